// `tremor evaluate` and `tremor sweep`: an intervention problem file into a results folder.
#include "cli_common.hpp"

#include "tremor/io/intervention_problem.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/report/evaluation_report.hpp"
#include "tremor/report/sweep_report.hpp"
#include "tremor/studies/evaluation_study.hpp"
#include "tremor/studies/patient_input.hpp"
#include "tremor/studies/sweep_study.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

namespace tremor::cli {

namespace {

constexpr const char* intervention_problem_help =
    "Intervention problem JSON (format tremor-intervention-problem/1; problems/*.json)";

/// A design that cannot be applied or makes the model unphysical is a bad problem file.
[[noreturn]] void refuse(const std::string& path, const std::string& pointer, const std::string& expected, const DesignError& e) {
  throw InputError(path, pointer, expected, e.what());
}


}  // namespace

InterventionProblem load_problem_in_patient_units(const std::string& path) {
  InterventionProblem problem = load_intervention_problem(path);
  apply_patient_input(problem);  // objective/input/measurement (fitted), then objective/input/match (scaled)
  return problem;
}

Command add_evaluate(CLI::App& app) {
  auto o = std::make_shared<FolderOptions>();
  CLI::App* sub = app.add_subcommand(
      "evaluate",
      "Evaluate the interventions of a problem file against the unmodified model (the baseline).\n"
      "Designs: all interventions together, then (when there are several) each one alone. For each design:\n"
      "the objective before and after and its reduction (%), tremor at every DOF (and at the hand, when the\n"
      "model has a hand Jacobian) as the band mean and at each report frequency before and after, every\n"
      "constraint value c with its name and whether it is satisfied (c <= 0), the added mass (kg) and the\n"
      "weakness (sum of reduction x peak force, N), and the objective in each of the problem's postures.\n"
      "The problem file's keys used: model, objective {phases, input {distribution, unit (a.u. or percent_mvc),\n"
      "amplitude(s), phases_deg, match (the patient's measured tremor the input is scaled to)}, output, frequency},\n"
      "report_amplitude (peak or rms), constraints\n"
      "{voluntary {band_hz, max_loss}, max_added_mass_kg, max_weakness_N}, interventions [joint_impedance\n"
      "{dof, inertia, damping, stiffness} | point_mass {mass_kg, radius_of_gyration_m} | muscle_gain\n"
      "{muscle, reduction}; each amount a number or {value, lower, upper}], postures {models, combine},\n"
      "report_band_hz {low, high, step} (default 4-12 Hz every 0.25 Hz).\n"
      "Writes report.md, evaluation.json, tremor.csv, tremor_band_mean.csv, tremor_spectrum.csv,\n"
      "objective_per_frequency.csv, constraints.csv and figures (SVG, PNG, gnuplot scripts).\n"
      "Exit codes: 0 written; 2 bad problem file (unknown DOF or muscle, reversed bounds, negative amounts,\n"
      "a hand mass on a model without a hand Jacobian, no interventions, or a design that makes the model\n"
      "unphysical), with the file, the JSON pointer, what was expected and what was found; 1 failed run\n"
      "(for example gnuplot missing, or the results folder exists without --force).");
  add_folder_options(sub, *o, intervention_problem_help);
  return {sub, [o]() {
            const auto start = std::chrono::steady_clock::now();
            auto say = [&](const std::string& line) {
              if (!o->quiet) progress("evaluate: " + line);
            };
            say("reading " + o->problem);
            const InterventionProblem problem = load_problem_in_patient_units(o->problem);
            if (problem.design.interventions.empty())  // refused before the results folder is made
              throw InputError(problem.path, "/interventions", "an \"interventions\" list with at least one intervention to evaluate", "none");
            const std::string out = o->out.empty() ? "results/" + problem.name : o->out;
            const std::vector<std::string> inputs = files_read(problem);
            ResultsFolder folder(out, o->force, {inputs.begin(), inputs.end()});
            say("evaluating " + std::to_string(problem.design.interventions.size()) + " intervention(s) on " + problem.model.name);
            EvaluationResult result;
            try {
              result = evaluate_problem(problem);
            } catch (const DesignError& e) {
              refuse(problem.path, "/interventions", "interventions that keep the model physical", e);
            }
            say("writing the report");
            InterventionReportOptions ro;
            ro.plots = !o->no_plots;
            ro.gnuplot = o->gnuplot;
            write_evaluation_report(result, folder, ro);
            // The limb with its absorbers as extra DOF, for `tremor modes`, `impulse` and `simulate`.
            if (result.designed_model) folder.write("designed_model.json", model_to_json(*result.designed_model));
            folder.commit();
            if (!o->quiet) std::cerr << "\nevaluate: wrote " << folder.target().string() << " in " << seconds_since(start) << " s\n";
            return 0;
          }};
}

Command add_sweep(CLI::App& app) {
  struct Opts : FolderOptions {
    std::vector<double> scales;
    std::string band;
    bool no_hand_mass = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "Where does adding inertia, damping, stiffness or a hand mass increase tremor, and where does it\n"
      "decrease it (principles 5 and 6 of Corie & Charles 2019)? Each kind is added on its own at each DOF,\n"
      "in amounts of each of the sweep's scales times that DOF's own diagonal value of I, D or K (default\n"
      "0.25, 1 and 4), and a hand mass of the same multiples of a reference mass (default 0.5 kg) when the\n"
      "model has a hand Jacobian. Reported: the ratio of tremor with the addition to tremor without, per\n"
      "measured DOF and frequency across the band, and for the problem's objective. A ratio above 1 means\n"
      "the addition increases tremor (the wrong DOF), below 1 that it suppresses tremor.\n"
      "The problem file's keys used: model, objective {phases, input, output, frequency} (see `evaluate`),\n"
      "sweep {scales, reference_mass_kg, radius_of_gyration_m, band_hz {low, high, step} (default 4-12 Hz\n"
      "every 0.5 Hz), hand_mass (true/false)}; its interventions are not used.\n"
      "Writes report.md, sweep.json (kinds, dofs, scales, frequencies_hz, tremor_ratio\n"
      "[kind][dof_where_added][scale][frequency][dof_measured], objective_ratio [kind][dof_where_added][scale],\n"
      "and more), sweep_tremor_ratio.csv, sweep_objective_ratio.csv, one CSV matrix per heatmap, and\n"
      "heatmaps (SVG, PNG, gnuplot scripts) coloured on a log scale about 1: red worse, blue better.\n"
      "Exit codes: 0 written; 2 bad problem file or option (with the file, JSON pointer, expected and\n"
      "found); 1 failed run (for example gnuplot missing, or the results folder exists without --force).");
  add_folder_options(sub, *o, intervention_problem_help);
  sub->add_option("--scales", o->scales,
                  "Multiples of each DOF's own diagonal value (and of the reference mass) to add, replacing the\n"
                  "problem's sweep.scales; comma-separated, each positive (for example 0.25,1,4)")
      ->delimiter(',')
      ->check(positive_number("positive multiples of the own diagonal values (for example 0.25,1,4)"));
  sub->add_option("--band", o->band, "Frequencies LO:HI:STEP in Hz, replacing the problem's sweep.band_hz (for example 4:12:0.5)");
  sub->add_flag("--no-hand-mass", o->no_hand_mass, "Leave out the hand mass even when the model has a hand Jacobian");
  return {sub, [o]() {
            const auto start = std::chrono::steady_clock::now();
            auto say = [&](const std::string& line) {
              if (!o->quiet) progress("sweep: " + line);
            };
            for (double x : o->scales)
              if (!(x > 0 && std::isfinite(x)))
                throw UsageError("--scales: expected positive multiples of the own diagonal values (for example 0.25,1,4), found " +
                                 format_number(x));
            std::vector<double> band;
            if (!o->band.empty()) band = parse_band(o->band);
            say("reading " + o->problem);
            InterventionProblem problem = load_problem_in_patient_units(o->problem);
            if (!o->scales.empty()) problem.sweep.scales = o->scales;
            if (!band.empty()) problem.sweep.frequencies_hz = band;
            if (o->no_hand_mass) problem.sweep.include_hand_mass = false;
            // Refused before the folder is made or anything computed.
            if (const SweepSize size = sweep_size(problem); size.too_large()) {
              if (!o->scales.empty() || !o->band.empty())
                throw UsageError(std::string(o->scales.empty() ? "--band" : "--scales") + ": expected " + size.expected() + ", found " +
                                 size.found());
              throw InputError(problem.path, "/sweep", size.expected(), size.found());
            }
            const std::string out = o->out.empty() ? "results/" + problem.name : o->out;
            const std::vector<std::string> inputs = files_read(problem);
            ResultsFolder folder(out, o->force, {inputs.begin(), inputs.end()});
            say("adding inertia, damping and stiffness at each of " + std::to_string(problem.model.dof_count()) + " DOF" +
                (problem.sweep.include_hand_mass && problem.model.hand_jacobian ? ", and a hand mass" : ""));
            SweepStudy result;
            try {
              result = run_sweep_study(problem);
            } catch (const DesignError& e) {
              refuse(problem.path, "/sweep/scales", "scales whose additions keep the model physical", e);
            }
            say("writing the report");
            InterventionReportOptions ro;
            ro.plots = !o->no_plots;
            ro.gnuplot = o->gnuplot;
            write_sweep_report(result, problem, folder, ro);
            folder.commit();
            if (!o->quiet) std::cerr << "\nsweep: wrote " << folder.target().string() << " in " << seconds_since(start) << " s\n";
            return 0;
          }};
}

}  // namespace tremor::cli
