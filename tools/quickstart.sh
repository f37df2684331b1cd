#!/usr/bin/env bash
# From a fresh Debian 12 machine to the main job: installs what is missing, builds, runs it.
#   tools/quickstart.sh [OUT]      (default OUT=emnav-quickstart)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
BUILD=${EMNAV_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j "$(nproc)" --target emnav
E="$BUILD/emnav"
[[ -x "$E" ]] || E="$BUILD/tools/emnav"
OUT=${1:-emnav-quickstart}
mkdir -p "$OUT"

echo "== 1/5 a 36-view panorama of the shipped example scene"
"$E" render --scene scenes/example/two_rooms.glb --position 2.0,2.0,1.5 --size 320x240 --out "$OUT/render"
echo "== 2/5 procedural houses"
[[ -f "$OUT/houses/houses.json" ]] || "$E" gen-houses --count 6 --seed 1 --out "$OUT/houses"
echo "== 3/5 nav graphs and VLN/NDH tasks"
[[ -f "$OUT/tasks/stats.json" ]] || "$E" gen-tasks --houses "$OUT/houses" --out "$OUT/tasks" --vln-per-house 8 --ndh-per-house 2
echo "== 4/5 baselines on val_unseen"
for task in R2R NDH; do
  for agent in shortest random stop; do
    "$E" eval --tasks "$OUT/tasks/${task}_val_unseen.json" --graphs "$OUT/tasks/graphs" --baseline "$agent" \
      --out "$OUT/eval/${task}_val_unseen_${agent}.json"
  done
done
echo "== 5/5 an image-log rollout of the shortest-path agent"
"$E" rollout --houses "$OUT/houses" --tasks "$OUT/tasks/R2R_val_unseen.json" --baseline shortest --episodes 3 \
  --size 320x240 --out "$OUT/rollout"
echo "quickstart: panorama in $OUT/render, houses in $OUT/houses, tasks in $OUT/tasks,"
echo "            metrics in $OUT/eval, rollout log in $OUT/rollout/index.html"
