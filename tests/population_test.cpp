// Virtual populations: the sampler (reproducible, redraws counted, moments of the distributions),
// the perturbation of a model (closed forms), the robust combinations and their gradients (finite
// differences), the population metrics on a hand-made case, the reader's errors, and the committed
// results/population_small against a fresh run.
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/population.hpp"
#include "tremor/optimise/population_objective.hpp"
#include "tremor/studies/population_study.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <numeric>

using namespace tremor;

namespace {

LimbModel population_test_model() { return load_model(test::source_path("problems/models/corie2019_default.json")); }

// Phi(x), the standard normal distribution function.
double population_test_phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

PopulationSpec population_test_spec(std::size_t n, std::uint64_t seed) {
  PopulationSpec s;
  s.subjects = n;
  s.seed = seed;
  s.t1_s = UniformRange{0.015, 0.030};
  s.t2_s = UniformRange{0.040, 0.080};
  s.inertia_log_sd = 0.2;
  s.damping_log_sd = 0.3;
  s.stiffness_log_sd = 0.25;
  s.peak_force_log_sd = 0.3;
  s.segment_length_sd = 0.05;
  s.input_log_sd = 0.4;
  return s;
}

struct PopulationTestMoments {
  double mean = 0, sd = 0;
};
PopulationTestMoments population_test_moments(const std::vector<double>& v) {
  PopulationTestMoments m;
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return m;
}

Design population_test_orthosis(const std::string& dof) {
  Design d;
  Intervention iv;
  iv.kind = InterventionKind::joint_impedance;
  iv.where = dof;
  iv.variables = {{"damping", "N m s/rad", 0, 2, 0.4}, {"stiffness", "N m/rad", 0, 20, 3}};
  d.interventions.push_back(iv);
  return d;
}

}  // namespace

TEST_CASE("portable normals: Box-Muller from the engine's bits has mean 0 and variance 1", "[population][sampler]") {
  PortableNormal rng(42);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  // Standard errors: 1/sqrt(n) for the mean, sqrt(2/n) for the variance, sqrt(96/n) for the 4th moment (3).
  CHECK(std::abs(sum / n) < 4 / std::sqrt(n));
  CHECK(std::abs(sum2 / n - 1) < 4 * std::sqrt(2.0 / n));
  CHECK(std::abs(sum4 / n - 3) < 4 * std::sqrt(96.0 / n));
  // Uniforms from the top 53 bits: the largest is below 1, the smallest 0.
  CHECK(unit_uniform(~0ULL) < 1.0);
  CHECK(unit_uniform(0) == 0.0);
  CHECK(unit_uniform(1ULL << 63) == 0.5);
}

TEST_CASE("sampler: the same seed gives the same subjects, a subject does not depend on the population's size", "[population][sampler]") {
  const LimbModel base = population_test_model();
  const std::vector<const LimbModel*> postures{&base};
  const PopulationSample a = sample_population(population_test_spec(40, 7), postures);
  const PopulationSample b = sample_population(population_test_spec(40, 7), postures);
  const PopulationSample small = sample_population(population_test_spec(10, 7), postures);
  const PopulationSample other = sample_population(population_test_spec(40, 8), postures);
  REQUIRE(a.subjects.size() == 40);
  for (std::size_t k = 0; k < 40; ++k) {
    CHECK(a.subjects[k].parameters.t1_s == b.subjects[k].parameters.t1_s);
    CHECK(a.subjects[k].parameters.peak_force_scale == b.subjects[k].parameters.peak_force_scale);
    CHECK(a.subjects[k].model.inertia == b.subjects[k].model.inertia);
    CHECK(*a.subjects[k].model.hand_jacobian == *b.subjects[k].model.hand_jacobian);
  }
  for (std::size_t k = 0; k < 10; ++k) CHECK(small.subjects[k].parameters.input_scale == a.subjects[k].parameters.input_scale);
  CHECK(other.subjects[0].parameters.t1_s != a.subjects[0].parameters.t1_s);
  CHECK(a.redraws == 0);
}

