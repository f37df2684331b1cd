#!/usr/bin/env bash
# From a fresh Debian 12 machine to the main job: installs what is missing, builds, runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
BUILD=${EMNAV_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j "$(nproc)" --target emnav
OUT=${1:-emnav-quickstart}
# The main job for now: a 36-view panorama of the shipped example scene.
"$BUILD/emnav" render --scene scenes/example/two_rooms.glb --position 2.0,2.0,1.5 --out "$OUT"
echo "quickstart: wrote $OUT"
