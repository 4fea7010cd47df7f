// Subcommands over the transfer-matrix core: response, modes, impulse, simulate.
#include "cli_common.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/report/core_outputs.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/time_domain.hpp"
#include "tremor/response/input_signals.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace

Command add_response(CLI::App& app) {
  struct Opts {
    std::string model, band, submodel = "full", format = "json", out;
    std::vector<double> freqs;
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
                  "force (force->displacement)")->capture_default_str();
  sub->add_option("--format", o->format, "json or csv")->capture_default_str();
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  return {sub, [o]() {
            check_format(o->format, {"json", "csv"});
            const Submodel submodel = named_value("--submodel", "one of full, excitation, geometry, impedance, force", o->submodel, parse_submodel);
            for (double f : o->freqs)
              if (f > defaults::max_frequency_hz)
                throw UsageError("--freq: expected a frequency of at most " + defaults::max_frequency_text() + ", found " +
                                 grid_number(f));
            const LimbModel model = load_model(o->model);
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
  struct Opts { std::string model, format = "text", out; double max_hz = 30.0; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("modes", "Natural frequencies and damping ratios of the impedance block, and the\n"
                                              "frequency of the magnitude peak of each of the DOF x muscle pairs.");
  sub->add_option("--model", o->model, "Limb-model JSON file")->required();
  sub->add_option("--format", o->format, "text or json")->capture_default_str();
  sub->add_option("--max-freq", o->max_hz, "Upper end of the resonance search (Hz), searched every 0.02 Hz (so at most 2000 Hz)")
      ->capture_default_str()
      ->check(positive_number("a positive frequency (Hz)"));
  sub->add_option("--out", o->out, "Output file (default: standard output)");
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
            const LimbModel model = load_model(o->model);
            const ImpedanceModes modes = impedance_modes(model);
            const Eigen::MatrixXd res = resonance_frequencies(model, Submodel::full, ro);
            emit(o->out, o->format == "json" ? modes_json(model, modes, res) : modes_text(model, modes, res));
            return 0;
          }};
}

Command add_impulse(CLI::App& app) {
  struct Opts { std::string model, format = "json", out; double dt = 1e-3, duration = 0; };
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
  return {sub, [o, dt, duration]() {
            check_format(o->format, {"json", "csv"});
            const LimbModel model = load_model(o->model);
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
            const LimbModel model = load_model(o->model);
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
            emit(o->out, simulation_csv(model, sim));
            return 0;
          }};
}

}  // namespace tremor::cli
