#include "test_support.hpp"

#include "tremor/io/intervention_problem.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/optimise/placement_search.hpp"
#include "tremor/response/frequency_response.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace tremor;

namespace {

LimbModel default_model() { return load_model(test::source_path("problems/models/corie2019_default.json")); }

TremorObjectiveSpec single_frequency(double f, PhaseAssumption phases, const LimbModel& m) {
  TremorObjectiveSpec s;
  s.phases = phases;
  s.aggregation = FrequencyAggregation::single;
  s.frequencies_hz = {f};
  return resolve(s, m);
}

Candidate toxin_candidate(const LimbModel& m, double cap) {
  Candidate c;
  c.name = "toxin";
  c.kind = InterventionKind::muscle_gain;
  c.places = m.muscle_names();
  c.variables = {{"reduction", "1", 0.0, cap, 0.0}};
  c.max_places = static_cast<int>(c.places.size());
  return c;
}

Placement all_muscles(const LimbModel& m) {
  Placement p;
  p.devices.push_back({0, m.muscle_names()});
  return p;
}

OptimiserSpec precise(const std::string& library) {
  OptimiserSpec o;
  o.library = library;
  o.algorithm = "LD_SLSQP";
  o.relative_tolerance = 1e-14;
  o.max_evaluations = 3000;
  return o;
}

}  // namespace

TEST_CASE("toxin, sum phases, one frequency: the optimum is the greedy fill by benefit per unit weakness", "[search][known-optimum]") {
  const LimbModel m = default_model();
  const double f = 6.0, cap = 0.6, budget = 700.0;
  SearchInputs in;
  in.models = {&m};
  in.objective = single_frequency(f, PhaseAssumption::sum, m);
  in.constraints.max_weakness_n = budget;
  in.search.candidates = {toxin_candidate(m, cap)};
  // The objective is linear in the doses: J = J0 - sum_k b_k r_k, b_k = sum_distal |G_ik| (a_k = 1),
  // and a dose costs C_k per unit: fill the best b_k / C_k first.
  const Eigen::MatrixXd mag = transfer_matrix(m, f).cwiseAbs();
  const Eigen::VectorXd w = in.objective.output_weights;
  const Eigen::Index nm = m.muscle_count();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(nm));
  std::iota(order.begin(), order.end(), 0);
  auto benefit = [&](Eigen::Index k) { return w.dot(mag.col(k)); };
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return benefit(a) / m.muscles[a].peak_force_n > benefit(b) / m.muscles[b].peak_force_n;
  });
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(nm);
  double left = budget;
  for (Eigen::Index k : order) {
    const double c = m.muscles[static_cast<std::size_t>(k)].peak_force_n;
    expected(k) = std::min(cap, left / c);
    left -= expected(k) * c;
    if (left <= 0) break;
  }
  REQUIRE(left <= 1e-9);                  // the budget binds
  REQUIRE((expected.array() == cap).count() >= 1);  // and at least one cap does
  for (const char* library : {"nlopt", "ipopt"}) {
    in.search.optimiser = precise(library);
    in.constraints.tolerance = 1e-12;  // the problem's tolerance, which the search gives the optimiser
    const PlacementResult r = optimise_placement(in, all_muscles(m), 0, 1.0);
    INFO(library << ": " << r.optimiser.message);
    CHECK(usable(r.optimiser.status));
    const Eigen::VectorXd x = r.design.values();
    CHECK((x - expected).cwiseAbs().maxCoeff() < 1e-6);
    double j0 = 0;
    for (Eigen::Index k = 0; k < nm; ++k) j0 += benefit(k);
    double jstar = j0;
    for (Eigen::Index k = 0; k < nm; ++k) jstar -= benefit(k) * expected(k);
    CHECK(r.objective == Approx(jstar).epsilon(1e-9));
  }
}