TEST_CASE("sampler: moments of every distribution within their standard errors", "[population][sampler]") {
  const LimbModel base = population_test_model();
  const std::vector<const LimbModel*> postures{&base, &base, &base};
  const std::size_t n = 4000;
  const PopulationSpec spec = population_test_spec(n, 2026);
  const PopulationSample s = sample_population(spec, postures);
  std::vector<double> t1, t2, li, ld, lk, lf, len, lin;
  std::vector<int> posture_counts(3, 0);
  for (const Subject& sub : s.subjects) {
    const SubjectParameters& p = sub.parameters;
    ++posture_counts[p.posture];
    t1.push_back(p.t1_s);
    t2.push_back(p.t2_s);
    li.push_back(std::log(p.inertia_scale));
    ld.push_back(std::log(p.damping_scale));
    lk.push_back(std::log(p.stiffness_scale));
    lf.push_back(std::log(p.peak_force_scale(3)));
    len.push_back(p.length_scale(1));
    lin.push_back(std::log(p.input_scale(14)));
    // The model carries the draw.
    CHECK(sub.model.muscles[5].t2_s == p.t2_s);
    CHECK(sub.model.stiffness(4, 4) == Approx(base.stiffness(4, 4) * p.stiffness_scale).epsilon(1e-14));
    CHECK(sub.model.muscles[3].peak_force_n == Approx(base.muscles[3].peak_force_n * p.peak_force_scale(3)).epsilon(1e-14));
  }
  const double root_n = std::sqrt(static_cast<double>(n));
  auto uniform_ok = [&](const std::vector<double>& v, double lo, double hi) {
    const PopulationTestMoments m = population_test_moments(v);
    const double sd = (hi - lo) / std::sqrt(12.0);
    CHECK(std::abs(m.mean - 0.5 * (lo + hi)) < 4 * sd / root_n);
    CHECK(std::abs(m.sd / sd - 1) < 4 / std::sqrt(2.0 * static_cast<double>(n)) * 1.5);
    CHECK(*std::min_element(v.begin(), v.end()) >= lo);
    CHECK(*std::max_element(v.begin(), v.end()) <= hi);
  };
  uniform_ok(t1, 0.015, 0.030);
  uniform_ok(t2, 0.040, 0.080);
  auto normal_ok = [&](const std::vector<double>& v, double mean, double sd) {
    const PopulationTestMoments m = population_test_moments(v);
    CHECK(std::abs(m.mean - mean) < 4 * sd / root_n);
    CHECK(std::abs(m.sd / sd - 1) < 4 / std::sqrt(2.0 * static_cast<double>(n)));
  };
  normal_ok(li, 0, spec.inertia_log_sd);
  normal_ok(ld, 0, spec.damping_log_sd);
  normal_ok(lk, 0, spec.stiffness_log_sd);
  normal_ok(lf, 0, spec.peak_force_log_sd);
  normal_ok(len, 1, spec.segment_length_sd);
  normal_ok(lin, 0, spec.input_log_sd);
  // Postures uniformly: each count within 4 binomial standard deviations of n / 3.
  for (int c : posture_counts) CHECK(std::abs(c - n / 3.0) < 4 * std::sqrt(n * (1.0 / 3) * (2.0 / 3)));
}

TEST_CASE("sampler: unphysical draws are redrawn and counted", "[population][sampler]") {
  const LimbModel base = population_test_model();
  const std::vector<const LimbModel*> postures{&base};
  SECTION("a spread that gives negative segment lengths: the count follows the geometric law") {
    PopulationSpec spec;
    spec.subjects = 3000;
    spec.seed = 11;
    spec.segment_length_sd = 0.5;  // a factor 1 + 0.5 z is not positive when z <= -2
    const PopulationSample s = sample_population(spec, postures);
    REQUIRE(s.subjects.size() == spec.subjects);
    for (const Subject& sub : s.subjects) CHECK((sub.parameters.length_scale.array() > 0).all());
    const double p = 1 - std::pow(population_test_phi(2.0), 3);  // a draw refused
    const double expected = static_cast<double>(spec.subjects) * p / (1 - p);
    const double sd = std::sqrt(static_cast<double>(spec.subjects) * p) / (1 - p);
    CHECK(std::abs(static_cast<double>(s.redraws) - expected) < 4 * sd);
    REQUIRE(!s.redraw_reasons.empty());
    CHECK(s.redraw_reasons.front().find("/segment_lengths_m/") != std::string::npos);
  }
  SECTION("an acceptance check refusing given draws: exactly those are counted") {
    PopulationSpec spec;
    spec.subjects = 5;
    int calls = 0;
    const PopulationSample s = sample_population(spec, postures, [&](const LimbModel&) { return ++calls > 3; });
    CHECK(s.subjects.size() == 5);
    CHECK(s.redraws == 3);
    CHECK(calls == 8);
  }
  SECTION("a check that refuses everything gives up with a ModelError") {
    PopulationSpec spec;
    spec.subjects = 2;
    spec.max_redraws_per_subject = 20;
    CHECK_THROWS_AS(sample_population(spec, postures, [](const LimbModel&) { return false; }), ModelError);
  }
}

