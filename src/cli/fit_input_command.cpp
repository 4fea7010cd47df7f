// `tremor fit-input`: the tremorogenic input inferred from a patient's measured tremor.
#include "cli_common.hpp"

#include "tremor/io/measurement.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/report/fit_report.hpp"
#include "tremor/studies/fit_input_study.hpp"

#include <chrono>
#include <iostream>
#include <memory>

namespace tremor::cli {

Command add_fit_input(CLI::App& app) {
  struct Opts {
    std::string measurement, model, out, phases;
    double tolerance_deg = -1, regularisation = 0.01, segment_s = 4.0, half_width_hz = 1.0;
    bool force = false, quiet = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "fit-input",
      "Estimate the tremorogenic inputs a_k >= 0 (in %MVC) that reproduce a patient's measured tremor per DOF.\n"
      "The measurement is a JSON file (format tremor-measurement/1: frequency_hz, dofs {NAME: {amplitude_deg, phase_deg}},\n"
      "phases sum | rms | given, tolerance_deg, input_phases_deg, or time_series naming a CSV) or a CSV time series (time_s, then\n"
      "one column per DOF named as in the model, angles in degrees), whose tremor peak (4-12 Hz) and band amplitudes are found by\n"
      "Welch's method. Fits: sum, non-negative least squares on |G|; rms, on |G|^2 against the squared amplitudes; given, a complex fit\n"
      "with an unknown common rotation. Reported: the fit and its residual per DOF, a regularised estimate (toward the uniform input,\n"
      "lambda stated), and each muscle's range over every input within the band (largest residual + tolerance; two linear programs\n"
      "per muscle): pinned or not determined by the data.\n"
      "Writes report.md, fit_input.json, muscles.csv, dofs.csv (and spectrum.csv for a time series).\n"
      "Exit codes: 0 written; 2 bad measurement, model or option (file, JSON pointer or CSV line, expected, found); 1 failed run (for\n"
      "example the results folder exists without --force).");
  sub->add_option("measurement", o->measurement, "Measurement: JSON (tremor-measurement/1) or CSV time series")->required();
  sub->add_option("--model", o->model, "Limb-model file (problems/models/*.json); its loop as the file says")->required();
  sub->add_option("--out", o->out, "Results folder to create (default results/fit_<measurement name>); written whole or not at all");
  sub->add_flag("--force", o->force, "Replace the results folder if it exists (only once the new one is complete)");
  sub->add_flag("--quiet", o->quiet, "No progress lines on stderr");
  sub->add_option("--phases", o->phases, "Phase assumption replacing the measurement's: sum, rms or given");
  sub->add_option("--tolerance", o->tolerance_deg, "Measurement tolerance (deg) replacing the measurement's (default 2% of the largest amplitude)")
      ->check(non_negative_number("a non-negative tolerance (deg)"));
  sub->add_option("--regularisation", o->regularisation, "Weight of the pull toward the uniform input, relative to the mean squared column norm")
      ->capture_default_str()
      ->check(non_negative_number("a non-negative weight"));
  sub->add_option("--segment", o->segment_s, "Time series: Welch segment length (s), clipped to the record")
      ->capture_default_str()
      ->check(positive_number("a positive segment length (s)"));
  sub->add_option("--band-half-width", o->half_width_hz, "Time series: half width (Hz) of the band about the peak whose power gives the amplitude")
      ->capture_default_str()
      ->check(positive_number("a positive half width (Hz)"));
  return {sub, [o]() {
            const auto start = std::chrono::steady_clock::now();
            auto say = [&](const std::string& line) {
              if (!o->quiet) progress("fit-input: " + line);
            };
            FitInputOptions fo;
            if (!o->phases.empty())
              fo.phases = interpret_value([&] {
                try {
                  return parse_phase_assumption(o->phases);
                } catch (const std::invalid_argument&) {
                  throw std::invalid_argument("--phases: expected sum, rms or given, found '" + o->phases + "'");
                }
              });
            if (o->tolerance_deg >= 0) fo.tolerance_rad = o->tolerance_deg * 3.14159265358979323846 / 180.0;
            fo.regularisation = o->regularisation;
            fo.segment_s = o->segment_s;
            fo.band_half_width_hz = o->half_width_hz;
            say("reading " + o->model);
            const LimbModel model = load_model(o->model);
            say("reading " + o->measurement);
            const TremorMeasurement measurement = load_measurement(o->measurement, model.dof_names, model.muscle_names());
            const std::string out = o->out.empty() ? "results/fit_" + measurement.name : o->out;
            std::vector<std::filesystem::path> inputs{o->model};
            for (const auto& f : measurement.input_files) inputs.emplace_back(f);
            ResultsFolder folder(out, o->force, inputs);
            say("fitting " + std::to_string(model.muscle_count()) + " inputs");
            const FitInputResult result = fit_input(model, o->model, measurement, fo);
            write_fit_input_report(result, folder);
            folder.commit();
            if (!o->quiet) {
              int pinned = 0;
              for (const auto& m : result.muscles) pinned += m.pinned ? 1 : 0;
              std::cerr << "\nfit-input: " << to_string(result.phases) << " fit at " << result.frequency_hz << " Hz, largest residual "
                        << result.max_residual_rad * 180.0 / 3.14159265358979323846 << " deg, " << pinned << " of " << result.muscles.size()
                        << " muscles pinned; wrote " << folder.target().string() << " in " << seconds_since(start) << " s\n";
            }
            return 0;
          }};
}

}  // namespace tremor::cli