TEST_CASE("toxin, rms phases, one output: the optimum is the closed-form water-filling", "[search][known-optimum]") {
  const LimbModel m = default_model();
  const double f = 8.0, cap = 0.7, budget = 500.0;
  SearchInputs in;
  in.models = {&m};
  TremorObjectiveSpec s;
  s.phases = PhaseAssumption::rms;
  s.aggregation = FrequencyAggregation::single;
  s.frequencies_hz = {f};
  s.output_weights = Eigen::VectorXd::Zero(m.dof_count());
  const Eigen::Index wfe = m.dof_index("WFE");
  s.output_weights(wfe) = 1.0;
  in.objective = resolve(s, m);
  in.constraints.max_weakness_n = budget;
  in.search.candidates = {toxin_candidate(m, cap)};
  // min sqrt(sum_k b_k (1 - r_k)^2), b_k = |G_wk|^2, s.t. sum C_k r_k <= B, 0 <= r_k <= cap:
  // KKT gives r_k = clip(1 - mu C_k / (2 b_k), 0, cap), mu set by bisection so the budget binds.
  const Eigen::VectorXd b = transfer_matrix(m, f).row(wfe).cwiseAbs2().transpose();
  const Eigen::VectorXd c = m.peak_forces_n();
  auto doses = [&](double mu) {
    Eigen::VectorXd r(b.size());
    for (Eigen::Index k = 0; k < b.size(); ++k) r(k) = std::clamp(1.0 - mu * c(k) / (2 * b(k)), 0.0, cap);
    return r;
  };
  double lo = 0, hi = 1;
  while (c.dot(doses(hi)) > budget) hi *= 2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (c.dot(doses(mid)) > budget ? lo : hi) = mid;
  }
  const Eigen::VectorXd expected = doses(hi);
  REQUIRE(c.dot(expected) == Approx(budget).epsilon(1e-9));
  REQUIRE((expected.array() > 0).count() >= 2);
  const double jstar = std::sqrt((b.array() * (1 - expected.array()).square()).sum());
  // Ipopt reaches the closed form to 1e-6 in every dose. SLSQP stalls earlier on this badly
  // scaled quadratic (the b_k span four decades): its doses agree to 1e-4, its objective to 1e-8.
  for (const auto& [library, dose_tolerance] : {std::pair{"ipopt", 1e-6}, std::pair{"nlopt", 1e-4}}) {
    in.search.optimiser = precise(library);
    in.constraints.tolerance = 1e-12;  // the problem's tolerance, which the search gives the optimiser
    const PlacementResult r = optimise_placement(in, all_muscles(m), 0, 1.0);
    INFO(library << ": " << r.optimiser.message);
    CHECK(usable(r.optimiser.status));
    CHECK((r.design.values() - expected).cwiseAbs().maxCoeff() < dose_tolerance);
    CHECK(r.objective == Approx(jstar).epsilon(1e-8));
    CHECK(r.objective >= jstar * (1 - 1e-12));  // never below the optimum: the budget holds
  }
}

namespace {

SearchInputs one_dof_inputs(const LimbModel& m, InterventionKind kind, const std::string& variable, double upper, double f) {
  SearchInputs in;
  in.models = {&m};
  TremorObjectiveSpec s;
  s.aggregation = FrequencyAggregation::single;
  s.frequencies_hz = {f};
  s.output_weights = Eigen::VectorXd::Ones(1);
  in.objective = resolve(s, m);
  Candidate c;
  c.name = variable;
  c.kind = kind;
  c.places = {kind == InterventionKind::point_mass ? "hand" : "J"};
  c.variables = {{variable, "", 0.0, upper, 0.0}};
  in.search.candidates = {c};
  in.search.optimiser = precise("nlopt");
  return in;
}

Placement first(const SearchInputs& in) { return enumerate_placements(in.search).front(); }

}  // namespace

