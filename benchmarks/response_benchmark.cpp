// Time per frequency point of the 7x15 transfer matrix G(jw), against the flop count and the
// machine's floor (peak_flops.cpp), and against NumPy and Octave (benchmarks/peers/, compared by
// scripts/run-benchmarks.sh on the result this program exports).
//
// Own options (before or among Google Benchmark's --benchmark_* flags):
//   --model=PATH         limb model (default problems/models/corie2019_default.json)
//   --frequencies=N      points of the grid (default 1000)
//   --band=LO:HI         grid end points in Hz, both included (default 4:12)
//   --export=DIR         write DIR/frequencies_hz.f64 and DIR/response_full.f64 for the peers
// The closed reflex loop (response/full_closed_loop) runs on the model with its own feedback block,
// or with lab posture 1's when it has none, at kP = 0.28 (half the margin) with tendon organs on.
#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/response_batch.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/LU>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using tremor::Complex;
using tremor::LimbModel;
using tremor::ResponseWorkspace;

namespace {

// ---------------------------------------------------------------------------------------------
// Flop count of one frequency point, derived for the algorithm ResponseWorkspace::full uses.
// Real flops; a complex multiply-add counts 8 (4 multiplies, 4 adds), a complex multiply 6, a
// complex times a real 2, a complex reciprocal 1/(a+jb) = (a-jb)/(a^2+b^2) 6 (3 for a^2+b^2,
// 1 division, 2 scalings). Only the arithmetic the mathematics needs is counted: not the pivot
// checks (comparisons, as in LAPACK's counts), not the padding lanes of vectors, not the
// kernel's bookkeeping (the next pivot computed twice, U's rows divided by their diagonal).
struct FlopCount {
  double dynamic_stiffness = 0;  // Z = K - w^2 I + j w D
  double excitation_gains = 0;   // C_k / ((1 + j w t1)(1 + j w t2)), every muscle
  double right_hand_side = 0;    // M diag(g): real moment arm times complex gain
  double factorisation = 0;      // LU of Z with partial pivoting
  double substitution = 0;       // forward (unit L) and back (U) substitution, m columns
  double total() const { return dynamic_stiffness + excitation_gains + right_hand_side + factorisation + substitution; }
};

FlopCount response_flop_count(double n, double m) {
  FlopCount c;
  c.dynamic_stiffness = 1 + 3 * n * n;  // w^2 once; per entry a multiply and a subtract (real), a multiply (imaginary)
  // d = (1 + j a)(1 + j b) = (1 - ab) + j(a + b), a = w t1, b = w t2: 5; |d|^2: 3; C_k / |d|^2: 1;
  // times conj(d): 2.
  c.excitation_gains = m * (5 + 3 + 1 + 2);
  c.right_hand_side = 2 * n * m;
  // Step k leaves r = n-1-k rows below the pivot: r multipliers (complex multiply by the pivot's
  // reciprocal) and an r x r rank-1 update (complex multiply-adds); plus n pivot reciprocals
  // (the last one is needed by the back substitution). Leading term 8 n^3 / 3 as in LAPACK.
  for (double r = 1; r <= n - 1; ++r) c.factorisation += 6 * r + 8 * r * r;
  c.factorisation += 6 * n;
  // Per column: n(n-1)/2 multiply-adds below the unit diagonal, n(n-1)/2 above, n multiplies by
  // the pivots' reciprocals.
  c.substitution = m * (8 * n * (n - 1) / 2 + 8 * n * (n - 1) / 2 + 6 * n);
  return c;
}

// Flop count of one frequency point as ResponseBatch computes it for a model with exactly
// symmetric K, I, D (the default model): the symmetric sweep leaves -Z^-1, then G = Z^-1 M diag(G1)
// skipping the zeros of M. Same conventions as above; a complex times a real multiply-add is 4.
struct BatchedFlopCount {
  double dynamic_stiffness = 0;  // upper triangle of Z
  double excitation_gains = 0;
  double inverse = 0;            // symmetric sweep
  double product = 0;            // Z^-1 times the nonzero entries of M
  double gains_applied = 0;      // times diag(G1)
  double total() const { return dynamic_stiffness + excitation_gains + inverse + product + gains_applied; }
};

BatchedFlopCount batched_flop_count(const LimbModel& model) {
  const double n = static_cast<double>(model.dof_count()), m = static_cast<double>(model.muscle_count());
  BatchedFlopCount c;
  c.dynamic_stiffness = 1 + 3 * n * (n + 1) / 2;
  c.excitation_gains = m * (5 + 3 + 1 + 2);
  // Per step: the pivot's reciprocal, n-1 entries of its column divided by it, and the update of
  // the other n-1 rows' upper triangle, n(n-1)/2 complex multiply-adds.
  c.inverse = n * (6 + 6 * (n - 1) + 8 * n * (n - 1) / 2);
  c.product = 4 * n * static_cast<double>((model.moment_arm_m.array() != 0.0).count());
  c.gains_applied = 6 * n * m;
  return c;
}

// ---------------------------------------------------------------------------------------------
// The computation as first written with Eigen's dynamic-size PartialPivLU: kept as a baseline (how
// much the hand-laid-out kernel gains) and as an independent check of its result.
class EigenLuResponse {
 public:
  // Binds a copy of the model, as ResponseWorkspace does, so that both run under one template.
  explicit EigenLuResponse(const LimbModel& model)
      : model_(model), z_(model.dof_count(), model.dof_count()), gains_(model.muscle_count()), lu_(model.dof_count()) {}

