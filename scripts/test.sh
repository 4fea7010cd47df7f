#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite through CTest (2 jobs); then the
# checked builds: the same suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (scripts/test-sanitizers.sh, build-asan/) and a bounded run of each loader's fuzz harness
# (scripts/test-fuzz.sh, build-fuzz/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
(cd build && ctest -j2 --output-on-failure)
scripts/test-sanitizers.sh
scripts/test-fuzz.sh
