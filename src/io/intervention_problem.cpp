#include "tremor/io/intervention_problem.hpp"

#include "json_reader.hpp"
#include "tremor/io/measurement.hpp"
#include "population_block.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/optimise/optimiser.hpp"
#include "tremor/optimise/placement_search.hpp"
#include "tremor/response/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace tremor {

namespace {

using io_detail::Node;

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::vector<double> read_band(const Node& b) {
  b.allow_only({"low", "high", "step"});
  const double lo = b.at("low").non_negative_number();
  const double hi = b.at("high").non_negative_number();
  if (hi < lo) b.at("high").fail("a value of at least low (" + num(lo) + ")");
  const double step = b.find("step") ? b.at("step").positive_number() : defaults::problem_band_step_hz;
  try {
    return frequency_grid(lo, hi, step);
  } catch (const GridError& e) {  // too many points, a step wider than the band, a high end beyond the limit
    b.fail(e.expected(), e.found());
  }
}

/// A frequency at which G(jw) is evaluated: positive and at most defaults::max_frequency_hz.
double read_frequency(const Node& node) {
  const double f = node.positive_number();
  if (f > defaults::max_frequency_hz) node.fail("a frequency of at most " + defaults::max_frequency_text());
  return f;
}

// A named variable {"value", "lower", "upper"} (or a bare number: the value, bounds [0, value]).
DesignVariable read_variable(const Node& node, const std::string& name, const std::string& unit, bool need_value) {
  DesignVariable v;
  v.name = name;
  v.unit = unit;
  if (node.json().is_number()) {
    v.value = node.non_negative_number();
    if (name == "reduction" && v.value > 1.0) node.fail("a reduction of at most 1 (the whole gain)", num(v.value));
    v.lower = 0.0;
    v.upper = v.value;
    return v;
  }
  node.allow_only({"value", "lower", "upper"});
  v.lower = node.find("lower") ? node.at("lower").number() : 0.0;
  if (v.lower < 0) node.at("lower").fail(name == "mass" ? "a non-negative mass (kg)" : "a non-negative amount (" + unit + ")");
  if (need_value && !node.find("value")) node.fail("an object with a \"value\"", "none");
  v.value = node.find("value") ? node.at("value").number() : v.lower;
  if (v.value < 0) node.at("value").fail(name == "mass" ? "a non-negative mass (kg)" : "a non-negative amount (" + unit + ")");
  v.upper = node.find("upper") ? node.at("upper").number() : std::max(v.value, v.lower);
  if (v.upper < v.lower) node.at("upper").fail("an upper bound of at least the lower bound (" + num(v.lower) + ")", num(v.upper));
  if (v.value < v.lower || v.value > v.upper)
    node.at("value").fail("a value within the bounds [" + num(v.lower) + ", " + num(v.upper) + "]", num(v.value));
  if (name == "reduction" && v.upper > 1.0) node.at("upper").fail("a reduction of at most 1 (the whole gain)", num(v.upper));
  return v;
}

/// The amounts of `kind` in `node`; `across_dof`: a link's amounts act on an angle (N m/rad), not a
/// distance (N/m).
std::vector<DesignVariable> read_kind_variables(const Node& node, InterventionKind kind, bool need_value, bool across_dof = false) {
  std::vector<DesignVariable> out;
  switch (kind) {
    case InterventionKind::joint_impedance:
      for (const auto& [key, unit] : std::vector<std::pair<std::string, std::string>>{
               {"inertia", "kg m^2"}, {"damping", "N m s/rad"}, {"stiffness", "N m/rad"}})
        if (auto v = node.find(key)) out.push_back(read_variable(*v, key, unit, need_value));
      if (out.empty()) node.fail("at least one of inertia, damping, stiffness", "none");
      break;
    case InterventionKind::point_mass:
      out.push_back(read_variable(node.at("mass_kg"), "mass", "kg", need_value));
      break;
    case InterventionKind::muscle_gain:
      out.push_back(read_variable(node.at("reduction"), "reduction", "1", need_value));
      break;
    case InterventionKind::attached_mass:
      out.push_back(read_variable(node.at("mass_kg"), "mass", "kg", need_value));
      break;
    case InterventionKind::tuned_absorber:
      out.push_back(read_variable(node.at("mass_kg"), "mass", "kg", need_value));
      out.push_back(read_variable(node.at("tuning_hz"), "tuning_hz", "Hz", need_value));
      if (!(out.back().lower > 0)) node.at("tuning_hz").fail("a tuning frequency whose lower bound is positive (Hz)", num(out.back().lower));
      out.push_back(read_variable(node.at("damping_ratio"), "damping_ratio", "1", need_value));
      break;
    case InterventionKind::viscoelastic_link: {
      for (const auto& [key, unit] : std::vector<std::pair<std::string, std::string>>{
               {"stiffness", across_dof ? "N m/rad" : "N/m"}, {"damping", across_dof ? "N m s/rad" : "N s/m"}})
        if (auto v = node.find(key)) out.push_back(read_variable(*v, key, unit, need_value));
      if (out.empty()) node.fail("at least one of stiffness, damping", "none");
      break;
    }
  }
  return out;
}

// A point on a segment: {"segment", "distance_m", "offset_m"}, and for a translational absorber
// its "direction" ("x", "y", "z", a unit 3-vector, or in a candidate "each": x, y and z as three
// sites) and the "frame" of that direction ("world", the default, or "segment").
std::vector<DeviceSite> read_point_sites(const Node& at, bool directed, bool allow_each) {
  std::vector<std::string> keys{"segment", "distance_m", "offset_m"};
  if (directed) keys.insert(keys.end(), {"direction", "frame"});
  at.allow_only(keys);
  DeviceSite site;
  site.kind = SiteKind::point;
  const Node seg = at.at("segment");
  try {
    site.point.segment = parse_segment(seg.string());
  } catch (const std::invalid_argument&) {
    seg.fail("one of upper_arm, forearm, hand");
  }
  site.point.distance_m = at.at("distance_m").non_negative_number();
  if (auto o = at.find("offset_m")) site.point.offset_m = o->vector(3);
  if (!directed) return {site};
  site.directed = true;
  if (auto f = at.find("frame")) {
    const std::string frame = f->string();
    if (frame != "world" && frame != "segment") f->fail("\"world\" or \"segment\"");
    site.segment_frame = frame == "segment";
  }
  const Node d = at.at("direction");
  std::vector<Eigen::Vector3d> directions;
  if (d.json().is_string()) {
    const std::string name = d.string();
    if (name == "x") directions = {Eigen::Vector3d::UnitX()};
    else if (name == "y") directions = {Eigen::Vector3d::UnitY()};
    else if (name == "z") directions = {Eigen::Vector3d::UnitZ()};
    else if (name == "each" && allow_each) directions = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    else d.fail(allow_each ? "\"x\", \"y\", \"z\", \"each\" or a unit vector [x, y, z]" : "\"x\", \"y\", \"z\" or a unit vector [x, y, z]");
  } else {
    const Eigen::VectorXd u = d.vector(3);
    if (!(std::abs(u.norm() - 1.0) <= 1e-6)) d.fail("a unit vector (length 1 within 1e-6)", "length " + num(u.norm()));
    directions = {u.normalized()};
  }
  std::vector<DeviceSite> out;
  for (const auto& u : directions) {
    site.direction = u;
    out.push_back(site);
  }
  return out;
}

// Where a device acts, from the keys of `node`: "at" (a point), "about" (a joint's axis), "dof"
// (one DOF's coordinate), or "from" and "to" (a link's two points).
std::vector<DeviceSite> read_sites(const Node& node, InterventionKind kind, bool allow_each) {
  const bool at = node.find("at").has_value(), about = node.find("about").has_value(), dof = node.find("dof").has_value(),
             span = node.find("from").has_value() || node.find("to").has_value();
  const int given = int(at) + int(about) + int(dof) + int(span);
  const char* expected = kind == InterventionKind::attached_mass    ? "\"at\": a point on a segment"
                         : kind == InterventionKind::tuned_absorber ? "one of \"at\" (a point and a direction), \"about\" (a joint's axis) or \"dof\""
                                                                    : "\"dof\" (across one joint) or \"from\" and \"to\" (two points)";
  if (given != 1) node.fail(expected, given == 0 ? "none" : "more than one");
  if (kind == InterventionKind::attached_mass && !at) node.fail(expected, "another kind of site");
  if (kind == InterventionKind::tuned_absorber && span) node.fail(expected, "\"from\"/\"to\"");
  if (kind == InterventionKind::viscoelastic_link && (at || about)) node.fail(expected, at ? "\"at\"" : "\"about\"");
  if (at) return read_point_sites(node.at("at"), kind == InterventionKind::tuned_absorber, allow_each);
  DeviceSite site;
  if (about || dof) {
    site.kind = about ? SiteKind::rotation : SiteKind::dof;
    site.dof = node.at(about ? "about" : "dof").string();
    return {site};
  }
  site.kind = SiteKind::span;
  site.point = read_point_sites(node.at("from"), false, false).front().point;
  site.second = read_point_sites(node.at("to"), false, false).front().point;
  return {site};
}

// Every model of the problem (and its postures) must be able to place the device at `site`.
void check_site(const Node& node, const DeviceSite& site, const InterventionProblem& p) {
  auto check = [&](const LimbModel& model, const std::string& path) {
    try {
      const std::string who = "the device at " + site.label();
      if (site.kind == SiteKind::point && !site.directed) {  // a mass: the point as a whole must move
        if (!(device_jacobian(model, site.point, who).norm() > 0)) throw DesignError(who + ": no joint moves that point");
      } else {
        (void)device_row(model, site, who);
      }
    } catch (const DesignError& e) {
      node.fail("a site that the model " + path + " can place a device at", e.what());
    }
  };
  check(p.model, p.model_path);
  for (const auto& nm : p.postures) check(nm.model, nm.label);
}

// The keys a device kind's entry may hold besides its site.
std::vector<std::string> device_keys(InterventionKind kind) {
  switch (kind) {
    case InterventionKind::attached_mass: return {"mass_kg", "radius_of_gyration_m", "inertia_per_kg_m2"};
    case InterventionKind::tuned_absorber: return {"mass_kg", "tuning_hz", "damping_ratio", "radius_of_gyration_m"};
    case InterventionKind::viscoelastic_link: return {"stiffness", "damping"};
    default: return {};
  }
}

// radius_of_gyration_m, or for an attached mass inertia_per_kg_m2 (a symmetric positive
// semi-definite 3 x 3, m^2); a rotational absorber needs a positive radius.
void read_rotational_inertia(const Node& node, InterventionKind kind, const std::vector<DeviceSite>& sites, double& radius,
                             std::optional<Eigen::Matrix3d>& per_kg) {
  if (auto r = node.find("radius_of_gyration_m")) radius = r->non_negative_number();
  if (auto t = node.find("inertia_per_kg_m2")) {
    if (node.find("radius_of_gyration_m")) t->fail("either radius_of_gyration_m or inertia_per_kg_m2, not both");
    const Eigen::Matrix3d m = t->matrix(3, 3);
    if (!((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, m.cwiseAbs().maxCoeff())))
      t->fail("a symmetric 3 x 3 matrix (m^2)");
    if (relative_min_eigenvalue(m) < -1e-12) t->fail("a positive semi-definite 3 x 3 matrix (m^2)");
    per_kg = m;
  }
  if (kind == InterventionKind::tuned_absorber)
    for (const auto& s : sites)
      if (s.kind != SiteKind::point && !(radius > 0))
        node.fail("a positive radius_of_gyration_m for a rotational absorber (its inertia is mass times its square)",
                  node.find("radius_of_gyration_m") ? num(radius) : "none");
}

InterventionKind read_kind(const Node& node) {
  const Node k = node.at("kind");
  try {
    return parse_intervention_kind(k.string());
  } catch (const std::invalid_argument&) {
    k.fail("one of joint_impedance, point_mass, muscle_gain, attached_mass, tuned_absorber, viscoelastic_link");
  }
}

void check_place(const Node& node, InterventionKind kind, const std::string& place, const LimbModel& model) {
  if (kind == InterventionKind::joint_impedance) {
    const auto& d = model.dof_names;
    if (std::find(d.begin(), d.end(), place) == d.end()) node.fail("a DOF name of the model (" + list(d) + ")", "'" + place + "'");
  } else if (kind == InterventionKind::muscle_gain) {
    const auto names = model.muscle_names();
    if (std::find(names.begin(), names.end(), place) == names.end())
      node.fail("a muscle name of the model (" + list(names) + ")", "'" + place + "'");
  }
}

void check_jacobian(const Node& node, const LimbModel& model, const std::string& model_path) {
  if (!model.hand_jacobian)
    node.fail("a model with a hand Jacobian for a point mass", "none in " + model_path + " (model '" + model.name + "')");
}

/// "objective/input": the tremor's amplitude (uniform, or given per muscle with a default for the
/// others) and, for the given phase assumption, its phase per muscle.
void read_objective_input(const Node& in, const LimbModel& model, TremorObjectiveSpec& s, InterventionProblem& p) {
  if (auto ms = in.find("measurement")) {
    // A patient's measurement: the input is fitted before the run (apply_measured_input of the
    // studies); until then uniform. Only the objective's own input phases may stand beside it.
    in.allow_only({"measurement", "phases_deg"});
    const std::string mp = io_detail::resolve_path(p.directory, ms->string());
    p.measurement = load_measurement(mp, model.dof_names, model.muscle_names());
    for (const auto& f : p.measurement->input_files) p.input_files.push_back(f);
    s.input_amplitude = Eigen::VectorXd::Ones(model.muscle_count());
  } else {
    in.allow_only({"distribution", "unit", "amplitude", "amplitudes", "default_amplitude", "phases_deg", "match"});
  }
  std::string dist = in.find("distribution") ? in.at("distribution").string() : (in.find("amplitudes") ? "given" : "uniform");
  if (dist != "uniform" && dist != "given") in.at("distribution").fail("\"uniform\" or \"given\"");
  // Amplitudes in a.u. (1 = the muscle's full peak force) or in %MVC (100 = 1 a.u.).
  double per_unit = 1.0;
  if (auto u = in.find("unit")) {
    const std::string unit = u->string();
    if (unit == "percent_mvc") per_unit = 0.01;
    else if (unit != "a.u.") u->fail("\"a.u.\" (1 = the muscle's full peak force) or \"percent_mvc\" (100 = 1 a.u.)");
  }
  if (auto a = in.find("amplitude"))
    if (dist != "uniform") a->fail("no \"amplitude\" with per-muscle amplitudes (use \"default_amplitude\")", "\"amplitude\" with " + dist);
  const double uniform = in.find("amplitude") ? in.at("amplitude").positive_number() * per_unit : 1.0;
  const double fallback =
      in.find("default_amplitude") ? in.at("default_amplitude").non_negative_number() * per_unit : (dist == "given" ? 0.0 : uniform);
  s.input_amplitude = Eigen::VectorXd::Constant(model.muscle_count(), dist == "uniform" ? uniform : fallback);
  if (auto a = in.find("amplitudes")) {
    a->expect_object();
    for (auto it = a->json().begin(); it != a->json().end(); ++it) {
      const Node item = a->at(it.key());
      check_place(item, InterventionKind::muscle_gain, it.key(), model);
      s.input_amplitude(model.muscle_index(it.key())) = item.non_negative_number() * per_unit;
    }
  }
  // No tremor in any muscle: the objective would be zero whatever the design.
  if (s.input_amplitude.maxCoeff() <= 0) in.fail("a positive amplitude in at least one muscle", "every amplitude 0");
  if (auto ph = in.find("phases_deg")) {
    ph->expect_object();
    s.input_phase_rad = Eigen::VectorXd::Zero(model.muscle_count());
    for (auto it = ph->json().begin(); it != ph->json().end(); ++it) {
      const Node item = ph->at(it.key());
      check_place(item, InterventionKind::muscle_gain, it.key(), model);
      s.input_phase_rad(model.muscle_index(it.key())) = item.number() * 3.14159265358979323846 / 180.0;
    }
  }
  if (s.phases == PhaseAssumption::given && !in.find("phases_deg") && !p.measurement)
    in.fail("\"phases_deg\" (per-muscle phases) for the given phase assumption", "none");
}

/// "objective/output": the hand's displacement, a set of DOF (weight 1 each) or weights per DOF.
void read_objective_output(const Node& out, const LimbModel& model, TremorObjectiveSpec& s) {
  out.allow_only({"dofs", "dof_weights", "hand_mm"});
  if (auto h = out.find("hand_mm"); h && h->boolean()) {
    if (!model.hand_jacobian) h->fail("a model with a hand Jacobian for hand displacement", "none in model '" + model.name + "'");
    s.hand_output = true;
  } else if (auto d = out.find("dofs")) {
    s.output_weights = Eigen::VectorXd::Zero(model.dof_count());
    for (std::size_t i = 0; i < d->size(); ++i) {
      const Node item = d->at(i);
      check_place(item, InterventionKind::joint_impedance, item.string(), model);
      s.output_weights(model.dof_index(item.string())) = 1.0;
    }
    // No DOF measured: the objective would be zero whatever the design.
    if (d->size() == 0) d->fail("at least one DOF");
  } else if (auto w = out.find("dof_weights")) {
    w->expect_object();
    s.output_weights = Eigen::VectorXd::Zero(model.dof_count());
    for (auto it = w->json().begin(); it != w->json().end(); ++it) {
      const Node item = w->at(it.key());
      check_place(item, InterventionKind::joint_impedance, it.key(), model);
      s.output_weights(model.dof_index(it.key())) = item.non_negative_number();
    }
    if (!(s.output_weights.maxCoeff() > 0)) w->fail("at least one positive weight", "every weight 0");
  } else {
    out.fail("where tremor is measured: \"hand_mm\": true, \"dofs\" or \"dof_weights\"");
  }
}

/// "objective/frequency": how J(w) is combined over frequencies, and at which.
void read_objective_frequency(const Node& f, TremorObjectiveSpec& s) {
  f.allow_only({"aggregation", "frequency_hz", "band_hz", "frequencies_hz", "weights", "power"});
  const Node agg = f.at("aggregation");
  try {
    s.aggregation = parse_frequency_aggregation(agg.string());
  } catch (const std::invalid_argument&) {
    agg.fail("one of single, mean, weighted, max, smooth_max, band_power");
  }
  if (s.aggregation == FrequencyAggregation::single) {
    s.frequencies_hz = {read_frequency(f.at("frequency_hz"))};
  } else if (auto b = f.find("band_hz")) {
    s.frequencies_hz = read_band(*b);
  } else {
    s.frequencies_hz.clear();
    const Node fs = f.at("frequencies_hz");
    for (std::size_t i = 0; i < fs.size(); ++i) s.frequencies_hz.push_back(read_frequency(fs.at(i)));
    if (s.frequencies_hz.empty()) fs.fail("at least one frequency");
  }
  if (s.aggregation == FrequencyAggregation::weighted || (s.aggregation == FrequencyAggregation::band_power && f.find("weights"))) {
    const Node w = f.at("weights");
    if (w.size() != s.frequencies_hz.size()) w.fail("one weight per frequency (" + std::to_string(s.frequencies_hz.size()) + ")");
    for (std::size_t i = 0; i < w.size(); ++i) s.frequency_weights.push_back(w.at(i).non_negative_number());
  }
  if (auto p = f.find("power")) {
    s.smooth_max_power = p->number();
    if (s.smooth_max_power < 1) p->fail("a power of at least 1");
  }
}

/// "objective/input/match": the patient's measured tremor the input is scaled to. Its frequency
/// defaults to the objective's when that is a single one.
PatientTremor read_patient_tremor(const Node& m, const LimbModel& model, const std::string& model_path, const TremorObjectiveSpec& objective) {
  m.expect_object();
  m.allow_only({"quantity", "dof", "amplitude", "frequency_hz", "spectrum", "statistic", "source"});
  PatientTremor t;
  const Node q = m.at("quantity");
  const std::string quantity = q.string();
  if (quantity == "dof_angle_deg") t.quantity = TremorQuantity::dof_angle;
  else if (quantity == "hand_displacement_mm") t.quantity = TremorQuantity::hand_displacement;
  else if (quantity == "hand_acceleration_m_s2") t.quantity = TremorQuantity::hand_acceleration;
  else q.fail("one of dof_angle_deg, hand_displacement_mm, hand_acceleration_m_s2");
  if (t.quantity == TremorQuantity::dof_angle) {
    const Node d = m.at("dof");
    check_place(d, InterventionKind::joint_impedance, d.string(), model);
    t.dof = d.string();
  } else {
    if (auto d = m.find("dof")) d->fail("no \"dof\" for a tremor measured at the hand");
    if (!model.hand_jacobian) q.fail("a model with a hand Jacobian for a tremor measured at the hand",
                                     "none in " + model_path + " (model '" + model.name + "')");
  }
  if (auto st = m.find("statistic")) {
    const std::string v = st->string();
    if (v == "rms") t.statistic = AmplitudeStatistic::rms;
    else if (v != "peak") st->fail("\"peak\" or \"rms\"");
  }
  if (auto src = m.find("source")) t.source = src->string();
  auto check_frequency = [](const Node& f) {
    const double hz = f.positive_number();
    if (hz > defaults::max_frequency_hz) f.fail("a frequency of at most " + defaults::max_frequency_text());
    return hz;
  };
  if (auto sp = m.find("spectrum")) {
    if (m.has("amplitude") || m.has("frequency_hz")) sp->fail("either \"spectrum\" or \"amplitude\" with \"frequency_hz\", not both");
    sp->expect_array();
    if (sp->size() == 0) sp->fail("at least one {frequency_hz, amplitude} entry", "an empty list");
    for (std::size_t i = 0; i < sp->size(); ++i) {
      const Node e = sp->at(i);
      e.expect_object();
      e.allow_only({"frequency_hz", "amplitude"});
      t.frequencies_hz.push_back(check_frequency(e.at("frequency_hz")));
      t.amplitudes.push_back(e.at("amplitude").non_negative_number());
    }
    double largest = 0;
    for (double a : t.amplitudes) largest = std::max(largest, a);
    if (largest <= 0) sp->fail("a positive amplitude at one frequency at least", "every amplitude 0");
  } else {
    t.amplitudes.push_back(m.at("amplitude").positive_number());
    if (auto f = m.find("frequency_hz")) t.frequencies_hz.push_back(check_frequency(*f));
    else if (objective.aggregation == FrequencyAggregation::single) t.frequencies_hz.push_back(objective.frequencies_hz.at(0));
    else m.fail("a \"frequency_hz\" for the measured amplitude (the objective has more than one frequency)", "none");
  }
  return t;
}

TremorObjectiveSpec read_objective(const Node& node, const LimbModel& model, InterventionProblem& p) {
  node.allow_only({"phases", "input", "output", "frequency"});
  TremorObjectiveSpec s;
  if (auto p = node.find("phases")) {
    try {
      s.phases = parse_phase_assumption(p->string());
    } catch (const std::invalid_argument&) {
      p->fail("one of sum, rms, given");
    }
  }
  if (auto in = node.find("input")) read_objective_input(*in, model, s, p);
  else if (s.phases == PhaseAssumption::given) node.fail("an \"input\" with \"phases_deg\" for the given phase assumption", "none");
  for (const char* key : {"output", "frequency"})
    if (!node.has(key))
      node.fail(std::string("an objective with its \"") + key + "\" (" +
                    (key == std::string("output") ? "hand_mm, dofs or dof_weights: where tremor is measured"
                                                  : "aggregation and frequency_hz or band_hz: when") +
                    "; the answer depends on it, so there is no default)",
                "no \"" + std::string(key) + "\"");
  read_objective_output(node.at("output"), model, s);
  read_objective_frequency(node.at("frequency"), s);
  try {
    return resolve(s, model);
  } catch (const std::invalid_argument& e) {  // sizes or a hand output that do not fit the model
    node.fail("an objective that fits the model", e.what());
  }
}

ConstraintSpec read_constraints(const Node& node) {
  node.allow_only({"voluntary", "max_added_mass_kg", "max_weakness_N", "max_stroke_mm", "max_stroke_deg", "min_reflex_margin", "tolerance"});
  ConstraintSpec c;
  if (auto t = node.find("tolerance")) c.tolerance = t->positive_number();
  if (auto v = node.find("voluntary")) {
    v->allow_only({"band_hz", "max_loss"});
    VoluntaryConstraint vc;
    if (auto b = v->find("band_hz")) vc.frequencies_hz = read_band(*b);
    if (auto l = v->find("max_loss")) {
      vc.max_loss = l->number();
      if (!(vc.max_loss >= 0 && vc.max_loss < 1)) l->fail("a fraction in [0, 1)");
    }
    c.voluntary = vc;
  }
  if (auto m = node.find("max_added_mass_kg")) c.max_added_mass_kg = m->non_negative_number();
  if (auto w = node.find("max_weakness_N")) c.max_weakness_n = w->non_negative_number();
  if (auto st = node.find("max_stroke_mm")) c.max_stroke_mm = st->non_negative_number();
  if (auto st = node.find("max_stroke_deg")) c.max_stroke_deg = st->non_negative_number();
  if (auto mr = node.find("min_reflex_margin")) {
    c.min_reflex_margin = mr->number();
    if (!(*c.min_reflex_margin >= 1 && std::isfinite(*c.min_reflex_margin))) mr->fail("a factor of at least 1 on the spindle scale kP");
  }
  return c;
}

std::vector<std::string> read_places(const Node& node, const char* key, InterventionKind kind, const LimbModel& model) {
  const Node p = node.at(key);
  if (p.json().is_string() && p.string() == "all")
    return kind == InterventionKind::joint_impedance ? model.dof_names : model.muscle_names();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Node item = p.at(i);
    check_place(item, kind, item.string(), model);
    out.push_back(item.string());
  }
  if (out.empty()) p.fail("at least one place, or \"all\"");
  return out;
}

