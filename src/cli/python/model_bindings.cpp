// tremor.Model: a limb model read and validated as the command line reads it, its parameters as
// read-only NumPy arrays, and the core computations (response, modes, resonance, impulse,
// simulate) returning arrays.
#include "bindings.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/input_signals.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/response_batch.hpp"
#include "tremor/response/stability.hpp"
#include "tremor/response/time_domain.hpp"
#include "tremor/studies/closed_loop.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>

namespace tremor::python {

namespace {

using ModelPtr = std::shared_ptr<LimbModel>;

std::string names_text(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// A read-only NumPy view of a matrix the model owns; `owner` (the Python Model) keeps it alive.
py::array view(const Eigen::MatrixXd& a, py::handle owner) {
  constexpr auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array_t<double> arr({a.rows(), a.cols()}, {d, d * a.rows()}, a.data(), owner);
  arr.attr("setflags")(py::arg("write") = false);
  return arr;
}

py::array readonly(py::array arr) {
  arr.attr("setflags")(py::arg("write") = false);
  return arr;
}

/// A closed loop is refused once, where a Model is made, when it is unstable at its own kP (the
/// command line refuses it at every command): every Model a caller holds can be evaluated.
ModelPtr checked(LimbModel model, const std::string& source) {
  if (model.closed_loop()) refuse_unstable_loop(model, "model " + source);
  return std::make_shared<LimbModel>(std::move(model));
}

/// The loop keywords of every computation, as the command line's --loop, --spindle-scale,
/// --margin-fraction and --tendon-organs: None keeps the model's own loop.
struct LoopArgs {
  std::optional<std::string> loop;
  std::optional<double> spindle_scale, margin_fraction;
  bool tendon_organs = true;
};

/// The model with its loop as the keywords ask, or nothing when they leave it as it is (the
/// caller then uses its own, uncopied). Called holding the GIL; the margin is found without it.
std::optional<LimbModel> with_loop_args(const LimbModel& model, const LoopArgs& a) {
  const bool scale_given = a.spindle_scale || a.margin_fraction;
  if (!a.loop) {
    if (scale_given) throw ArgumentError("spindle_scale, margin_fraction", "loop=\"closed\" beside them", "no loop");
    return std::nullopt;
  }
  if (*a.loop != "open" && *a.loop != "closed") throw ArgumentError("loop", "\"open\" or \"closed\"", "'" + *a.loop + "'");
  if (*a.loop == "open") {
    if (scale_given) throw ArgumentError("spindle_scale, margin_fraction", "loop=\"closed\" beside them", "loop=\"open\"");
    if (!model.closed_loop()) return std::nullopt;
    LimbModel open = model;
    if (open.feedback) open.feedback->closed = false;
    return open;
  }
  if (!model.feedback) throw ArgumentError("loop", "a model with a feedback block to close", "none in model " + model.name);
  if (scale_given == false || (a.spindle_scale && a.margin_fraction))
    throw ArgumentError("loop=\"closed\"", "exactly one of spindle_scale and margin_fraction", scale_given ? "both" : "neither");
  LoopSpec spec;
  spec.closed = true;
  const char* which = a.spindle_scale ? "spindle_scale" : "margin_fraction";
  const double value = a.spindle_scale ? *a.spindle_scale : *a.margin_fraction;
  if (!(std::isfinite(value) && value >= 0)) throw ArgumentError(which, "a finite non-negative number", number_text(value));
  if (a.margin_fraction && *a.margin_fraction >= 1) throw ArgumentError(which, "a fraction below 1", number_text(value));
  if (a.spindle_scale) spec.spindle_scale = *a.spindle_scale;
  else spec.margin_fraction = *a.margin_fraction;
  spec.tendon_organ_scale = a.tendon_organs ? 1.0 : 0.0;
  LoopSetting setting;
  try {
    py::gil_scoped_release release;
    return close_loop(model, spec, "model " + model.name, setting);
  } catch (const InputError& e) {
    throw ArgumentError(which, e.expected(), e.found());
  }
}

Submodel submodel_of(const std::string& name, const LimbModel& model) {
  Submodel s;
  try {
    s = parse_submodel(name);
  } catch (const std::invalid_argument&) {
    throw ArgumentError("submodel", "one of full, excitation, geometry, impedance, force, loop, sensitivity", "'" + name + "'");
  }
  if ((s == Submodel::loop || s == Submodel::sensitivity) && !model.feedback)
    throw ArgumentError("submodel", "a model with a feedback block for " + name, "none in model " + model.name);
  return s;
}

std::vector<double> frequencies_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& f) {
  if (f.ndim() > 1) throw ArgumentError("frequencies_hz", "a number or a one-dimensional array of frequencies (Hz)", std::to_string(f.ndim()) + " dimensions");
  std::vector<double> out(f.data(), f.data() + f.size());
  if (out.empty()) throw ArgumentError("frequencies_hz", "at least one frequency (Hz)", "none");
  if (static_cast<double>(out.size()) > defaults::max_grid_points)
    throw ArgumentError("frequencies_hz", defaults::grid_limit_text(), defaults::grid_size_text(static_cast<double>(out.size())));
  for (double hz : out)
    if (!(std::isfinite(hz) && hz >= 0 && hz <= defaults::max_frequency_hz))
      throw ArgumentError("frequencies_hz", "frequencies from 0 to " + defaults::max_frequency_text(), number_text(hz));
  return out;
}

/// G(jw) of a submodel at every frequency as an array (frequency, output, input). The full
/// model's is written by the batch kernel straight into the array's memory: each frequency's
/// matrix is column-major there, so the array returned is a transposed view of a C-ordered
/// (frequency, input, output) buffer, with no copy.
py::array response(const LimbModel& base, const py::array_t<double, py::array::c_style | py::array::forcecast>& frequencies_hz,
                   const std::string& submodel_name, const LoopArgs& loop) {
  const std::vector<double> freqs = frequencies_of(frequencies_hz);
  const std::optional<LimbModel> looped = with_loop_args(base, loop);
  const LimbModel& model = looped ? *looped : base;
  const Submodel submodel = submodel_of(submodel_name, model);
  const auto rows = static_cast<py::ssize_t>(output_names(model, submodel).size());
  const auto cols = static_cast<py::ssize_t>(input_names(model, submodel).size());
  py::array_t<std::complex<double>> buffer({static_cast<py::ssize_t>(freqs.size()), cols, rows});
  std::complex<double>* data = buffer.mutable_data();
  {
    py::gil_scoped_release release;
    if (submodel == Submodel::full) {
      std::vector<double> omegas(freqs.size());
      std::transform(freqs.begin(), freqs.end(), omegas.begin(), angular_frequency);
      ResponseBatch(model).full(omegas.data(), omegas.size(), data);
    } else {
      const FrequencySweep s = sweep(model, freqs, submodel);
      for (std::size_t f = 0; f < freqs.size(); ++f)
        Eigen::Map<Eigen::MatrixXcd>(data + static_cast<std::ptrdiff_t>(f) * rows * cols, rows, cols) = s.values[f];
    }
  }
  return buffer.attr("transpose")(0, 2, 1);
}

py::dict modes(const LimbModel& base, const LoopArgs& loop) {
  const std::optional<LimbModel> looped = with_loop_args(base, loop);
  const LimbModel& model = looped ? *looped : base;
  ImpedanceModes m;
  {
    py::gil_scoped_release release;
    m = impedance_modes(model);
  }
  py::dict out;
  out["poles"] = m.poles;
  out["natural_frequencies_hz"] = m.natural_frequencies_hz;
  out["damping_ratios"] = m.damping_ratios;
  return out;
}

Eigen::MatrixXd resonance(const LimbModel& base, double max_frequency_hz, const LoopArgs& loop) {
  ResonanceOptions ro;
  ro.max_frequency_hz = max_frequency_hz;
  try {
    (void)frequency_grid(0.0, ro.max_frequency_hz, ro.grid_step_hz);
  } catch (const GridError& e) {
    throw ArgumentError("max_frequency_hz", e.expected() + " (a search every " + number_text(ro.grid_step_hz) + " Hz)", e.found());
  }
  const std::optional<LimbModel> looped = with_loop_args(base, loop);
  const LimbModel& model = looped ? *looped : base;
  py::gil_scoped_release release;
  return resonance_frequencies(model, Submodel::full, ro);
}

py::dict reflex_margin(const LimbModel& model, bool tendon_organs) {
  if (!model.feedback) throw ArgumentError("model", "a model with a feedback block", "none in model " + model.name);
  SpindleMargin m;
  {
    py::gil_scoped_release release;
    m = spindle_margin(with_loop(model, true, 0.0, tendon_organs ? 1.0 : 0.0));
  }
  py::dict out;
  out["margin"] = m.margin;
  out["frequency_hz"] = m.frequency_hz;
  out["tendon_loop_stable"] = m.tendon_loop_stable;
  out["confirmed"] = m.confirmed();
  return out;
}

void check_record(double duration_s, double dt_s, const char* duration_name) {
  try {
    check_time_grid(duration_s, dt_s);
  } catch (const GridError& e) {
    throw ArgumentError(duration_name, e.expected(), e.found());
  }
}

py::dict impulse(const LimbModel& base, double dt_s, double duration_s, const LoopArgs& loop) {
  if (!(std::isfinite(dt_s) && dt_s > 0)) throw ArgumentError("dt_s", "a positive time step (s)", number_text(dt_s));
  if (!(std::isfinite(duration_s) && duration_s >= 0)) throw ArgumentError("duration_s", "a non-negative duration (s)", number_text(duration_s));
  const std::optional<LimbModel> looped = with_loop_args(base, loop);
  const LimbModel& model = looped ? *looped : base;
  ImpulseOptions io;
  io.dt_s = dt_s;
  io.duration_s = duration_s;
  check_record(impulse_duration_s(model, io), io.dt_s, duration_s > 0 ? "duration_s" : "dt_s");
  ImpulseResponses r;
  {
    py::gil_scoped_release release;
    r = impulse_responses(model, io);
  }
  const auto t = static_cast<py::ssize_t>(r.time_s.size());
  const auto n = static_cast<py::ssize_t>(model.dof_count());
  const auto inputs = static_cast<py::ssize_t>(r.displacement.size());
  py::array_t<double> responses({t, n, inputs});
  auto a = responses.mutable_unchecked<3>();
  for (py::ssize_t k = 0; k < inputs; ++k)
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t s = 0; s < t; ++s) a(s, i, k) = r.displacement[static_cast<std::size_t>(k)](s, i);
  py::dict out;
  out["time_s"] = r.time_s;
  out["responses"] = responses;
  out["settling_time_s"] = r.settling_time_s;
  out["closed_loop"] = r.closed_loop;
  out["max_delay_rounding_s"] = r.max_delay_rounding_s;
  return out;
}

struct PulseArgs {
  std::optional<std::vector<std::string>> muscles;
  std::string input = "triangle";
  double frequency_hz = 5.0, width_s = 0.110, amplitude = 1.0, duration_s = 3.0;
};

Eigen::MatrixXd pulse_activity(const LimbModel& model, const PulseArgs& p, double dt_s) {
  PulseTrain train;
  try {
    train.shape = parse_pulse_shape(p.input);
  } catch (const std::invalid_argument&) {
    throw ArgumentError("input", "one of triangle, rectangle, squared_sine, double_squared_sine, sine", "'" + p.input + "'");
  }
  if (!(std::isfinite(p.frequency_hz) && p.frequency_hz > 0)) throw ArgumentError("frequency_hz", "a positive frequency (Hz)", number_text(p.frequency_hz));
  if (!(std::isfinite(p.width_s) && p.width_s > 0)) throw ArgumentError("width_s", "a positive pulse width (s)", number_text(p.width_s));
  if (!std::isfinite(p.amplitude)) throw ArgumentError("amplitude", "a finite amplitude", number_text(p.amplitude));
  if (!(std::isfinite(p.duration_s) && p.duration_s > 0)) throw ArgumentError("duration_s", "a positive duration (s)", number_text(p.duration_s));
  train.frequency_hz = p.frequency_hz;
  train.width_s = p.width_s;
  train.amplitude = p.amplitude;
  if ((train.shape == PulseShape::triangle || train.shape == PulseShape::rectangle) && p.width_s > (1.0 / p.frequency_hz) * (1 + 1e-12))
    throw ArgumentError("width_s", "a pulse width within one period of frequency_hz (" + number_text(1.0 / p.frequency_hz) + " s)",
                        number_text(p.width_s));
  check_record(p.duration_s, dt_s, "duration_s");
  if (p.frequency_hz >= 0.5 / dt_s)
    throw ArgumentError("frequency_hz", "a frequency below half the sampling rate of dt_s (" + number_text(0.5 / dt_s) + " Hz)",
                        number_text(p.frequency_hz));
  if (!p.muscles || p.muscles->empty()) throw ArgumentError("muscles", "the muscles driven (names of the model's, or \"all\")", "none");
  const auto names = model.muscle_names();
  for (const auto& name : *p.muscles)
    if (name != "all" && std::find(names.begin(), names.end(), name) == names.end())
      throw ArgumentError("muscles", "muscle names of the model (" + names_text(names) + ") or all", "'" + name + "'");
  const auto steps = static_cast<Eigen::Index>(std::llround(p.duration_s / dt_s)) + 1;
  const Eigen::VectorXd a = sample(train, dt_s, steps);
  Eigen::MatrixXd activity = Eigen::MatrixXd::Zero(steps, model.muscle_count());
  for (const auto& name : *p.muscles) {
    if (name == "all") activity.colwise() = a;
    else activity.col(model.muscle_index(name)) = a;
  }
  return activity;
}

py::dict simulate(const LimbModel& base, const std::optional<Eigen::MatrixXd>& given, double dt_s, const PulseArgs& pulses, const LoopArgs& loop) {
  if (!(std::isfinite(dt_s) && dt_s > 0)) throw ArgumentError("dt_s", "a positive time step (s)", number_text(dt_s));
  Eigen::MatrixXd activity;
  if (given) {
    if (pulses.muscles) throw ArgumentError("activity", "either an activity array or muscles with a pulse train", "both");
    if (given->cols() != base.muscle_count() || given->rows() < 2)
      throw ArgumentError("activity", "an array of at least 2 samples x " + std::to_string(base.muscle_count()) + " muscles (a.u.)",
                          std::to_string(given->rows()) + " x " + std::to_string(given->cols()));
    if (!given->allFinite()) throw ArgumentError("activity", "finite activities", "a NaN or infinity");
    check_record(dt_s * static_cast<double>(given->rows() - 1), dt_s, "activity");
    activity = *given;
  } else {
    activity = pulse_activity(base, pulses, dt_s);
  }
  const std::optional<LimbModel> looped = with_loop_args(base, loop);
  const LimbModel& model = looped ? *looped : base;
  Simulation sim;
  {
    py::gil_scoped_release release;
    sim = simulate(model, activity, dt_s);
  }
  py::dict out;
  out["time_s"] = sim.time_s;
  out["activity"] = sim.activity;
  out["force_n"] = sim.force_n;
  out["torque_n_m"] = sim.torque_n_m;
  out["displacement_rad"] = sim.displacement;
  out["closed_loop"] = sim.closed_loop;
  out["max_delay_rounding_s"] = sim.max_delay_rounding_s;
  // The command's CSV columns by name, each a view of the arrays above.
  py::dict channels;
  const auto add = [&](const std::string& key, const std::string& prefix, const std::vector<std::string>& names, const std::string& suffix) {
    py::array whole = out[key.c_str()];
    for (std::size_t j = 0; j < names.size(); ++j)
      channels[py::str(prefix + names[j] + suffix)] = whole[py::make_tuple(py::slice(py::none(), py::none(), py::none()), j)];
  };
  add("activity", "activity_", model.muscle_names(), "");
  add("force_n", "force_", model.muscle_names(), "_N");
  add("torque_n_m", "torque_", model.dof_names, "_Nm");
  add("displacement_rad", "displacement_", model.dof_names, "_rad");
  out["channels"] = channels;
  return out;
}

std::string loop_text(const LimbModel& m) {
  if (!m.feedback) return "no reflex loop";
  if (!m.feedback->closed) return "reflex loop open";
  return "reflex loop closed at kP " + number_text(m.feedback->spindle_scale);
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<LimbModel, std::shared_ptr<LimbModel>> cls(m, "Model", R"doc(
A linear upper-limb model (format tremor-limb-model/1): n DOF, m muscles, the excitation-
contraction dynamics of each muscle, the moment arms M (n x m, m), and the joint inertia I
(kg m^2), damping D (N m s/rad) and stiffness K (N m/rad), n x n each; optionally the hand
Jacobian and the reflex loop (feedback). Made by tremor.load_model(path) or Model.from_dict(d),
which validate it as the command line does. Immutable: every array is a read-only view.

Every computation takes the loop keywords of the command line's --loop options:
  loop=None (the model's own loop), "open", or "closed" with exactly one of
  spindle_scale=kP or margin_fraction=F (kP = F x the spindle-gain margin, F in [0, 1)),
  and tendon_organs=True/False.
)doc");
  cls.attr("__module__") = "tremor";  // as users import it (tremor.Model), in help() and reprs
  cls.def_static(
         "from_dict",
         [](const py::dict& d, const std::string& source) {
           const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
           LimbModel model;
           {
             py::gil_scoped_release release;
             model = parse_model(text, source);
           }
           return checked(std::move(model), source);
         },
         py::arg("d"), py::arg("source") = "<dict>",
         R"doc(A model from a dict in the model file's format, validated as a file is; errors name `source`
(tremor.InputError with file=source, pointer, expected, found).)doc")
      .def("to_dict", [](const LimbModel& self) { return py::module_::import("json").attr("loads")(model_to_json(self)); },
           "The model as a dict in its file format (Model.from_dict(m.to_dict()) is the same model).")
      .def_property_readonly("name", [](const LimbModel& self) { return self.name; })
      .def_property_readonly("provenance", [](const LimbModel& self) { return self.provenance; })
      .def_property_readonly("dofs", [](const LimbModel& self) { return self.dof_names; }, "The n DOF names, in the order of q.")
      .def_property_readonly("muscles", [](const LimbModel& self) { return self.muscle_names(); }, "The m muscle names, in the order of u.")
      .def_property_readonly("inertia", [](py::object self) { return view(self.cast<const LimbModel&>().inertia, self); },
                             "I, n x n (kg m^2), read-only.")
      .def_property_readonly("damping", [](py::object self) { return view(self.cast<const LimbModel&>().damping, self); },
                             "D, n x n (N m s/rad), read-only.")
      .def_property_readonly("stiffness", [](py::object self) { return view(self.cast<const LimbModel&>().stiffness, self); },
                             "K, n x n (N m/rad), read-only.")
      .def_property_readonly("moment_arms", [](py::object self) { return view(self.cast<const LimbModel&>().moment_arm_m, self); },
                             "M, n x m (m): torque = M force; read-only.")
      .def_property_readonly("peak_forces", [](const LimbModel& self) { return readonly(py::cast(self.peak_forces_n())); },
                             "C, m (N): each muscle's gain from activity (a.u.) to force.")
      .def_property_readonly("activation_time_constants",
                             [](const LimbModel& self) {
                               Eigen::MatrixXd t(self.muscle_count(), 2);
                               for (Eigen::Index k = 0; k < self.muscle_count(); ++k) {
                                 t(k, 0) = self.muscles[static_cast<std::size_t>(k)].t1_s;
                                 t(k, 1) = self.muscles[static_cast<std::size_t>(k)].t2_s;
                               }
                               return readonly(py::cast(t));
                             },
                             "m x 2 (s): t1 and t2 of each muscle's two first-order activation lags.")
      .def_property_readonly("posture",
                             [](const LimbModel& self) -> py::object {
                               if (self.posture_rad.size() == 0) return py::none();
                               return readonly(py::cast(self.posture_rad));
                             },
                             "The n joint angles (rad), or None when the file gives none.")
      .def_property_readonly("hand_jacobian",
                             [](py::object self) -> py::object {
                               const auto& j = self.cast<const LimbModel&>().hand_jacobian;
                               if (!j) return py::none();
                               return view(*j, self);
                             },
                             "6 x n: the hand's linear (m/rad) then angular rows, or None.")
      .def_property_readonly("has_feedback", [](const LimbModel& self) { return self.feedback.has_value(); },
                             "Whether the model has a reflex loop (a feedback block) that can be closed.")
      .def_property_readonly("closed_loop", [](const LimbModel& self) { return self.closed_loop(); },
                             "Whether every computation closes the reflex loop (loop=None).")
      .def(
          "with_loop",
          [](const LimbModel& self, std::optional<std::string> loop, std::optional<double> spindle_scale, std::optional<double> margin_fraction,
             bool tendon_organs) {
            std::optional<LimbModel> looped = with_loop_args(self, LoopArgs{std::move(loop), spindle_scale, margin_fraction, tendon_organs});
            return std::make_shared<LimbModel>(looped ? std::move(*looped) : self);
          },
          py::arg("loop"), py::kw_only(), py::arg("spindle_scale") = py::none(), py::arg("margin_fraction") = py::none(),
          py::arg("tendon_organs") = true,
          R"doc(A copy with its reflex loop open or closed (the loop keywords), so that later calls with
loop=None need not find the margin again.)doc")
      .def("output_names", [](const LimbModel& self, const std::string& submodel) { return output_names(self, submodel_of(submodel, self)); },
           py::arg("submodel") = "full", "Row names of a submodel's matrix (the DOF for all but excitation).")
      .def("input_names", [](const LimbModel& self, const std::string& submodel) { return input_names(self, submodel_of(submodel, self)); },
           py::arg("submodel") = "full", "Column names of a submodel's matrix (the muscles, or the DOF for impedance, loop, sensitivity).")
      .def(
          "response",
          [](const LimbModel& self, const py::array_t<double, py::array::c_style | py::array::forcecast>& f, const std::string& submodel,
             std::optional<std::string> loop, std::optional<double> spindle_scale, std::optional<double> margin_fraction, bool tendon_organs) {
            return response(self, f, submodel, LoopArgs{std::move(loop), spindle_scale, margin_fraction, tendon_organs});
          },
          py::arg("frequencies_hz"), py::arg("submodel") = "full", py::kw_only(), py::arg("loop") = py::none(),
          py::arg("spindle_scale") = py::none(), py::arg("margin_fraction") = py::none(), py::arg("tendon_organs") = true,
          R"doc(
The transfer matrix G(jw) of the model or one of its submodels at each frequency.

frequencies_hz: a number or a 1-D array (Hz), each in [0, 1e6], at most 100000.
submodel: "full" (muscle activity in a.u. -> joint displacement in rad, n x m: G = G3 G2 G1),
  "excitation" (activity -> force, N per a.u., m x m diagonal), "geometry" (force -> torque, M,
  m), "impedance" (torque -> displacement, rad per N m, n x n), "force" (force -> displacement,
  rad per N), "loop" (the reflex loop transfer L, n x n) or "sensitivity" ((I + L)^-1); in closed
  loop, full, excitation, impedance and force are the closed loop's.
Returns a complex128 array shaped (frequencies, outputs, inputs); output_names(submodel) and
input_names(submodel) name the last two axes. The full model's array is the kernel's own
output (each frequency's matrix column-major), with no copy. The GIL is released while it runs.
)doc")
      .def(
          "modes",
          [](const LimbModel& self, std::optional<std::string> loop, std::optional<double> spindle_scale, std::optional<double> margin_fraction,
             bool tendon_organs) { return modes(self, LoopArgs{std::move(loop), spindle_scale, margin_fraction, tendon_organs}); },
          py::kw_only(), py::arg("loop") = py::none(), py::arg("spindle_scale") = py::none(), py::arg("margin_fraction") = py::none(),
          py::arg("tendon_organs") = true,
          R"doc(The impedance block's modes, as `tremor modes`: a dict of "poles" (complex, 1/s),
"natural_frequencies_hz" (|pole| / 2 pi) and "damping_ratios" (-Re(pole) / |pole|), 2n each.)doc")
      .def(
          "resonance",
          [](const LimbModel& self, double max_frequency_hz, std::optional<std::string> loop, std::optional<double> spindle_scale,
             std::optional<double> margin_fraction, bool tendon_organs) {
            return resonance(self, max_frequency_hz, LoopArgs{std::move(loop), spindle_scale, margin_fraction, tendon_organs});
          },
          py::arg("max_frequency_hz") = 30.0, py::kw_only(), py::arg("loop") = py::none(), py::arg("spindle_scale") = py::none(),
          py::arg("margin_fraction") = py::none(), py::arg("tendon_organs") = true,
          R"doc(The frequency (Hz) of the magnitude peak of each DOF x muscle pair of |G|, an n x m array
(0 where the magnitude is largest at 0 Hz), searched every 0.02 Hz up to max_frequency_hz, as
`tremor modes` reports it.)doc")
      .def("reflex_margin", &reflex_margin, py::arg("tendon_organs") = true,
           R"doc(The spindle-gain margin of the model's reflex loop: a dict of "margin" (the kP at which the
loop first becomes unstable), "frequency_hz" (where), "tendon_loop_stable" and "confirmed"
(the Nyquist counts just below and above agree).)doc")
      .def(
          "impulse",
          [](const LimbModel& self, double dt_s, double duration_s, std::optional<std::string> loop, std::optional<double> spindle_scale,
             std::optional<double> margin_fraction, bool tendon_organs) {
            return impulse(self, dt_s, duration_s, LoopArgs{std::move(loop), spindle_scale, margin_fraction, tendon_organs});
          },
          py::arg("dt_s") = 1e-3, py::arg("duration_s") = 0.0, py::kw_only(), py::arg("loop") = py::none(),
          py::arg("spindle_scale") = py::none(), py::arg("margin_fraction") = py::none(), py::arg("tendon_organs") = true,
          R"doc(
Impulse responses of every DOF to each muscle, as `tremor impulse`: a dict of "time_s" (T),
"responses" (T x n x m, rad per a.u. s), "settling_time_s" (n x m, the 2% settling time of
each pair), "closed_loop" and "max_delay_rounding_s" (delays rounded to the step in closed
loop). duration_s=0 chooses a record over which every response decays by 1e6.
)doc")
      .def(
          "simulate",
          [](const LimbModel& self, std::optional<Eigen::MatrixXd> activity, double dt_s, std::optional<std::vector<std::string>> muscles,
             const std::string& input, double frequency_hz, double width_s, double amplitude, double duration_s, std::optional<std::string> loop,
             std::optional<double> spindle_scale, std::optional<double> margin_fraction, bool tendon_organs) {
            PulseArgs p{std::move(muscles), input, frequency_hz, width_s, amplitude, duration_s};
            return simulate(self, activity, dt_s, p, LoopArgs{std::move(loop), spindle_scale, margin_fraction, tendon_organs});
          },
          py::arg("activity") = py::none(), py::kw_only(), py::arg("dt_s") = 1e-3, py::arg("muscles") = py::none(),
          py::arg("input") = "triangle", py::arg("frequency_hz") = 5.0, py::arg("width_s") = 0.110, py::arg("amplitude") = 1.0,
          py::arg("duration_s") = 3.0, py::arg("loop") = py::none(), py::arg("spindle_scale") = py::none(),
          py::arg("margin_fraction") = py::none(), py::arg("tendon_organs") = true,
          R"doc(
The response from rest to muscle activity (exact first-order-hold discretisation), as
`tremor simulate`. Either `activity`, a T x m array (a.u.) sampled every dt_s, or `muscles`
(names, or ["all"]) driven by a pulse train: input ("triangle", "rectangle", "squared_sine",
"double_squared_sine", "sine"), frequency_hz, width_s, amplitude (a.u.), duration_s.
Returns a dict of "time_s" (T), "activity" (T x m), "force_n" (T x m, N), "torque_n_m" (T x n,
N m), "displacement_rad" (T x n, rad), "closed_loop", "max_delay_rounding_s", and "channels":
the command's CSV columns by name (activity_<muscle>, force_<muscle>_N, torque_<dof>_Nm,
displacement_<dof>_rad), each a view of the arrays.
)doc")
      .def("__repr__", [](const LimbModel& self) {
        return "<tremor.Model '" + self.name + "': " + std::to_string(self.dof_count()) + " DOF, " + std::to_string(self.muscle_count()) +
               " muscles, " + loop_text(self) + ">";
      });

  m.def(
      "load_model",
      [](const std::string& path) {
        LimbModel model;
        {
          py::gil_scoped_release release;
          model = load_model(path);
        }
        return checked(std::move(model), path);
      },
      py::arg("path"),
      R"doc(Reads and validates a limb-model file (problems/models/*.json), as the command line does: a
malformed or unphysical model raises tremor.InputError (file, pointer, expected, found); a
closed loop unstable at its own spindle scale raises tremor.DesignError.)doc");
}

}  // namespace tremor::python