TEST_CASE("perturbed model: scale factors and segment lengths in closed form", "[population][model]") {
  const LimbModel base = population_test_model();
  SubjectParameters p;
  p.t1_s = 0.02;
  p.t2_s = 0.07;
  p.inertia_scale = 1.5;
  p.damping_scale = 0.5;
  p.stiffness_scale = 2.0;
  p.peak_force_scale = Eigen::VectorXd::Constant(base.muscle_count(), 1.1);
  p.length_scale = Eigen::Vector3d::Constant(2.0);
  const LimbModel m = perturbed_model(base, p);
  CHECK((m.inertia - 1.5 * base.inertia).norm() == Approx(0).margin(1e-15));
  CHECK((m.damping - 0.5 * base.damping).norm() == Approx(0).margin(1e-15));
  CHECK((m.stiffness - 2.0 * base.stiffness).norm() == Approx(0).margin(1e-14));
  for (std::size_t k = 0; k < m.muscles.size(); ++k) {
    CHECK(m.muscles[k].t1_s == 0.02);
    CHECK(m.muscles[k].peak_force_n == Approx(1.1 * base.muscles[k].peak_force_n).epsilon(1e-15));
  }
  // Every length doubled: the chain's points double (the shoulder is the origin), so the hand
  // Jacobian's linear rows double and its axes stay.
  CHECK((m.hand_jacobian->topRows(3) - 2.0 * base.hand_jacobian->topRows(3)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((m.hand_jacobian->bottomRows(3) - base.hand_jacobian->bottomRows(3)).cwiseAbs().maxCoeff() == 0);
  CHECK(m.segment_lengths->forearm_m == Approx(2 * base.segment_lengths->forearm_m).epsilon(1e-15));
  // Only the forearm longer: the wrist DOF's linear columns (the hand about the wrist) are unchanged.
  SubjectParameters q;
  q.length_scale = Eigen::Vector3d(1.0, 1.3, 1.0);
  const LimbModel f = perturbed_model(base, q);
  for (const char* dof : {"WFE", "WRUD"}) {
    const Eigen::Index j = base.dof_index(dof);
    CHECK((f.hand_jacobian->col(j).head(3) - base.hand_jacobian->col(j).head(3)).norm() < 1e-9);
  }
  const Eigen::Index elbow = base.dof_index("EFE");
  CHECK(f.hand_jacobian->col(elbow).head(3).norm() > 1.1 * base.hand_jacobian->col(elbow).head(3).norm());
  SubjectParameters bad;
  bad.length_scale = Eigen::Vector3d(1.0, -0.1, 1.0);
  CHECK_THROWS_AS(perturbed_model(base, bad), ModelError);
}

TEST_CASE("robust combinations: mean, worst and CVaR on hand-made values", "[population][robust]") {
  Eigen::VectorXd v(10);
  v << 0.3, 0.9, 0.1, 0.5, 1.0, 0.7, 0.2, 0.8, 0.4, 0.6;
  RobustSpec mean{RobustMeasure::mean};
  CHECK(combine_robust(v, mean).value == Approx(0.55).epsilon(1e-14));
  RobustSpec worst{RobustMeasure::worst};
  const RobustValue w = combine_robust(v, worst);
  CHECK(w.value == 1.0);
  CHECK(w.weights(4) == 1.0);
  CHECK(w.weights.sum() == 1.0);
  // CVaR at 80%: the mean of the two largest, 0.95; the smoothed value lies within
  // [0.95 - eps c, 0.95 + eps (log 2 / 0.2 - c)], c = softplus(a) / 0.2 - a, a = log(0.2 / 0.8).
  const double a = std::log(0.25), c_excess = std::log1p(std::exp(a)) / 0.2 - a;
  for (double eps : {1e-2, 1e-3, 1e-5}) {
    RobustSpec cvar{RobustMeasure::cvar, 0.8, eps};
    const RobustValue c = combine_robust(v, cvar);
    CHECK(c.value >= 0.95 - eps * c_excess - 1e-12);
    CHECK(c.value <= 0.95 + eps * (std::log(2.0) / 0.2 - c_excess) + 1e-12);
    // Equal values combine to themselves.
    CHECK(combine_robust(Eigen::VectorXd::Constant(9, 0.7), cvar).value == Approx(0.7).epsilon(1e-12));
    CHECK(c.weights.sum() == Approx(1).epsilon(1e-9));
    if (eps == 1e-5) {
      CHECK(c.value == Approx(0.95).margin(1e-4));
      CHECK(c.weights(4) == Approx(0.5).margin(1e-3));
      CHECK(c.weights(1) == Approx(0.5).margin(1e-3));
      CHECK(c.threshold == Approx(0.85).margin(0.05 + 1e-9));  // any t in [0.8, 0.9] is a minimiser of the exact form
    }
  }
  // A level between order statistics: beta = 0.75 (2.5 subjects): (1.0 + 0.9 + 0.5 * 0.8) / 2.5.
  RobustSpec quarter{RobustMeasure::cvar, 0.75, 1e-6};
  CHECK(combine_robust(v, quarter).value == Approx((1.0 + 0.9 + 0.4) / 2.5).margin(1e-4));
  CHECK_THROWS_AS(combine_robust(Eigen::VectorXd(), mean), std::invalid_argument);
  CHECK_THROWS_AS(combine_robust(v, RobustSpec{RobustMeasure::cvar, 1.0, 1e-3}), std::invalid_argument);
}

TEST_CASE("robust combinations: the weights are the derivatives (central differences)", "[population][robust][gradient]") {
  Eigen::VectorXd v(7);
  v << 0.93, 0.71, 0.88, 0.9, 0.55, 0.97, 0.89;
  for (RobustMeasure m : {RobustMeasure::mean, RobustMeasure::cvar, RobustMeasure::worst}) {
    const RobustSpec spec{m, 0.7, 0.02};
    const RobustValue c = combine_robust(v, spec);
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double h = 1e-6;
      Eigen::VectorXd up = v, down = v;
      up(i) += h;
      down(i) -= h;
      const double fd = (combine_robust(up, spec).value - combine_robust(down, spec).value) / (2 * h);
      CHECK(c.weights(i) == Approx(fd).margin(1e-6));
    }
  }
}

TEST_CASE("population objective: the gradient of mean, CVaR and worst over subjects matches finite differences", "[population][robust][gradient]") {
  const LimbModel base = population_test_model();
  PopulationSpec spec = population_test_spec(6, 3);
  const PopulationSample s = sample_population(spec, {&base});
  TremorObjectiveSpec obj;
  obj.phases = PhaseAssumption::sum;
  obj.aggregation = FrequencyAggregation::single;
  obj.frequencies_hz = {6.0};
  obj = resolve(obj, base);
  std::vector<const LimbModel*> models;
  std::vector<TremorObjectiveSpec> specs;
  Eigen::VectorXd baselines(6);
  for (std::size_t k = 0; k < 6; ++k) {
    models.push_back(&s.subjects[k].model);
    TremorObjectiveSpec o = obj;
    o.input_amplitude = obj.input_amplitude.cwiseProduct(s.subjects[k].parameters.input_scale);
    specs.push_back(o);
    baselines(static_cast<Eigen::Index>(k)) = DesignEvaluator(DesignMap(*models[k], Design{}), o).objective(Eigen::VectorXd());
  }
  const Design design = population_test_orthosis("WFE");
  const Eigen::VectorXd x = design.values();
  for (RobustMeasure m : {RobustMeasure::mean, RobustMeasure::cvar, RobustMeasure::worst}) {
    const PopulationEvaluator pe(models, specs, design, baselines, RobustSpec{m, 0.6, 0.01});
    Eigen::VectorXd g;
    const double f = pe.objective(x, &g);
    CHECK(std::isfinite(f));
    for (Eigen::Index j = 0; j < x.size(); ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x(j)));
      Eigen::VectorXd up = x, down = x;
      up(j) += h;
      down(j) -= h;
      const double fd = (pe.objective(up) - pe.objective(down)) / (2 * h);
      CHECK(g(j) == Approx(fd).epsilon(1e-5).margin(1e-9));
    }
  }
  // With no design every ratio is 1, and so is every combination.
  const PopulationEvaluator none(models, specs, Design{}, baselines, RobustSpec{});
  CHECK(none.objective(Eigen::VectorXd()) == Approx(1.0).epsilon(1e-12));
  CHECK((none.ratios(Eigen::VectorXd()).array() - 1).abs().maxCoeff() < 1e-12);
}

