#!/usr/bin/env bash
# The sanitizer and fuzzing guard (CI runs it after the tests; tests/fuzz/README.md):
#   1. a clang build with AddressSanitizer + UndefinedBehaviorSanitizer of every target that does
#      not link LibTorch (simulator, metrics, MOT I/O, baselines, the scenario and run-config
#      readers) and their unit tests, run under the sanitizers;
#   2. each libFuzzer target for FUZZ_SECONDS (default 30) on its seed corpus.
# Usage: tests/sanitizer/check.sh [BUILD_DIR]   (default build-sanitize; FUZZ_SECONDS=0 skips 2)
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build-sanitize}"
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLDTRACK_WITH_TORCH=OFF -DLDTRACK_SANITIZE=ON -DLDTRACK_BUILD_FUZZERS=ON \
  -DLDTRACK_BUILD_BENCHMARKS=OFF -DLDTRACK_WERROR=ON
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
if [ "${FUZZ_SECONDS:-30}" != 0 ]; then
  tests/fuzz/run_fuzzers.sh "$build" "${FUZZ_SECONDS:-30}"
fi
