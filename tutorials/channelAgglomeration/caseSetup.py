#!/usr/bin/env python3
"""Options, defaults and derived values of the channelAgglomeration tutorial:
./Allrun passes its options here, and this writes the cases'
system/caseParameters (cohesivehs.cases.channel, where the options and
their defaults are set; in the shell of scripts/env.sh).

    python3 caseSetup.py -help
    python3 caseSetup.py -particles 50 -endTime 0.0005
    python3 caseSetup.py -restoreDefaults   # the files as in git
"""
import os
import sys

try:
    from cohesivehs.cases.channel import main
except ModuleNotFoundError as err:
    if err.name != "cohesivehs":
        raise
    sys.exit("caseSetup.py: the project's Python package is not on the path: "
             "source scripts/env.sh first")

if __name__ == "__main__":
    sys.exit(main(folder=os.path.dirname(os.path.abspath(__file__))))
