// `tremor fit-input` (the tremorogenic input inferred from a measured tremor): the NNLS and LP
// solvers against closed forms, enumeration and their optimality conditions; Welch's estimate
// against Parseval and a known sinusoid; fits of synthetic patients made from the model (exact
// and noisy measurements) whose truth the ranges must contain; the CSV and JSON readers' refusals
// through the command line; the committed example results against a fresh run; and an
// intervention problem that names a measurement.
#include "json_schema_check.hpp"
#include "test_support.hpp"

#include "tremor/io/intervention_problem.hpp"
#include "tremor/io/measurement.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/optimise/linear_fit.hpp"
#include "tremor/report/fit_report.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/stability.hpp"
#include "tremor/response/spectral.hpp"
#include "tremor/studies/fit_input_study.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

using namespace tremor;

namespace {

constexpr double fit_test_pi = 3.14159265358979323846;
constexpr double fit_test_deg = fit_test_pi / 180.0;

LimbModel fit_test_published_model() { return load_model(test::source_path("problems/models/corie2019_default.json")); }

// 2 x 2 solve by Cramer's rule; false when singular.
bool fit_cramer2(double a, double b, double c, double d, double e, double f, double& x, double& y) {
  const double det = a * d - b * c;
  if (std::abs(det) < 1e-14) return false;
  x = (e * d - b * f) / det;
  y = (a * f - e * c) / det;
  return true;
}

// A synthetic patient: the model's tremor at `hz` for input a, at every DOF, under `phases`
// (sum and rms by the objectives layer's route; with phasors for given).
TremorMeasurement fit_test_patient(const LimbModel& model, const Eigen::VectorXd& a, double hz, PhaseAssumption phases,
                                   const Eigen::VectorXd& noise_rad = {}) {
  TremorMeasurement m;
  m.path = "synthetic";
  m.name = "synthetic";
  m.phases = phases;
  TremorAmplitudes t;
  t.frequency_hz = hz;
  t.dofs = model.dof_names;
  const Eigen::MatrixXcd g = transfer_matrix(model, hz);
  const Eigen::VectorXcd q = g * a.cast<Complex>();  // a common drive (input phases 0)
  if (phases == PhaseAssumption::given) {
    t.amplitude_rad = q.cwiseAbs();
    t.phase_rad.resize(q.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) t.phase_rad(i) = std::arg(q(i)) - std::arg(q(0));
    t.reference_dof = model.dof_names.front();
  } else {
    TremorObjectiveSpec spec;
    spec.phases = phases;
    spec.input_amplitude = a;
    spec.frequencies_hz = {hz};
    spec.aggregation = FrequencyAggregation::single;
    t.amplitude_rad = tremor_per_output(model, tremor_at_every_dof(spec, model), {hz}).col(0);
  }
  if (noise_rad.size() > 0) t.amplitude_rad += noise_rad;
  m.amplitudes = t;
  return m;
}

std::string fit_test_series_csv(const std::vector<std::string>& dofs, const std::vector<double>& amp_deg, const std::vector<double>& phase_deg,
                                double hz, double fs, double seconds) {
  std::ostringstream out;
  out << "time_s";
  for (const auto& d : dofs) out << "," << d;
  out << "\n";
  out.precision(10);
  const int n = static_cast<int>(std::round(seconds * fs));
  for (int i = 0; i < n; ++i) {
    const double t = i / fs;
    out << t;
    for (std::size_t c = 0; c < dofs.size(); ++c)
      out << "," << 10.0 + amp_deg[c] * std::cos(2 * fit_test_pi * hz * t + phase_deg[c] * fit_test_deg);
    out << "\n";
  }
  return out.str();
}

// Numbers of two result documents equal to `tol` relative, the file names aside.
std::string fit_test_json_difference(const nlohmann::json& a, const nlohmann::json& b, double tol, const std::string& at = "") {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= tol * std::max({std::abs(x), std::abs(y), 1e-12}) ? "" : at + ": " + a.dump() + " vs " + b.dump();
  }
  if (a.type() != b.type()) return at + ": types differ";
  if (a.is_object()) {
    if (a.size() != b.size()) return at + ": key counts differ";
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (it.key() == "file") continue;
      if (!b.contains(it.key())) return at + "/" + it.key() + ": missing";
      const std::string d = fit_test_json_difference(it.value(), b.at(it.key()), tol, at + "/" + it.key());
      if (!d.empty()) return d;
    }
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return at + ": lengths differ";
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string d = fit_test_json_difference(a[i], b[i], tol, at + "/" + std::to_string(i));
      if (!d.empty()) return d;
    }
    return "";
  }
  return a == b ? "" : at + ": " + a.dump() + " vs " + b.dump();
}

}  // namespace