TEST_CASE("1-DOF: closed-form best added damping, stiffness, inertia and mass, at a bound and inside", "[search][known-optimum]") {
  const double i = 0.01, d = 0.05, k = 2.0, f = 6.0;
  const LimbModel m = test::one_dof_model(i, d, k);
  const double w = angular_frequency(f);
  REQUIRE(w * w * i > k);  // the tremor frequency lies above the resonance

  SECTION("damping always helps: the optimum is the upper bound") {
    const SearchInputs in = one_dof_inputs(m, InterventionKind::joint_impedance, "damping", 0.8, f);
    const PlacementResult r = optimise_placement(in, first(in), 0, 1.0);
    CHECK(r.design.values()(0) == Approx(0.8).epsilon(1e-9));
  }
  SECTION("damping limited by voluntary movement: the optimum is inside the bounds, where the constraint binds") {
    SearchInputs in = one_dof_inputs(m, InterventionKind::joint_impedance, "damping", 5.0, f);
    VoluntaryConstraint v;
    v.frequencies_hz = {0.5};
    v.max_loss = 0.25;
    in.constraints.voluntary = v;
    // |Z(w_v)| may grow to |Z0(w_v)| / (1 - L): dd* = sqrt(R^2 - (k - w_v^2 i)^2) / w_v - d.
    const double wv = angular_frequency(0.5), re = k - wv * wv * i;
    const double r0 = std::hypot(re, wv * d) / (1 - v.max_loss);
    const double expected = std::sqrt(r0 * r0 - re * re) / wv - d;
    REQUIRE(expected > 0);
    REQUIRE(expected < 5.0);
    const PlacementResult r = optimise_placement(in, first(in), 0, 1.0);
    INFO(r.optimiser.message);
    CHECK(r.design.values()(0) == Approx(expected).epsilon(1e-7));
    CHECK(std::abs(r.constraint_margin) < 1e-8);
  }
  SECTION("stiffness: a local search from zero is trapped by the resonance, multistart finds the far bound") {
    // |G| ~ 1/|k + dk - w^2 i + j w d|: dk moves the resonance up through w (tremor peaks at
    // dk = w^2 i - k) and past it. With U = 3 (w^2 i - k), dk = U beats dk = 0.
    const double peak = w * w * i - k, upper = 3 * peak;
    SearchInputs in = one_dof_inputs(m, InterventionKind::joint_impedance, "stiffness", upper, f);
    const PlacementResult local = optimise_placement(in, first(in), 0, 1.0);
    CHECK(local.design.values()(0) == Approx(0.0).margin(1e-9));
    in.search.multistart = 8;
    const PlacementResult global = optimise_placement(in, first(in), 0, 1.0);
    CHECK(global.design.values()(0) == Approx(upper).epsilon(1e-9));
  }
  SECTION("inertia above resonance: the optimum is the upper bound") {
    const SearchInputs in = one_dof_inputs(m, InterventionKind::joint_impedance, "inertia", 0.02, f);
    const PlacementResult r = optimise_placement(in, first(in), 0, 1.0);
    CHECK(r.design.values()(0) == Approx(0.02).epsilon(1e-9));
  }
  SECTION("a hand mass within a mass budget: the optimum is the budget, inside the bounds") {
    LimbModel with_hand = m;
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(6, 1);
    jac(1, 0) = 0.3;  // 0.3 m lever: dI = m 0.09
    with_hand.hand_jacobian = jac;
    SearchInputs in = one_dof_inputs(with_hand, InterventionKind::point_mass, "mass", 1.0, f);
    in.models = {&with_hand};
    in.constraints.max_added_mass_kg = 0.35;
    const PlacementResult r = optimise_placement(in, first(in), 0, 1.0);
    CHECK(r.design.values()(0) == Approx(0.35).epsilon(1e-8));
    const double re = k - w * w * (i + 0.35 * 0.09);
    const double g1 = 100.0 / std::sqrt((1 + w * w * 0.03 * 0.03) * (1 + w * w * 0.04 * 0.04));
    CHECK(r.objective == Approx(g1 * 0.02 / std::hypot(re, w * d)).epsilon(1e-10));
  }
}

