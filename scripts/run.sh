#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job on the shipped default problem:
# which single intervention (orthosis at one DOF, weighted utensil, or toxin in up to two
# muscles) best reduces a 6 Hz tremor on the published default model. Writes results/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh tremor  # only the command; scripts/test.sh builds the tests
build/tremor optimise problems/default.json --out results/default --force
echo "Read results/default/ranking.md"
