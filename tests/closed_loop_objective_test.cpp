// Objectives and constraints in closed loop (issue "reflex loop"): gradients of every objective and
// constraint with respect to every intervention kind against finite differences, and the reflex
// margin constraint against the whole margin of the design.
#include "test_support.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/stability.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tremor;

namespace {

// The published model (it has the hand Jacobian and segment lengths that devices need) with the
// lab's reflex loop, closed at kP and with tendon organs.
LimbModel closed_published_model(double kp) {
  LimbModel m = load_model(test::source_path("problems/models/corie2019_default.json"));
  m.feedback = load_model(test::source_path("problems/models/lab_posture_1.json")).feedback;
  return with_loop(m, true, kp, 1.0);
}

DesignVariable cl_variable(const std::string& name, double lower, double upper, double value) {
  DesignVariable v;
  v.name = name;
  v.lower = lower;
  v.upper = upper;
  v.value = value;
  return v;
}

Design cl_every_kind() {
  Intervention orthosis;
  orthosis.kind = InterventionKind::joint_impedance;
  orthosis.where = "WFE";
  orthosis.variables = {cl_variable("inertia", 0, 0.01, 0.002), cl_variable("damping", 0, 1, 0.2), cl_variable("stiffness", 0, 5, 1.0)};
  Intervention toxin;
  toxin.kind = InterventionKind::muscle_gain;
  toxin.where = "FCU";
  toxin.variables = {cl_variable("reduction", 0, 0.9, 0.3)};
  Intervention weight;
  weight.kind = InterventionKind::point_mass;
  weight.where = "hand";
  weight.radius_of_gyration_m = 0.03;
  weight.variables = {cl_variable("mass", 0, 1, 0.2)};
  Intervention cuff;
  cuff.kind = InterventionKind::attached_mass;
  cuff.site.kind = SiteKind::point;
  cuff.site.point.segment = Segment::forearm;
  cuff.site.point.distance_m = 0.2;
  cuff.radius_of_gyration_m = 0.04;
  cuff.variables = {cl_variable("mass", 0, 1, 0.15)};
  Intervention link;
  link.kind = InterventionKind::viscoelastic_link;
  link.site.kind = SiteKind::dof;
  link.site.dof = "FPS";
  link.variables = {cl_variable("stiffness", 0, 5, 0.8), cl_variable("damping", 0, 1, 0.05)};
  Intervention absorber;
  absorber.kind = InterventionKind::tuned_absorber;
  absorber.site.kind = SiteKind::point;
  absorber.site.point.segment = Segment::hand;
  absorber.site.point.distance_m = 0.05;
  absorber.site.direction = Eigen::Vector3d::UnitY();
  absorber.site.directed = true;
  absorber.where = absorber.site.label();
  absorber.variables = {cl_variable("mass", 0, 1, 0.03), cl_variable("tuning_hz", 0.5, 20, 5.8), cl_variable("damping_ratio", 0, 2, 0.15)};
  return Design{{orthosis, toxin, weight, cuff, link, absorber}};
}

}  // namespace