OptimiserSpec read_optimiser(const Node& node) {
  if (auto t = node.find("constraint_tolerance"))
    t->fail("no constraint_tolerance here: the one feasibility tolerance of the problem is /constraints/tolerance",
            "a constraint_tolerance under the optimiser");
  node.allow_only({"library", "algorithm", "local_algorithm", "relative_tolerance", "max_evaluations", "verbose"});
  OptimiserSpec o;
  if (auto l = node.find("library")) {
    o.library = l->string();
    if (o.library != "nlopt" && o.library != "ipopt") l->fail("\"nlopt\" or \"ipopt\"");
  }
  for (const char* key : {"algorithm", "local_algorithm"}) {
    const std::optional<Node> a = node.find(key);
    if (!a) continue;
    if (o.library == "ipopt") a->fail("no NLopt algorithm with the Ipopt library (Ipopt has its own interior-point method)");
    if (!known_nlopt_algorithm(a->string())) a->fail("an NLopt algorithm name (offered: " + nlopt_algorithm_list() + ")");
    (key == std::string("algorithm") ? o.algorithm : o.local_algorithm) = a->string();
  }
  if (auto t = node.find("relative_tolerance")) o.relative_tolerance = t->positive_number();
  if (auto e = node.find("max_evaluations")) o.max_evaluations = static_cast<int>(e->integer(1, std::numeric_limits<int>::max()));
  if (auto v = node.find("verbose")) o.verbose = v->boolean();
  return o;
}

