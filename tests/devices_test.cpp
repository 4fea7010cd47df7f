// Devices with their own dynamics (issue "devices"): attachment points, attached masses, links and
// tuned absorbers, checked against closed forms, an independent route (the augmented model against
// the frequency-dependent term), finite differences, and the classical absorber optima.
#include "test_support.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/optimise/optimiser.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/modes.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <filesystem>
#include <map>
#include <tuple>

using namespace tremor;

namespace {

constexpr double pi = 3.14159265358979323846;

LimbModel published_model() { return load_model(test::source_path("problems/models/corie2019_default.json")); }

AttachmentPoint on(Segment segment, double distance) {
  AttachmentPoint p;
  p.segment = segment;
  p.distance_m = distance;
  return p;
}

DesignVariable variable(const std::string& name, double lower, double upper, double value) {
  DesignVariable v;
  v.name = name;
  v.lower = lower;
  v.upper = upper;
  v.value = value;
  return v;
}

Intervention absorber_at(const DeviceSite& site, double mass, double tuning_hz, double zeta, double rho = 0.0) {
  Intervention iv;
  iv.kind = InterventionKind::tuned_absorber;
  iv.site = site;
  iv.where = site.label();
  iv.radius_of_gyration_m = rho;
  iv.variables = {variable("mass", 0, 1, mass), variable("tuning_hz", 0.5, 20, tuning_hz), variable("damping_ratio", 0, 2, zeta)};
  return iv;
}

DeviceSite point_site(Segment segment, double distance, const Eigen::Vector3d& direction) {
  DeviceSite s;
  s.kind = SiteKind::point;
  s.point = on(segment, distance);
  s.direction = direction;
  s.directed = true;
  return s;
}

DeviceSite dof_site(const std::string& dof, SiteKind kind = SiteKind::dof) {
  DeviceSite s;
  s.kind = kind;
  s.dof = dof;
  return s;
}

// A primary of unit inertia on a spring, 1 Hz, with a damping ratio of 1e-7 (the limb must be
// asymptotically stable with a margin, also with an undamped absorber on it) and a force input
// whose excitation-contraction lags are 1e-9 s: the "undamped primary under a harmonic force" of
// the absorber literature, to about 1e-7.
LimbModel primary(double natural_hz = 1.0) {
  const double k = std::pow(2 * pi * natural_hz, 2);
  return test::one_dof_model(1.0, 2e-7 * std::sqrt(k), k, 1.0, 1.0, 1e-9, 1e-9);
}

// |x| / (F / k): the primary's dimensionless amplitude under the design at x, at f (Hz).
double amplitude(const DesignMap& map, const Eigen::VectorXd& x, double hz) {
  const LimbModel at_w = map.at_frequency(map.apply(x), x, 2 * pi * hz);
  return std::abs(transfer_matrix(at_w, hz)(0, 0)) * map.base().stiffness(0, 0);
}

// The optimiser on a design's objective alone, from its values, within its bounds.
OptimiserResult optimise_objective(const DesignEvaluator& ev, const std::string& algorithm, int max_evaluations) {
  const Design& design = ev.map().design();
  OptimisationProblem op;
  op.lower = design.lower_bounds();
  op.upper = design.upper_bounds();
  op.start = design.values();
  op.objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) { return ev.objective(x, g); };
  OptimiserSpec os;
  os.algorithm = algorithm;
  os.relative_tolerance = 1e-14;
  os.max_evaluations = max_evaluations;
  return minimise(op, os);
}

}  // namespace

TEST_CASE("segment lengths: the shipped models rebuild their hand Jacobian from them, other lengths are refused", "[devices]") {
  const LimbModel m = published_model();
  REQUIRE(m.segment_lengths);
  CHECK(m.segment_lengths->upper_arm_m == 0.2853);
  for (const std::string& f : test::shipped_model_files()) {
    const LimbModel s = load_model(f);
    if (s.hand_jacobian) CHECK(s.segment_lengths.has_value());
  }
  LimbModel wrong = m;
  wrong.segment_lengths->forearm_m = 0.25;
  try {
    validate(wrong);
    FAIL("accepted lengths that do not rebuild the hand Jacobian");
  } catch (const ModelError& e) {
    CHECK(e.pointer() == "/segment_lengths_m");
    CHECK_THAT(e.found(), Catch::Contains("/hand_jacobian/"));
  }
  LimbModel no_jacobian = m;
  no_jacobian.hand_jacobian.reset();
  CHECK_THROWS_AS(validate(no_jacobian), ModelError);
}

