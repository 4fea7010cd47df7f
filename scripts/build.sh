#!/usr/bin/env bash
# Installs the dependencies (Debian packages), then configures and builds into build/.
# With arguments, builds only those targets (scripts/run.sh builds just `tremor`); without, all.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/configure.sh build -DCMAKE_BUILD_TYPE=Release
if [ $# -gt 0 ]; then
  for target in "$@"; do cmake --build build -j2 --target "$target"; done
else
  cmake --build build -j2
fi
