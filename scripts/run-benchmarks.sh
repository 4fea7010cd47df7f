#!/usr/bin/env bash
# The response benchmark: G(jw) of the default 7 x 15 model on one core, from the C++ core, from
# NumPy (batched solve over the frequencies) and from Octave's control package (freqresp on the
# equivalent state space), on the same model file and the same frequency grid, each peer's result
# checked against the C++ one. Prints the time per frequency point of each, the ratios, the flop
# count of a point and the floor it implies on this machine (one core's measured peak).
#
# Installs what it needs (build dependencies, python3-numpy, octave, octave-control) only if
# missing, so running it twice is safe. Results: build/benchmark-results/ (JSON of every run).
set -euo pipefail
cd "$(dirname "$0")/.."

model=problems/models/corie2019_default.json
frequencies=1000
band=4:12
out=build/benchmark-results

# --- dependencies: Debian packages, installed only if missing -------------------------------
scripts/install-deps.sh
peers=(python3-numpy octave octave-control)
missing=()
for p in "${peers[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "run-benchmarks: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  # Without recommends: the peers keep the system's BLAS/LAPACK (the summary names the libraries).
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# --- build -------------------------------------------------------------------------------------
scripts/configure.sh build -DCMAKE_BUILD_TYPE=Release -DTREMOR_BUILD_BENCHMARKS=ON
cmake --build build -j2 --target tremor_benchmarks

