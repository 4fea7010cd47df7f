#!/usr/bin/env bash
# The README's test command, and CI's (.ci/run): installs the dependencies; builds everything with
# GCC under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer and runs the whole
# CTest suite there, the catalogue of bad inputs included (scripts/test-sanitizers.sh, build-asan/);
# then a bounded run of each loader's fuzz harness (scripts/test-fuzz.sh, build-fuzz/).
# The same suite on the optimised build that the tool runs is scripts/test-release.sh (build/).
# Measured on an idle 2-core machine, from a fresh clone: this command took 16 min 36 s (the
# sanitized build about 11 min, its suite of 402 tests 4 min 11 s, the fuzz build and its runs of
# 10 s per harness about 1.5 min); the Release build and its suite would add about 5.5 min, and
# CI's machine has run about 4-13% slower than this one, beyond its budget of 20. So CI runs the
# stricter suite: it compiles the same sources, with every response kernel, and compares its
# results with the committed ones, which the Release build wrote.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/test-sanitizers.sh
scripts/test-fuzz.sh
