#!/usr/bin/env bash
# Configures a build folder with CMake's Ninja generator:
#   scripts/configure.sh DIR [cmake options...]
# Ninja compiles a layer's files while the layers below it are still linking. With the Makefile
# generator each library waits for the one it links, and the layers with one or two large files
# (the model, the interventions) left one of 2 cores idle: the sanitized build took about 10
# minutes that way against 6 with Ninja. A folder configured before with another generator is
# configured afresh (its cache is removed; the objects are rebuilt).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$1
shift
if [ -f "$dir/CMakeCache.txt" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$dir/CMakeCache.txt"; then
  rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
fi
cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
