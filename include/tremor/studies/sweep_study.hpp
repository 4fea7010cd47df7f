// Where does adding inertia, damping, stiffness or a hand mass help, and where does it hurt?
// The sweep behind principles 5 and 6: each kind added at each DOF in amounts proportional to
// that DOF's own diagonal value, tremor with it over tremor without, per DOF and frequency.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/problem/intervention_problem.hpp"
#include "tremor/studies/closed_loop.hpp"
#include "tremor/studies/principles.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>

#include <string>
#include <vector>

namespace tremor {

struct SweepResult {
  std::vector<std::string> kinds;                   ///< "inertia", "damping", "stiffness"[, "hand_mass"]
  std::vector<std::string> dofs;                    ///< DOF names (the measured DOF)
  std::vector<std::vector<std::string>> where;      ///< [kind]: DOF names, or {"hand"}
  std::vector<double> scales;
  std::vector<double> frequencies_hz;
  std::vector<std::vector<std::vector<double>>> amounts;  ///< [kind][where][scale] in the kind's unit
  /// [kind][where][scale][frequency][dof_measured]: tremor with / tremor without.
  std::vector<std::vector<std::vector<std::vector<std::vector<double>>>>> tremor_ratio;
  std::vector<std::vector<std::vector<double>>> objective_ratio;  ///< [kind][where][scale]
  Eigen::MatrixXd baseline_tremor;  ///< dof x frequency (rad)
  double baseline_objective = 0;
};

SweepResult run_sweep(const LimbModel& model, const TremorObjectiveSpec& objective, const SweepSpec& spec);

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
/// DOF (defaults::distal_dof_weights) for a hand objective.
SweepSummary summarise_sweep(const SweepResult& sweep, const TremorObjectiveSpec& objective);

/// Ratios within this distance of 1 count as "no change" (rounding, not an effect).
constexpr double sweep_ratio_tolerance = 1e-9;

/// One (kind, where, scale) cell of the sweep at the frequency of its extreme weighted ratio.
struct SweepCell {
  std::size_t kind = 0, where = 0, scale = 0, frequency = 0;
  double objective_ratio = 1, weighted_ratio = 1;
};

/// The extreme weighted ratio of each (kind, where, scale) cell, above 1 + sweep_ratio_tolerance
/// (increases, largest first) or below 1 - sweep_ratio_tolerance (decreases, smallest first).
std::vector<SweepCell> extreme_cells(const SweepResult& sweep, const SweepSummary& summary, bool increases);

/// The evidence of principle 5 or 6 for one kind of addition.
struct SweepKindEvidence {
  std::string kind;               ///< "inertia", "hand_mass", "stiffness" or "damping"
  std::size_t cells = 0;          ///< (where, scale) cells of this kind
  std::size_t raising = 0, lowering = 0;  ///< cells raising / lowering the weighted tremor somewhere
  std::optional<SweepCell> most_raising, most_lowering;
};

/// Principle 5 (inertia, hand mass) or 6 (stiffness, damping): it holds when some cell of one of
/// its kinds raises the weighted tremor and another of the same kind lowers it.
struct SweepPrinciple {
  PrincipleCheck check;
  std::vector<SweepKindEvidence> kinds;  ///< the kinds present in the sweep, in order
};

/// The sweep with everything its reports print: the raw ratios, their summary, the increasing and
/// decreasing cells, and principles 5 and 6.
struct SweepStudy {
  SweepResult sweep;
  SweepSummary summary;
  std::vector<SweepCell> increases, decreases;
  std::vector<SweepPrinciple> principles;  ///< 5, then 6
  /// [kind][where]: the DOF's own diagonal I, D or K, or the reference mass for the hand mass.
  std::vector<std::vector<double>> own_diagonal;
  LoopSetting loop;  ///< open unless the problem closes the reflex loop
};

/// How many tremor ratios the problem's sweep computes, counted in floating point before anything
/// is sized: additions (3 kinds x DOF, and the hand mass) x scales x frequencies x measured DOF.
/// A sweep of more than defaults::max_sweep_ratios is refused by every front end, naming the
/// problem's /sweep (or the option that changed it) with expected() and found().
struct SweepSize {
  double additions = 0, scales = 0, frequencies = 0, dofs = 0;
  double ratios() const { return additions * scales * frequencies * dofs; }
  bool too_large() const;
  std::string expected() const;
  std::string found() const;
};
SweepSize sweep_size(const InterventionProblem& problem);

/// Runs the problem's sweep on its model and objective and derives everything above.
SweepStudy run_sweep_study(const InterventionProblem& problem);
/// The summary, cells, principles and own diagonals of an existing sweep (the part of
/// run_sweep_study after run_sweep).
SweepStudy study_of_sweep(SweepResult sweep, const InterventionProblem& problem);

}  // namespace tremor