TEST_CASE("NNLS matches the closed forms of one and two columns and meets the optimality conditions", "[fit_input][linear_fit]") {
  // One column: x = max(0, a.b / a.a).
  Eigen::MatrixXd a1(3, 1);
  a1 << 1, 2, 2;
  Eigen::VectorXd b1(3);
  b1 << 3, 1, 2;
  CHECK(nnls(a1, b1).x(0) == Approx(9.0 / 9.0));
  CHECK(nnls(a1, -b1).x(0) == 0.0);
  // Two columns, three rows: every active set by Cramer's rule, the best feasible one.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd a(3, 2);
    Eigen::VectorXd b(3);
    for (int i = 0; i < 3; ++i) {
      a(i, 0) = u(rng);
      a(i, 1) = u(rng);
      b(i) = u(rng);
    }
    double best = b.squaredNorm();  // x = 0
    Eigen::Vector2d best_x(0, 0);
    for (int j = 0; j < 2; ++j) {  // one column free
      const double x = a.col(j).dot(b) / a.col(j).squaredNorm();
      if (x <= 0) continue;
      Eigen::Vector2d v(0, 0);
      v(j) = x;
      const double r = (a * v - b).squaredNorm();
      if (r < best) {
        best = r;
        best_x = v;
      }
    }
    double x0 = 0, x1 = 0;
    const Eigen::Matrix2d n = a.transpose() * a;
    const Eigen::Vector2d rhs = a.transpose() * b;
    if (fit_cramer2(n(0, 0), n(0, 1), n(1, 0), n(1, 1), rhs(0), rhs(1), x0, x1) && x0 > 0 && x1 > 0) {
      const Eigen::Vector2d v(x0, x1);
      const double r = (a * v - b).squaredNorm();
      if (r < best) {
        best = r;
        best_x = v;
      }
    }
    const NnlsResult got = nnls(a, b);
    INFO("trial " << trial);
    CHECK(got.converged);
    CHECK((got.x - best_x).norm() <= 1e-10 * (1 + best_x.norm()));
    CHECK(got.residual_norm * got.residual_norm == Approx(best).margin(1e-12));
  }
  // Larger cases, under- and over-determined: x >= 0 and the KKT conditions w = A^T (b - A x):
  // w_j = 0 where x_j > 0, w_j <= 0 where x_j = 0 (necessary and sufficient: the problem is convex).
  int active_seen = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Index rows = trial % 2 ? 7 : 20, cols = 15;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, cols);
    Eigen::VectorXd b(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
      for (Eigen::Index j = 0; j < cols; ++j) a(i, j) = u(rng) + (trial % 4 < 2 ? 1.0 : 0.0);  // non-negative for half
      b(i) = u(rng) + 0.5;
    }
    const NnlsResult got = nnls(a, b);
    const Eigen::VectorXd w = a.transpose() * (b - a * got.x);
    const double scale = a.norm() * b.norm();
    INFO("trial " << trial);
    CHECK(got.converged);
    CHECK(got.x.minCoeff() >= 0.0);
    for (Eigen::Index j = 0; j < cols; ++j) {
      if (got.x(j) > 0) {
        CHECK(std::abs(w(j)) <= 1e-9 * scale);
      } else {
        CHECK(w(j) <= 1e-9 * scale);
        ++active_seen;
      }
    }
  }
  CHECK(active_seen > 0);  // the bounds were active somewhere: the test exercised them
}