  void full(double omega, Eigen::MatrixXcd& out) {
    for (Eigen::Index k = 0; k < gains_.size(); ++k) {
      const tremor::Muscle& mu = model_.muscles[static_cast<std::size_t>(k)];
      gains_(k) = mu.peak_force_n / (Complex(1.0, omega * mu.t1_s) * Complex(1.0, omega * mu.t2_s));
    }
    z_.real() = model_.stiffness - omega * omega * model_.inertia;
    z_.imag() = omega * model_.damping;
    lu_.compute(z_);
    out.noalias() = lu_.solve(model_.moment_arm_m.cast<Complex>());
    out *= gains_.asDiagonal();
  }

 private:
  LimbModel model_;
  Eigen::MatrixXcd z_;
  Eigen::VectorXcd gains_;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
};

// ---------------------------------------------------------------------------------------------
struct Options {
  std::string model_path = std::string(TREMOR_SOURCE_DIR) + "/problems/models/corie2019_default.json";
  int frequency_count = 1000;
  double low_hz = 4.0, high_hz = 12.0;
  std::string export_dir;
};

// Takes this program's options out of argv so that Google Benchmark sees only its own.
Options take_options(int& argc, char** argv) {
  Options o;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value_of = [&](const std::string& flag) -> const char* {
      return arg.rfind(flag, 0) == 0 ? argv[i] + flag.size() : nullptr;
    };
    if (const char* v = value_of("--model=")) {
      o.model_path = v;
    } else if (const char* v = value_of("--frequencies=")) {
      o.frequency_count = std::stoi(v);
      if (o.frequency_count < 2) throw std::invalid_argument("--frequencies needs at least 2 points");
    } else if (const char* v = value_of("--band=")) {
      std::istringstream in(v);
      char colon = 0;
      if (!(in >> o.low_hz >> colon >> o.high_hz) || colon != ':' || !(o.high_hz > o.low_hz))
        throw std::invalid_argument("--band expects LO:HI with LO < HI (Hz)");
    } else if (const char* v = value_of("--export=")) {
      o.export_dir = v;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  return o;
}

// Evenly spaced, both ends included: the peers read these exact values back from the export.
std::vector<double> angular_frequency_grid(const Options& o) {
  std::vector<double> omegas(static_cast<std::size_t>(o.frequency_count));
  for (int i = 0; i < o.frequency_count; ++i)
    omegas[static_cast<std::size_t>(i)] =
        tremor::angular_frequency(o.low_hz + (o.high_hz - o.low_hz) * i / (o.frequency_count - 1));
  return omegas;
}

// One iteration is the whole grid, each point's G into its own preallocated matrix (as NumPy fills
// its (frequencies, 7, 15) array), one core, nothing allocated inside the loop.
template <class EvaluateGrid>
void time_grid(benchmark::State& state, const LimbModel& model, std::size_t grid_points, double flops,
               EvaluateGrid&& evaluate) {
  std::vector<Eigen::MatrixXcd> g(grid_points, Eigen::MatrixXcd(model.dof_count(), model.muscle_count()));
  for (auto _ : state) {
    evaluate(g);
    benchmark::DoNotOptimize(g.data());
    benchmark::ClobberMemory();
  }
  const double points = static_cast<double>(grid_points) * static_cast<double>(state.iterations());
  state.counters["seconds_per_point"] =
      benchmark::Counter(points, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["flops_per_second"] = benchmark::Counter(points * flops, benchmark::Counter::kIsRate);
}

// One frequency at a time.
template <class Evaluator>
void run_sweep(benchmark::State& state, const LimbModel& model, const std::vector<double>& omegas, double flops) {
  Evaluator evaluator(model);
  time_grid(state, model, omegas.size(), flops, [&](std::vector<Eigen::MatrixXcd>& g) {
    for (std::size_t f = 0; f < omegas.size(); ++f) evaluator.full(omegas[f], g[f]);
  });
}

// The same grid through ResponseBatch: one call for the whole grid, W frequencies per vector.
void run_batched_sweep(benchmark::State& state, const LimbModel& model, const std::vector<double>& omegas, double flops) {
  tremor::ResponseBatch batch(model);
  time_grid(state, model, omegas.size(), flops,
            [&](std::vector<Eigen::MatrixXcd>& g) { batch.full(omegas.data(), omegas.size(), g.data()); });
  state.counters["pivoted_points"] = static_cast<double>(batch.pivoted_points());
}

// Largest entry-wise |a - b| / max(|b|, 1e-12 max|b|) over every frequency: the floor keeps an
// entry that is zero in exact arithmetic from dominating.
double max_relative_difference(const std::vector<Eigen::MatrixXcd>& a, const std::vector<Eigen::MatrixXcd>& b) {
  double worst = 0;
  for (std::size_t f = 0; f < a.size(); ++f) {
    const double floor = 1e-12 * b[f].cwiseAbs().maxCoeff();
    worst = std::max(worst, ((a[f] - b[f]).cwiseAbs().array() / b[f].cwiseAbs().array().max(floor)).maxCoeff());
  }
  return worst;
}

template <class Evaluator>
std::vector<Eigen::MatrixXcd> evaluate_grid(const LimbModel& model, const std::vector<double>& omegas) {
  Evaluator evaluator(model);
  std::vector<Eigen::MatrixXcd> out(omegas.size());
  for (std::size_t f = 0; f < omegas.size(); ++f) evaluator.full(omegas[f], out[f]);
  return out;
}

void write_doubles(const std::string& path, const std::vector<double>& values) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(double)));
  if (!out) throw std::runtime_error("cannot write " + path);
}