/// "postures": models with the same DOF and muscles as the problem's model (each labelled by its
/// own name) and how the objective is combined over them.
void read_postures(const Node& ps, InterventionProblem& p) {
  ps.allow_only({"models", "combine"});
  const Node models = ps.at("models");
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Node item = models.at(i);
    NamedModel nm;
    const std::string mp = io_detail::resolve_path(p.directory, item.string());
    nm.model = load_model(mp);
    p.input_files.push_back(mp);
    nm.label = nm.model.name;
    if (nm.model.dof_names != p.model.dof_names || nm.model.muscle_names() != p.model.muscle_names())
      item.fail("a model with the same DOF and muscles as " + p.model_path, "other names in " + mp);
    p.postures.push_back(std::move(nm));
  }
  if (auto c = ps.find("combine")) {
    const std::string s = c->string();
    if (s == "mean") p.posture_combination = PostureCombination::mean;
    else if (s == "worst") p.posture_combination = PostureCombination::worst;
    else c->fail("\"mean\" or \"worst\"");
  }
}

/// A point mass sits at the hand: the model and every posture need a hand Jacobian.
void check_jacobians(const Node& node, const InterventionProblem& p) {
  check_jacobian(node, p.model, p.model_path);
  for (const auto& nm : p.postures) check_jacobian(node, nm.model, nm.label);
}

