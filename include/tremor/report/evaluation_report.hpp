// Outputs of `tremor evaluate`: evaluation.json, the CSVs, the figures and report.md of an
// evaluation study (studies/evaluation_study.hpp).
//
// Units everywhere: tremor at a DOF in rad (mrad in reports and CSV columns that say so),
// hand tremor in mm, frequencies in Hz, objective in the objective's units (rad for DOF outputs,
// mm for hand outputs), ratios dimensionless (with / without). Non-finite numbers are null.
//
// ---- evaluation.json (format "tremor-evaluation-result/1") ---------------------------------
//   format, problem {name, description, file, model, model_file}
//   objective {phases ("sum" | "rms" | "given"), hand_output (bool), outputs [names],
//              output_weights [per output], aggregation, frequencies_hz [..], frequency_weights,
//              smooth_max_power, muscles [names], input_amplitude [per muscle], and
//              input_phase_rad [per muscle] for given phases}
//   constraints_spec {voluntary: {frequencies_hz, max_loss} | null, max_added_mass_kg | null,
//                     max_weakness_N | null, tolerance (the feasibility tolerance)}
//   dofs [names], report_frequencies_hz [..]
//   baseline {objective, objective_per_frequency [per objective frequency],
//             tremor_rad [dof][report frequency], tremor_band_mean_rad [dof],
//             hand_tremor_mm [report frequency] and hand_tremor_band_mean_mm (a number: the
//             hand's displacement amplitude, frame-independent)
//             (only with a hand Jacobian), constraints [{name, value, state, satisfied}]}
//   designs [ one entry for all interventions together ("all interventions"), then (when there
//             are several) one per intervention alone, the others at zero:
//     {label, interventions [labels], variables [{label, unit, value, lower, upper}],
//      objective_before, objective_after, reduction_percent (100 (1 - after/before)),
//      objective_per_frequency [per objective frequency],
//      tremor_before_rad / tremor_after_rad [dof][report frequency],
//      tremor_band_mean_before_rad / tremor_band_mean_after_rad [dof],
//      tremor_band_mean_reduction_percent [dof],
//      hand_tremor_after_mm [report frequency], hand_tremor_band_mean_after_mm (a number)
//      (only with a hand Jacobian),
//      constraints [{name, value, state ("satisfied" | "active" | "violated" against the
//      problem's tolerance, constraints_spec.tolerance), satisfied (true unless violated)}], feasible (bool),
//      added_mass_kg, weakness_N,
//      postures [{label, objective_before, objective_after, reduction_percent}] and
//      robust {combine ("mean" | "worst"), objective_before, objective_after, reduction_percent}
//      (both only when the problem lists postures)} ]
//   The band mean is the mean over report_frequencies_hz.
//
// ---- CSV files -----------------------------------------------------------------------------
//   evaluate: tremor.csv (design, dof, frequency_hz, tremor_before_mrad, tremor_after_mrad, ratio),
//     tremor_band_mean.csv (dof, baseline, design_1, ...; mrad), tremor_spectrum.csv (frequency_hz,
//     baseline_<DOF>..., design_<i>_<DOF>...; mrad), objective_per_frequency.csv
//     (frequency_hz, baseline, design_1, ...), constraints.csv (design, constraint, value, satisfied, state)
#pragma once

#include "tremor/report/files.hpp"
#include "tremor/report/report_options.hpp"
#include "tremor/studies/evaluation_study.hpp"

#include <string>

namespace tremor {

std::string evaluation_json(const EvaluationResult& result);
/// tremor.csv: design, dof, frequency_hz, tremor_before_mrad, tremor_after_mrad, ratio.
std::string evaluation_tremor_csv(const EvaluationResult& result);

/// Writes evaluation.json, the CSVs, the figures and report.md into `folder`.
void write_evaluation_report(const EvaluationResult& result, const ResultsFolder& folder,
                             const InterventionReportOptions& options);

}  // namespace tremor
