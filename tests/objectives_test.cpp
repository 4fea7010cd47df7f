#include "test_support.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/response/frequency_response.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tremor;

namespace {

Intervention joint(const std::string& dof, std::initializer_list<const char*> vars, double upper = 10.0) {
  Intervention iv;
  iv.kind = InterventionKind::joint_impedance;
  iv.where = dof;
  for (const char* v : vars) iv.variables.push_back({v, "", 0.0, upper, 0.0});
  return iv;
}

Intervention hand_mass(double upper = 2.0, double rho = 0.03) {
  Intervention iv;
  iv.kind = InterventionKind::point_mass;
  iv.where = "hand";
  iv.radius_of_gyration_m = rho;
  iv.variables.push_back({"mass", "kg", 0.0, upper, 0.0});
  return iv;
}

Intervention toxin(const std::string& muscle, double upper = 0.9) {
  Intervention iv;
  iv.kind = InterventionKind::muscle_gain;
  iv.where = muscle;
  iv.variables.push_back({"reduction", "1", 0.0, upper, 0.0});
  return iv;
}

// Central finite differences of the objective, compared entry by entry to the analytic gradient.
double worst_gradient_error(const DesignEvaluator& ev, const Eigen::VectorXd& x) {
  Eigen::VectorXd g;
  ev.objective(x, &g);
  double worst = 0;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    // Richardson-extrapolated central difference: truncation error O(h^4).
    auto central = [&](double h) {
      Eigen::VectorXd xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      return (ev.objective(xp) - ev.objective(xm)) / (2 * h);
    };
    const double h = 1e-4 * std::max(1e-2, std::abs(x(j)));
    const double fd = (4 * central(h / 2) - central(h)) / 3;
    const double scale = std::max({std::abs(fd), std::abs(g(j)), 1e-8 * std::abs(ev.objective(x))});
    worst = std::max(worst, std::abs(fd - g(j)) / scale);
  }
  return worst;
}

// The tremor of the one DOF at one frequency.
TremorObjectiveSpec one_dof_at(double frequency_hz) {
  TremorObjectiveSpec spec;
  spec.aggregation = FrequencyAggregation::single;
  spec.frequencies_hz = {frequency_hz};
  spec.output_weights = Eigen::VectorXd::Ones(1);
  return spec;
}

}  // namespace

TEST_CASE("1-DOF: the objective is |G| in closed form, and its stiffness and damping derivatives", "[objectives]") {
  const double i = 0.01, d = 0.05, k = 2.0, r = 0.02, c = 100.0, t1 = 0.03, t2 = 0.04, f = 6.0;
  const LimbModel m = test::one_dof_model(i, d, k, r, c, t1, t2);
  Design design;
  design.interventions = {joint("J", {"damping", "stiffness"}, 100.0)};
  const DesignEvaluator ev(DesignMap(m, design), one_dof_at(f));
  const double w = angular_frequency(f);
  for (double dd : {0.0, 0.1, 1.0})
    for (double dk : {0.0, 5.0, 14.2, 30.0}) {
      Eigen::VectorXd x(2);
      x << dd, dk;
      Eigen::VectorXd g;
      const double got = ev.objective(x, &g);
      const double re = k + dk - w * w * i, im = w * (d + dd);
      const double g1 = c / std::sqrt((1 + w * w * t1 * t1) * (1 + w * w * t2 * t2));
      const double expected = g1 * r / std::hypot(re, im);
      CHECK(got == Approx(expected).epsilon(1e-12));
      // d|1/z|/dk = -re / |z|^3, d|1/z|/dd = -w im / |z|^3.
      const double z3 = std::pow(std::hypot(re, im), 3);
      CHECK(g(1) == Approx(-g1 * r * re / z3).epsilon(1e-10));
      CHECK(g(0) == Approx(-g1 * r * w * im / z3).epsilon(1e-10));
      CHECK(g(0) < 0);  // added damping never increases tremor
    }
}

TEST_CASE("1-DOF: the worst added stiffness puts the resonance at the tremor frequency", "[objectives]") {
  const double i = 0.01, k = 2.0, f = 6.0;
  const LimbModel m = test::one_dof_model(i, 0.05, k);
  Design design;
  design.interventions = {joint("J", {"stiffness"}, 100.0)};
  const DesignEvaluator ev(DesignMap(m, design), one_dof_at(f));
  const double w = angular_frequency(f);
  const double worst = w * w * i - k;  // k + dk = w^2 I
  Eigen::VectorXd x(1), g;
  x << worst;
  ev.objective(x, &g);
  CHECK(std::abs(g(0)) < 1e-12 * ev.objective(x));
  x << worst * 0.9;
  ev.objective(x, &g);
  CHECK(g(0) > 0);
  x << worst * 1.1;
  ev.objective(x, &g);
  CHECK(g(0) < 0);
  // And it is the maximum over a fine scan.
  double best = 0, best_dk = 0;
  for (double dk = 0; dk < 60; dk += 0.01) {
    x << dk;
    const double v = ev.objective(x);
    if (v > best) { best = v; best_dk = dk; }
  }
  CHECK(best_dk == Approx(worst).margin(0.011));
}

