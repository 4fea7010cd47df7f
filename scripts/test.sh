#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite through CTest (2 jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
ctest -j2 --output-on-failure
