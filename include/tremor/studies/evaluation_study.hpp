// The evaluation behind `tremor evaluate`: the problem's interventions (all together, then each
// alone) against the unmodified model, with every number its reports print.
//
// Units: tremor at a DOF in rad, hand tremor in mm, the objective in its own units (rad for DOF
// outputs, mm for hand outputs), constraint values as ConstraintValues documents them.
#pragma once

#include "tremor/interventions/intervention.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/problem/intervention_problem.hpp"
#include "tremor/studies/closed_loop.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace tremor {

struct ConstraintCheck {
  std::string name;
  double value = 0;  ///< c(x): met when <= the problem's tolerance
  ConstraintState state = ConstraintState::satisfied;  ///< satisfied, active (at its limit) or violated
  bool met() const { return state != ConstraintState::violated; }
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
  Eigen::MatrixXd hand_tremor_mm;           ///< 1 x report frequency (the hand output), or empty
  std::vector<ConstraintCheck> constraints;
  bool feasible = true;
  double added_mass_kg = 0, weakness_n = 0;
  std::vector<PostureOutcome> postures;     ///< the problem's postures (empty when none)
  double robust_before = 0, robust_after = 0;  ///< postures combined (mean or worst)
  /// Closed loop: the design's spindle-gain margin and the frequency where it is lost (Hz).
  double reflex_margin = 0, reflex_margin_hz = 0;
};

struct EvaluationResult {
  std::string problem_name, problem_description, problem_path, model_name, model_path;
  TremorObjectiveSpec objective;  ///< resolved
  std::optional<InputScaling> input_scaling;  ///< the problem's, when its input was scaled to a patient's tremor
  std::optional<std::string> measurement_path;  ///< the measurement the input was fitted to (objective/input/measurement)
  AmplitudeStatistic statistic = AmplitudeStatistic::peak;  ///< how the reports state amplitudes
  ConstraintSpec constraint_spec;
  std::vector<std::string> dofs, muscles;
  std::vector<double> report_frequencies_hz;
  double baseline_objective = 0;
  Eigen::VectorXd baseline_objective_per_frequency;
  Eigen::MatrixXd baseline_tremor;         ///< dof x report frequency (rad)
  Eigen::MatrixXd baseline_hand_tremor_mm;  ///< 1 x report frequency (the hand output), or empty
  std::vector<ConstraintCheck> baseline_constraints;
  std::vector<DesignAssessment> designs;
  bool robust = false;
  PostureCombination combine = PostureCombination::mean;
  /// With tuned absorbers: the limb with all the interventions and each absorber as an extra DOF
  /// (DesignMap::augmented_model), for the time-domain commands (`tremor evaluate` writes it as
  /// designed_model.json).
  std::optional<LimbModel> designed_model;
  /// The loop the evaluation ran with (closed_loop.hpp); open unless the problem closes it.
  LoopSetting loop;
};

/// Evaluates the problem's interventions (all together, then each alone when there are several)
/// against the unmodified model. Throws DesignError when a design cannot be applied or makes the
/// model unphysical, and InputError (at /interventions) when the problem has none.
EvaluationResult evaluate_problem(const InterventionProblem& problem);

/// The objective over postures: their mean or their largest (0 for none).
double combine(const std::vector<double>& values, PostureCombination how);
/// 100 (1 - after / before); NaN when before is 0.
double reduction_percent(double before, double after);

}  // namespace tremor
