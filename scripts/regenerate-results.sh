#!/usr/bin/env bash
# Rebuilds every committed results folder from the shipped problems (run after a change that
# moves a number; the tests compare the committed analysis.json and sweep.json with fresh runs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh tremor >/dev/null
t=build/tremor
for p in corie2019 davidson2017 postures reflex; do $t analyse "problems/$p.json" --out "results/$p" --force --quiet; done
$t sweep problems/principles56.json --out results/principles56 --force --quiet
$t evaluate problems/evaluate_example.json --out results/evaluate_example --force --quiet
$t evaluate problems/orthosis_cuffs.json --out results/orthosis_cuffs --force --quiet
for p in default inertia stiffness_orthosis utensil toxin robust_postures nlopt_vs_ipopt absorber absorber_gebai default_reflex population_small population_default patient_example; do
  $t optimise "problems/$p.json" --out "results/$p" --force --quiet
done
$t fit-input problems/measurements/patient_example.json --model problems/models/corie2019_default.json --out results/fit_input_example --force --quiet
$t fit-input problems/measurements/patient_series.json --model problems/models/corie2019_default.json --out results/fit_input_series --force --quiet
echo "regenerated: $(ls results | tr '\n' ' ')"
