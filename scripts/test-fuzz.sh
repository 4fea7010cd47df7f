#!/usr/bin/env bash
# Builds the libFuzzer harnesses of the loaders (build-fuzz/, Clang, TREMOR_FUZZ: the loaders'
# files only) and runs them through CTest: each harness loads its shipped seeds, then fuzzes for
# TREMOR_FUZZ_SECONDS (default 10) seconds. scripts/test.sh runs it last; scripts/fuzz-long.sh
# runs one harness for longer.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/configure.sh build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DTREMOR_FUZZ=ON \
      -DTREMOR_FUZZ_SECONDS="${TREMOR_FUZZ_SECONDS:-10}"
cmake --build build-fuzz -j2
cd build-fuzz
ctest -j2 --output-on-failure
