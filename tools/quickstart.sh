#!/usr/bin/env bash
# From a fresh Debian 12 machine to the main job: installs what is missing, builds, runs it.
#   tools/quickstart.sh [OUT]      (default OUT=emnav-demo)
# The main job is `emnav demo`: 110 generated houses (60 train, 20 val_unseen, 30 test) -> nav graphs -> renders -> view CNN and
# features -> VLN and NDH tasks -> the multitask environment-agnostic agent trained -> its
# evaluation against the random and shortest-path agents (OUT/summary.json), then an image-log
# rollout of the trained agent. The demo takes about 4 minutes on 2 cores after the build; a
# second run reuses the work.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
BUILD=${EMNAV_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j "$(nproc)" --target emnav
# The Python modules into Debian's python3 (import emnav, MatterSim, emnav_agent), built in the
# same build folder (docs/python.md). Not fatal: the demo does not need them.
echo "== Python modules: pip install into /usr/bin/python3"
EMNAV_CMAKE_BUILD_DIR="$(cd "$BUILD" && pwd)" /usr/bin/python3 -m pip install -q --no-build-isolation --no-deps --no-index \
  --break-system-packages . ||
  echo "quickstart: warning: the Python modules were not installed (see above); PYTHONPATH=$BUILD/python works"
E="$BUILD/emnav"
[[ -x "$E" ]] || E="$BUILD/tools/emnav"
OUT=${1:-emnav-demo}

"$E" demo --out "$OUT"
echo "== rollout: image logs of the trained agent on 3 val_unseen episodes"
"$E" rollout --run "$OUT/run" --houses "$OUT/houses" --tasks "$OUT/tasks/R2R_val_unseen.json" --episodes 3 \
  --size 320x240 --out "$OUT/rollout"
echo "quickstart: table in $OUT/summary.json, rollout log in $OUT/rollout/index.html"
