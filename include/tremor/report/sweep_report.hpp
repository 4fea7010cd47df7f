// Outputs of `tremor sweep`: sweep.json, the CSVs, the heatmaps and report.md of a sweep study
// (studies/sweep_study.hpp): where adding inertia, damping, stiffness or a hand mass helps and
// where it hurts.
//
// Units everywhere: tremor at a DOF in rad (mrad in reports and CSV columns that say so),
// hand tremor in mm, frequencies in Hz, objective in the objective's units (rad for DOF outputs,
// mm for hand outputs), ratios dimensionless (with / without). Non-finite numbers are null.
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
//   sweep: sweep_tremor_ratio.csv (kind, where, scale, amount, frequency_hz, dof_measured, ratio),
//     sweep_objective_ratio.csv (kind, where, scale, amount, objective_ratio), and one matrix per
//     heatmap (first row the column names, first column the row names): heat_band_<kind>_s<i>.csv
//     (where x measured), heat_weighted_<kind>_s<i>.csv (where x frequency), heat_objective.csv
//     (where x kind and scale), and for the hand mass heat_band_hand_mass.csv,
//     heat_weighted_hand_mass.csv (scale x measured / frequency)
#pragma once

#include "tremor/problem/intervention_problem.hpp"
#include "tremor/report/files.hpp"
#include "tremor/report/report_options.hpp"
#include "tremor/studies/sweep_study.hpp"

#include <string>

namespace tremor {

std::string sweep_json(const SweepStudy& study, const InterventionProblem& problem);

/// Writes sweep.json, the CSVs, the heatmaps and report.md into `folder`.
void write_sweep_report(const SweepStudy& study, const InterventionProblem& problem, const ResultsFolder& folder,
                        const InterventionReportOptions& options);

}  // namespace tremor
