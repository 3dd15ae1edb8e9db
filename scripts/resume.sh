#!/bin/bash
#------------------------------------------------------------------------------
# Continue a run from its last complete write (doc/resume.md):
#
#     scripts/resume.sh [-check] [-serial | -parallel | -decompose
#                       [-decomposeParDict FILE]] [-reconstruct] CASE
#
# Incomplete later time directories become <time>.incomplete-<n> (never
# deleted); the collision records a reconstructed write lacks are written;
# the case's application continues from there in log.<application>.resume-<n>.
# The work is done by the project's Python package, cohesivehs.resume.
#------------------------------------------------------------------------------
here=$(cd "$(dirname "$0")" && pwd)

# The OpenFOAM environment of scripts/env.sh, when the shell lacks it
if [ -z "${WM_PROJECT_DIR:-}" ] || ! command -v foamDictionary > /dev/null 2>&1
then
    . "$here/env.sh"
fi

PYTHONPATH=$here${PYTHONPATH:+:$PYTHONPATH} exec python3 -m cohesivehs.resume "$@"

#------------------------------------------------------------------------------