TEST_CASE("the linear program matches vertex enumeration and reports infeasible and unbounded programs", "[fit_input][linear_fit]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int solved = 0, infeasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // Five random half-planes (some with b < 0: phase 1) and a box x1 + x2 <= 10 keeping it bounded.
    Eigen::MatrixXd a(6, 2);
    Eigen::VectorXd b(6), c(2);
    for (int i = 0; i < 5; ++i) {
      a(i, 0) = u(rng);
      a(i, 1) = u(rng);
      b(i) = u(rng) + 0.3;
    }
    a.row(5) << 1, 1;
    b(5) = 10;
    c << u(rng), u(rng);
    // Vertices: intersections of two of the 6 lines and the 2 axes.
    std::vector<Eigen::Vector3d> lines;  // p x + q y = r
    for (int i = 0; i < 6; ++i) lines.emplace_back(a(i, 0), a(i, 1), b(i));
    lines.emplace_back(1, 0, 0);
    lines.emplace_back(0, 1, 0);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < lines.size(); ++i)
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        double x = 0, y = 0;
        if (!fit_cramer2(lines[i](0), lines[i](1), lines[j](0), lines[j](1), lines[i](2), lines[j](2), x, y)) continue;
        if (x < -1e-9 || y < -1e-9) continue;
        const Eigen::Vector2d v(x, y);
        if (((a * v - b).array() > 1e-9).any()) continue;
        best = std::min(best, c.dot(v));
      }
    const LpResult got = linear_program(c, a, b);
    INFO("trial " << trial);
    if (std::isinf(best)) {
      CHECK(got.status == LpStatus::infeasible);
      ++infeasible;
    } else {
      REQUIRE(got.status == LpStatus::optimal);
      CHECK(got.objective == Approx(best).margin(1e-9));
      CHECK(((a * got.x - b).array() <= 1e-9).all());
      CHECK(got.x.minCoeff() >= 0);
      ++solved;
    }
  }
  CHECK(solved > 50);
  CHECK(infeasible > 0);
  // x1 + x2 <= 1 and x1 + x2 >= 2: infeasible. min -x1 with only x2 <= 1: unbounded.
  Eigen::MatrixXd a(2, 2);
  a << 1, 1, -1, -1;
  Eigen::VectorXd b(2);
  b << 1, -2;
  CHECK(linear_program(Eigen::Vector2d(1, 1), a, b).status == LpStatus::infeasible);
  Eigen::MatrixXd a2(1, 2);
  a2 << 0, 1;
  CHECK(linear_program(Eigen::Vector2d(-1, 0), a2, Eigen::VectorXd::Ones(1)).status == LpStatus::unbounded);
  // An equality as two inequalities (x1 + 2 x2 = 4), min x1: x = (0, 2).
  Eigen::MatrixXd a3(2, 2);
  a3 << 1, 2, -1, -2;
  const LpResult eq = linear_program(Eigen::Vector2d(1, 0), a3, Eigen::Vector2d(4, -4));
  REQUIRE(eq.status == LpStatus::optimal);
  CHECK(eq.x(0) == Approx(0).margin(1e-12));
  CHECK(eq.x(1) == Approx(2));
}

