#!/usr/bin/env bash
# Installs every dependency from Debian's packages and builds the project (Release). clang,
# libclang-rt-14-dev and llvm serve the sanitizer and fuzzing build (tests/sanitizer/check.sh).
# Usage: ./setup.sh [--no-build]
# LDTRACK_CMAKE_ARGS (environment) adds CMake options, e.g. -DLDTRACK_WERROR=ON as CI does.
set -euo pipefail
cd "$(dirname "$0")"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake pkg-config \
  libmujoco-dev libosmesa6-dev libgl-dev \
  libopencv-dev libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml-dev \
  libtorch-dev libopenblas0-pthread \
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  ffmpeg slurm-wlm python3 \
  clang libclang-rt-14-dev llvm
if [ "${1:-}" != "--no-build" ]; then
  # shellcheck disable=SC2086  # LDTRACK_CMAKE_ARGS holds several words
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${LDTRACK_CMAKE_ARGS:-}
  cmake --build build -j"$(nproc)"
fi
