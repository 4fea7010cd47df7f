#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite through CTest (2 jobs); then a
# bounded run of each loader's fuzz harness (scripts/test-fuzz.sh, build-fuzz/).
# The same suite under AddressSanitizer and UndefinedBehaviorSanitizer is scripts/test-sanitizers.sh
# (build-asan/): on 2 cores its build alone takes about 30 minutes of CPU, beyond this command's
# budget of 20 minutes, so it is run on its own (README, "Sanitizers and fuzzing").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
(cd build && ctest -j2 --output-on-failure)
scripts/test-fuzz.sh