/// One entry of "interventions": its kind, where it acts and its variables (each with a value).
Intervention read_intervention(const Node& node, const InterventionProblem& p) {
  const InterventionKind kind = read_kind(node);
  Intervention iv;
  iv.kind = kind;
  switch (kind) {
    case InterventionKind::joint_impedance:
      node.allow_only({"kind", "dof", "inertia", "damping", "stiffness", "label"});
      iv.where = node.at("dof").string();
      check_place(node.at("dof"), kind, iv.where, p.model);
      break;
    case InterventionKind::point_mass:
      node.allow_only({"kind", "mass_kg", "radius_of_gyration_m", "label"});
      iv.where = "hand";
      check_jacobians(node, p);
      if (auto r = node.find("radius_of_gyration_m")) iv.radius_of_gyration_m = r->non_negative_number();
      break;
    case InterventionKind::muscle_gain:
      node.allow_only({"kind", "muscle", "reduction", "label"});
      iv.where = node.at("muscle").string();
      check_place(node.at("muscle"), kind, iv.where, p.model);
      break;
    case InterventionKind::attached_mass:
    case InterventionKind::tuned_absorber:
    case InterventionKind::viscoelastic_link: {
      std::vector<std::string> keys{"kind", "label", "at", "about", "dof", "from", "to"};
      for (const auto& k : device_keys(kind)) keys.push_back(k);
      node.allow_only(keys);
      const std::vector<DeviceSite> sites = read_sites(node, kind, false);
      iv.site = sites.front();
      iv.where = iv.site.label();
      read_rotational_inertia(node, kind, sites, iv.radius_of_gyration_m, iv.inertia_per_kg_m2);
      check_site(node, iv.site, p);
      break;
    }
  }
  iv.variables = read_kind_variables(node, kind, true, iv.site.kind == SiteKind::dof);
  return iv;
}

