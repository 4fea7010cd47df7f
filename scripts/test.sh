#!/usr/bin/env bash
# The README's test command, and CI's (.ci/run): installs the dependencies; builds everything with
# GCC under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer and runs the whole
# CTest suite there, the catalogue of bad inputs included (scripts/test-sanitizers.sh, build-asan/);
# then a bounded run of each loader's fuzz harness (scripts/test-fuzz.sh, build-fuzz/).
# The same suite on the optimised build that the tool runs is scripts/test-release.sh (build/).
# Measured on an idle 2-core machine, from a fresh clone with the packages installed: this command
# took 14 min 48 s (the sanitized build, with the Python module, about 9 min; its suite of 406 tests,
# the module's pytest files among them, 4 min 9 s; the fuzz build and its runs of 10 s per harness
# about 1.5 min); a second run, when the machine compiled 40% slower (the same build took 1324 s
# of CPU instead of 934), took 17 min 6 s. Installing the packages on a fresh machine adds about
# 1 min (48 s here for the Python module's). The Release build and its suite would add about 5.5 min, and CI's machine has
# run about 4-13% slower than this one, beyond its budget of 20. So CI runs the stricter suite: it
# compiles the same sources, with every response kernel, and compares its results with the
# committed ones, which the Release build wrote.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/test-sanitizers.sh
scripts/test-fuzz.sh
