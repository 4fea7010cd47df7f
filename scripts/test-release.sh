#!/usr/bin/env bash
# The whole CTest suite on the optimised (Release) build that `scripts/run.sh` and the results use:
# installs the dependencies, builds into build/ and runs CTest with 2 jobs. scripts/test.sh runs the
# same suite under the sanitizers instead (README, "Sanitizers and fuzzing").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
(cd build && ctest -j2 --output-on-failure)
