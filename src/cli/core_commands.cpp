// Subcommands over the transfer-matrix core: response, modes, impulse, simulate.
#include "cli_common.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/report/core_outputs.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/time_domain.hpp"
#include "tremor/response/input_signals.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/stability.hpp"
#include "tremor/studies/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

namespace tremor::cli {

namespace {

void check_format(const std::string& format, std::initializer_list<const char*> allowed) {
  for (const char* a : allowed)
    if (format == a) return;
  std::string list;
  for (const char* a : allowed) list += (list.empty() ? "" : " or ") + std::string(a);
  throw UsageError("--format: expected " + list + ", found '" + format + "'");
}

/// `parse(text)` for a name given to `option`, refused as "OPTION: expected WHAT, found 'TEXT'".
template <class Parse>
auto named_value(const std::string& option, const std::string& what, const std::string& text, Parse parse) -> decltype(parse(text)) {
  try {
    return parse(text);
  } catch (const std::invalid_argument&) {
    throw UsageError(option + ": expected " + what + ", found '" + text + "'");
  }
}

/// Refuses a time record that --dt and --duration cannot sample (see check_time_grid), naming
/// --duration when only it was given and --dt otherwise.
void check_record(double duration_s, double dt_s, const CLI::Option& dt, const CLI::Option& duration) {
  try {
    check_time_grid(duration_s, dt_s);
  } catch (const GridError& e) {
    const std::string option = duration.count() > 0 && dt.count() == 0 ? "--duration" : "--dt";
    throw UsageError(option + ": expected " + e.expected() + ", found " + e.found());
  }
}

/// --loop, --spindle-scale, --margin-fraction, --tendon-organs: how a core command closes the
/// model's reflex loop (a model file may also carry "loop": "closed" in its feedback block).
struct LoopOptions {
  std::string loop, tendon_organs = "on";
  double spindle_scale = -1, margin_fraction = -1;
};

void add_loop_options(CLI::App* sub, LoopOptions& o) {
  sub->add_option("--loop", o.loop, "open or closed: close the model's reflex loop (its feedback block; Syndergaard et al. 2025, exact delays)");
  sub->add_option("--spindle-scale", o.spindle_scale, "With --loop closed: the spindle gain scale kP (below the model's margin)")
      ->check(non_negative_number("a non-negative spindle scale"));
  sub->add_option("--margin-fraction", o.margin_fraction, "With --loop closed: kP as this fraction of the model's spindle-gain margin (in [0, 1))")
      ->check(non_negative_number("a fraction in [0, 1)"));
  sub->add_option("--tendon-organs", o.tendon_organs, "With --loop closed: on (default) or off");
}

/// The model as the options say: as loaded unless --loop is given; `setting` receives the loop.
LimbModel with_loop_options(LimbModel model, const LoopOptions& o, const std::string& model_path, LoopSetting& setting) {
  setting = LoopSetting{};
  const bool scale_given = o.spindle_scale >= 0 || o.margin_fraction >= 0;
  if (o.loop.empty()) {
    if (scale_given) throw UsageError("--spindle-scale, --margin-fraction: expected --loop closed beside them, found no --loop");
    if (model.closed_loop()) {
      setting.closed = true;
      setting.spindle_scale = model.feedback->spindle_scale;
      setting.tendon_organ_scale = model.feedback->gto_scale;
      setting.margin = spindle_margin(with_loop(model, true, 0.0, model.feedback->gto_scale));
      refuse_unstable_loop(model, "model " + model_path);
    }
    return model;
  }
  if (o.loop != "open" && o.loop != "closed") throw UsageError("--loop: expected open or closed, found '" + o.loop + "'");
  if (o.loop == "open") {
    if (scale_given) throw UsageError("--spindle-scale, --margin-fraction: expected --loop closed beside them, found --loop open");
    if (model.feedback) model.feedback->closed = false;
    return model;
  }
  if (!model.feedback) throw UsageError("--loop: expected a model with a feedback block to close, found none in " + model_path);
  if ((o.spindle_scale >= 0) == (o.margin_fraction >= 0))
    throw UsageError("--loop closed: expected exactly one of --spindle-scale and --margin-fraction, found " +
                     std::string(scale_given ? "both" : "neither"));
  if (o.margin_fraction >= 1) throw UsageError("--margin-fraction: expected a fraction below 1, found " + grid_number(o.margin_fraction));
  if (o.tendon_organs != "on" && o.tendon_organs != "off") throw UsageError("--tendon-organs: expected on or off, found '" + o.tendon_organs + "'");
  LoopSpec spec;
  spec.closed = true;
  if (o.spindle_scale >= 0) spec.spindle_scale = o.spindle_scale;
  if (o.margin_fraction >= 0) spec.margin_fraction = o.margin_fraction;
  spec.tendon_organ_scale = o.tendon_organs == "on" ? 1.0 : 0.0;
  try {
    return close_loop(model, spec, model_path, setting);
  } catch (const InputError& e) {
    throw UsageError((o.spindle_scale >= 0 ? "--spindle-scale: expected " : "--margin-fraction: expected ") + e.expected() + ", found " + e.found());
  }
}

}  // namespace

Command add_response(CLI::App& app) {
  struct Opts {
    std::string model, band, submodel = "full", format = "json", out;
    std::vector<double> freqs;
    LoopOptions loop;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("response", "Frequency response G(jw) of a limb model or one of its submodels:\n"
                                                 "magnitude (output units per input unit) and phase (deg, unwrapped).");
  sub->add_option("--model", o->model, "Limb-model JSON file (problems/models/*.json)")->required();
  sub->add_option("--freq", o->freqs, "A frequency (Hz), at most 1e6; repeat for several")
      ->check(non_negative_number("a frequency of at least 0 Hz"));
  sub->add_option("--band", o->band, "A frequency grid LO:HI:STEP in Hz (default 4:12:0.5 when no --freq)");
  sub->add_option("--submodel", o->submodel,
                  "full (activity->displacement, 7x15), excitation (activity->force, 15x15 diagonal),\n"
                  "geometry (force->torque, M), impedance (torque->displacement, 7x7),\n"
                  "force (force->displacement), loop (the reflex loop transfer L, 7x7),\n"
                  "sensitivity ((I + L)^-1, 7x7); in closed loop full, excitation, impedance and force are the closed loop's")->capture_default_str();
  sub->add_option("--format", o->format, "json or csv")->capture_default_str();
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  add_loop_options(sub, o->loop);
  return {sub, [o]() {
            check_format(o->format, {"json", "csv"});
            const Submodel submodel =
                named_value("--submodel", "one of full, excitation, geometry, impedance, force, loop, sensitivity", o->submodel, parse_submodel);
            for (double f : o->freqs)
              if (f > defaults::max_frequency_hz)
                throw UsageError("--freq: expected a frequency of at most " + defaults::max_frequency_text() + ", found " +
                                 grid_number(f));
            LoopSetting loop;
            const LimbModel model = with_loop_options(load_model(o->model), o->loop, o->model, loop);
            if ((submodel == Submodel::loop || submodel == Submodel::sensitivity) && !model.feedback)
              throw UsageError("--submodel: expected a model with a feedback block for " + o->submodel + ", found none in " + o->model);
            std::vector<double> freqs = o->freqs;
            if (!o->band.empty()) {
              const auto grid = parse_band(o->band);
              freqs.insert(freqs.end(), grid.begin(), grid.end());
            }
            if (freqs.empty())
              freqs = frequency_grid(defaults::tremor_band_low_hz, defaults::tremor_band_high_hz, defaults::coarse_band_step_hz);
            const FrequencySweep s = interpret_value([&] { return sweep(model, freqs, submodel); });
            emit(o->out, o->format == "json" ? response_json(model, s) : response_csv(model, s));
            return 0;
          }};
}

Command add_modes(CLI::App& app) {
  struct Opts { std::string model, format = "text", out; double max_hz = 30.0; LoopOptions loop; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("modes", "Natural frequencies and damping ratios of the impedance block, and the\n"
                                              "frequency of the magnitude peak of each of the DOF x muscle pairs.");
  sub->add_option("--model", o->model, "Limb-model JSON file")->required();
  sub->add_option("--format", o->format, "text or json")->capture_default_str();
  sub->add_option("--max-freq", o->max_hz, "Upper end of the resonance search (Hz), searched every 0.02 Hz (so at most 2000 Hz)")
      ->capture_default_str()
      ->check(positive_number("a positive frequency (Hz)"));
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  add_loop_options(sub, o->loop);
  return {sub, [o]() {
            check_format(o->format, {"text", "json"});
            ResonanceOptions ro;
            ro.max_frequency_hz = o->max_hz;
            try {
              (void)frequency_grid(0.0, ro.max_frequency_hz, ro.grid_step_hz);
            } catch (const GridError& e) {
              throw UsageError("--max-freq: expected " + e.expected() + " (a search every " + grid_number(ro.grid_step_hz) + " Hz), found " +
                               e.found());
            }
            LoopSetting loop;
            const LimbModel model = with_loop_options(load_model(o->model), o->loop, o->model, loop);
            const ImpedanceModes modes = impedance_modes(model);
            const Eigen::MatrixXd res = resonance_frequencies(model, Submodel::full, ro);
            std::optional<ClosedLoopModes> closed;
            if (loop.closed) closed = ClosedLoopModes{loop.spindle_scale, loop.tendon_organ_scale, loop.margin, nyquist_count(model)};
            emit(o->out, o->format == "json" ? modes_json(model, modes, res, closed) : modes_text(model, modes, res, closed));
            return 0;
          }};
}

Command add_impulse(CLI::App& app) {
  struct Opts { std::string model, format = "json", out; double dt = 1e-3, duration = 0; LoopOptions loop; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("impulse", "Impulse responses of every DOF to each muscle, and their 2% settling times\n"
                                                "(the time after which |y| stays below 2% of its peak).");
  sub->add_option("--model", o->model, "Limb-model JSON file")->required();
  sub->add_option("--format", o->format, "json (settling times) or csv (the responses, one column per pair)")->capture_default_str();
  auto* dt = sub->add_option("--dt", o->dt, "Sampling step (s)")->capture_default_str()->check(positive_number("a positive time step (s)"));
  auto* duration = sub->add_option("--duration", o->duration, "Record length (s); 0 chooses one from the slowest pole; at most 1000000 samples")
                       ->capture_default_str()
                       ->check(non_negative_number("a non-negative duration (s)"));
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  add_loop_options(sub, o->loop);
  return {sub, [o, dt, duration]() {
            check_format(o->format, {"json", "csv"});
            LoopSetting loop;
            const LimbModel model = with_loop_options(load_model(o->model), o->loop, o->model, loop);
            ImpulseOptions io;
            io.dt_s = o->dt;
            io.duration_s = o->duration;
            check_record(impulse_duration_s(model, io), io.dt_s, *dt, *duration);
            const ImpulseResponses imp = impulse_responses(model, io);
            emit(o->out, o->format == "json" ? impulse_json(model, imp) : impulse_csv(model, imp));
            return 0;
          }};
}

Command add_simulate(CLI::App& app) {
  struct Opts {
    std::string model, out, input = "triangle";
    std::vector<std::string> muscles;
    double freq = 5.0, width = 0.110, duration = 3.0, dt = 1e-3, amplitude = 1.0;
    LoopOptions loop;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("simulate", "Time-domain response from rest to a tremorogenic pulse train in one or more muscles:\n"
                                                 "activity, force, torque and displacement as CSV (exact first-order-hold discretisation).");
  sub->add_option("--model", o->model, "Limb-model JSON file")->required();
  sub->add_option("--muscle", o->muscles, "Muscle driven (repeat for several; 'all' for every muscle)")->required();
  sub->add_option("--input", o->input, "triangle, rectangle, squared_sine, double_squared_sine or sine")->capture_default_str();
  sub->add_option("--freq", o->freq, "Pulse (tremor) frequency (Hz), below half the sampling rate 1/dt")
      ->capture_default_str()
      ->check(positive_number("a positive frequency (Hz)"));
  sub->add_option("--width", o->width, "Pulse width for triangle and rectangle (s)")
      ->capture_default_str()
      ->check(positive_number("a positive pulse width (s)"));
  sub->add_option("--amplitude", o->amplitude, "Peak activity (a.u.)")->capture_default_str()->check(finite_number("a finite amplitude"));
  auto* duration = sub->add_option("--duration", o->duration, "Simulated time (s); at most 1000000 samples of --dt")
                       ->capture_default_str()
                       ->check(positive_number("a positive duration (s)"));
  auto* dt = sub->add_option("--dt", o->dt, "Time step (s)")->capture_default_str()->check(positive_number("a positive time step (s)"));
  sub->add_option("--out", o->out, "CSV output file (default: standard output)");
  add_loop_options(sub, o->loop);
  return {sub, [o, dt, duration]() {
            PulseTrain train;
            train.shape = named_value("--input", "one of triangle, rectangle, squared_sine, double_squared_sine, sine", o->input, parse_pulse_shape);
            train.frequency_hz = o->freq;
            train.width_s = o->width;
            train.amplitude = o->amplitude;
            if ((train.shape == PulseShape::triangle || train.shape == PulseShape::rectangle) && o->width > (1.0 / o->freq) * (1 + 1e-12))
              throw UsageError("--width: expected a pulse width within one period of --freq (" + grid_number(1.0 / o->freq) + " s), found " +
                               grid_number(o->width));
            check_record(o->duration, o->dt, *dt, *duration);
            if (o->freq >= 0.5 / o->dt)
              throw UsageError("--freq: expected a frequency below half the sampling rate of --dt (" + grid_number(0.5 / o->dt) +
                               " Hz), found " + grid_number(o->freq));
            interpret_value([&] { train.check(); });
            LoopSetting loop;
            const LimbModel model = with_loop_options(load_model(o->model), o->loop, o->model, loop);
            for (const auto& name : o->muscles) {
              const auto names = model.muscle_names();
              if (name != "all" && std::find(names.begin(), names.end(), name) == names.end()) {
                std::string list;
                for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
                throw UsageError("--muscle: expected a muscle name of the model (" + list + ") or all, found '" + name + "'");
              }
            }
            const auto steps = static_cast<Eigen::Index>(std::llround(o->duration / o->dt)) + 1;
            const Eigen::VectorXd a = sample(train, o->dt, steps);
            Eigen::MatrixXd activity = Eigen::MatrixXd::Zero(steps, model.muscle_count());
            for (const auto& name : o->muscles) {
              if (name == "all") activity.colwise() = a;
              else activity.col(model.muscle_index(name)) = a;
            }
            const Simulation sim = simulate(model, activity, o->dt);
            if (sim.closed_loop && !o->out.empty())
            {
              char line[128];
              std::snprintf(line, sizeof line, "simulate: closed reflex loop, delays rounded to the time step (largest rounding %.3f ms)\n",
                            1000 * sim.max_delay_rounding_s);
              std::cerr << line;
            }
            emit(o->out, simulation_csv(model, sim));
            return 0;
          }};
}

}  // namespace tremor::cli