TEST_CASE("attached mass: at the hand's end it is the point mass, on the forearm only the joints above move it", "[devices]") {
  const LimbModel m = published_model();
  Intervention hand_mass;
  hand_mass.kind = InterventionKind::point_mass;
  hand_mass.where = "hand";
  hand_mass.radius_of_gyration_m = 0.03;
  hand_mass.variables = {variable("mass", 0, 1, 0.2)};
  Intervention attached = hand_mass;
  attached.kind = InterventionKind::attached_mass;
  attached.site = point_site(Segment::hand, m.segment_lengths->wrist_to_hand_m, Eigen::Vector3d::UnitX());
  Eigen::VectorXd x(1);
  x << 0.2;
  const LimbModel a = DesignMap(m, Design{{hand_mass}}).apply(x), b = DesignMap(m, Design{{attached}}).apply(x);
  CHECK((a.inertia - b.inertia).cwiseAbs().maxCoeff() < 1e-12 * a.inertia.cwiseAbs().maxCoeff());

  // On the forearm: the wrist's DOF carry none of it; with a tensor equal to rho^2 I, the same as rho.
  Intervention cuff = attached;
  cuff.site = point_site(Segment::forearm, 0.2, Eigen::Vector3d::UnitX());
  const Eigen::MatrixXd di = DesignMap(m, Design{{cuff}}).apply(x).inertia - m.inertia;
  CHECK(di.rightCols(2).cwiseAbs().maxCoeff() == 0.0);
  CHECK(di.bottomRows(2).cwiseAbs().maxCoeff() == 0.0);
  CHECK(di(3, 3) > 0.0);  // the elbow carries it
  Intervention tensor = cuff;
  tensor.radius_of_gyration_m = 0;
  tensor.inertia_per_kg_m2 = 0.03 * 0.03 * Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd dt = DesignMap(m, Design{{tensor}}).apply(x).inertia - m.inertia;
  CHECK((dt - di).cwiseAbs().maxCoeff() < 1e-15);
  // The mass counts in the added-mass budget.
  CHECK(DesignMap(m, Design{{cuff}}).added_mass_kg(x) == 0.2);
}

