#!/usr/bin/env bash
# Installs the Debian 12 packages emnav needs; skips what is already present.
#   tools/install-deps.sh           build + run dependencies
#   tools/install-deps.sh --test    also what the tests need: the real meshes they render
#                                   (assimp-testmodels, Sweet Home 3D), clang for the fuzzers, ...
set -euo pipefail

pkgs=(
  cmake g++ ninja-build pkg-config ccache
  libassimp-dev libembree-dev libosmesa6-dev libbullet-dev libompl-dev libeigen3-dev
  libtorch-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libstb-dev
  libgtest-dev libbenchmark-dev libpng-dev zlib1g-dev
  libgif-dev  # rollout GIFs (sim/gif_writer.cpp)
  libtinyxml2-dev libminizip-dev libglu1-mesa-dev  # Sweet Home 3D import (assets/sweethome_*)
  libhdf5-dev  # `emnav features --export hdf5` (agent/formats/feature_export.h)
  sweethome3d  # its jar's default furniture catalog: `emnav import` of Sweet Home 3D homes
  sweethome3d-furniture  # 5 more libraries of models: `gen-houses --furniture catalog`
  # Debian's libtorch falls back to the netlib reference BLAS (30x slower) without this;
  # the pthread OpenBLAS build ignores torch's thread count, so the openmp one it is.
  libopenblas0-openmp
  # c10d's ProcessGroupGloo headers
  libgloo-dev
  # `emnav experiment`'s plots (tools/plot_experiment.py, run by /usr/bin/python3)
  python3-matplotlib
  # the Python modules (tools/python/: pybind11, built against Debian's python3 and numpy)
  pybind11-dev python3-dev python3-numpy
  # `pip install --no-build-isolation .` (pyproject.toml: setuptools driving CMake), into a venv
  python3-pip python3-setuptools python3-venv
)
if [[ "${1:-}" == "--test" ]]; then
  pkgs+=(assimp-testmodels)
  pkgs+=(chromium)  # tests/test_rollout_cli (RolloutHtml): rollout pages in a headless browser
  pkgs+=(unzip)  # real OBJ+MTL furniture unpacked for tests/test_assets_real_meshes
  pkgs+=(clang-format)  # tests: the code follows .clang-format (tools/format.sh --check)
  pkgs+=(python3-pytest)  # tests: the Python modules' suites (tools/python/tests)
  pkgs+=(python3-h5py)  # tests: exported HDF5 features read as VLN codebases read them
  pkgs+=(clang libclang-rt-14-dev)  # tools/fuzz.sh: libFuzzer, ASan and UBSan (the test command's smoke run)
fi

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