/// One entry of "candidates": a device the search may place, with a name not used before (in
/// `names`), the places it may go and its variables' bounds.
Candidate read_candidate(const Node& node, const InterventionProblem& p, std::map<std::string, std::string>& names) {
  Candidate c;
  c.kind = read_kind(node);
  const bool named = node.find("name").has_value();
  c.name = named ? node.at("name").string() : to_string(c.kind);
  if (const auto [first, fresh] = names.emplace(c.name, node.pointer()); !fresh) {
    if (named) node.at("name").fail("a candidate name not used before", "a duplicate of '" + c.name + "' (" + first->second + ")");
    node.fail("a \"name\" for each candidate of the same kind (a candidate without one is named after its kind)",
              "a duplicate of the name '" + c.name + "' (" + first->second + ")");
  }
  switch (c.kind) {
    case InterventionKind::joint_impedance:
      node.allow_only({"kind", "name", "dofs", "inertia", "damping", "stiffness"});
      c.places = read_places(node, "dofs", c.kind, p.model);
      break;
    case InterventionKind::point_mass:
      node.allow_only({"kind", "name", "mass_kg", "radius_of_gyration_m"});
      c.places = {"hand"};
      check_jacobians(node, p);
      if (auto r = node.find("radius_of_gyration_m")) c.radius_of_gyration_m = r->non_negative_number();
      break;
    case InterventionKind::muscle_gain:
      node.allow_only({"kind", "name", "muscles", "reduction", "max_muscles"});
      c.places = read_places(node, "muscles", c.kind, p.model);
      if (auto mm = node.find("max_muscles")) {
        const long v = mm->integer();
        if (v < 1 || v > static_cast<long>(c.places.size()))
          mm->fail("an integer from 1 to the number of muscles listed (" + std::to_string(c.places.size()) + ")");
        c.max_places = static_cast<int>(v);
      }
      break;
    case InterventionKind::attached_mass:
    case InterventionKind::tuned_absorber:
    case InterventionKind::viscoelastic_link: {
      std::vector<std::string> keys{"kind", "name", "sites"};
      for (const auto& k : device_keys(c.kind)) keys.push_back(k);
      node.allow_only(keys);
      const Node list_node = node.at("sites");
      if (list_node.size() == 0) list_node.fail("at least one site");
      std::set<std::string> seen;
      for (std::size_t i = 0; i < list_node.size(); ++i) {
        const Node item = list_node.at(i);
        item.allow_only({"at", "about", "dof", "from", "to"});
        for (const DeviceSite& site : read_sites(item, c.kind, true)) {
          if (!seen.insert(site.label()).second) item.fail("a site not listed before", "'" + site.label() + "' again");
          check_site(item, site, p);
          c.sites.push_back(site);
          c.places.push_back(site.label());
        }
      }
      read_rotational_inertia(node, c.kind, c.sites, c.radius_of_gyration_m, c.inertia_per_kg_m2);
      break;
    }
  }
  // One candidate's amounts have one unit: its links all across a DOF (N m/rad), or all between points (N/m).
  const auto across = std::count_if(c.sites.begin(), c.sites.end(), [](const DeviceSite& s) { return s.kind == SiteKind::dof; });
  if (c.kind == InterventionKind::viscoelastic_link && across > 0 && across < static_cast<long>(c.sites.size()))
    node.at("sites").fail("sites all across a DOF or all between two points (their amounts' units differ: N m/rad or N/m)", "both");
  c.variables = read_kind_variables(node, c.kind, false, across > 0);
  return c;
}