TEST_CASE("viscoelastic link: across a DOF it is the joint impedance; between points only the joints between them stretch it", "[devices]") {
  const LimbModel m = published_model();
  Intervention joint;
  joint.kind = InterventionKind::joint_impedance;
  joint.where = "WFE";
  joint.variables = {variable("stiffness", 0, 5, 1.5), variable("damping", 0, 1, 0.1)};
  Intervention link = joint;
  link.kind = InterventionKind::viscoelastic_link;
  link.site = dof_site("WFE");
  Eigen::VectorXd x(2);
  x << 1.5, 0.1;
  const LimbModel a = DesignMap(m, Design{{joint}}).apply(x), b = DesignMap(m, Design{{link}}).apply(x);
  CHECK(a.stiffness == b.stiffness);
  CHECK(a.damping == b.damping);

  // A wrist brace from the forearm to the hand: the shoulder's and elbow's joints move both ends
  // rigidly together, so the stretch u . (v_b - v_a) has no component from them.
  DeviceSite span;
  span.kind = SiteKind::span;
  span.point = on(Segment::forearm, 0.15);
  span.second = on(Segment::hand, 0.06);
  span.second.offset_m = Eigen::Vector3d(0, 0.02, 0);  // on the back of the hand, off the wrist's axes
  const Eigen::RowVectorXd r = device_row(m, span, "brace");
  CHECK(r.head(5).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(r.tail(2).norm() > 1e-3);
  link.site = span;
  const LimbModel c = DesignMap(m, Design{{link}}).apply(x);
  const Eigen::MatrixXd dk = c.stiffness - m.stiffness;
  CHECK((dk - 1.5 * r.transpose() * r).cwiseAbs().maxCoeff() < 1e-14);
  // Two ends on one segment never stretch.
  span.second = on(Segment::forearm, 0.25);
  CHECK_THROWS_WITH(device_row(m, span, "brace"), Catch::Contains("no joint moves"));
}

TEST_CASE("devices on a model without segment lengths are refused with what is missing", "[devices]") {
  LimbModel m = published_model();
  m.segment_lengths.reset();
  CHECK_THROWS_WITH(device_row(m, point_site(Segment::forearm, 0.1, Eigen::Vector3d::UnitX()), "absorber"),
                    Catch::Contains("segment_lengths_m"));
  CHECK_THROWS_WITH(device_row(m, point_site(Segment::forearm, 0.5, Eigen::Vector3d::UnitX()), "absorber"),
                    Catch::Contains("segment_lengths_m"));
  const LimbModel full = published_model();
  CHECK_THROWS_WITH(device_row(full, point_site(Segment::forearm, 0.5, Eigen::Vector3d::UnitX()), "absorber"),
                    Catch::Contains("expected a distance from 0 to"));
  // On a DOF's own coordinate no kinematics is needed.
  CHECK(device_row(m, dof_site("FPS"), "absorber")(4) == 1.0);
}

TEST_CASE("tuned absorber: the augmented model's G on the limb equals the frequency-dependent term, and so does its stroke", "[devices]") {
  const LimbModel m = published_model();
  Design design{{absorber_at(point_site(Segment::forearm, 0.2, Eigen::Vector3d::UnitY()), 0.03, 5.5, 0.12),
                 absorber_at(dof_site("WFE", SiteKind::rotation), 0.02, 6.5, 0.2, 0.04)}};
  const DesignMap map(m, design);
  const Eigen::VectorXd x = design.values();
  const LimbModel augmented = map.augmented_model(x);
  REQUIRE(augmented.dof_count() == 9);
  validate(augmented);
  for (double hz : {0.7, 3.0, 5.5, 6.0, 6.5, 9.0, 15.0}) {
    const double w = 2 * pi * hz;
    const Eigen::MatrixXcd schur = transfer_matrix(map.at_frequency(map.apply(x), x, w), hz);
    const Eigen::MatrixXcd full = transfer_matrix(augmented, hz);
    CHECK((full.topRows(7) - schur).cwiseAbs().maxCoeff() < 1e-12 * schur.cwiseAbs().maxCoeff());
    // The absorbers' own rows: z - y = rho y, with y = r q.
    for (std::size_t b = 0; b < 2; ++b) {
      const AbsorberSite& a = map.absorbers()[b];
      const AbsorberTerms t = absorber_terms(a.inertia(x), x(a.tuning), x(a.damping_ratio), w);
      const Eigen::RowVectorXcd y = a.row.cast<std::complex<double>>() * full.topRows(7);
      const Eigen::RowVectorXcd z = full.row(7 + static_cast<Eigen::Index>(b));
      CHECK(((z - y) - t.stroke * y).cwiseAbs().maxCoeff() < 1e-12 * y.cwiseAbs().maxCoeff());
    }
  }
  // The augmented model's modes: two more, and still all decaying.
  const ImpedanceModes modes = impedance_modes(augmented);
  CHECK(modes.poles.size() == impedance_modes(m).poles.size() + 2);
  CHECK(modes.poles.real().maxCoeff() < 0.0);
}

TEST_CASE("tuned absorber: z_a and the stroke transfer match their closed forms and their derivatives", "[devices]") {
  const double m = 0.03, f = 6.0, zeta = 0.1, w = 2 * pi * 5.0;
  const AbsorberParameters p = tuned_absorber(m, f, zeta);
  const AbsorberTerms t = absorber_terms(m, f, zeta, w);
  CHECK(std::abs(t.z - absorber_dynamic_stiffness(p, w)) < 1e-12 * std::abs(t.z));
  CHECK(std::abs(t.stroke - absorber_relative_motion(p, w)) < 1e-12 * std::abs(t.stroke));
  const double h = 1e-6;
  auto fd = [&](auto pick, double dm, double df, double dzeta) {
    return (pick(absorber_terms(m + dm, f + df, zeta + dzeta, w)) - pick(absorber_terms(m - dm, f - df, zeta - dzeta, w))) / (2 * h);
  };
  auto z = [](const AbsorberTerms& a) { return a.z; };
  auto rho = [](const AbsorberTerms& a) { return a.stroke; };
  CHECK(std::abs(fd(z, h, 0, 0) - t.dz_dinertia) < 1e-6 * std::abs(t.dz_dinertia));
  CHECK(std::abs(fd(z, 0, h, 0) - t.dz_dtuning) < 1e-6 * std::abs(t.dz_dtuning));
  CHECK(std::abs(fd(z, 0, 0, h) - t.dz_ddamping) < 1e-6 * std::abs(t.dz_ddamping));
  CHECK(std::abs(fd(rho, 0, h, 0) - t.dstroke_dtuning) < 1e-6 * std::abs(t.dstroke_dtuning));
  CHECK(std::abs(fd(rho, 0, 0, h) - t.dstroke_ddamping) < 1e-6 * std::abs(t.dstroke_ddamping));
}

TEST_CASE("devices: objective and constraint gradients equal finite differences, for every aggregation", "[devices][gradients]") {
  const LimbModel m = published_model();
  Intervention mass;
  mass.kind = InterventionKind::attached_mass;
  mass.site = point_site(Segment::forearm, 0.22, Eigen::Vector3d::UnitX());
  mass.radius_of_gyration_m = 0.04;
  mass.variables = {variable("mass", 0, 1, 0.15)};
  Intervention link;
  link.kind = InterventionKind::viscoelastic_link;
  link.site.kind = SiteKind::span;
  link.site.point = on(Segment::forearm, 0.15);
  link.site.second = on(Segment::hand, 0.05);
  link.site.second.offset_m = Eigen::Vector3d(0.0, 0.02, 0.01);
  link.variables = {variable("stiffness", 0, 500, 120), variable("damping", 0, 10, 1.5)};
  Design design{{absorber_at(point_site(Segment::hand, 0.05, Eigen::Vector3d::UnitY()), 0.03, 5.8, 0.15), mass, link,
                 absorber_at(dof_site("FPS", SiteKind::rotation), 0.02, 6.3, 0.25, 0.03)}};
  ConstraintSpec cs;
  cs.voluntary = VoluntaryConstraint{};
  cs.max_added_mass_kg = 0.5;
  cs.max_stroke_mm = 5.0;
  cs.max_stroke_deg = 3.0;
  for (FrequencyAggregation agg : {FrequencyAggregation::mean, FrequencyAggregation::band_power, FrequencyAggregation::smooth_max}) {
    for (bool hand : {false, true}) {
      TremorObjectiveSpec spec;
      spec.aggregation = agg;
      spec.hand_output = hand;
      spec.frequencies_hz = {4.0, 5.5, 6.0, 7.5};
      const DesignEvaluator ev(DesignMap(m, design), spec, cs);
      const Eigen::VectorXd x = design.values();
      Eigen::VectorXd g;
      const double j0 = ev.objective(x, &g);
      REQUIRE(j0 > 0);
      const ConstraintValues c = ev.constraints(x, true);
      REQUIRE(c.values.size() == 28 + 1 + 2 * 4);
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        const double h = 1e-6 * std::max(1.0, std::abs(x(i)));
        Eigen::VectorXd up = x, down = x;
        up(i) += h;
        down(i) -= h;
        const double fd = (ev.objective(up) - ev.objective(down)) / (2 * h);
        INFO(to_string(agg) << (hand ? " hand" : " dofs") << " variable " << design.variable_labels()[static_cast<std::size_t>(i)]);
        CHECK(std::abs(fd - g(i)) <= 1e-6 * std::abs(j0) / std::max(1.0, std::abs(x(i))) + 1e-6 * std::abs(g(i)));
        const Eigen::VectorXd cfd = (ev.constraints(up).values - ev.constraints(down).values) / (2 * h);
        const double scale = std::max(1.0, c.jacobian.col(i).cwiseAbs().maxCoeff());
        CHECK((cfd - c.jacobian.col(i)).cwiseAbs().maxCoeff() <= 1e-5 * scale);
      }
    }
  }
}

