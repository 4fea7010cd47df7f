#!/usr/bin/env bash
# Runs one libFuzzer harness of the loaders for long, at low priority (nice -n 10):
#   scripts/fuzz-long.sh HARNESS --seconds N [libFuzzer options...]
#   scripts/fuzz-long.sh HARNESS --runs N [libFuzzer options...]
# HARNESS is model, analysis, evaluate, sweep or optimise. Builds build-fuzz/ first (as
# scripts/test-fuzz.sh). The corpus grows in build-fuzz/tests/fuzz/corpus/HARNESS/, a failing
# input is saved as build-fuzz/tests/fuzz/findings/HARNESS-crash-... (or -leak-, -timeout-, -oom-);
# run the harness on that file alone to see the report again. Keep an input worth keeping as a
# regression seed in tests/fuzz/seeds/HARNESS/.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: scripts/fuzz-long.sh model|analysis|evaluate|sweep|optimise --seconds N|--runs N [libFuzzer options]" >&2; exit 2; }
[ $# -ge 3 ] || usage
harness=$1
case "$harness" in model | analysis | evaluate | sweep | optimise) ;; *) usage ;; esac
case "$2" in
  --seconds) limit="-max_total_time=$3" ;;
  --runs) limit="-runs=$3" ;;
  *) usage ;;
esac
[[ "$3" =~ ^[0-9]+$ ]] || usage
shift 3

scripts/install-deps.sh >/dev/null
scripts/configure.sh build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DTREMOR_FUZZ=ON
cmake --build build-fuzz -j2 --target "tremor_fuzz_$harness"

dir=build-fuzz/tests/fuzz
case "$harness" in model) dict=model ;; analysis) dict=analysis_problem ;; *) dict=intervention_problem ;; esac
exec nice -n 10 "$dir/tremor_fuzz_$harness" "$limit" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -dict="tests/fuzz/$dict.dict" -artifact_prefix="$dir/findings/$harness-" "$@" \
  "$dir/corpus/$harness" "$dir/seeds/$harness" "tests/fuzz/seeds/$harness"
