#!/usr/bin/env bash
# The project's tests: set up and build if needed (scripts/setup.sh), then
# run the pytest suite under validation/ in the project's environment.
# Extra arguments go to pytest.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

bash "$top/scripts/setup.sh"
. "$top/scripts/env.sh"

cd "$top"
python3 -m pytest validation -ra "$@"