TEST_CASE("Frahm: an undamped absorber tuned to the forcing frequency stills the primary, and the optimiser finds that tuning", "[devices][optima]") {
  const LimbModel p = primary(1.0);
  const double forcing_hz = 1.3;
  Intervention a = absorber_at(dof_site("J"), 0.05, 1.0, 0.0, 1.0);
  a.variables[0] = variable("mass", 0.05, 0.05, 0.05);
  // Tunings below the forcing frequency pass a resonance of the pair (where (1 - g^2)(f^2 - g^2) =
  // mu f^2 g^2, at f = 1.227 for g = 1.3): the search starts above it, from 1.6.
  a.variables[1] = variable("tuning_hz", 1.25, 1.6, 1.6);
  a.variables[2] = variable("damping_ratio", 0.0, 0.0, 0.0);
  const Design design{{a}};
  const DesignMap map(p, design);
  Eigen::VectorXd tuned(3);
  tuned << 0.05, forcing_hz, 0.0;
  CHECK(amplitude(map, tuned, forcing_hz) < 1e-6);
  TremorObjectiveSpec spec;
  spec.aggregation = FrequencyAggregation::single;
  spec.output_weights = Eigen::VectorXd::Ones(1);
  spec.frequencies_hz = {forcing_hz};
  const DesignEvaluator ev(map, spec);
  const OptimiserResult r = optimise_objective(ev, "LN_BOBYQA", 2000);
  INFO(r.message);
  REQUIRE(usable(r.status));
  CHECK(std::abs(r.x(1) - forcing_hz) < 1e-4);
}