TEST_CASE("population metrics on a hand-made case", "[population][metrics]") {
  PopulationDesign d;
  d.reduction_percent.resize(6);
  d.reduction_percent << 30, -10, 5, 50, 0, 20;
  population_metrics(d, 20);
  CHECK(d.helped_fraction == Approx(3.0 / 6));  // 30, 50, 20
  CHECK(d.harmed_fraction == Approx(1.0 / 6));  // -10 (0 is neither)
  CHECK(d.median_percent == Approx(12.5));      // sorted -10 0 5 20 30 50
  CHECK(d.p10_percent == Approx(-5));           // position 0.5
  CHECK(d.p90_percent == Approx(40));           // position 4.5
  CHECK(d.mean_percent == Approx(95.0 / 6));
  Eigen::VectorXd one(1);
  one << 7;
  CHECK(population_quantile(one, 0.9) == 7);
}

TEST_CASE("population block: bad input names the pointer", "[population][io]") {
  const std::string dir = test::temp_dir("population-io");
  const nlohmann::json base = nlohmann::json::parse(test::read_text(test::source_path("problems/population_small.json")));
  auto run = [&](const nlohmann::json& doc) {
    nlohmann::json d = doc;
    d["model"] = test::source_path("problems/models/corie2019_default.json");
    if (d["population"].contains("postures")) d["population"].erase("postures");
    test::write_text(dir + "/p.json", d.dump());
    return test::run_cli("optimise \"" + dir + "/p.json\" --out \"" + dir + "/out\" --no-plots --quiet --force");
  };
  nlohmann::json level = base;
  level["population"]["robust"]["level"] = 1.0;
  auto r = run(level);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/population/robust/level") != std::string::npos);
  nlohmann::json measure = base;
  measure["population"]["robust"]["measure"] = "median";
  r = run(measure);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/population/robust/measure") != std::string::npos);
  nlohmann::json range = base;
  range["population"]["t2_s"] = {{"low", 0.08}, {"high", 0.04}};
  r = run(range);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/population/t2_s/high") != std::string::npos);
  nlohmann::json size = base;
  size["population"]["subjects"] = 0;
  r = run(size);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/population/subjects") != std::string::npos);
}