# --- run: one core, every engine single-threaded ------------------------------------------------
mkdir -p "$out"
rm -f "$out"/*.json
pin=()
if command -v taskset >/dev/null 2>&1; then pin=(taskset -c 0); fi
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
uptime > "$out/load.txt" || true

# Other work on the machine slows whichever engine happens to run alongside it, so the three run
# in two interleaved rounds and each keeps its fastest repetition over both.
for round in 1 2; do
  echo "run-benchmarks: round $round: C++"
  # (Debian's libbenchmark reports itself "built as DEBUG": that is the library's own bookkeeping,
  # the code timed is this project's Release build.)
  "${pin[@]}" build/benchmarks/tremor_benchmarks --model="$model" --frequencies="$frequencies" --band="$band" \
    --export="$out" --benchmark_repetitions=15 --benchmark_min_time=0.05 \
    --benchmark_out="$out/cpp_$round.json" --benchmark_out_format=json >"$out/cpp_$round.log" 2>&1 ||
    { cat "$out/cpp_$round.log"; exit 1; }
  echo "run-benchmarks: round $round: NumPy"
  "${pin[@]}" /usr/bin/python3 benchmarks/peers/numpy_response.py "$model" "$out" \
    --repetitions 100 --json "$out/numpy_$round.json" >/dev/null
  echo "run-benchmarks: round $round: Octave"
  # Octave 7 prints "error: ignoring const execution_exception& while preparing to exit" on leaving
  # once the control package is loaded (Octave bug #62515, harmless); that line is dropped.
  "${pin[@]}" octave-cli --no-gui --norc --quiet benchmarks/peers/octave_response.m "$model" "$out" 6 \
    "$out/octave_$round.json" > /dev/null 2> >(grep -v "ignoring const execution_exception" >&2)
done
uptime >> "$out/load.txt" || true

# --- summary -------------------------------------------------------------------------------------
/usr/bin/python3 - "$out" <<'PY'
import glob, json, os, platform, sys

out = sys.argv[1]
cpp_runs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(out, "cpp_*.json")))]
numpy_runs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(out, "numpy_*.json")))]
octave_runs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(out, "octave_*.json")))]
context = cpp_runs[0]["context"]

def cpp_stat(name, counter):
    values = [b[counter] for run in cpp_runs for b in run["benchmarks"]
              if b.get("run_name") == name and b.get("run_type") == "iteration"]
    values.sort()
    return values

def peer(runs):
    return (min(r["seconds_per_point_min"] for r in runs),
            sorted(r["seconds_per_point_median"] for r in runs)[len(runs) // 2],
            max(r["max_relative_difference_vs_cpp"] for r in runs))

batched = cpp_stat("response/full_batched", "seconds_per_point")
single = cpp_stat("response/full", "seconds_per_point")
eigen = cpp_stat("response/full_eigen_partial_piv_lu", "seconds_per_point")
core = batched  # the ratios: the peers also compute the whole grid at once
rows = [
    ("C++ core, ResponseBatch::full (batched)", batched[0], batched[len(batched) // 2],
     float(context["max_relative_difference_batched_vs_eigen_lu"])),
    ("C++ ResponseWorkspace::full (one point)", single[0], single[len(single) // 2],
     float(context["max_relative_difference_kernel_vs_eigen_lu"])),
    ("C++ same, Eigen PartialPivLU (old)", eigen[0], eigen[len(eigen) // 2], None),
    ("NumPy %s batched solve" % numpy_runs[0]["numpy_version"],) + peer(numpy_runs),
    ("Octave %s control %s freqresp" % (octave_runs[0]["octave_version"], octave_runs[0]["control_version"]),)
    + peer(octave_runs),
]
peaks = {}
for isa in ("fma_avx512", "fma_avx2", "mul_add_sse2"):
    rates = cpp_stat("peak/" + isa, "flops_per_second")
    if rates:
        peaks[isa] = rates[-1]
best_isa = max(peaks, key=peaks.get)

print()
print("Response benchmark: G(jw) of %s (%s DOF x %s muscles), %s frequencies %s-%s Hz, one core"
      % (context["model"], context["dofs"], context["muscles"], context["frequency_points"],
         context["band_low_hz"], context["band_high_hz"]))
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
print("machine: %s (%s CPUs); load average before / after: %s" % (
    cpu, context.get("num_cpus", "?"),
    " / ".join(l.split("load average:")[-1].strip() for l in open(os.path.join(out, "load.txt")))))
print()
print("%-42s %12s %12s %12s %14s" % ("", "ns/point", "ns/point", "ratio to", "max rel diff"))
print("%-42s %12s %12s %12s %14s" % ("", "(fastest)", "(median)", "C++ core", "vs reference"))
for name, fastest, median, diff in rows:
    print("%-42s %12.1f %12.1f %11.1fx %14s" % (
        name, fastest * 1e9, median * 1e9, fastest / core[0], "-" if diff is None else "%.1e" % diff))
print("(fastest: best repetition over both rounds, the ratios use it; median: a typical repetition;")
print(" reference: Eigen's PartialPivLU for the C++ kernels, the C++ core for the peers)")
print()
print("BLAS/LAPACK used by NumPy: %s" % ", ".join(numpy_runs[0]["linear_algebra_libraries"]) )
print("BLAS/LAPACK used by Octave: %s; %s" % (octave_runs[0]["blas"], octave_runs[0]["lapack"]))
print()
print("one core's peak (multiply-add chains): " + ", ".join(
    "%s %.1f GFLOP/s" % (k, v / 1e9) for k, v in sorted(peaks.items(), key=lambda kv: -kv[1])))

def floor_line(label, flops, seconds):
    floor = flops / peaks[best_isa]
    print("%s: %.0f flops / %.1f GFLOP/s = %.1f ns per point floor; takes %.1f ns: %.0f%% of peak "
          "(%.1f GFLOP/s), %.1fx the floor"
          % (label, flops, peaks[best_isa] / 1e9, floor * 1e9, seconds * 1e9, 100 * floor / seconds,
             flops / seconds / 1e9, seconds / floor))

print("flops per point, LU with partial pivoting (a complex multiply-add counted as 8): Z %s, G1 %s, "
      "M diag(G1) %s, LU %s, forward+back substitution %s"
      % (context["flops_dynamic_stiffness"], context["flops_excitation_gains"],
         context["flops_right_hand_side"], context["flops_factorisation"], context["flops_substitution"]))
floor_line("  ResponseWorkspace::full", float(context["flops_per_point"]), single[0])
print("flops per point, batched (symmetric sweep, zeros of M skipped%s): Z %s, G1 %s, inverse %s, "
      "Z^-1 M %s, times G1 %s"
      % ("" if context["model_exactly_symmetric"] == "1" else "; NOTE: this model is not exactly symmetric, "
         "so Gauss-Jordan ran and the count is low",
         context["batched_flops_dynamic_stiffness"], context["batched_flops_excitation_gains"],
         context["batched_flops_inverse"], context["batched_flops_product"], context["batched_flops_gains_applied"]))
floor_line("  ResponseBatch::full", float(context["batched_flops_per_point"]), batched[0])
numpy_ratio = rows[3][1] / core[0]
octave_ratio = rows[4][1] / core[0]
print("targets: >= 20x NumPy: %.1fx (%s); >= 100x Octave: %.1fx (%s)" % (
    numpy_ratio, "met" if numpy_ratio >= 20 else "NOT met",
    octave_ratio, "met" if octave_ratio >= 100 else "NOT met"))
worst = max(r[3] for r in rows if r[3] is not None)
if worst > 1e-9:
    print("results DISAGREE (max relative difference %.2e)" % worst)
    sys.exit(1)
PY
