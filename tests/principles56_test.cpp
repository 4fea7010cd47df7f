// Principles 5 and 6 (Corie & Charles 2019): added inertia or viscoelasticity can increase tremor
// when added at the wrong DOF. First by construction on a 2-DOF model, with the expected ratio
// from the explicit 2x2 inverse of K - w^2 I + j w D (independent of the library); then on the
// shipped default model, cell by cell, and the committed results/principles56 against a fresh run.
#include "test_support.hpp"

#include "tremor/studies/sweep_study.hpp"
#include "tremor/io/intervention_problem.hpp"
#include "tremor/report/evaluation_report.hpp"
#include "tremor/report/sweep_report.hpp"
#include "tremor/studies/evaluation_study.hpp"
#include "tremor/response/frequency_response.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>

using namespace tremor;
using nlohmann::json;

namespace {

using C = std::complex<double>;
constexpr double pi = 3.14159265358979323846;

// Two DOF, P and Q, coupled only by inertia (I_PQ); muscle A acts on P, muscle B on Q. P's own
// resonance (sqrt(K_P / I_P) = 10.1 Hz) lies above the test frequencies and Q's (3.6 Hz) below.
struct TwoDof {
  double ip = 0.02, iq = 0.004, ipq = 0.006;  // kg m^2
  double dp = 0.1, dq = 0.02;                 // N m s/rad
  double kp = 80.0, kq = 2.0;                 // N m/rad
  double rp = 0.02, rq = 0.01;                // moment arms (m)
  double cp = 200.0, cq = 100.0;              // peak forces (N)
  double t1 = 0.03, t2 = 0.04;

  LimbModel model() const {
    LimbModel m;
    m.name = "two_dof_inertial_coupling";
    m.dof_names = {"P", "Q"};
    m.muscles = {Muscle{"A", t1, t2, cp}, Muscle{"B", t1, t2, cq}};
    m.moment_arm_m.resize(2, 2);
    m.moment_arm_m << rp, 0.0, 0.0, rq;
    m.inertia.resize(2, 2);
    m.inertia << ip, ipq, ipq, iq;
    m.damping.resize(2, 2);
    m.damping << dp, 0.0, 0.0, dq;
    m.stiffness.resize(2, 2);
    m.stiffness << kp, 0.0, 0.0, kq;
    return m;
  }

  // Tremor at DOF r (0 = P, 1 = Q) with phases aligned and unit input in both muscles:
  // T_r = sum_k |(Z^-1)_rk' M_k'k g1 C_k|, where M is diagonal so only k' = k contributes, and
  // Z^-1 = [z_QQ, -z_PQ; -z_PQ, z_PP] / (z_PP z_QQ - z_PQ^2).
  double tremor(int r, double f_hz, double add_ip = 0, double add_kq = 0) const {
    const double w = 2 * pi * f_hz;
    const C zpp = C(kp - w * w * (ip + add_ip), w * dp);
    const C zqq = C(kq + add_kq - w * w * iq, w * dq);
    const C zpq = C(-w * w * ipq, 0.0);
    const C det = zpp * zqq - zpq * zpq;
    const C g1 = 1.0 / (C(1.0, w * t1) * C(1.0, w * t2));
    const C inv_rp = r == 0 ? zqq / det : -zpq / det;  // (Z^-1)_{r,P}
    const C inv_rq = r == 0 ? -zpq / det : zpp / det;  // (Z^-1)_{r,Q}
    return std::abs(inv_rp * rp * g1 * cp) + std::abs(inv_rq * rq * g1 * cq);
  }
};

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  REQUIRE(it != names.end());
  return static_cast<std::size_t>(it - names.begin());
}

std::size_t frequency_index(const std::vector<double>& f, double hz) {
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::abs(f[i] - hz) < 1e-9) return i;
  FAIL("frequency " << hz << " Hz not in the sweep");
  return 0;
}

TremorObjectiveSpec objective_at(const std::string& dof_name, const LimbModel& m, double f) {
  TremorObjectiveSpec s;
  s.aggregation = FrequencyAggregation::single;
  s.frequencies_hz = {f};
  s.output_weights = Eigen::VectorXd::Zero(m.dof_count());
  s.output_weights(m.dof_index(dof_name)) = 1.0;
  return s;
}

}  // namespace