TEST_CASE("gradients match central differences for every intervention, phase assumption and aggregation", "[objectives]") {
  const LimbModel base = load_model(test::source_path("problems/models/corie2019_default.json"));
  Design design;
  design.interventions = {joint("WFE", {"inertia", "damping", "stiffness"}), joint("SAA", {"inertia", "stiffness"}), hand_mass(),
                          toxin("ECU"), toxin("FCR")};
  Eigen::VectorXd x(design.variable_count());
  x << 0.002, 0.03, 0.4, 0.01, 1.5, 0.3, 0.2, 0.4;
  for (PhaseAssumption ph : {PhaseAssumption::sum, PhaseAssumption::rms, PhaseAssumption::given}) {
    for (FrequencyAggregation agg : {FrequencyAggregation::single, FrequencyAggregation::mean, FrequencyAggregation::weighted,
                                     FrequencyAggregation::max, FrequencyAggregation::smooth_max}) {
      for (bool hand : {false, true}) {
        TremorObjectiveSpec spec;
        spec.phases = ph;
        spec.aggregation = agg;
        spec.hand_output = hand;
        if (agg == FrequencyAggregation::single) spec.frequencies_hz = {6.0};
        if (agg == FrequencyAggregation::weighted) spec.frequency_weights = {1, 2, 3, 4, 3, 2, 1, 1, 1};
        if (ph == PhaseAssumption::given) {
          spec.input_phase_rad = Eigen::VectorXd::LinSpaced(base.muscle_count(), 0.0, 3.0);
          spec.input_amplitude = Eigen::VectorXd::LinSpaced(base.muscle_count(), 0.5, 1.5);
        }
        const DesignEvaluator ev(DesignMap(base, design), spec);
        INFO(to_string(ph) << " " << to_string(agg) << (hand ? " hand" : " dofs"));
        CHECK(worst_gradient_error(ev, x) < 1e-6);
      }
    }
  }
}

TEST_CASE("constraint Jacobians match central differences", "[objectives]") {
  const LimbModel base = load_model(test::source_path("problems/models/corie2019_default.json"));
  Design design;
  design.interventions = {joint("EFE", {"inertia", "damping", "stiffness"}), hand_mass(), toxin("BRA")};
  ConstraintSpec cs;
  cs.voluntary = VoluntaryConstraint{};
  cs.max_added_mass_kg = 0.5;
  cs.max_weakness_n = 300;
  const DesignEvaluator ev(DesignMap(base, design), TremorObjectiveSpec{}, cs);
  Eigen::VectorXd x(5);
  x << 0.01, 0.2, 3.0, 0.3, 0.5;
  const ConstraintValues c = ev.constraints(x, true);
  REQUIRE(c.values.size() == 7 * 4 + 2);
  CHECK(c.values(c.values.size() - 2) == Approx(0.3 - 0.5));
  CHECK(c.values(c.values.size() - 1) == Approx(0.5 * 1177.4 - 300));
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    auto central = [&](double h) {
      Eigen::VectorXd xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      return Eigen::VectorXd((ev.constraints(xp).values - ev.constraints(xm).values) / (2 * h));
    };
    const double h = 1e-3 * std::max(0.1, std::abs(x(j)));
    const Eigen::VectorXd fd = (4 * central(h / 2) - central(h)) / 3;
    const double column_scale = c.jacobian.col(j).cwiseAbs().maxCoeff();
    for (Eigen::Index r = 0; r < fd.size(); ++r) {
      INFO(c.names[static_cast<std::size_t>(r)] << " wrt variable " << j << ": fd " << fd(r) << " analytic " << c.jacobian(r, j) << " column " << column_scale);
      // Round-off in the differences is about 1e-14 |c| / h: entries below it are compared at that floor.
      const double noise = 1e-14 * std::max(1.0, std::abs(c.values(r))) / h;
      CHECK(std::abs(fd(r) - c.jacobian(r, j)) <= 1e-6 * std::max(std::abs(fd(r)), std::abs(c.jacobian(r, j))) + noise);
    }
  }
  // At x = 0 the voluntary constraints have the margin max_loss |G3_ii|.
  const ConstraintValues c0 = ev.constraints(Eigen::VectorXd::Zero(5));
  for (Eigen::Index r = 0; r < 28; ++r) CHECK(c0.values(r) < 0);
}