TEST_CASE("Den Hartog: the fixed points' height is sqrt(1 + 2/mu) at every damping, and equalising them gives f = 1/(1+mu)", "[devices][optima]") {
  // Den Hartog, Mechanical Vibrations (1934; 4th ed. 1956, section 3.3): with mass ratio mu and the
  // tuning f = 1/(1 + mu) (absorber frequency over the primary's), every amplitude curve passes
  // through two points P, Q at g^2 = (1 -+ sqrt(mu / (2 + mu))) / (1 + mu) (forcing over primary
  // frequency) of height sqrt(1 + 2/mu), whatever the damping (here to 1e-5: the primary's own
  // damping ratio of 1e-7 moves them by a few 1e-6).
  const double mu = 0.1, f_dh = 1.0 / (1.0 + mu);
  const double gp = std::sqrt((1 - std::sqrt(mu / (2 + mu))) / (1 + mu)), gq = std::sqrt((1 + std::sqrt(mu / (2 + mu))) / (1 + mu));
  const LimbModel p = primary(1.0);
  Intervention a = absorber_at(dof_site("J"), mu, f_dh, 0.1, 1.0);
  a.variables[0] = variable("mass", mu, mu, mu);
  a.variables[1] = variable("tuning_hz", 0.8, 1.0, 0.85);
  a.variables[2] = variable("damping_ratio", 0.1, 0.1, 0.1);
  const Design design{{a}};
  const DesignMap map(p, design);
  for (double zeta : {0.02, 0.1, 0.168, 0.4, 1.5}) {
    Eigen::VectorXd x(3);
    x << mu, f_dh, zeta;
    CHECK(std::abs(amplitude(map, x, gp) - std::sqrt(1 + 2 / mu)) < 1e-5);
    CHECK(std::abs(amplitude(map, x, gq) - std::sqrt(1 + 2 / mu)) < 1e-5);
  }
  CHECK(std::abs(std::sqrt(1 + 2 / mu) - 4.582576) < 1e-6);
  // The larger of the amplitudes at P and Q is least where they are equal: at Den Hartog's tuning.
  TremorObjectiveSpec spec;
  spec.aggregation = FrequencyAggregation::max;
  spec.output_weights = Eigen::VectorXd::Ones(1);
  spec.frequencies_hz = {gp, gq};
  const DesignEvaluator ev(map, spec);
  const OptimiserResult r = optimise_objective(ev, "LN_BOBYQA", 2000);
  REQUIRE(usable(r.status));
  CHECK(std::abs(r.x(1) - f_dh) < 1e-4);
}

