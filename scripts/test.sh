#!/usr/bin/env bash
# The project's tests: set up and build if needed (scripts/setup.sh), then
# run the pytest suite under validation/ in the project's environment.
# Extra arguments go to pytest. The tiers are folders, each marked by
# validation/conftest.py: -m fast (validation/unit, 2 to 3 minutes), -m cloud
# (validation/cloud, serial OpenFOAM runs), -m mpi (validation/parallel,
# decomposed runs); -m "not mpi" where mpirun cannot run. The script's exit
# status is pytest's, 5 (no test collected, e.g. a -m or -k that selects
# none) included: an error.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

bash "$top/scripts/setup.sh"
. "$top/scripts/env.sh"

cd "$top"
python3 -m pytest validation -ra "$@"