TEST_CASE("closed loop: objective and constraint gradients equal finite differences for every intervention kind", "[reflex][gradients]") {
  const LimbModel m = closed_published_model(0.25);
  const Design design = cl_every_kind();
  ConstraintSpec cs;
  cs.voluntary = VoluntaryConstraint{};
  cs.max_added_mass_kg = 0.5;
  cs.max_weakness_n = 100;
  cs.max_stroke_mm = 5.0;
  for (PhaseAssumption phases : {PhaseAssumption::sum, PhaseAssumption::rms, PhaseAssumption::given}) {
    for (bool hand : {false, true}) {
      TremorObjectiveSpec spec;
      spec.phases = phases;
      if (phases == PhaseAssumption::given) spec.input_phase_rad = Eigen::VectorXd::LinSpaced(15, 0.0, 2.5);
      spec.hand_output = hand;
      spec.aggregation = FrequencyAggregation::band_power;
      spec.frequencies_hz = {4.0, 5.5, 6.5};
      const DesignEvaluator ev(DesignMap(m, design), spec, cs);
      const Eigen::VectorXd x = design.values();
      Eigen::VectorXd g;
      const double j0 = ev.objective(x, &g);
      REQUIRE(j0 > 0);
      const ConstraintValues c = ev.constraints(x, true);
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        const double h = 1e-6 * std::max(1.0, std::abs(x(i)));
        Eigen::VectorXd up = x, down = x;
        up(i) += h;
        down(i) -= h;
        const double fd = (ev.objective(up) - ev.objective(down)) / (2 * h);
        INFO(to_string(phases) << (hand ? " hand" : " dofs") << " variable " << design.variable_labels()[static_cast<std::size_t>(i)]);
        CHECK(std::abs(fd - g(i)) <= 1e-6 * std::abs(j0) / std::max(1.0, std::abs(x(i))) + 1e-6 * std::abs(g(i)));
        const Eigen::VectorXd cfd = (ev.constraints(up).values - ev.constraints(down).values) / (2 * h);
        const double scale = std::max(1.0, c.jacobian.col(i).cwiseAbs().maxCoeff());
        CHECK((cfd - c.jacobian.col(i)).cwiseAbs().maxCoeff() <= 1e-5 * scale);
      }
    }
  }
}

TEST_CASE("closed loop: the gain's gradient sees the reflexes through the muscle it weakens", "[reflex][gradients]") {
  // Without the reflex term of dZ/dC the gradient in a muscle gain would be that of the open loop's
  // formula; check it against finite differences where the reflex share is large (kP near the margin).
  const LimbModel m = closed_published_model(0.5);
  Intervention toxin;
  toxin.kind = InterventionKind::muscle_gain;
  toxin.where = "ECU";
  toxin.variables = {cl_variable("reduction", 0, 0.9, 0.4)};
  TremorObjectiveSpec spec;
  spec.frequencies_hz = {5.0, 5.5};
  const DesignEvaluator ev(DesignMap(m, Design{{toxin}}), spec);
  Eigen::VectorXd x(1), g;
  x << 0.4;
  ev.objective(x, &g);
  const double h = 1e-6;
  const double fd = (ev.objective(x + Eigen::VectorXd::Constant(1, h)) - ev.objective(x - Eigen::VectorXd::Constant(1, h))) / (2 * h);
  CHECK(g(0) == Approx(fd).epsilon(1e-6));
}

TEST_CASE("closed loop: the reflex-margin constraint is the design's whole margin, followed as the design changes", "[reflex]") {
  const double kp = 0.3;
  const LimbModel m = closed_published_model(kp);
  Intervention orthosis;
  orthosis.kind = InterventionKind::joint_impedance;
  orthosis.where = "WFE";
  orthosis.variables = {cl_variable("inertia", 0, 0.01, 0.0), cl_variable("damping", 0, 1, 0.0), cl_variable("stiffness", 0, 5, 0.0)};
  ConstraintSpec cs;
  cs.min_reflex_margin = 1.2;
  TremorObjectiveSpec spec;
  const DesignMap map(m, Design{{orthosis}});
  const DesignEvaluator ev(map, spec, cs);
  REQUIRE(ev.constraint_names().back() == "reflex margin");
  for (const Eigen::Vector3d x : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.004, 0.3, 2.0)}) {
    const SpindleMargin whole = spindle_margin(map.apply(x));
    REQUIRE(whole.confirmed());
    const ConstraintValues c = ev.constraints(x, true);
    CHECK(c.values(c.values.size() - 1) == Approx(1.2 * kp / whole.margin - 1.0).epsilon(1e-9));
    // Its gradient (central differences inside) against wider differences of the whole margin.
    const double h = 1e-6;
    Eigen::Vector3d up = x, down = x;
    up(1) += h;
    down(1) = std::max(0.0, down(1) - h);
    const double fd = (1.2 * kp / spindle_margin(map.apply(up)).margin - 1.2 * kp / spindle_margin(map.apply(down)).margin) / (up(1) - down(1));
    CHECK(c.jacobian(c.values.size() - 1, 1) == Approx(fd).epsilon(1e-4).margin(1e-9));
  }
}
