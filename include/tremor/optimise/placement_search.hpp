// Placement search: enumerate where the candidate devices may go (within the device limits),
// optimise the continuous amounts of each placement, and rank every placement by objective.
// Feasible placements rank first, by objective; the rest follow with their status. Placements
// where no feasible amount lowers tremor are kept and flagged harmful: they are where principles
// 5 and 6 bite.
#pragma once

#include "tremor/interventions/intervention.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/optimise/optimiser.hpp"
#include "tremor/optimise/search_spec.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace tremor {

/// One candidate device at some of its places (a muscle_gain candidate may take several muscles).
struct PlacedDevice {
  std::size_t candidate = 0;
  std::vector<std::string> places;
};

struct Placement {
  std::vector<PlacedDevice> devices;
  std::string label(const SearchSpec& spec) const;  ///< "orthosis@WFE + toxin@ECU,FCU"
};

/// Every placement: non-empty sets of at most max_devices distinct candidates, each at one place
/// (or up to max_places muscles for a muscle_gain candidate). Deterministic order.
/// Refuses (std::invalid_argument) more than defaults::max_placements: count them first.
std::vector<Placement> enumerate_placements(const SearchSpec& spec);
/// How many placements enumerate_placements gives, counted in floating point (never overflows).
double placement_count(const SearchSpec& spec);

/// The interventions of a placement, with the candidates' bounds (values at the lower bounds).
Design design_of(const SearchSpec& spec, const Placement& placement);

/// The objective and constraints of a design over one or several postures: the objective is the
/// mean or the worst (largest; its gradient is that of the worst posture) over the postures; the
/// constraints are those of every posture, stacked.
class PostureSetEvaluator {
 public:
  /// `reflex_crossings`: one per model, the crossing a reflex-margin constraint follows (empty:
  /// each evaluator finds its own).
  PostureSetEvaluator(const std::vector<const LimbModel*>& models, const Design& design, const TremorObjectiveSpec& objective,
                      const ConstraintSpec& constraints, bool worst_case, const std::vector<LocusCrossing>& reflex_crossings = {});
  double objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) const;
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian) const;
  Eigen::Index constraint_count() const { return constraint_count_; }
  std::vector<std::string> constraint_names() const;
  const std::vector<DesignEvaluator>& evaluators() const { return evaluators_; }
  /// The problem as a solver sees it, starting from `start`.
  OptimisationProblem problem(const Eigen::VectorXd& start) const;

 private:
  std::vector<DesignEvaluator> evaluators_;
  bool worst_ = false;
  Eigen::Index constraint_count_ = 0;
  Eigen::VectorXd lower_, upper_;
};

struct PlacementResult {
  Placement placement;
  std::string label;
  Design design;                    ///< variables' values = the optimum found
  OptimiserResult optimiser;        ///< of the best start
  int starts = 0;
  int evaluations = 0;              ///< over all starts
  double objective = 0;
  double reduction_percent = 0;     ///< 100 (1 - objective / baseline)
  Eigen::VectorXd output_tremor;    ///< per objective output: frequency-mean tremor at the optimum
  Eigen::VectorXd output_reduction_percent;  ///< per output, against the baseline
  std::string tightest_constraint;  ///< name of the constraint with the smallest margin
  double constraint_margin = 0;     ///< min over constraints of -c(x) (>= 0: satisfied); +inf without
  double added_mass_kg = 0, weakness_n = 0;
  /// Every constraint within the problem's tolerance at the reported amounts.
  bool feasible = true;
  /// No feasible amount lowers the objective: the feasible optimum is no better than doing
  /// nothing, and each probe (10%, 50%, 100% of the range, pulled back into the feasible set)
  /// makes tremor worse. Only a ranked placement can be harmful.
  bool harmful = false;
  double worst_increase_percent = 0;  ///< largest increase among the feasible probes (0 if none)

  /// Ranked among the placements that answer the question: feasible, with a usable optimiser
  /// status and a finite objective. The others are listed after them, with their status.
  bool ranked() const { return feasible && usable(optimiser.status) && std::isfinite(objective); }
};

struct SearchResult {
  double baseline_objective = 0;
  Eigen::VectorXd baseline_output_tremor;  ///< per output, frequency-mean, without intervention
  std::vector<std::string> output_names;
  std::vector<PlacementResult> placements;  ///< ranked ones best first (ties: enumeration order), then the rest
  int evaluations = 0;
  double seconds = 0;
};

struct SearchInputs {
  std::vector<const LimbModel*> models;  ///< one, or several postures
  bool worst_case = false;               ///< worst posture instead of the mean
  TremorObjectiveSpec objective;
  ConstraintSpec constraints;
  SearchSpec search;
  /// With a reflex-margin constraint: each model's first locus crossing, which the constraint
  /// follows as a design changes. Empty: search_placements finds them once for every placement.
  std::vector<LocusCrossing> reflex_crossings;
};

/// Runs the search on `search.threads` threads; `progress(done, total)` is called from one thread
/// at a time. The result does not depend on the thread count. An exception thrown by `progress`
/// (a caller cancelling the search) or by a placement's optimisation stops the search once the
/// placements being optimised are done, and is rethrown here.
SearchResult search_placements(const SearchInputs& inputs, const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Optimises the amounts of one placement (all starts); used by search_placements and tests.
PlacementResult optimise_placement(const SearchInputs& inputs, const Placement& placement, std::size_t index, double baseline_objective);

}  // namespace tremor
