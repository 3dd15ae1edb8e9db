#!/usr/bin/env bash
# The project's main job: set up and build (scripts/setup.sh), then collide
# the paper's Fig. 4 pair without and with cohesion through the calculator
# cohesiveCollide, and draw the regime map of that pair.
# Output: validation/fig4Pair/{classic,cohesive}.jsonl and regimeMap.png
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

bash "$top/scripts/setup.sh"
. "$top/scripts/env.sh"

cd "$top/validation/fig4Pair"
for case in classic cohesive; do
    cohesiveCollide "$case.dict" > "$case.jsonl"
    echo "== Fig. 4 pair, $case:"
    cat "$case.jsonl"
done
python3 "$top/scripts/regimeMap.py" --d1 15e-6 --d2 10e-6 -o regimeMap.png
echo "== main job done: results in validation/fig4Pair/"