TEST_CASE("a design that makes the model unphysical is refused, not evaluated", "[objectives]") {
  const LimbModel base = load_model(test::source_path("problems/models/corie2019_default.json"));
  Design design;
  design.interventions = {toxin("ECU", 1.0)};
  const DesignMap map(base, design);
  Eigen::VectorXd x(1);
  x << 1.5;  // outside the bounds: peak force becomes negative
  CHECK_THROWS_WITH(map.apply_checked(x), Catch::Contains("the design makes the model unphysical") &&
                                              Catch::Contains("/muscles/14/peak_force_N: expected a non-negative peak force (N)"));
  LimbModel no_jac = base;
  no_jac.hand_jacobian.reset();
  no_jac.name = "no_jacobian";
  Design mass;
  mass.interventions = {hand_mass()};
  CHECK_THROWS_WITH(DesignMap(no_jac, mass),
                    "point_mass@hand: the model 'no_jacobian' has no hand Jacobian, so a mass at the hand cannot be placed");
  Design reversed;
  reversed.interventions = {joint("WFE", {"damping"})};
  reversed.interventions[0].variables[0].lower = 2.0;
  reversed.interventions[0].variables[0].upper = 1.0;
  CHECK_THROWS_WITH(DesignMap(base, reversed), "joint_impedance@WFE.damping: bounds reversed (lower 2.000000 > upper 1.000000)");
}

TEST_CASE("hand tremor does not depend on the frame of the hand Jacobian", "[objectives][hand]") {
  const LimbModel base = load_model(test::source_path("problems/models/corie2019_default.json"));
  REQUIRE(base.hand_jacobian.has_value());
  // A proper rotation about an oblique axis (Rodrigues), applied to the translational rows.
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  const double angle = 0.7;
  Eigen::Matrix3d k;
  k << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  const Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity() + std::sin(angle) * k + (1 - std::cos(angle)) * k * k;
  REQUIRE((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  LimbModel rotated = base;
  rotated.hand_jacobian->topRows(3) = rotation * base.hand_jacobian->topRows(3);
  Design design;
  design.interventions = {joint("WFE", {"damping", "stiffness"}), hand_mass(), toxin("ECU")};
  Eigen::VectorXd x(design.variable_count());
  x << 0.05, 0.3, 0.4, 0.3;
  for (PhaseAssumption ph : {PhaseAssumption::sum, PhaseAssumption::rms, PhaseAssumption::given}) {
    TremorObjectiveSpec spec;
    spec.phases = ph;
    spec.hand_output = true;
    if (ph == PhaseAssumption::given) spec.input_phase_rad = Eigen::VectorXd::LinSpaced(base.muscle_count(), 0.0, 3.0);
    const DesignEvaluator original(DesignMap(base, design), spec), turned(DesignMap(rotated, design), spec);
    Eigen::VectorXd g1, g2;
    const double v1 = original.objective(x, &g1), v2 = turned.objective(x, &g2);
    INFO(to_string(ph));
    CHECK(original.spec().output_names == std::vector<std::string>{"hand"});
    CHECK(v2 == Approx(v1).epsilon(1e-12));
    CHECK((g2 - g1).norm() <= 1e-12 * g1.norm());
    // The frame-dependent sum of axis magnitudes would have changed: the rotation is not trivial.
    const Eigen::MatrixXcd g = transfer_matrix(base, 6.0, Submodel::full);
    const Eigen::MatrixXcd y1 = (1000.0 * base.hand_jacobian->topRows(3)).cast<Complex>() * g;
    const Eigen::MatrixXcd y2 = (1000.0 * rotated.hand_jacobian->topRows(3)).cast<Complex>() * g;
    CHECK(std::abs(y1.cwiseAbs().sum() - y2.cwiseAbs().sum()) > 1e-3 * y1.cwiseAbs().sum());
  }
}

TEST_CASE("hand tremor under sum is the sum over muscles of the length of each displacement vector", "[objectives][hand]") {
  const LimbModel base = load_model(test::source_path("problems/models/corie2019_default.json"));
  TremorObjectiveSpec spec;
  spec.hand_output = true;
  spec.aggregation = FrequencyAggregation::single;
  spec.frequencies_hz = {6.0};
  const DesignEvaluator ev(DesignMap(base, Design{}), spec);
  // Independent route: G(jw) from the direct solve, times 1000 Jv, then column norms.
  const Eigen::MatrixXcd y = (1000.0 * base.hand_jacobian->topRows(3)).cast<Complex>() * transfer_matrix(base, 6.0, Submodel::full);
  double expected = 0;
  for (Eigen::Index k = 0; k < y.cols(); ++k) expected += y.col(k).norm();
  CHECK(ev.objective(Eigen::VectorXd()) == Approx(expected).epsilon(1e-10));
}
