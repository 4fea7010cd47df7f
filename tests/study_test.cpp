#include "json_schema_check.hpp"
#include "test_support.hpp"

#include "tremor/studies/analysis_study.hpp"
#include "tremor/io/analysis_problem.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/report/analysis_report.hpp"
#include "tremor/response/frequency_response.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

using namespace tremor;

namespace {

StudyOptions small_options(std::vector<Analysis> analyses) {
  StudyOptions o;
  o.analyses = std::move(analyses);
  o.distal_dofs = {"Q"};
  o.forearm_muscles = {"B"};
  o.time_domain_input = "A";
  o.postures.clear();
  return o;
}

// Relative comparison of two JSON documents: same structure, strings and booleans equal, numbers
// within `tolerance` of each other relative to max(|a|, |b|, floor).
std::string json_difference(const nlohmann::json& a, const nlohmann::json& b, double tolerance, const std::string& at = "") {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    const double scale = std::max({std::abs(x), std::abs(y), 1e-300});
    // A peak's frequency is only determined to about sqrt(machine epsilon) relative: |G| is flat
    // there, so round-off in |G| moves the golden-section search's answer by ~1e-8.
    const double tol = at.rfind("/resonance_hz", 0) == 0 ? std::max(tolerance, 1e-6) : tolerance;
    return std::abs(x - y) <= tol * scale ? "" : at + ": " + a.dump() + " vs " + b.dump();
  }
  if (a.type() != b.type()) return at + ": type differs";
  if (a.is_object()) {
    if (a.size() != b.size()) return at + ": key count differs";
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) return at + ": key " + it.key() + " missing";
      if (auto d = json_difference(it.value(), b[it.key()], tolerance, at + "/" + it.key()); !d.empty()) return d;
    }
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return at + ": length differs";
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = json_difference(a[i], b[i], tolerance, at + "/" + std::to_string(i)); !d.empty()) return d;
    return "";
  }
  return a == b ? "" : at + ": " + a.dump() + " vs " + b.dump();
}

}  // namespace

