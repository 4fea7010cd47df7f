// Outputs of `tremor evaluate` and `tremor sweep`: the computation of an evaluation (baseline
// against the problem's interventions), its JSON, CSV and Markdown report, and the same for a
// sweep (where adding inertia, damping, stiffness or a hand mass helps and where it hurts).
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
//                     max_weakness_N | null}
//   dofs [names], report_frequencies_hz [..], hand_axes [names] (only with a hand Jacobian)
//   baseline {objective, objective_per_frequency [per objective frequency],
//             tremor_rad [dof][report frequency], tremor_band_mean_rad [dof],
//             hand_tremor_mm [axis][report frequency] and hand_tremor_band_mean_mm [axis]
//             (only with a hand Jacobian), constraints [{name, value, satisfied}]}
//   designs [ one entry for all interventions together ("all interventions"), then (when there
//             are several) one per intervention alone, the others at zero:
//     {label, interventions [labels], variables [{label, unit, value, lower, upper}],
//      objective_before, objective_after, reduction_percent (100 (1 - after/before)),
//      objective_per_frequency [per objective frequency],
//      tremor_before_rad / tremor_after_rad [dof][report frequency],
//      tremor_band_mean_before_rad / tremor_band_mean_after_rad [dof],
//      tremor_band_mean_reduction_percent [dof],
//      hand_tremor_after_mm [axis][report frequency], hand_tremor_band_mean_after_mm [axis]
//      (only with a hand Jacobian),
//      constraints [{name, value, satisfied}] (value <= 0 is satisfied), feasible (bool),
//      added_mass_kg, weakness_N,
//      postures [{label, objective_before, objective_after, reduction_percent}] and
//      robust {combine ("mean" | "worst"), objective_before, objective_after, reduction_percent}
//      (both only when the problem lists postures)} ]
//   The band mean is the mean over report_frequencies_hz.
//
// ---- sweep.json (format "tremor-sweep-result/1") -------------------------------------------
//   format, problem {name, description, file, model, model_file}, objective {as above}
//   kinds ["inertia", "damping", "stiffness"(, "hand_mass")]
//   units [per kind: "kg m^2", "N m s/rad", "N m/rad", "kg"]
//   dofs [names]: the measured DOF, and the DOF where inertia, damping, stiffness are added
//   where [kind][dof_where_added]: DOF names, or ["hand"] for the hand mass
//   own_diagonal [kind][dof_where_added]: the DOF's own I, D or K (the reference mass for the
//     hand mass), in the kind's unit; amounts = scales x own_diagonal
//   scales [..], amounts [kind][dof_where_added][scale] in the kind's unit
//   frequencies_hz [..]
//   baseline_tremor_rad [frequency][dof_measured], baseline_objective
//   tremor_ratio [kind][dof_where_added][scale][frequency][dof_measured]: tremor with / without
//   objective_ratio [kind][dof_where_added][scale]: objective with / without
//   band_ratio [kind][dof_where_added][scale][dof_measured]: band-mean tremor with / without
//     (mean over frequencies_hz of the tremor, then the ratio)
//   weighted_dofs [names], weighted_dof_weights [per DOF]: the objective's DOF weights (the
//     distal DOF FPS, WFE, WRUD when the objective measures the hand)
//   weighted_ratio [kind][dof_where_added][scale][frequency]: sum_r w_r T_r with / without, the
//     objective-relevant (distal) tremor at each frequency
//   increases [{kind, where, scale, amount, objective_ratio, weighted_ratio, frequency_hz}]: every
//     (kind, where, scale) cell whose weighted ratio exceeds 1 at some frequency, with its largest
//     weighted ratio and where it occurs, largest first; decreases [same keys]: every cell whose
//     weighted ratio falls below 1 at some frequency, with its smallest, smallest first
//     (1 +- 1e-9 counts as 1)
//   principles [{id (5 | 6), statement, holds, evidence}]: 5 holds when added inertia (or the
//     hand mass) raises the weighted tremor in some cell and lowers it in another cell of the same
//     kind; 6 the same for stiffness or damping; evidence counts the cells and names the extremes
//
// ---- CSV files -----------------------------------------------------------------------------
//   evaluate: tremor.csv (design, dof, frequency_hz, tremor_before_mrad, tremor_after_mrad, ratio),
//     tremor_band_mean.csv (dof, baseline, design_1, ...; mrad), tremor_spectrum.csv (frequency_hz,
//     baseline_<DOF>..., design_<i>_<DOF>...; mrad), objective_per_frequency.csv
//     (frequency_hz, baseline, design_1, ...), constraints.csv (design, constraint, value, satisfied)
//   sweep: sweep_tremor_ratio.csv (kind, where, scale, amount, frequency_hz, dof_measured, ratio),
//     sweep_objective_ratio.csv (kind, where, scale, amount, objective_ratio), and one matrix per
//     heatmap (first row the column names, first column the row names): heat_band_<kind>_s<i>.csv
//     (where x measured), heat_weighted_<kind>_s<i>.csv (where x frequency), heat_objective.csv
//     (where x kind and scale), and for the hand mass heat_band_hand_mass.csv,
//     heat_weighted_hand_mass.csv (scale x measured / frequency)
#pragma once

