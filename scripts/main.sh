#!/usr/bin/env bash
# The project's main job, on a fresh Debian 12 machine or again:
#   1. set up and build (scripts/setup.sh);
#   2. the paper's Fig. 4 pair through the calculator cohesiveCollide, and
#      its regime map (validation/fig4Pair/);
#   3. the same pair in OpenFOAM's cloud and its Fig. 4
#      (tutorials/twoParticleCollision/fig4.png);
#   4. the paper's channel: the developed laminar flow, the particles, and
#      Figs. 6 and 7 (tutorials/channelAgglomeration/{particles,collisions}.png).
# Options go to the channel's Allrun, e.g.
#   bash scripts/main.sh -particles 5000 -endTime 0.05      (a quick look)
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

echo "== The Fig. 4 pair in the cloud"
"$top/tutorials/twoParticleCollision/Allclean" >/dev/null
"$top/tutorials/twoParticleCollision/Allrun"

echo "== The channel (Figs. 5-7)"
"$top/tutorials/channelAgglomeration/Allrun" "$@"

echo "== main job done:"
echo "   validation/fig4Pair/: the calculator's Fig. 4 pair, regimeMap.png"
echo "   tutorials/twoParticleCollision/fig4.png: Fig. 4 from the cloud"
echo "   tutorials/channelAgglomeration/collisions.png: Fig. 7"
echo "   tutorials/channelAgglomeration/particles.png: Fig. 6"