TEST_CASE("the shipped default problem: the ranking agrees with an exhaustive grid search", "[search][default]") {
  const InterventionProblem p = load_intervention_problem(test::source_path("problems/default.json"));
  SearchInputs in = search_inputs(p);
  const SearchResult result = search_placements(in);
  REQUIRE(result.placements.size() == 7 + 1 + 15 + 105);
  // Grid over every variable of every placement: 33 points for the orthosis amounts, spaced as
  // the cube of a uniform grid (dense near zero, where the voluntary constraint stops damping),
  // 33 uniform points for the hand mass and 17 for each toxin dose; feasible points only.
  auto grid_best = [&](const PlacementResult& pr) {
    const PostureSetEvaluator ev(in.models, pr.design, in.objective, in.constraints, false);
    const Eigen::VectorXd lo = pr.design.lower_bounds(), hi = pr.design.upper_bounds();
    const Eigen::Index n = lo.size();
    const InterventionKind kind = pr.design.interventions.front().kind;
    const int steps = kind == InterventionKind::muscle_gain ? 17 : 33;
    const bool cubic = kind == InterventionKind::joint_impedance;
    double best = std::numeric_limits<double>::infinity();
    std::vector<int> idx(static_cast<std::size_t>(n), 0);
    while (true) {
      Eigen::VectorXd x(n);
      for (Eigen::Index j = 0; j < n; ++j) {
        const double t = static_cast<double>(idx[static_cast<std::size_t>(j)]) / (steps - 1);
        x(j) = lo(j) + (hi(j) - lo(j)) * (cubic ? t * t * t : t);
      }
      const double v = ev.objective(x);
      if (v < best) {
        Eigen::VectorXd c;
        ev.constraints(x, c, nullptr);
        if (c.size() == 0 || c.maxCoeff() <= 0) best = v;
      }
      Eigen::Index j = 0;
      while (j < n && ++idx[static_cast<std::size_t>(j)] == steps) idx[static_cast<std::size_t>(j++)] = 0;
      if (j == n) break;
    }
    return best;
  };
  std::vector<std::pair<double, std::string>> grid;
  for (const auto& pr : result.placements) {
    const double g = grid_best(pr);
    INFO(pr.label);
    // The optimiser is never beaten by the grid, and the grid comes within 3% of it.
    CHECK(pr.objective <= g * (1 + 1e-9));
    CHECK(g <= pr.objective * 1.03);
    CHECK(pr.constraint_margin >= -1e-8);
    grid.emplace_back(g, pr.label);
  }
  std::stable_sort(grid.begin(), grid.end());
  CHECK(grid.front().second == result.placements.front().label);
  CHECK(result.placements.front().label == "orthosis@WRUD");
}

TEST_CASE("NLopt and Ipopt reach the same optimum on a smooth problem", "[search][ipopt][nlopt]") {
  const InterventionProblem p = load_intervention_problem(test::source_path("problems/nlopt_vs_ipopt.json"));
  SearchInputs in = search_inputs(p);
  const auto placements = enumerate_placements(in.search);
  REQUIRE(placements.size() == 1);
  in.search.optimiser.library = "nlopt";
  const PlacementResult a = optimise_placement(in, placements[0], 0, 1.0);
  in.search.optimiser.library = "ipopt";
  const PlacementResult b = optimise_placement(in, placements[0], 0, 1.0);
  INFO(a.optimiser.message << " / " << b.optimiser.message);
  REQUIRE(usable(a.optimiser.status));
  REQUIRE(usable(b.optimiser.status));
  const Eigen::VectorXd xa = a.design.values(), xb = b.design.values();
  for (Eigen::Index j = 0; j < xa.size(); ++j) CHECK(std::abs(xa(j) - xb(j)) <= 1e-4 * std::max(1.0, std::abs(xa(j))));
  CHECK(a.objective == Approx(b.objective).epsilon(1e-6));
  // The optimum is interior in at least one variable, so the comparison is not just two bounds.
  const Eigen::VectorXd lo = a.design.lower_bounds(), hi = a.design.upper_bounds();
  CHECK(((xa.array() > lo.array() + 1e-6) && (xa.array() < hi.array() - 1e-6)).any());
}

