#include "tremor/io/analysis_problem.hpp"

#include "json_reader.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/time_domain.hpp"

#include <algorithm>
#include <filesystem>

namespace tremor {

namespace {

using io_detail::Node;

std::string resolve(const std::string& problem_path, const std::string& relative) {
  return io_detail::resolve_path(std::filesystem::path(problem_path).parent_path().string(), relative);
}

PulseTrain read_train(const Node& node, double default_frequency) {
  node.allow_only({"shape", "frequency_hz", "width_s", "amplitude"});
  PulseTrain t;
  t.frequency_hz = default_frequency;
  if (auto s = node.find("shape")) {
    try {
      t.shape = parse_pulse_shape(s->string());
    } catch (const std::invalid_argument&) {
      s->fail("one of triangle, rectangle, squared_sine, double_squared_sine, sine");
    }
  }
  if (auto f = node.find("frequency_hz")) t.frequency_hz = f->positive_number();
  if (auto w = node.find("width_s")) t.width_s = w->positive_number();
  else if (t.shape == PulseShape::rectangle) t.width_s = 0.020;
  if (auto a = node.find("amplitude")) t.amplitude = a->number();
  try {
    t.check();
  } catch (const std::invalid_argument& e) {
    node.fail("a pulse width within one period (1/frequency)", "width " + grid_number(t.width_s) + " s at " + grid_number(t.frequency_hz) + " Hz");
  }
  return t;
}

/// "input": muscle activity (the full model) or joint torque (the impedance submodel).
Submodel read_input_kind(const Node& node) {
  const std::string s = node.string();
  if (s == "muscle") return Submodel::full;
  if (s == "torque") return Submodel::impedance;
  node.fail("\"muscle\" (activity in each muscle) or \"torque\" (torque at each DOF)");
}

void read_band(const Node& b, StudyOptions& o) {
  b.allow_only({"low", "high", "step"});
  o.band_low_hz = b.at("low").non_negative_number();
  o.band_high_hz = b.at("high").positive_number();
  if (auto s = b.find("step")) o.band_step_hz = s->positive_number();
  if (o.band_high_hz < o.band_low_hz) b.at("high").fail("a value at least low (" + grid_number(o.band_low_hz) + ")");
  try {
    (void)frequency_grid(o.band_low_hz, o.band_high_hz, o.band_step_hz);  // the grid the study will build
  } catch (const GridError& e) {
    b.fail(e.expected(), e.found());
  }
}

/// A time record's step and duration (`dt_key`, `duration_key` in `node`): refused at the key the
/// user gave (the step when both or neither), with check_time_grid's reason.
void check_record(const Node& node, const char* dt_key, const char* duration_key, double duration_s, double dt_s) {
  try {
    check_time_grid(duration_s, dt_s);
  } catch (const GridError& e) {
    const bool duration_only = node.find(duration_key) && !node.find(dt_key);
    const Node at = duration_only ? node.at(duration_key) : node.find(dt_key) ? node.at(dt_key) : node;
    at.fail(e.expected(), e.found());
  }
}

std::vector<Analysis> read_analyses(const Node& a) {
  std::vector<Analysis> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Node item = a.at(i);
    try {
      out.push_back(parse_analysis(item.string()));
    } catch (const std::invalid_argument&) {
      std::string list;
      for (Analysis x : known_analyses()) list += (list.empty() ? "" : ", ") + to_string(x);
      item.fail("one of " + list);
    }
  }
  return out;
}

/// A list of names, each one of `allowed` (`what` names them in the error: "DOF name").
std::vector<std::string> read_names(const Node& node, const std::vector<std::string>& allowed, const char* what) {
  std::vector<std::string> names = node.string_list();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (std::find(allowed.begin(), allowed.end(), names[i]) == allowed.end())
      node.at(i).fail(std::string("a ") + what + " of the model", "'" + names[i] + "'");
  return names;
}

/// "time_domain": the driven input (a muscle, or a DOF for torque input), its pulse train (the
/// train's keys sit in the same object) and the run's length and step.
void read_time_domain(const Node& td, const LimbModel& model, StudyOptions& o) {
  td.allow_only({"input", "shape", "frequency_hz", "width_s", "amplitude", "duration_s", "dt_s"});
  if (auto in = td.find("input")) {
    o.time_domain_input = in->string();
    const auto names = o.input == Submodel::impedance ? model.dof_names : model.muscle_names();
    if (std::find(names.begin(), names.end(), o.time_domain_input) == names.end())
      in->fail(o.input == Submodel::impedance ? "a DOF name of the model" : "a muscle name of the model", "'" + o.time_domain_input + "'");
  }
  nlohmann::json train = nlohmann::json::object();
  for (const char* k : {"shape", "frequency_hz", "width_s", "amplitude"})
    if (td.json().contains(k)) train[k] = td.json()[k];
  o.time_domain_train = read_train(Node(train, td.file(), td.pointer()), 5.0);
  if (auto d = td.find("duration_s")) o.time_domain_duration_s = d->positive_number();
  if (auto dt = td.find("dt_s")) o.time_step_s = dt->positive_number();
  check_record(td, "dt_s", "duration_s", o.time_domain_duration_s, o.time_step_s);
  const double nyquist = 0.5 / o.time_step_s;
  if (o.time_domain_train.frequency_hz >= nyquist) {
    const Node at = td.find("frequency_hz") ? td.at("frequency_hz") : td;
    at.fail("a pulse frequency below half the sampling rate of dt_s (" + grid_number(nyquist) + " Hz)",
            grid_number(o.time_domain_train.frequency_hz) + " Hz");
  }
}

void read_impulse(const Node& im, const LimbModel& model, ImpulseOptions& impulse) {
  im.allow_only({"dt_s", "duration_s"});
  if (auto dt = im.find("dt_s")) impulse.dt_s = dt->positive_number();
  if (auto d = im.find("duration_s")) impulse.duration_s = d->non_negative_number();
  check_record(im, "dt_s", "duration_s", impulse_duration_s(model, impulse), impulse.dt_s);
}

/// "sensitivity/postures": models with the same DOF and muscles as the problem's model.
std::vector<NamedModel> read_sensitivity_postures(const Node& pos, AnalysisProblem& p) {
  std::vector<NamedModel> out;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const Node item = pos.at(i);
    item.allow_only({"label", "model"});
    NamedModel nm;
    nm.label = item.at("label").string();
    const std::string mp = resolve(p.path, item.at("model").string());
    nm.model = load_model(mp);
    p.input_files.push_back(mp);
    if (nm.model.dof_names != p.model.dof_names || nm.model.muscle_names() != p.model.muscle_names())
      item.at("model").fail("a model with the same DOF and muscles as " + p.model_path, "other names in " + nm.model.name);
    out.push_back(std::move(nm));
  }
  return out;
}

