#!/usr/bin/env bash
# The whole CTest suite, built with GCC under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer: configures build-asan/ with TREMOR_SANITIZE (-O1, assertions on, no
# benchmarks; the AVX2 and AVX-512 kernel copies uninstrumented) and runs CTest with 2 jobs.
# scripts/test.sh (the README's test command) runs it. A sanitizer report fails the test that
# triggered it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/configure.sh build-asan -DCMAKE_BUILD_TYPE=Debug -DTREMOR_SANITIZE=ON -DTREMOR_PYTHON=ON
cmake --build build-asan -j2
cd build-asan
ctest -j2 --output-on-failure
