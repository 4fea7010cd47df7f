// Closing a problem's reflex loop, and judging a design in closed loop: the spindle scale resolved
// from the problem's "reflex" block, the margin of the model and of a design, and the refusal of
// a design that destabilises the loop.
#pragma once

#include "tremor/interventions/intervention.hpp"
#include "tremor/problem/analysis_problem.hpp"
#include "tremor/problem/intervention_problem.hpp"
#include "tremor/response/stability.hpp"

#include <limits>
#include <optional>
#include <string>

namespace tremor {

/// The loop a study ran with, for its report.
struct LoopSetting {
  bool closed = false;
  double spindle_scale = 0;        ///< kP
  double tendon_organ_scale = 0;   ///< g
  CommandEntry command = CommandEntry::muscle;
  std::optional<double> margin_fraction;  ///< when kP was given as a fraction of the margin
  SpindleMargin margin;            ///< of the problem's model (kP-independent), with its tendon organs
  double margin_factor() const { return spindle_scale > 0 ? margin.margin / spindle_scale : std::numeric_limits<double>::infinity(); }
};

/// The problem's model with its loop closed as `spec` says (a copy), and the setting. Throws
/// InputError (file `problem_path`, pointer /reflex/...) for a spindle scale at or above the
/// model's margin, or a model whose tendon-organ loops alone are unstable.
LimbModel close_loop(const LimbModel& model, const LoopSpec& spec, const std::string& problem_path, LoopSetting& setting);
/// Closes the loop of the problem's model and of every posture (the same kP and g); returns the
/// setting (open when the problem's loop is open; the models are then left as they are).
LoopSetting close_loop(InterventionProblem& problem);
LoopSetting close_loop(AnalysisProblem& problem);

/// The loop of a design on a closed-loop base: the limb at x, with tuned absorbers as extra DOF.
LimbModel design_loop_model(const DesignMap& map, const Eigen::VectorXd& x);
/// Throws DesignError, naming `who`, when the closed loop of `model` is unstable at its kP (with
/// the number of poles in the right half-plane and the design's own margin). Nothing for an open loop.
void refuse_unstable_loop(const LimbModel& model, const std::string& who);

}  // namespace tremor
