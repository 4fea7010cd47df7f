#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job on the shipped default problem:
# the frequency response of the published default model across 4-12 Hz, into results/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
mkdir -p results/default
build/tremor response --model problems/models/corie2019_default.json --band 4:12:0.5 \
  --out results/default/response.json
build/tremor response --model problems/models/corie2019_default.json --band 4:12:0.5 --format csv \
  --out results/default/response.csv
echo "wrote results/default/response.json and response.csv"
