#!/usr/bin/env bash
# The README's test command, and CI's (.ci/run): installs the dependencies; builds everything with
# GCC under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer and runs the whole
# CTest suite there, the catalogue of bad inputs included (scripts/test-sanitizers.sh, build-asan/);
# then a bounded run of each loader's fuzz harness (scripts/test-fuzz.sh, build-fuzz/).
# The same suite on the optimised build that the tool runs is scripts/test-release.sh (build/).
# Measured on an idle 2-core machine, from a fresh clone: this command took 17 min 49 s with the
# reflex loop's tests (the sanitized build about 8 min, its suite 6.5 min, the fuzz build and runs
# 3 min with 20 s per harness; the harnesses now run 10 s each, about 30 s less); the Release build
# and its suite would add about 5.5 min, and CI's machine has run about 13% slower than this one,
# beyond its budget of 20. So CI runs the stricter suite: it compiles the same sources, with every
# response kernel, and compares its results with the committed ones, which the Release build wrote.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/test-sanitizers.sh
scripts/test-fuzz.sh
