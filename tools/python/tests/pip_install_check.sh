#!/usr/bin/env bash
# `pip install --no-build-isolation .` into a fresh venv (Debian's python3, system site
# packages for numpy), reusing the CMake build BUILD_DIR; then both modules import from the
# venv, outside the source tree.
#   tools/python/tests/pip_install_check.sh PYTHON SOURCE_DIR BUILD_DIR
set -euo pipefail
python=$1 src=$2 build=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages "$work/venv"
(cd "$src" && EMNAV_CMAKE_BUILD_DIR=$build "$work/venv/bin/pip" install -q --no-build-isolation --no-deps \
  --no-index .)
cd "$work"
"$work/venv/bin/python" - "$work/venv" <<'PY'
import sys
import MatterSim
import emnav
import emnav_agent
venv = sys.argv[1]
for m in (emnav, MatterSim, emnav_agent):
    assert m.__file__.startswith(venv), (m.__name__, m.__file__)
try:
    emnav.load_graph("missing_connectivity.json")
except ValueError as e:
    assert "missing_connectivity.json" in str(e), e
else:
    raise AssertionError("no error for a missing graph")
print("installed:", emnav.__file__)
PY