TEST_CASE("Welch's estimate keeps a signal's power and finds a sinusoid's frequency, amplitude and phase", "[fit_input][spectral]") {
  const double fs = 200, hz = 6.3, seconds = 20;
  const auto n = static_cast<Eigen::Index>(fs * seconds);
  Eigen::MatrixXd x(n, 2);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.05);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    x(i, 0) = 2.0 * std::cos(2 * fit_test_pi * hz * t) + noise(rng);
    x(i, 1) = 0.7 * std::cos(2 * fit_test_pi * hz * t + 40 * fit_test_deg) + noise(rng);
  }
  const WelchSpectrum s = welch(x, fs, 800);
  CHECK(s.segments == 9);
  CHECK(s.resolution_hz == Approx(0.25));
  // Parseval: the PSD integrated over every bin is the (mean-removed) signal's variance, to the
  // window's averaging (the segments see different noise): within 2%.
  const Eigen::VectorXd total = s.psd.colwise().sum().transpose() * s.resolution_hz;
  for (Eigen::Index c = 0; c < 2; ++c) {
    const double variance = (x.col(c).array() - x.col(c).mean()).square().mean();
    CHECK(total(c) == Approx(variance).epsilon(0.02));
  }
  const SpectralPeak p = spectral_peak(s, 4, 12);
  CHECK(std::abs(p.frequency_hz - hz) <= s.resolution_hz / 2);
  const Eigen::VectorXd amp = band_amplitude(s, p.frequency_hz - 1, p.frequency_hz + 1);
  CHECK(amp(0) == Approx(2.0).epsilon(0.02));
  CHECK(amp(1) == Approx(0.7).epsilon(0.02));
  CHECK(relative_phase(s, p.bin)(1) / fit_test_deg == Approx(40).margin(1.0));
}

TEST_CASE("an exactly representable measurement is fitted with zero residual under each phase assumption", "[fit_input]") {
  const LimbModel model = fit_test_published_model();
  Eigen::VectorXd truth = Eigen::VectorXd::Constant(model.muscle_count(), 0.005);
  truth(model.muscle_index("FCR")) = 0.03;
  truth(model.muscle_index("ECR")) = 0.02;
  for (PhaseAssumption ph : {PhaseAssumption::sum, PhaseAssumption::rms, PhaseAssumption::given}) {
    INFO(to_string(ph));
    const TremorMeasurement m = fit_test_patient(model, truth, 6.0, ph);
    const FitInputResult r = fit_input(model, "model", m);
    const double scale = m.amplitudes->amplitude_rad.maxCoeff();
    CHECK(r.max_residual_rad <= 1e-7 * scale);
    // The best fit reproduces the measurement by the objectives layer's own route too.
    const Eigen::VectorXd back = fitted_amplitudes(r, model, r.best());
    CHECK((back - m.amplitudes->amplitude_rad).cwiseAbs().maxCoeff() <= 1e-6 * scale);
    // The truth lies in every range (sum and rms: exactly, the band being the tolerance; given:
    // the rotation found may differ from the truth's, where the fit is not unique).
    if (ph != PhaseAssumption::given)
      for (Eigen::Index k = 0; k < truth.size(); ++k) {
        INFO(r.muscles[static_cast<std::size_t>(k)].name);
        CHECK(r.muscles[static_cast<std::size_t>(k)].lower <= truth(k) + 1e-9);
        CHECK(r.muscles[static_cast<std::size_t>(k)].upper >= truth(k) - 1e-9);
      }
    // Each range's bounds are inputs that fit within the band: a muscle's upper bound is attained.
    CHECK(r.linear_programs == 2 * model.muscle_count());
    CHECK(r.tolerance_is_default);
    CHECK(r.tolerance_rad == Approx(0.02 * scale));
  }
}

TEST_CASE("a closed-loop model is fitted through its closed-loop G", "[fit_input][reflex]") {
  const LimbModel open = load_model(test::source_path("problems/models/lab_posture_1.json"));
  const double margin = spindle_margin(with_loop(open, true, 1.0, 1.0)).margin;
  const LimbModel closed = with_loop(open, true, 0.5 * margin, 1.0);  // tendon organs on
  REQUIRE(closed.closed_loop());
  Eigen::VectorXd truth = Eigen::VectorXd::Constant(closed.muscle_count(), 0.004);
  truth(closed.muscle_index("FCU")) = 0.02;
  const TremorMeasurement m = fit_test_patient(closed, truth, 7.0, PhaseAssumption::sum);
  const FitInputResult r = fit_input(closed, "model", m);
  CHECK(r.closed_loop);
  CHECK(r.max_residual_rad <= 1e-7 * m.amplitudes->amplitude_rad.maxCoeff());
  // The open loop's gains differ: the fit did use the loop.
  const FitInputResult ro = fit_input(open, "model", m);
  CHECK_FALSE(ro.closed_loop);
  CHECK((r.gain_rad_per_au - ro.gain_rad_per_au).norm() > 0.05 * ro.gain_rad_per_au.norm());
}