/// "sensitivity/pulse_widths_s" and "pulse_shapes", after "pulse_frequency_hz": every width must
/// fit in one period, and the shapes without their own frequency take that one.
void read_pulse_inputs(const Node& s, StudyOptions& o) {
  if (auto pw = s.find("pulse_widths_s")) {
    o.pulse_widths_s.clear();
    for (std::size_t i = 0; i < pw->size(); ++i) {
      const double w = pw->at(i).positive_number();
      if (w > 1.0 / o.pulse_frequency_hz) pw->at(i).fail("a width within one period (" + grid_number(1.0 / o.pulse_frequency_hz) + " s)");
      o.pulse_widths_s.push_back(w);
    }
  }
  if (auto ps = s.find("pulse_shapes")) {
    o.pulse_shapes.clear();
    for (std::size_t i = 0; i < ps->size(); ++i) o.pulse_shapes.push_back(read_train(ps->at(i), o.pulse_frequency_hz));
  } else {
    for (auto& t : o.pulse_shapes) t.frequency_hz = o.pulse_frequency_hz;
  }
}

void read_sensitivity(const Node& s, AnalysisProblem& p) {
  StudyOptions& o = p.options;
  s.allow_only({"time_constants_ms", "impedance_scales", "pulse_frequency_hz", "pulse_widths_s", "pulse_shapes", "harmonics", "postures"});
  if (auto tc = s.find("time_constants_ms")) {
    o.time_constants_s.clear();
    for (std::size_t i = 0; i < tc->size(); ++i) {
      const Eigen::VectorXd pair = tc->at(i).vector(2);
      if (!(pair(0) > 0 && pair(1) > 0)) tc->at(i).fail("two positive time constants [t1, t2] in ms");
      o.time_constants_s.emplace_back(pair(0) / 1000.0, pair(1) / 1000.0);
    }
  }
  if (auto sc = s.find("impedance_scales")) {
    o.impedance_scales.clear();
    for (std::size_t i = 0; i < sc->size(); ++i) o.impedance_scales.push_back(sc->at(i).positive_number());
  }
  if (auto pf = s.find("pulse_frequency_hz")) o.pulse_frequency_hz = pf->positive_number();
  read_pulse_inputs(s, o);
  if (auto h = s.find("harmonics")) {
    const long v = h->integer();
    if (v < 1 || v > 100) h->fail("an integer from 1 to 100");
    o.harmonics = static_cast<int>(v);
  }
  if (auto pos = s.find("postures")) o.postures = read_sensitivity_postures(*pos, p);
}

}  // namespace