#include "tremor/interventions/sweep.hpp"
#include "tremor/io/intervention_problem.hpp"
#include "tremor/report/files.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace tremor {

struct ConstraintCheck {
  std::string name;
  double value = 0;  ///< c(x): satisfied when <= 0
  bool satisfied = true;
};

struct PostureOutcome {
  std::string label;
  double objective_before = 0, objective_after = 0;
};

/// One design (a subset of the problem's interventions at their values) against the baseline.
struct DesignAssessment {
  std::string label;                       ///< "all interventions", or the intervention's label
  std::vector<std::string> interventions;  ///< labels of the interventions switched on
  std::vector<DesignVariable> variables;   ///< every variable of the problem's design
  std::vector<std::string> variable_labels;
  Eigen::VectorXd x;                        ///< the design vector (zeros for the ones off)
  double objective = 0;                     ///< J(x)
  Eigen::VectorXd objective_per_frequency;  ///< J(w) at the objective's frequencies
  Eigen::MatrixXd tremor;                   ///< dof x report frequency (rad)
  Eigen::MatrixXd hand_tremor_mm;           ///< 3 x report frequency, or empty
  std::vector<ConstraintCheck> constraints;
  bool feasible = true;
  double added_mass_kg = 0, weakness_n = 0;
  std::vector<PostureOutcome> postures;     ///< the problem's postures (empty when none)
  double robust_before = 0, robust_after = 0;  ///< postures combined (mean or worst)
};

struct EvaluationResult {
  std::string problem_name, problem_description, problem_path, model_name, model_path;
  TremorObjectiveSpec objective;  ///< resolved
  ConstraintSpec constraint_spec;
  std::vector<std::string> dofs, muscles;
  std::vector<double> report_frequencies_hz;
  double baseline_objective = 0;
  Eigen::VectorXd baseline_objective_per_frequency;
  Eigen::MatrixXd baseline_tremor;         ///< dof x report frequency (rad)
  Eigen::MatrixXd baseline_hand_tremor_mm;  ///< 3 x report frequency, or empty
  std::vector<ConstraintCheck> baseline_constraints;
  std::vector<DesignAssessment> designs;
  bool robust = false;
  PostureCombination combine = PostureCombination::mean;
};

/// Evaluates the problem's interventions (all together, then each alone when there are several)
/// against the unmodified model. Throws DesignError when a design cannot be applied or makes the
/// model unphysical, and std::invalid_argument when the problem has no interventions.
EvaluationResult evaluate_problem(const InterventionProblem& problem);

std::string evaluation_json(const EvaluationResult& result);
/// tremor.csv: design, dof, frequency_hz, tremor_before_mrad, tremor_after_mrad, ratio.
std::string evaluation_tremor_csv(const EvaluationResult& result);

struct InterventionReportOptions {
  bool plots = true;  ///< draw figures with gnuplot (SVG and PNG)
  std::string gnuplot = "gnuplot";
};

/// Writes evaluation.json, the CSVs, the figures and report.md into `folder`.
void write_evaluation_report(const EvaluationResult& result, const ResultsFolder& folder,
                             const InterventionReportOptions& options);

/// Derived quantities of a sweep that the JSON and the report share.
struct SweepSummary {
  std::vector<std::string> weighted_dofs;
  Eigen::VectorXd weighted_dof_weights;  ///< per DOF
  /// [kind][where][scale][frequency]: the weighted (objective-relevant) tremor ratio.
  std::vector<std::vector<std::vector<std::vector<double>>>> weighted_ratio;
  /// [kind][where][scale][dof_measured]: band-mean tremor with / without.
  std::vector<std::vector<std::vector<std::vector<double>>>> band_ratio;
};

/// The weights of the DOF behind the objective: the objective's own DOF weights, or the distal
/// DOF (FPS, WFE, WRUD; all DOF if the model has none of them) for a hand objective.
SweepSummary summarise_sweep(const SweepResult& sweep, const TremorObjectiveSpec& objective);

std::string sweep_json(const SweepResult& sweep, const InterventionProblem& problem);

/// Writes sweep.json, the CSVs, the heatmaps and report.md into `folder`.
void write_sweep_report(const SweepResult& sweep, const InterventionProblem& problem, const ResultsFolder& folder,
                        const InterventionReportOptions& options);

}  // namespace tremor
