#!/usr/bin/env bash
# The project's main job: set up and build (scripts/setup.sh), then collide
# the paper's Fig. 4 pair without and with cohesion through the calculator
# cohesiveCollide, draw the regime map of that pair, and run the pair in
# OpenFOAM's cloud (tutorials/twoParticleCollision) and draw its Fig. 4.
# Output: validation/fig4Pair/{classic,cohesive}.jsonl, regimeMap.png and
# tutorials/twoParticleCollision/fig4.png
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

# The same pair in OpenFOAM's cloud (icoUncoupledKinematicParcelFoam)
"$top/tutorials/twoParticleCollision/Allclean" >/dev/null
"$top/tutorials/twoParticleCollision/Allrun"
echo "== main job done: validation/fig4Pair/ (calculator, regime map),"
echo "   tutorials/twoParticleCollision/fig4.png (the cloud's Fig. 4)"
