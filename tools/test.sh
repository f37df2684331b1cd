#!/usr/bin/env bash
# Installs what is missing, builds everything and runs every test (CTest), then a 60-second
# libFuzzer smoke run of each reader (tools/fuzz.sh smoke; its clang build is BUILD-fuzz).
#   tools/test.sh [extra ctest args]
#   EMNAV_FUZZ_SMOKE=0 tools/test.sh ...   without the smoke run (about 6 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh --test
BUILD=${EMNAV_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j "$(nproc)"
(cd "$BUILD" && ctest --output-on-failure -j "$(nproc)" "$@")
if [[ ${EMNAV_FUZZ_SMOKE:-1} != 0 ]]; then
  build=$(cd "$BUILD" && pwd)
  echo "fuzz smoke run (tools/fuzz.sh smoke 60; corpus and logs in $build-fuzz)"
  EMNAV_FUZZ_DIR="$build-fuzz" EMNAV_BINARY="$build/tools/emnav" EMNAV_FUZZ_JOBS=$(nproc) \
    bash tools/fuzz.sh smoke "${EMNAV_FUZZ_SECONDS:-60}"
fi