TEST_CASE("exact H-infinity optimum (Nishihara & Asami 2002): the optimiser's max over the band finds it", "[devices][optima]") {
  // Nishihara & Asami, J Vib Acoust 124:576 (2002), the exact minimax of the primary's amplitude:
  //   f = 2/(1+mu) sqrt(2 (16 + 23 mu + 9 mu^2 + 2 (2 + mu) sqrt(4 + 3 mu)) / (3 (64 + 80 mu + 27 mu^2)))
  //   zeta = 1/4 sqrt((8 + 9 mu - 4 sqrt(4 + 3 mu)) / (1 + mu))   (of the absorber's own frequency)
  // At mu = 0.1: f = 0.909058, zeta = 0.185470, two equal peaks of 4.58917.
  const double mu = 0.1;
  const double s = std::sqrt(4 + 3 * mu);
  const double f_opt = 2 / (1 + mu) * std::sqrt(2 * (16 + 23 * mu + 9 * mu * mu + 2 * (2 + mu) * s) / (3 * (64 + 80 * mu + 27 * mu * mu)));
  const double zeta_opt = 0.25 * std::sqrt((8 + 9 * mu - 4 * s) / (1 + mu));
  CHECK(std::abs(f_opt - 0.909058) < 1e-6);
  CHECK(std::abs(zeta_opt - 0.185470) < 1e-6);
  const LimbModel p = primary(1.0);
  Intervention a = absorber_at(dof_site("J"), mu, 0.85, 0.1, 1.0);
  a.variables[0] = variable("mass", mu, mu, mu);
  a.variables[1] = variable("tuning_hz", 0.8, 1.0, 0.85);
  a.variables[2] = variable("damping_ratio", 0.05, 0.4, 0.1);
  const Design design{{a}};
  const DesignMap map(p, design);
  TremorObjectiveSpec spec;
  spec.aggregation = FrequencyAggregation::max;
  spec.output_weights = Eigen::VectorXd::Ones(1);
  spec.frequencies_hz = frequency_grid(0.8, 1.1, 1e-4);  // both peaks, 3001 points
  const DesignEvaluator ev(map, spec);
  // Derivative-free: the max is not smooth where the two peaks are equal.
  const OptimiserResult r = optimise_objective(ev, "LN_NELDERMEAD", 3000);
  REQUIRE(usable(r.status));
  CHECK(std::abs(r.x(1) - f_opt) < 1e-4);
  CHECK(std::abs(r.x(2) - zeta_opt) < 1e-4);
  CHECK(std::abs(r.objective * p.stiffness(0, 0) - 4.58917) < 1e-4);
}

TEST_CASE("H2 optimum (Warburton 1982): the band power over a wide band finds it", "[devices][optima]") {
  // Warburton, Earthq Eng Struct Dyn 10:381 (1982), a force of white spectrum on an undamped
  // primary: the least mean square displacement at f = sqrt(1 + mu/2) / (1 + mu) and
  // zeta = sqrt(mu (4 + 3 mu) / (8 (1 + mu) (2 + mu))) (of the absorber's own frequency).
  const double mu = 0.1;
  const double f_opt = std::sqrt(1 + mu / 2) / (1 + mu), zeta_opt = std::sqrt(mu * (4 + 3 * mu) / (8 * (1 + mu) * (2 + mu)));
  const LimbModel p = primary(1.0);
  Intervention a = absorber_at(dof_site("J"), mu, 0.85, 0.1, 1.0);
  a.variables[0] = variable("mass", mu, mu, mu);
  a.variables[1] = variable("tuning_hz", 0.8, 1.0, 0.85);
  a.variables[2] = variable("damping_ratio", 0.05, 0.4, 0.1);
  const Design design{{a}};
  const DesignMap map(p, design);
  TremorObjectiveSpec spec;
  spec.aggregation = FrequencyAggregation::band_power;
  spec.output_weights = Eigen::VectorXd::Ones(1);
  // The integral over 0-40 Hz by the trapezoid rule (the band power's weights), finely where the
  // two resonances are; beyond 40 Hz the displacement's power falls as f^-4 and is negligible.
  std::vector<double> f;
  for (const auto& [lo, hi, step] : {std::tuple{0.0, 0.6, 0.01}, std::tuple{0.6, 1.4, 0.0005}, std::tuple{1.4, 5.0, 0.005},
                                      std::tuple{5.0, 40.0, 0.05}}) {
    const std::vector<double> part = frequency_grid(lo, hi, step);
    f.insert(f.end(), part.begin() + (f.empty() ? 0 : 1), part.end());
  }
  spec.frequencies_hz = f;
  spec.frequency_weights.assign(f.size(), 0.0);
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    spec.frequency_weights[i] += 0.5 * (f[i + 1] - f[i]);
    spec.frequency_weights[i + 1] += 0.5 * (f[i + 1] - f[i]);
  }
  const DesignEvaluator ev(map, spec);
  const OptimiserResult r = optimise_objective(ev, "LD_SLSQP", 500);
  REQUIRE(usable(r.status));
  CHECK(std::abs(r.x(1) - f_opt) < 1e-4);
  CHECK(std::abs(r.x(2) - zeta_opt) < 1e-4);
}