TEST_CASE("problems/population_small.json: the committed population ranking is a fresh run's", "[population][results]") {
  const std::string dir = test::temp_dir("population-small");
  const auto r = test::run_cli("optimise \"" + test::source_path("problems/population_small.json") + "\" --out \"" + dir + "/out\" --no-plots --quiet");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json fresh = nlohmann::json::parse(test::read_text(dir + "/out/ranking.json"))["population"];
  const nlohmann::json committed = nlohmann::json::parse(test::read_text(test::source_path("results/population_small/ranking.json")))["population"];
  REQUIRE(fresh.is_object());
  CHECK(fresh["subjects"] == 30);
  CHECK(fresh["subjects"] == committed["subjects"]);
  CHECK(fresh["redraws"] == committed["redraws"]);
  CHECK(fresh["robust_best"] == committed["robust_best"]);
  CHECK(fresh["nominal_best_robust_rank"] == committed["nominal_best_robust_rank"]);
  REQUIRE(fresh["designs"].size() == committed["designs"].size());
  for (std::size_t i = 0; i < fresh["designs"].size(); ++i) {
    const auto& a = fresh["designs"][i];
    const auto& b = committed["designs"][i];
    CHECK(a["label"] == b["label"]);
    CHECK(a["nominal_rank"] == b["nominal_rank"]);
    for (const char* key : {"robust_objective_percent_of_baseline", "median_reduction_percent", "p10_reduction_percent", "p90_reduction_percent"})
      CHECK(a[key].get<double>() == Approx(b[key].get<double>()).epsilon(1e-6).margin(1e-6));
    CHECK(a["helped_percent"].get<double>() == Approx(b["helped_percent"].get<double>()).margin(1e-9));
    CHECK(a["harmed_percent"].get<double>() == Approx(b["harmed_percent"].get<double>()).margin(1e-9));
    // The robust optimum is never worse than the nominal optimum judged over the same subjects.
    CHECK(a["robust_objective_percent_of_baseline"].get<double>() <= a["nominal_amounts_robust_objective_percent_of_baseline"].get<double>() + 1e-9);
  }
  // The subjects and their reductions, cell by cell (text cells equal, numbers to 1e-6 relative:
  // the committed file is a Release build's).
  auto cells = [](const std::string& text) {
    std::vector<std::string> out;
    std::string cell;
    for (char c : text) {
      if (c == ',' || c == '\n') {
        out.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    return out;
  };
  const std::vector<std::string> a = cells(test::read_text(dir + "/out/population_subjects.csv"));
  const std::vector<std::string> b = cells(test::read_text(test::source_path("results/population_small/population_subjects.csv")));
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    char* end = nullptr;
    const double x = std::strtod(a[i].c_str(), &end);
    if (a[i].empty() || *end != '\0') {
      CHECK(a[i] == b[i]);
    } else {
      CHECK(x == Approx(std::strtod(b[i].c_str(), nullptr)).epsilon(1e-6).margin(1e-9));
    }
  }
}
