#!/usr/bin/env bash
# Installs what is missing, builds everything and runs every test (CTest), then a 60-second
# libFuzzer smoke run of each reader (tools/fuzz.sh all 60; its clang build is BUILD-fuzz).
#   tools/test.sh [extra ctest args]
#   EMNAV_FUZZ_SMOKE=0 tools/test.sh ...   without the smoke run (about 6 minutes on 2 cores)
#   tools/test.sh --sanitize [ctest args]  (or EMNAV_SANITIZE=1) the suite built with ASan and
#                                          UBSan in build-asan (tools/sanitizers/: the options and
#                                          suppressions, each explained); no smoke run
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=${EMNAV_SANITIZE:-0}
if [[ ${1:-} == --sanitize ]]; then
  sanitize=1
  shift
fi
bash tools/install-deps.sh --test
# The tests' scratch folders (and those of the emnav runs they start) go into the build tree,
# emptied before each run, instead of piling up in /tmp.
scratch() {
  TMPDIR="$(cd "$1" && pwd)/test-tmp"
  export TMPDIR TEST_TMPDIR=$TMPDIR
  rm -rf "$TMPDIR"
  mkdir -p "$TMPDIR"
}
if [[ $sanitize != 0 ]]; then
  BUILD=${EMNAV_BUILD_DIR:-build-asan}
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEMNAV_SANITIZE=ON >/dev/null
  cmake --build "$BUILD" -j "$(nproc)"
  san=$PWD/tools/sanitizers
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:$(grep -v '^#' "$san/asan.options" | paste -sd:)"
  export LSAN_OPTIONS="suppressions=$san/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$san/ubsan.supp"
  scratch "$BUILD"
  # The Python modules are skipped: an instrumented extension cannot load into Debian's
  # uninstrumented python3 without preloading libasan into the interpreter itself.
  (cd "$BUILD" && ctest --output-on-failure -j "$(nproc)" -E '^python_' "$@")
  exit 0
fi
BUILD=${EMNAV_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j "$(nproc)"
scratch "$BUILD"
(cd "$BUILD" && ctest --output-on-failure -j "$(nproc)" "$@")
if [[ ${EMNAV_FUZZ_SMOKE:-1} != 0 ]]; then
  build=$(cd "$BUILD" && pwd)
  echo "fuzz smoke run (tools/fuzz.sh all 60; corpus and logs in $build-fuzz)"
  EMNAV_FUZZ_DIR="$build-fuzz" EMNAV_BINARY="$build/tools/emnav" EMNAV_FUZZ_JOBS=$(nproc) EMNAV_FUZZ_SEED=1 \
    bash tools/fuzz.sh all "${EMNAV_FUZZ_SECONDS:-60}"
fi