TEST_CASE("an exception from the progress callback stops the search after the placements in flight", "[search]") {
  // How a caller cancels (the Python module on Ctrl-C): the search rethrows the callback's
  // exception and optimises no further placement; a later search is unaffected.
  struct Cancel {};
  const InterventionProblem p = load_intervention_problem(test::source_path("problems/default.json"));
  SearchInputs in = search_inputs(p);
  for (int threads : {1, 2}) {
    in.search.threads = threads;
    // The callback runs on the search's threads (one at a time): it only records, the checks follow.
    std::size_t thrown_at = 0, after_throw = 0;
    CHECK_THROWS_AS(search_placements(in,
                                      [&](std::size_t done, std::size_t) {
                                        if (thrown_at > 0) ++after_throw;
                                        if (done >= 5) {
                                          thrown_at = done;
                                          throw Cancel{};
                                        }
                                      }),
                    Cancel);
    CHECK(after_throw == 0);  // no report after the one that threw
    CHECK(thrown_at >= 5);
    CHECK(thrown_at < 5 + static_cast<std::size_t>(threads));
  }
  in.search.threads = 2;
  const SearchResult whole = search_placements(in);
  CHECK(whole.placements.size() == 128);
}

TEST_CASE("the ranking does not depend on the thread count and is reproducible", "[search]") {
  const InterventionProblem p = load_intervention_problem(test::source_path("problems/default.json"));
  SearchInputs in = search_inputs(p);
  in.search.threads = 1;
  const SearchResult one = search_placements(in);
  in.search.threads = 2;
  const SearchResult two = search_placements(in);
  REQUIRE(one.placements.size() == two.placements.size());
  for (std::size_t i = 0; i < one.placements.size(); ++i) {
    CHECK(one.placements[i].label == two.placements[i].label);
    CHECK(one.placements[i].objective == two.placements[i].objective);
  }
}

TEST_CASE("Ipopt on many placements at once: 2 and 4 threads, repeated, give the 1-thread ranking", "[search][ipopt][threads]") {
  // The default problem's orthosis and utensil placements (8, one start each), every one solved
  // by Ipopt. Before the solves were serialised, two threads running Ipopt's sequential MUMPS at
  // once crashed or aborted within a few placements. (Without the toxin's 120 placements the test
  // also stays short under the sanitizers.)
  const InterventionProblem p = load_intervention_problem(test::source_path("problems/default.json"));
  SearchInputs in = search_inputs(p);
  in.search.candidates.erase(std::remove_if(in.search.candidates.begin(), in.search.candidates.end(),
                                            [](const Candidate& c) { return c.kind == InterventionKind::muscle_gain; }),
                             in.search.candidates.end());
  in.search.optimiser.library = "ipopt";
  in.search.optimiser.max_evaluations = 100;
  in.search.multistart = 1;  // one start per placement: the 8 solves still overlap on every thread
  in.search.threads = 1;
  const SearchResult one = search_placements(in);
  REQUIRE(one.placements.size() == 8);
  for (int threads : {2, 4})
    for (int repeat = 0; repeat < 2; ++repeat) {
      in.search.threads = threads;
      const SearchResult many = search_placements(in);
      INFO(threads << " threads, repeat " << repeat);
      REQUIRE(many.placements.size() == one.placements.size());
      for (std::size_t i = 0; i < one.placements.size(); ++i) {
        CHECK(many.placements[i].label == one.placements[i].label);
        CHECK(many.placements[i].objective == one.placements[i].objective);
        CHECK(many.placements[i].optimiser.status == one.placements[i].optimiser.status);
      }
    }
}