TEST_CASE("a synthetic patient with noise: the ranges hold the truth and the pinned muscles are recovered", "[fit_input]") {
  // The published model (7 DOF, 15 muscles: under sum the data pin none, and the test checks that
  // every range holds the truth), and a two-DOF model with two muscles, which the data determine
  // (each muscle pinned within the noise).
  LimbModel two = test::two_dof_model();
  two.muscles.pop_back();
  two.moment_arm_m = Eigen::MatrixXd(two.moment_arm_m.leftCols(2));
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> level(0.0, 0.04);
  int pinned_total = 0, open_total = 0;
  for (const LimbModel& model : {fit_test_published_model(), two}) {
    const bool small = model.muscle_count() == 2;
    for (int patient = 0; patient < 6; ++patient) {
      Eigen::VectorXd truth(model.muscle_count());
      for (Eigen::Index k = 0; k < truth.size(); ++k) truth(k) = small ? 0.01 + level(rng) : level(rng);
      // Some muscles silent in the large model.
      if (!small)
        for (Eigen::Index k = patient % 3; k < truth.size(); k += 3) truth(k) = 0;
      for (PhaseAssumption ph : {PhaseAssumption::sum, PhaseAssumption::rms}) {
        const double hz = 5.0 + patient;
        const TremorMeasurement clean = fit_test_patient(model, truth, hz, ph);
        const double tol = (small ? 0.01 : 0.03) * clean.amplitudes->amplitude_rad.maxCoeff();
        std::uniform_real_distribution<double> noise(-tol, tol);
        Eigen::VectorXd e(model.dof_count());
        for (Eigen::Index i = 0; i < e.size(); ++i) e(i) = noise(rng);
        TremorMeasurement m = fit_test_patient(model, truth, hz, ph, e);
        m.amplitudes->amplitude_rad = m.amplitudes->amplitude_rad.cwiseMax(0.0);
        m.tolerance_rad = tol;
        const FitInputResult r = fit_input(model, "model", m);
        INFO(model.name << " patient " << patient << " " << to_string(ph));
        CHECK(r.band_rad == Approx(r.max_residual_rad + tol));
        for (Eigen::Index k = 0; k < truth.size(); ++k) {
          const MuscleEstimate& est = r.muscles[static_cast<std::size_t>(k)];
          INFO(est.name << " truth " << truth(k) << " range " << est.lower << " - " << est.upper << " best " << est.best);
          // The truth is within the tolerance of every DOF, so within the band: inside its range.
          CHECK(est.lower <= truth(k) + 1e-9);
          CHECK(est.upper >= truth(k) - 1e-9);
          CHECK(est.lower <= est.best + 1e-12);
          CHECK(est.best <= est.upper + 1e-12);
          if (est.pinned) {
            ++pinned_total;
            // Pinned: the whole range, truth and best fit in it, is narrower than 20% of the scale.
            const double scale = std::max(0.5 * (est.lower + est.upper), r.uniform_level);
            CHECK(std::abs(est.best - truth(k)) <= 0.2 * scale + 1e-12);
            CHECK(std::abs(est.best - truth(k)) <= 0.2 * truth(k) + 1e-12);
          } else {
            ++open_total;
          }
          if (small) CHECK(est.pinned);
        }
      }
    }
  }
  // The data pin some muscles and leave others open: both verdicts were exercised.
  CHECK(pinned_total > 0);
  CHECK(open_total > 0);
}