AnalysisProblem load_analysis_problem(const std::string& path) {
  const nlohmann::json doc = io_detail::read_json_file(path);
  const Node root(doc, path, "");
  root.expect_object();
  root.allow_only({"format", "name", "description", "model", "loop", "reflex", "input", "band_hz", "reference_frequency_hz", "analyses",
                   "distal_dofs", "forearm_muscles", "time_domain", "impulse", "sensitivity", "notes"});
  const Node format = root.at("format");
  if (format.string() != "tremor-analysis-problem/1") format.fail("\"tremor-analysis-problem/1\"");
  AnalysisProblem p;
  p.path = path;
  StudyOptions& o = p.options;
  o.name = root.at("name").string();
  if (auto d = root.find("description")) o.description = d->string();
  p.model_path = resolve(path, root.at("model").string());
  p.model = load_model(p.model_path);
  p.input_files = {p.path, p.model_path};
  p.loop = io_detail::read_loop(root, p.model, p.model_path);
  if (auto in = root.find("input")) o.input = read_input_kind(*in);
  if (o.input == Submodel::impedance) o.time_domain_input = p.model.dof_names.back();
  if (auto b = root.find("band_hz")) read_band(*b, o);
  if (auto f = root.find("reference_frequency_hz")) {
    o.reference_frequency_hz = f->positive_number();
    if (o.reference_frequency_hz > defaults::max_frequency_hz) f->fail("a frequency of at most " + defaults::max_frequency_text());
  }
  if (auto a = root.find("analyses")) {
    o.analyses = read_analyses(*a);
    if (std::find(o.analyses.begin(), o.analyses.end(), Analysis::reflex) != o.analyses.end() && !p.model.feedback)
      a->fail("no \"reflex\" analysis for a model without a feedback block", "\"reflex\" with model '" + p.model.name + "'");
  } else if (p.model.feedback) {
    o.analyses = known_analyses();
  }
  if (p.loop.closed && o.input == Submodel::impedance)
    root.at("loop").fail("muscle input for a closed reflex loop (it is driven by muscle activity)", "\"input\": \"torque\"");
  if (auto d = root.find("distal_dofs")) o.distal_dofs = read_names(*d, p.model.dof_names, "DOF name");
  if (auto f = root.find("forearm_muscles")) o.forearm_muscles = read_names(*f, p.model.muscle_names(), "muscle name");
  if (auto td = root.find("time_domain")) read_time_domain(*td, p.model, o);
  if (auto im = root.find("impulse")) read_impulse(*im, p.model, o.impulse);
  if (auto s = root.find("sensitivity")) read_sensitivity(*s, p);
  return p;
}

}  // namespace tremor