/// "search": settings of the placement search over the candidates already in `s`.
void read_search(const Node& se, SearchSpec& s) {
  se.allow_only({"max_devices", "optimiser", "multistart", "seed", "threads"});
  if (auto md = se.find("max_devices")) {
    const long v = md->integer();
    if (v < 1 || v > static_cast<long>(s.candidates.size()))
      md->fail("an integer from 1 to the number of candidates (" + std::to_string(s.candidates.size()) + ")");
    s.max_devices = static_cast<int>(v);
  }
  if (auto o = se.find("optimiser")) s.optimiser = read_optimiser(*o);
  if (auto ms = se.find("multistart")) {
    const long v = ms->integer();
    if (v < 1 || v > 1000) ms->fail("an integer from 1 to 1000");
    s.multistart = static_cast<int>(v);
  }
  if (auto sd = se.find("seed")) {
    const long v = sd->integer();
    if (v < 0) sd->fail("a non-negative integer");
    s.seed = static_cast<std::uint64_t>(v);
  }
  if (auto th = se.find("threads")) {
    const long v = th->integer();
    if (v < 1 || v > 64) th->fail("an integer from 1 to 64");
    s.threads = static_cast<int>(v);
  }
}

/// "candidates" and, with them, "search" (a "search" without candidates is refused).
std::optional<SearchSpec> read_search_spec(const Node& root, const InterventionProblem& p) {
  if (auto cs = root.find("candidates")) {
    SearchSpec s;
    std::map<std::string, std::string> names;  // name -> pointer of the candidate that has it
    for (std::size_t i = 0; i < cs->size(); ++i) s.candidates.push_back(read_candidate(cs->at(i), p, names));
    if (s.candidates.empty()) cs->fail("at least one candidate intervention");
    if (auto se = root.find("search")) read_search(*se, s);
    // Count the work before any of it: a combinatorial explosion is refused with its size.
    const double count = placement_count(s);
    if (!(count <= defaults::max_placements)) {
      // Name what makes it explode: one candidate's own places (toxin in too many muscles at once),
      // else the number of devices combined, else the list.
      std::optional<Node> where;
      for (std::size_t i = 0; i < s.candidates.size() && !where; ++i) {
        SearchSpec alone;
        alone.candidates = {s.candidates[i]};
        if (placement_count(alone) > defaults::max_placements) {
          const Node c = cs->at(i);
          where = c.has("max_muscles") ? c.at("max_muscles") : c;
        }
      }
      if (!where) where = root.find("search") && root.at("search").has("max_devices") ? root.at("search").at("max_devices") : *cs;
      char found[96];
      std::snprintf(found, sizeof found, count < 1e15 ? "%.0f placements" : "%.3g placements", count);
      where->fail("a search of at most " + std::to_string(static_cast<long>(defaults::max_placements)) +
                     " placements (fewer candidates, places, max_places or max_devices)",
                 found);
    }
    return s;
  }
  if (auto se = root.find("search")) se->fail("a \"candidates\" list to go with \"search\"", "no candidates");
  return std::nullopt;
}