TEST_CASE("principle 5 by construction: inertia added at P raises the tremor at Q (explicit 2x2 inverse)", "[principles56]") {
  const TwoDof t;
  const LimbModel m = t.model();
  validate(m);
  const double f = 7.0;
  SweepSpec spec;
  spec.scales = {1.0};  // add I_P again: P's resonance moves from 10.1 Hz towards 7 Hz
  spec.frequencies_hz = {5.0, f};
  const SweepResult r = run_sweep(m, objective_at("Q", m, f), spec);
  REQUIRE(r.kinds == std::vector<std::string>{"inertia", "damping", "stiffness"});  // no hand Jacobian, no hand mass
  REQUIRE(r.amounts[0][0][0] == Approx(t.ip));
  const double expected_q = t.tremor(1, f, t.ip) / t.tremor(1, f);
  const double expected_p = t.tremor(0, f, t.ip) / t.tremor(0, f);
  CHECK(expected_q == Approx(1.41756).margin(1e-5));  // the construction, checked once by hand
  CHECK(r.tremor_ratio[0][0][0][1][1] == Approx(expected_q).epsilon(1e-10));
  CHECK(r.tremor_ratio[0][0][0][1][0] == Approx(expected_p).epsilon(1e-10));
  CHECK(r.objective_ratio[0][0][0] == Approx(expected_q).epsilon(1e-10));
  CHECK(expected_q > 1.4);  // tremor in the other DOF rises by 40%
  // And the same at 5 Hz, from the same closed form.
  CHECK(r.tremor_ratio[0][0][0][0][1] == Approx(t.tremor(1, 5.0, t.ip) / t.tremor(1, 5.0)).epsilon(1e-10));
  // The absolute tremor agrees too, not only the ratio.
  CHECK(r.baseline_tremor(1, 1) == Approx(t.tremor(1, f)).epsilon(1e-10));
  CHECK(r.baseline_tremor(0, 0) == Approx(t.tremor(0, 5.0)).epsilon(1e-10));
}

TEST_CASE("principle 6 by construction: stiffness added at Q raises the tremor at P; at P it lowers it", "[principles56]") {
  const TwoDof t;
  const LimbModel m = t.model();
  const double f = 5.0;
  SweepSpec spec;
  spec.scales = {1.0};  // add K_Q again: Q's resonance moves from 3.6 Hz up towards 5 Hz
  spec.frequencies_hz = {f, 7.0};
  const SweepResult r = run_sweep(m, objective_at("P", m, f), spec);
  const std::size_t stiffness = index_of(r.kinds, "stiffness");
  REQUIRE(r.amounts[stiffness][1][0] == Approx(t.kq));
  const double expected_p = t.tremor(0, f, 0.0, t.kq) / t.tremor(0, f);
  CHECK(expected_p == Approx(1.85210).margin(1e-5));
  CHECK(r.tremor_ratio[stiffness][1][0][0][0] == Approx(expected_p).epsilon(1e-10));
  CHECK(r.objective_ratio[stiffness][1][0] == Approx(expected_p).epsilon(1e-10));
  CHECK(expected_p > 1.8);
  CHECK(r.tremor_ratio[stiffness][1][0][0][1] == Approx(t.tremor(1, f, 0.0, t.kq) / t.tremor(1, f)).epsilon(1e-10));
  // The other half of the principle: stiffness at P (own resonance above the band) lowers P's
  // tremor, from the same closed form with K_P doubled.
  TwoDof stiff_p = t;
  stiff_p.kp *= 2;
  const double expected_own = stiff_p.tremor(0, f) / t.tremor(0, f);
  CHECK(r.tremor_ratio[stiffness][0][0][0][0] == Approx(expected_own).epsilon(1e-10));
  CHECK(expected_own < 0.6);
}

