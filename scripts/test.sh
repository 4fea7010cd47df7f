#!/usr/bin/env bash
# The README's test command, and CI's (.ci/run): installs the dependencies; builds everything with
# GCC under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer and runs the whole
# CTest suite there, the catalogue of bad inputs included (scripts/test-sanitizers.sh, build-asan/);
# then a bounded run of each loader's fuzz harness (scripts/test-fuzz.sh, build-fuzz/).
# The same suite on the optimised build that the tool runs is scripts/test-release.sh (build/).
# Measured on an idle 2-core machine: the sanitized build 12 CPU-minutes (6 min) and its suite
# 3.7 min; the Release build 9 CPU-minutes (4.5 min) and its suite 0.7 min; the fuzz build and runs
# 2.5 min. Both suites would take about 18 minutes here, and CI's machine ran 20% slower than this
# one, beyond its budget of 20. So CI runs the stricter one: it compiles the same sources, with
# every response kernel, and compares its results with the committed ones, which the Release
# build wrote.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/test-sanitizers.sh
scripts/test-fuzz.sh