TEST_CASE("problems/absorber.json: each absorber beats the plain mass at its point, and the committed ranking is a fresh run's", "[devices][results]") {
  const std::string dir = test::temp_dir("absorber-problem");
  const auto r = test::run_cli("optimise \"" + test::source_path("problems/absorber.json") + "\" --out \"" + dir + "/out\" --no-plots --quiet");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json fresh = nlohmann::json::parse(test::read_text(dir + "/out/ranking.json"));
  const nlohmann::json committed = nlohmann::json::parse(test::read_text(test::source_path("results/absorber/ranking.json")));
  CHECK(fresh["best"] == committed["best"]);
  REQUIRE(fresh["absorbers"].size() == committed["absorbers"].size());
  for (std::size_t i = 0; i < fresh["absorbers"].size(); ++i) {
    const auto& a = fresh["absorbers"][i];
    const auto& b = committed["absorbers"][i];
    CHECK(a["placement"] == b["placement"]);
    CHECK(a["tuning_hz"].get<double>() == Approx(b["tuning_hz"].get<double>()).epsilon(1e-6));
    CHECK(a["damping_ratio"].get<double>() == Approx(b["damping_ratio"].get<double>()).margin(1e-6));
    const char* stroke = a["rotational"].get<bool>() ? "max_stroke_deg" : "max_stroke_mm";
    CHECK(a[stroke].get<double>() == Approx(b[stroke].get<double>()).epsilon(1e-6));
  }
  for (std::size_t i = 0; i < fresh["placements"].size(); ++i)
    CHECK(fresh["placements"][i]["reduction_percent"].get<double>() ==
          Approx(committed["placements"][i]["reduction_percent"].get<double>()).epsilon(1e-6));
  // At every point both were tried, the tuned absorber lowers the objective more than the same 30 g
  // as a plain mass, and every absorber is tuned near the tremor (within 10% of 6 Hz).
  std::map<std::string, double> reduction;
  for (const auto& p : fresh["placements"]) reduction[p["label"].get<std::string>()] = p["reduction_percent"].get<double>();
  for (const char* point : {"forearm 0.100 m", "forearm 0.200 m", "hand 0.069 m"}) {
    const double plain = reduction.at(std::string("plain mass@") + point);
    for (const char* axis : {"x", "y", "z"}) {
      INFO(point << " along " << axis);
      CHECK(reduction.at(std::string("absorber@") + point + " along " + axis) > plain);
    }
  }
  for (const auto& a : fresh["absorbers"]) CHECK(std::abs(a["tuning_ratio"].get<double>() - 1.0) < 0.1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("problems/orthosis_cuffs.json: the damper alone is the default problem's ideal WFE orthosis, the cuffs' mass costs voluntary movement", "[devices][results]") {
  // The damper's stretch is the wrist's flexion times its 3 cm lever, nothing else to first order.
  const LimbModel m = published_model();
  DeviceSite span;
  span.kind = SiteKind::span;
  span.point = on(Segment::forearm, 0.2);
  span.point.offset_m = Eigen::Vector3d(0, 0, 0.03);
  span.second = on(Segment::hand, 0.05);
  span.second.offset_m = Eigen::Vector3d(0, 0, 0.03);
  const Eigen::RowVectorXd r = device_row(m, span, "damper");
  CHECK(std::abs(std::abs(r(5)) - 0.03) < 1e-12);
  CHECK((r.head(5).cwiseAbs().maxCoeff() < 1e-12));

  const std::string dir = test::temp_dir("orthosis-cuffs");
  const auto run = test::run_cli("evaluate \"" + test::source_path("problems/orthosis_cuffs.json") + "\" --out \"" + dir + "/out\" --no-plots --quiet");
  REQUIRE(run.exit_code == 0);
  const nlohmann::json e = nlohmann::json::parse(test::read_text(dir + "/out/evaluation.json"));
  const nlohmann::json ideal = nlohmann::json::parse(test::read_text(test::source_path("results/default/ranking.json")));
  double ideal_wfe = 0;
  for (const auto& p : ideal["placements"])
    if (p["label"] == "orthosis@WFE") ideal_wfe = p["reduction_percent"].get<double>();
  const auto& designs = e["designs"];
  REQUIRE(designs.size() == 4);
  // 26.2 N s/m at 3 cm is 0.02358 N m s/rad, the ideal orthosis's 0.0236 to its three digits.
  CHECK(std::abs(designs[1]["reduction_percent"].get<double>() - ideal_wfe) < 0.01);
  CHECK(designs[1]["feasible"] == true);
  CHECK(designs[0]["feasible"] == false);  // with the cuffs, voluntary movement falls too far
  const nlohmann::json committed = nlohmann::json::parse(test::read_text(test::source_path("results/orthosis_cuffs/evaluation.json")));
  for (std::size_t i = 0; i < designs.size(); ++i)
    CHECK(designs[i]["reduction_percent"].get<double>() == Approx(committed["designs"][i]["reduction_percent"].get<double>()).epsilon(1e-9));
  std::filesystem::remove_all(dir);
}

TEST_CASE("absorbers in the time domain: the best placement's model with its absorbers as DOF runs through impulse and modes", "[devices][cli]") {
  const std::string dir = test::temp_dir("absorber-time-domain");
  auto r = test::run_cli("optimise \"" + test::source_path("problems/absorber.json") + "\" --out \"" + dir + "/out\" --no-plots --quiet");
  REQUIRE(r.exit_code == 0);
  const LimbModel best = load_model(dir + "/out/best_model.json");
  REQUIRE(best.dof_count() == 8);
  CHECK_THAT(best.dof_names.back(), Catch::StartsWith("absorber: tuned_absorber@"));
  // Its G on the limb's DOF is the design's, by the other route (the Schur complement).
  const nlohmann::json ranking = nlohmann::json::parse(test::read_text(dir + "/out/ranking.json"));
  const LimbModel m = published_model();
  Intervention a = absorber_at(point_site(Segment::forearm, 0.2, Eigen::Vector3d::UnitZ()), ranking["absorbers"][0]["mass_kg"].get<double>(),
                               ranking["absorbers"][0]["tuning_hz"].get<double>(), ranking["absorbers"][0]["damping_ratio"].get<double>());
  REQUIRE(ranking["best"] == "absorber@forearm 0.200 m along z");
  const DesignMap map(m, Design{{a}});
  const Eigen::VectorXd x = map.design().values();
  for (double hz : {4.0, 6.0, 9.0}) {
    const Eigen::MatrixXcd schur = transfer_matrix(map.at_frequency(map.apply(x), x, 2 * pi * hz), hz);
    CHECK((transfer_matrix(best, hz).topRows(7) - schur).cwiseAbs().maxCoeff() < 1e-9 * schur.cwiseAbs().maxCoeff());
  }
  r = test::run_cli("modes --model \"" + dir + "/out/best_model.json\"");
  CHECK(r.exit_code == 0);
  r = test::run_cli("impulse --model \"" + dir + "/out/best_model.json\" --out \"" + dir + "/impulse.json\"");
  CHECK(r.exit_code == 0);
  std::filesystem::remove_all(dir);
}