void read_sweep(const Node& sw, SweepSpec& sweep) {
  sw.allow_only({"scales", "reference_mass_kg", "radius_of_gyration_m", "band_hz", "hand_mass"});
  if (auto sc = sw.find("scales")) {
    sweep.scales.clear();
    for (std::size_t i = 0; i < sc->size(); ++i) sweep.scales.push_back(sc->at(i).positive_number());
    if (sweep.scales.empty()) sc->fail("at least one scale");
  }
  if (auto m = sw.find("reference_mass_kg")) sweep.reference_mass_kg = m->positive_number();
  if (auto r = sw.find("radius_of_gyration_m")) sweep.radius_of_gyration_m = r->non_negative_number();
  if (auto b = sw.find("band_hz")) sweep.frequencies_hz = read_band(*b);
  if (auto h = sw.find("hand_mass")) sweep.include_hand_mass = h->boolean();
}

/// The problem in `doc`: `source` names it in errors, relative paths resolve in `directory`, and
/// `source` is one of the files read when `source_is_file`.
InterventionProblem read_problem(const nlohmann::json& doc, const std::string& source, const std::string& directory, bool source_is_file) {
  const std::string& path = source;
  const Node root(doc, path, "");
  root.expect_object();
  root.allow_only({"format", "name", "description", "model", "loop", "reflex", "postures", "objective", "constraints", "interventions",
                   "candidates", "search", "sweep", "report_band_hz", "report_amplitude", "population", "notes", "reference_answer"});
  const Node format = root.at("format");
  if (format.string() != "tremor-intervention-problem/1") format.fail("\"tremor-intervention-problem/1\"");
  InterventionProblem p;
  p.path = path;
  p.directory = directory;
  p.name = root.at("name").string();
  if (auto d = root.find("description")) p.description = d->string();
  p.model_path = io_detail::resolve_path(p.directory, root.at("model").string());
  p.model = load_model(p.model_path);
  if (source_is_file) p.input_files.push_back(p.path);
  p.input_files.push_back(p.model_path);
  if (auto ps = root.find("postures")) read_postures(*ps, p);
  p.loop = io_detail::read_loop(root, p.model, p.model_path);
  if (p.loop.closed)
    for (const NamedModel& nm : p.postures)
      if (!nm.model.feedback) root.at("loop").fail("a feedback block in every posture's model to close the loop of", "none in " + nm.label);
  // The question is the user's to ask: no default objective (where tremor is measured, and at
  // which frequencies, changes the answer).
  if (!root.has("objective"))
    throw InputError(path, "/objective",
                     "an objective (its \"output\": where tremor is measured, and its \"frequency\": at which frequencies)", "none");
  p.objective = read_objective(root.at("objective"), p.model, p);
  if (auto in = root.at("objective").find("input"))
    if (auto m = in->find("match")) p.patient_tremor = read_patient_tremor(*m, p.model, p.model_path, p.objective);
  if (auto ra = root.find("report_amplitude")) {
    const std::string v = ra->string();
    if (v == "rms") p.report_statistic = AmplitudeStatistic::rms;
    else if (v != "peak") ra->fail("\"peak\" or \"rms\"");
  }
  if (auto c = root.find("constraints")) {
    p.constraints = read_constraints(*c);
    if (p.constraints.min_reflex_margin && !p.loop.closed)
      c->at("min_reflex_margin").fail("a closed loop (\"loop\": \"closed\") for a reflex-margin constraint", "an open loop");
  }
  if (auto ivs = root.find("interventions"))
    for (std::size_t i = 0; i < ivs->size(); ++i) p.design.interventions.push_back(read_intervention(ivs->at(i), p));
  p.search = read_search_spec(root, p);
  if (auto sw = root.find("sweep")) read_sweep(*sw, p.sweep);
  if (auto pop = root.find("population")) io_detail::read_population(*pop, p);
  p.report_frequencies_hz = root.find("report_band_hz") ? read_band(root.at("report_band_hz"))
                                                        : frequency_grid(defaults::tremor_band_low_hz, defaults::tremor_band_high_hz,
                                                                         defaults::report_band_step_hz);
  return p;
}

}  // namespace

InterventionProblem load_intervention_problem(const std::string& path) {
  const std::string directory = std::filesystem::path(path).parent_path().string();
  return read_problem(io_detail::read_json_file(path), path, directory, true);
}

InterventionProblem parse_intervention_problem(const std::string& json_text, const std::string& source, const std::string& directory) {
  return read_problem(io_detail::parse_json_text(json_text, source), source, directory, false);
}

}  // namespace tremor