TEST_CASE("coupling analysis attributes spreading to the coupling put into a 2-DOF model", "[study]") {
  // Muscle A acts on P only, B on Q only, C on both. Spread pairs: A->Q, B->P, and C's other DOF.
  SECTION("inertial coupling only: the M-quasi-diagonal model carries the spread, the I-diagonal one none") {
    const LimbModel m = test::two_dof_model(0.004, 0.0);
    const StudyResult r = run_study(m, small_options({Analysis::coupling}));
    REQUIRE(r.coupling);
    // With no geometric sharing, diagonalising I leaves no path between P and Q at all.
    CHECK(r.coupling->geometry_only(1, 0) == 0.0);
    CHECK(r.coupling->geometry_only(0, 1) == 0.0);
    CHECK(r.coupling->inertia_only(1, 0) > 0.0);
    CHECK(r.coupling->inertia_dominant_fraction_spread == 1.0);
  }
  SECTION("geometric coupling only: the I-diagonal model carries the spread, the M-quasi-diagonal one none") {
    const LimbModel m = test::two_dof_model(0.0, 0.01);
    const StudyResult r = run_study(m, small_options({Analysis::coupling}));
    REQUIRE(r.coupling);
    const auto primary = primary_dof(m, Submodel::full);
    REQUIRE(primary[2] == 1);  // C's largest moment arm (0.012 m) is at Q; its spread DOF is P
    CHECK(r.coupling->inertia_only(0, 2) == 0.0);
    CHECK(r.coupling->geometry_only(0, 2) > 0.0);
    CHECK(r.coupling->inertia_dominant_fraction_spread == 0.0);
    // The I-diagonal model is the default model here, so it reproduces it exactly.
    CHECK((r.coupling->geometry_only - r.coupling->default_magnitude).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("pulse harmonics have their closed forms", "[study]") {
  // sin^2(pi f t) = 1/2 - cos(2 pi f t) / 2: c_1 = -1/4, nothing above.
  const Eigen::VectorXcd sq = pulse_harmonics({PulseShape::squared_sine, 5.0, 0.1, 1.0, 0.0}, 4);
  CHECK(std::abs(sq(0) - Complex(-0.25, 0.0)) < 1e-12);
  CHECK(sq.tail(3).cwiseAbs().maxCoeff() < 1e-12);
  // A rectangle of width w in period T: |c_h| = |sin(pi h w / T)| / (pi h).
  const double f = 5.0, w = 0.02;
  const Eigen::VectorXcd rect = pulse_harmonics({PulseShape::rectangle, f, w, 1.0, 0.0}, 6, 1 << 16);
  for (int h = 1; h <= 6; ++h)
    CHECK(std::abs(rect(h - 1)) == Approx(std::abs(std::sin(3.14159265358979 * h * w * f)) / (3.14159265358979 * h)).epsilon(1e-4));
  // A triangle of width w (peak 1): |c_h| = (w / 2T) sinc^2(h w / 2T).
  const double tw = 0.11;
  const Eigen::VectorXcd tri = pulse_harmonics({PulseShape::triangle, f, tw, 1.0, 0.0}, 5, 1 << 16);
  for (int h = 1; h <= 5; ++h) {
    const double x = 3.14159265358979 * h * tw * f / 2;
    CHECK(std::abs(tri(h - 1)) == Approx(tw * f / 2 * std::pow(std::sin(x) / x, 2)).epsilon(1e-6));
  }
}

TEST_CASE("analyses on a 2-DOF model with answers known by hand", "[study]") {
  const LimbModel m = test::two_dof_model(0.004, 0.01);
  StudyOptions o = small_options(all_analyses());
  o.time_constants_s = {{0.015, 0.04}};
  o.impedance_scales = {2.0};
  o.pulse_widths_s = {0.05, 0.1};
  o.pulse_shapes = {{PulseShape::squared_sine, 5.0, 0.1, 1.0, 0.0}};
  const StudyResult r = run_study(m, o);
  REQUIRE(r.table);
  const Eigen::MatrixXd mag = transfer_matrix(m, 8.0).cwiseAbs();
  CHECK((r.table->magnitude - mag).cwiseAbs().maxCoeff() == 0.0);
  CHECK(r.table->distal_dof_share == Approx(mag.row(1).sum() / mag.sum()).epsilon(1e-14));
  CHECK(r.table->forearm_muscle_share == Approx(mag.col(1).sum() / mag.sum()).epsilon(1e-14));
  CHECK(r.table->row_mean(0) == Approx(mag.row(0).mean()).epsilon(1e-14));
  // Top contributors at the first band frequency, by hand.
  REQUIRE(r.top);
  const Eigen::MatrixXd m4 = transfer_matrix(m, 4.0).cwiseAbs();
  for (Eigen::Index k = 0; k < 3; ++k) CHECK(r.top->top_dof_per_input[0][static_cast<std::size_t>(k)] == (m4(0, k) > m4(1, k) ? "P" : "Q"));
  // The squared sine has no harmonics beyond the first: nothing reaches the output above it.
  REQUIRE(r.sensitivity);
  CHECK(r.sensitivity->pulse_shapes[0].harmonic_ratio.maxCoeff() < 1e-10);
  // Time constants change every column of G by the same factor, so the shares do not move.
  CHECK(r.sensitivity->time_constants[0].distal_dof_share == Approx(r.sensitivity->baseline[0].distal_dof_share).epsilon(1e-12));
  // Time domain: the steady peak-to-peak displacement of a sine-like train is finite and positive.
  REQUIRE(r.time_domain);
  CHECK(r.time_domain->steady_peak_to_peak_rad.minCoeff() > 0);
  REQUIRE(r.impulse);
  CHECK(r.impulse->settling_time_s.rows() == 2);
  CHECK(r.principles.size() == 4);
}

TEST_CASE("principles 1-4 hold on the published default model, with the numbers behind them", "[study][paper]") {
  const AnalysisProblem p = load_analysis_problem(test::source_path("problems/corie2019.json"));
  StudyOptions o = p.options;
  o.analyses = {Analysis::magnitude, Analysis::magnitude_table, Analysis::top_contributors, Analysis::coupling, Analysis::principles};
  const StudyResult r = run_study(p.model, o);
  REQUIRE(r.principles.size() == 4);
  for (const auto& pr : r.principles) {
    INFO("principle " << pr.id);
    CHECK(pr.holds);
  }
  // 1: every curve falls across the band (a strong low-pass filter); the resonances lie below it.
  CHECK(r.magnitude->decreasing_in_band_fraction == 1.0);
  CHECK(r.magnitude->resonance_below_band_fraction == 1.0);
  const double low = transfer_matrix(p.model, 4.0).cwiseAbs().sum(), high = transfer_matrix(p.model, 12.0).cwiseAbs().sum();
  CHECK(low / high == Approx(28.32).epsilon(1e-3));
  // 2: inertia spreads more than geometry in most spread pairs, by a large median factor.
  CHECK(r.coupling->inertia_dominant_fraction_spread == Approx(74.0 / 90.0).epsilon(1e-12));
  CHECK(r.coupling->median_ratio_spread == Approx(9.26).epsilon(1e-3));
  CHECK(r.coupling->inertia_dominant_fraction == Approx(89.0 / 105.0).epsilon(1e-12));
  CHECK(r.coupling->damping_stiffness_coupling_median_change < 0.1);
  // 3: each muscle's two largest DOF carry over half its tremor (the least: PECM2, 58%).
  const Eigen::MatrixXd mag = transfer_matrix(p.model, 8.0).cwiseAbs();
  double least = 1;
  for (Eigen::Index k = 0; k < mag.cols(); ++k) {
    Eigen::VectorXd col = mag.col(k);
    std::sort(col.data(), col.data() + col.size(), std::greater<double>());
    least = std::min(least, (col(0) + col(1)) / col.sum());
  }
  CHECK(least == Approx(0.58).margin(0.005));
  // 4: distal DOF carry 83.5% of the summed tremor; every muscle's largest DOF is distal at all 33 frequencies.
  CHECK(r.table->distal_dof_share == Approx(0.8352).epsilon(1e-3));
  CHECK(r.table->forearm_muscle_share == Approx(0.6662).epsilon(1e-3));
  for (const auto& per_muscle : r.top->top_dof_per_input)
    for (const auto& d : per_muscle) CHECK((d == "FPS" || d == "WFE" || d == "WRUD"));
}

TEST_CASE("analysis.json of the shipped study validates against its schema and matches the committed results", "[study][results]") {
  const AnalysisProblem p = load_analysis_problem(test::source_path("problems/corie2019.json"));
  const StudyResult r = run_study(p.model, p.options);
  const nlohmann::json fresh = nlohmann::json::parse(analysis_json(r));
  const nlohmann::json schema = nlohmann::json::parse(test::read_text(test::source_path("problems/schema/analysis-result.schema.json")));
  CHECK(test::schema_violation(schema, fresh) == "");
  // With every analysis run, every documented key is there, but those of a model with a feedback
  // block ("reflex") or a closed loop ("loop"): the reflex study's committed file has the former.
  for (auto it = schema["properties"].begin(); it != schema["properties"].end(); ++it) {
    INFO(it.key());
    if (it.key() == "reflex" || it.key() == "loop") continue;
    CHECK(fresh.contains(it.key()));
  }
  CHECK_FALSE(fresh.contains("reflex"));
  CHECK(nlohmann::json::parse(test::read_text(test::source_path("results/reflex/analysis.json"))).contains("reflex"));
  CHECK(fresh["principles"].size() == 4);
  // The schema is not vacuous: a document missing a required key, or with a wrong type, fails.
  nlohmann::json broken = fresh;
  broken.erase("dofs");
  CHECK(test::schema_violation(schema, broken) == ": missing required key dofs");
  broken = fresh;
  broken["principles"][0]["holds"] = "yes";
  CHECK_THAT(test::schema_violation(schema, broken), Catch::StartsWith("/principles/0/holds: expected type \"boolean\""));
  for (const char* name : {"corie2019", "davidson2017", "postures", "reflex"}) {
    const std::string committed_path = test::source_path(std::string("results/") + name + "/analysis.json");
    INFO(committed_path);
    REQUIRE(std::filesystem::exists(committed_path));
    // corie2019 is the study run above.
    const nlohmann::json regenerated = [&] {
      if (std::string(name) == "corie2019") return fresh;
      const AnalysisProblem q = load_analysis_problem(test::source_path(std::string("problems/") + name + ".json"));
      return nlohmann::json::parse(analysis_json(run_study(q.model, q.options)));
    }();
    const nlohmann::json committed = nlohmann::json::parse(test::read_text(committed_path));
    CHECK(test::schema_violation(schema, committed) == "");
    CHECK(json_difference(regenerated, committed, 1e-9) == "");
  }
}