TEST_CASE("the time-series path recovers a sinusoid's frequency and amplitude, and its phases under given", "[fit_input][spectral]") {
  const LimbModel model = fit_test_published_model();
  const std::string csv = fit_test_series_csv({"WFE", "FPS", "WRUD"}, {2.0, 0.8, 1.1}, {0, -30, 75}, 5.7, 100, 30);
  TremorMeasurement m;
  m.path = "series.csv";
  m.name = "series";
  m.input_files = {"series.csv"};
  m.series = parse_time_series_csv(csv, "series.csv", model.dof_names);
  REQUIRE(m.series->dofs.size() == 3);
  CHECK(m.series->sample_rate_hz() == Approx(100));
  m.phases = PhaseAssumption::given;
  const FitInputResult r = fit_input(model, "model", m);
  REQUIRE(r.spectrum);
  CHECK(std::abs(r.frequency_hz - 5.7) <= r.spectrum->resolution_hz);
  CHECK(r.spectrum->resolution_hz == Approx(0.25));
  CHECK(r.measured_rad(0) / fit_test_deg == Approx(2.0).epsilon(0.02));
  CHECK(r.measured_rad(1) / fit_test_deg == Approx(0.8).epsilon(0.02));
  CHECK(r.measured_rad(2) / fit_test_deg == Approx(1.1).epsilon(0.02));
  CHECK(r.measured_phase_rad(1) / fit_test_deg == Approx(-30).margin(1));
  CHECK(r.measured_phase_rad(2) / fit_test_deg == Approx(75).margin(1));
  CHECK(r.unmeasured_dofs.size() == 4);
  CHECK(r.gain_rad_per_au.rows() == 3);
}

