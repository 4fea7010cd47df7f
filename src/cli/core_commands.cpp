// Subcommands over the transfer-matrix core: response, modes, impulse, simulate.
#include "cli_common.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/report/core_outputs.hpp"
#include "tremor/response/input_signals.hpp"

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
  sub->add_option("--freq", o->freqs, "A frequency (Hz); repeat for several")->check(CLI::NonNegativeNumber);
  sub->add_option("--band", o->band, "A frequency grid LO:HI:STEP in Hz (default 4:12:0.5 when no --freq)");
  sub->add_option("--submodel", o->submodel,
                  "full (activity->displacement, 7x15), excitation (activity->force, 15x15 diagonal),\n"
                  "geometry (force->torque, M), impedance (torque->displacement, 7x7),\n"
                  "force (force->displacement)")->capture_default_str();
  sub->add_option("--format", o->format, "json or csv")->capture_default_str();
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  return {sub, [o]() {
            check_format(o->format, {"json", "csv"});
            const Submodel submodel = interpret_value([&] { return parse_submodel(o->submodel); });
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
  sub->add_option("--max-freq", o->max_hz, "Upper end of the resonance search (Hz)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  return {sub, [o]() {
            check_format(o->format, {"text", "json"});
            const LimbModel model = load_model(o->model);
            const ImpedanceModes modes = impedance_modes(model);
            ResonanceOptions ro;
            ro.max_frequency_hz = o->max_hz;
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
  sub->add_option("--dt", o->dt, "Sampling step (s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--duration", o->duration, "Record length (s); 0 chooses one from the slowest pole")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--out", o->out, "Output file (default: standard output)");
  return {sub, [o]() {
            check_format(o->format, {"json", "csv"});
            const LimbModel model = load_model(o->model);
            ImpulseOptions io;
            io.dt_s = o->dt;
            io.duration_s = o->duration;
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
  sub->add_option("--freq", o->freq, "Pulse (tremor) frequency (Hz)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--width", o->width, "Pulse width for triangle and rectangle (s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--amplitude", o->amplitude, "Peak activity (a.u.)")->capture_default_str();
  sub->add_option("--duration", o->duration, "Simulated time (s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--dt", o->dt, "Time step (s)")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--out", o->out, "CSV output file (default: standard output)");
  return {sub, [o]() {
            const LimbModel model = load_model(o->model);
            PulseTrain train;
            train.shape = interpret_value([&] { return parse_pulse_shape(o->input); });
            train.frequency_hz = o->freq;
            train.width_s = o->width;
            train.amplitude = o->amplitude;
            interpret_value([&] { train.check(); });
            const auto steps = static_cast<Eigen::Index>(std::llround(o->duration / o->dt)) + 1;
            const Eigen::VectorXd a = sample(train, o->dt, steps);
            Eigen::MatrixXd activity = Eigen::MatrixXd::Zero(steps, model.muscle_count());
            for (const auto& name : o->muscles) {
              if (name == "all") activity.colwise() = a;
              else activity.col(interpret_value([&] { return model.muscle_index(name); })) = a;
            }
            const Simulation sim = simulate(model, activity, o->dt);
            emit(o->out, simulation_csv(model, sim));
            return 0;
          }};
}

}  // namespace tremor::cli