TEST_CASE("default model: inertia and stiffness each raise the distal tremor in some cells and lower it in others",
          "[principles56]") {
  const InterventionProblem p = load_intervention_problem(test::source_path("problems/principles56.json"));
  REQUIRE(p.model.name == "corie2019_default");
  REQUIRE(p.objective.phases == PhaseAssumption::sum);
  REQUIRE((p.objective.input_amplitude.array() == 1.0).all());
  const SweepResult r = run_sweep(p.model, p.objective, p.sweep);
  const SweepSummary s = summarise_sweep(r, p.objective);
  REQUIRE(s.weighted_dofs == std::vector<std::string>{"FPS", "WFE", "WRUD"});
  REQUIRE(r.kinds == std::vector<std::string>{"inertia", "damping", "stiffness", "hand_mass"});
  REQUIRE(r.scales == std::vector<double>{0.25, 1.0, 4.0});
  REQUIRE(r.frequencies_hz.size() == 17);

  struct Expected {
    const char* kind;
    const char* where;
    std::size_t scale;
    double hz, weighted, objective, amount;
  };
  // Principle 5 (inertia) and 6 (stiffness): increases (> 1) and decreases (< 1) of the tremor at
  // FPS + WFE + WRUD (the objective's DOF), each cell with the objective ratio of that addition.
  const std::vector<Expected> cells{
      {"inertia", "WRUD", 1, 4.0, 1.0655533013, 0.9625992413, 0.003},     // wrong DOF: distal tremor +6.6% at 4 Hz
      {"inertia", "SIER", 1, 4.0, 1.0553477989, 0.9475832143, 0.079},     // a proximal DOF: +5.5% at 4 Hz
      {"inertia", "WFE", 2, 6.0, 0.6434559281, 0.6696446826, 0.012},      // right DOF: -36%
      {"inertia", "WRUD", 2, 12.0, 0.5308774637, 0.7546362386, 0.012},    // the same DOF, more of it: -47% at 12 Hz
      {"stiffness", "FPS", 2, 7.0, 1.7257219296, 1.0301670569, 3.024},    // wrong DOF: +73% at 7 Hz
      {"stiffness", "FPS", 1, 5.0, 1.2851543245, 1.1809944150, 0.756},    // and the objective itself +18%
      {"stiffness", "WFE", 2, 10.0, 1.3189166085, 0.8526598404, 3.968},   // helps on average, hurts at 10 Hz
      {"stiffness", "FPS", 2, 4.0, 0.6619065071, 1.0301670569, 3.024},    // same cell lowers it at 4 Hz
      {"stiffness", "WRUD", 2, 7.5, 0.7188534436, 0.7599431544, 11.68},   // right DOF: -28%
  };
  for (const auto& e : cells) {
    INFO(e.kind << " at " << e.where << " scale " << r.scales[e.scale] << ", " << e.hz << " Hz");
    const std::size_t k = index_of(r.kinds, e.kind), w = index_of(r.where[k], e.where), f = frequency_index(r.frequencies_hz, e.hz);
    CHECK(r.amounts[k][w][e.scale] == Approx(e.amount).epsilon(1e-9));
    CHECK(s.weighted_ratio[k][w][e.scale][f] == Approx(e.weighted).epsilon(1e-8));
    CHECK(r.objective_ratio[k][w][e.scale] == Approx(e.objective).epsilon(1e-8));
  }
  // One cell from scratch: the modified model's transfer matrix, sum of |G_rk| over the distal rows.
  {
    LimbModel stiff = p.model;
    const Eigen::Index fps = p.model.dof_index("FPS");
    stiff.stiffness(fps, fps) += 4.0 * p.model.stiffness(fps, fps);
    auto distal = [&](const LimbModel& m) {
      const Eigen::MatrixXcd g = transfer_matrix(m, 7.0);
      double t = 0;
      for (const char* d : {"FPS", "WFE", "WRUD"}) t += g.row(m.dof_index(d)).cwiseAbs().sum();
      return t;
    };
    CHECK(distal(stiff) / distal(p.model) == Approx(1.7257219296).epsilon(1e-8));
  }
  // Damping never raised the distal tremor (the paper's impedance-only finding) on this model.
  const std::size_t damping = index_of(r.kinds, "damping");
  double worst = 0;
  for (const auto& a : s.weighted_ratio[damping])
    for (const auto& b : a) worst = std::max(worst, *std::max_element(b.begin(), b.end()));
  CHECK(worst < 1.0);
  CHECK(worst == Approx(0.9998951623).epsilon(1e-8));
}

TEST_CASE("the committed results/principles56 matches a fresh sweep", "[principles56]") {
  const std::string path = test::source_path("results/principles56/sweep.json");
  REQUIRE(std::filesystem::exists(path));
  const json j = json::parse(test::read_text(path));
  const InterventionProblem p = load_intervention_problem(test::source_path("problems/principles56.json"));
  const SweepResult r = run_sweep(p.model, p.objective, p.sweep);
  REQUIRE(j.at("format") == "tremor-sweep-result/1");
  REQUIRE(j.at("kinds").get<std::vector<std::string>>() == r.kinds);
  REQUIRE(j.at("scales").get<std::vector<double>>() == r.scales);
  REQUIRE(j.at("frequencies_hz").get<std::vector<double>>() == r.frequencies_hz);
  double worst = 0;
  for (std::size_t k = 0; k < r.kinds.size(); ++k)
    for (std::size_t w = 0; w < r.where[k].size(); ++w)
      for (std::size_t sc = 0; sc < r.scales.size(); ++sc) {
        worst = std::max(worst, std::abs(j["objective_ratio"][k][w][sc].get<double>() - r.objective_ratio[k][w][sc]));
        for (std::size_t f = 0; f < r.frequencies_hz.size(); ++f)
          for (std::size_t d = 0; d < r.dofs.size(); ++d)
            worst = std::max(worst, std::abs(j["tremor_ratio"][k][w][sc][f][d].get<double>() - r.tremor_ratio[k][w][sc][f][d]));
      }
  CHECK(worst < 1e-9);
  for (const auto& pr : j.at("principles")) {
    INFO(pr.dump());
    CHECK(pr.at("holds").get<bool>());
  }
}