TEST_CASE("fit-input refuses a non-uniform time column, an unknown DOF and a bad measurement with exit code 2", "[fit_input][cli]") {
  const std::string dir = test::temp_dir("fit_input_cli");
  const std::string model = test::source_path("problems/models/corie2019_default.json");
  std::string csv = fit_test_series_csv({"WFE"}, {1.0}, {0}, 6, 100, 5);
  // Sample 101 a step late.
  std::string uneven = csv;
  {
    std::istringstream in(csv);
    std::ostringstream out;
    std::string line;
    int i = 0;
    while (std::getline(in, line)) {
      if (i == 102) line = "1.0150000," + line.substr(line.find(',') + 1);
      out << line << "\n";
      ++i;
    }
    uneven = out.str();
  }
  test::write_text(dir + "/uneven.csv", uneven);
  auto r = test::run_cli("fit-input " + dir + "/uneven.csv --model " + model + " --out " + dir + "/out --quiet");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("uneven.csv: line 103, column 1: expected a uniform time column"));
  std::string unknown = csv;
  unknown.replace(unknown.find("WFE"), 3, "WRIST");
  test::write_text(dir + "/unknown.csv", unknown);
  r = test::run_cli("fit-input " + dir + "/unknown.csv --model " + model + " --out " + dir + "/out --quiet");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown.csv: line 1, column 2: expected a DOF of the model (SFE, SAA, SIER, EFE, FPS, WFE, WRUD), found 'WRIST'"));
  test::write_text(dir + "/bad.json",
                   R"({"format": "tremor-measurement/1", "frequency_hz": 6, "dofs": {"WFE": {"amplitude_deg": -1}}})");
  r = test::run_cli("fit-input " + dir + "/bad.json --model " + model + " --out " + dir + "/out --quiet");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.json: /dofs/WFE/amplitude_deg: expected"));
  test::write_text(dir + "/nodof.json", R"({"format": "tremor-measurement/1", "frequency_hz": 6, "dofs": {"KNEE": {"amplitude_deg": 1}}})");
  r = test::run_cli("fit-input " + dir + "/nodof.json --model " + model + " --out " + dir + "/out --quiet");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("nodof.json: /dofs/KNEE: expected a DOF of the model"));
  r = test::run_cli("fit-input " + dir + "/nodof.json --model " + model + " --phases sideways --quiet");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--phases: expected sum, rms or given, found 'sideways'"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
  // A good series is written.
  test::write_text(dir + "/good.csv", csv);
  r = test::run_cli("fit-input " + dir + "/good.csv --model " + model + " --out " + dir + "/out --quiet");
  CHECK(r.exit_code == 0);
  CHECK(std::filesystem::exists(dir + "/out/report.md"));
  CHECK(std::filesystem::exists(dir + "/out/spectrum.csv"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("the committed fit-input examples match a fresh run and the measurement schema", "[fit_input][results]") {
  const LimbModel model = fit_test_published_model();
  const nlohmann::json schema = nlohmann::json::parse(test::read_text(test::source_path("problems/schema/measurement.schema.json")));
  for (const char* name : {"patient_example.json", "patient_series.json"}) {
    const std::string path = test::source_path(std::string("problems/measurements/") + name);
    INFO(path);
    CHECK(test::schema_violation(schema, nlohmann::json::parse(test::read_text(path))) == "");
  }
  for (const auto& [measurement, folder] : std::vector<std::pair<std::string, std::string>>{
           {"patient_example.json", "fit_input_example"}, {"patient_series.json", "fit_input_series"}}) {
    INFO(folder);
    const TremorMeasurement m =
        load_measurement(test::source_path("problems/measurements/" + measurement), model.dof_names, model.muscle_names());
    const FitInputResult r = fit_input(model, "problems/models/corie2019_default.json", m);
    const nlohmann::json fresh = nlohmann::json::parse(fit_input_json(r));
    const nlohmann::json committed = nlohmann::json::parse(test::read_text(test::source_path("results/" + folder + "/fit_input.json")));
    CHECK(fit_test_json_difference(fresh, committed, 1e-8) == "");
    CHECK(committed["format"] == "tremor-fit-input-result/1");
  }
}

TEST_CASE("an intervention problem naming a measurement optimises for the fitted input", "[fit_input][cli]") {
  const std::string dir = test::temp_dir("fit_input_problem");
  nlohmann::json p = nlohmann::json::parse(test::read_text(test::source_path("problems/evaluate_example.json")));
  p["model"] = test::source_path("problems/models/corie2019_default.json");
  p["objective"]["input"] = {{"measurement", test::source_path("problems/measurements/patient_example.json")}};
  test::write_text(dir + "/problem.json", p.dump(2));
  const nlohmann::json schema = nlohmann::json::parse(test::read_text(test::source_path("problems/schema/intervention-problem.schema.json")));
  CHECK(test::schema_violation(schema, p) == "");
  InterventionProblem problem = load_intervention_problem(dir + "/problem.json");
  REQUIRE(problem.measurement);
  CHECK(problem.objective.input_amplitude == Eigen::VectorXd::Ones(problem.model.muscle_count()));
  const auto fit = apply_measured_input(problem);
  REQUIRE(fit);
  CHECK(problem.objective.input_amplitude == fit->regularised());
  CHECK(problem.objective.input_amplitude.maxCoeff() > 0);
  CHECK(problem.input_files.size() == 3);  // the problem, its model and the measurement
  const auto r = test::run_cli("evaluate " + dir + "/problem.json --out " + dir + "/out --no-plots --quiet");
  CHECK(r.exit_code == 0);
  const nlohmann::json ev = nlohmann::json::parse(test::read_text(dir + "/out/evaluation.json"));
  const auto& amp = ev["objective"]["input_amplitude"];
  REQUIRE(amp.size() == static_cast<std::size_t>(problem.model.muscle_count()));
  for (Eigen::Index k = 0; k < problem.model.muscle_count(); ++k)
    CHECK(amp[static_cast<std::size_t>(k)].get<double>() == Approx(fit->regularised()(k)).margin(1e-15));
  // A measurement beside the input's amplitudes is refused.
  p["objective"]["input"]["distribution"] = "uniform";
  test::write_text(dir + "/both.json", p.dump(2));
  const auto both = test::run_cli("evaluate " + dir + "/both.json --out " + dir + "/out2 --no-plots --quiet");
  CHECK(both.exit_code == 2);
  CHECK_THAT(both.err, Catch::Contains("/objective/input/distribution"));
  std::filesystem::remove_all(dir);
}