// Little-endian float64, no header. frequencies_hz.f64: the grid. response_full.f64: for each
// frequency, for each row (DOF), for each column (muscle), real then imaginary part.
void export_for_peers(const std::string& dir, const std::vector<double>& omegas, const std::vector<Eigen::MatrixXcd>& g) {
  std::vector<double> hz;
  for (double w : omegas) hz.push_back(w / tremor::two_pi);
  std::vector<double> values;
  for (const Eigen::MatrixXcd& gf : g)
    for (Eigen::Index i = 0; i < gf.rows(); ++i)
      for (Eigen::Index k = 0; k < gf.cols(); ++k) {
        values.push_back(gf(i, k).real());
        values.push_back(gf(i, k).imag());
      }
  write_doubles(dir + "/frequencies_hz.f64", hz);
  write_doubles(dir + "/response_full.f64", values);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  LimbModel model;
  try {
    options = take_options(argc, argv);
    model = tremor::load_model(options.model_path);
  } catch (const std::exception& e) {
    std::cerr << "tremor_benchmarks: " << e.what() << "\n";
    return 2;
  }
  const std::vector<double> omegas = angular_frequency_grid(options);
  const double n = static_cast<double>(model.dof_count()), m = static_cast<double>(model.muscle_count());
  const FlopCount flops = response_flop_count(n, m);

  // The optimised kernel must agree with the plain Eigen solve before its time means anything.
  const std::vector<Eigen::MatrixXcd> kernel = evaluate_grid<ResponseWorkspace>(model, omegas);
  const std::vector<Eigen::MatrixXcd> eigen_lu = evaluate_grid<EigenLuResponse>(model, omegas);
  const double difference = max_relative_difference(kernel, eigen_lu);
  std::vector<Eigen::MatrixXcd> batched;
  tremor::ResponseBatch(model).full(omegas, batched);
  const double batched_difference = max_relative_difference(batched, eigen_lu);
  if (!options.export_dir.empty()) export_for_peers(options.export_dir, omegas, kernel);

  auto context = [](const std::string& key, double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", value);
    benchmark::AddCustomContext(key, text);
  };
  benchmark::AddCustomContext("model", model.name);
  context("dofs", n);
  context("muscles", m);
  context("frequency_points", static_cast<double>(omegas.size()));
  context("band_low_hz", options.low_hz);
  context("band_high_hz", options.high_hz);
  context("flops_per_point", flops.total());
  context("flops_dynamic_stiffness", flops.dynamic_stiffness);
  context("flops_excitation_gains", flops.excitation_gains);
  context("flops_right_hand_side", flops.right_hand_side);
  context("flops_factorisation", flops.factorisation);
  context("flops_substitution", flops.substitution);
  context("max_relative_difference_kernel_vs_eigen_lu", difference);
  context("max_relative_difference_batched_vs_eigen_lu", batched_difference);
  const BatchedFlopCount batched_flops = batched_flop_count(model);
  context("batched_flops_per_point", batched_flops.total());
  context("batched_flops_dynamic_stiffness", batched_flops.dynamic_stiffness);
  context("batched_flops_excitation_gains", batched_flops.excitation_gains);
  context("batched_flops_inverse", batched_flops.inverse);
  context("batched_flops_product", batched_flops.product);
  context("batched_flops_gains_applied", batched_flops.gains_applied);
  context("model_exactly_symmetric", tremor::ResponseBatch(model).uses_symmetric_sweep());
  context("batch_lanes", tremor::ResponseBatch::lanes());

  // The closed loop: the reflexes' Zr(jw) added to Z, one frequency at a time, checked against the
  // muscle-space loop first.
  LimbModel closed = model;
  if (!closed.feedback) {
    const std::string lab = options.model_path.substr(0, options.model_path.find_last_of('/') + 1) + "lab_posture_1.json";
    closed.feedback = tremor::load_model(lab).feedback;
  }
  closed = tremor::with_loop(closed, true, 0.28, 1.0);
  const std::vector<Eigen::MatrixXcd> closed_kernel = evaluate_grid<ResponseWorkspace>(closed, omegas);
  double closed_difference = 0;
  for (std::size_t f = 0; f < omegas.size(); ++f) {
    const Eigen::MatrixXcd reference = tremor::closed_loop_by_muscles(closed, omegas[f]);
    closed_difference = std::max(closed_difference, (closed_kernel[f] - reference).norm() / reference.norm());
  }
  context("max_relative_difference_closed_loop_vs_muscle_loop", closed_difference);

  benchmark::RegisterBenchmark("response/full_batched", run_batched_sweep, model, omegas, batched_flops.total());
  benchmark::RegisterBenchmark("response/full_closed_loop", run_sweep<ResponseWorkspace>, closed, omegas, flops.total());
  benchmark::RegisterBenchmark("response/full", run_sweep<ResponseWorkspace>, model, omegas, flops.total());
  benchmark::RegisterBenchmark("response/full_eigen_partial_piv_lu", run_sweep<EigenLuResponse>, model, omegas,
                               flops.total());

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (closed_difference > 1e-10) {
    std::cerr << "tremor_benchmarks: the closed loop and the muscle-space loop differ by " << closed_difference << ", relative\n";
    return 1;
  }
  if (difference > 1e-10 || batched_difference > 1e-10) {
    std::cerr << "tremor_benchmarks: the kernels and Eigen LU differ by " << difference << " (one frequency) and "
              << batched_difference << " (batched), relative\n";
    return 1;
  }
  return 0;
}
