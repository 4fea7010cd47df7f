// The population stage of `tremor optimise`: the problem's virtual subjects are drawn once, and
// every ranked placement of the nominal search is judged over all of them (common random numbers:
// the same subjects for every candidate, so that rankings compare). The best placements by nominal
// rank have their amounts re-optimised for the robust objective, from their nominal optimum, with
// the constraints (voluntary movement, budgets) on the nominal model; the others keep their
// nominal optimum. The designs are then ranked by the robust objective.
#pragma once

#include "tremor/optimise/placement_search.hpp"
#include "tremor/problem/intervention_problem.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tremor {

/// A placement of the nominal ranking judged over the population.
struct PopulationDesign {
  std::size_t placement = 0;  ///< index into the nominal SearchResult::placements
  std::string label;
  int nominal_rank = 0;       ///< 1-based rank in the nominal ranking
  Design design;              ///< the amounts judged (robust optimum, or the nominal one)
  bool reoptimised = false;
  bool moved = false;         ///< the re-optimisation changed the amounts (else the nominal ones were kept)
  int evaluations = 0;        ///< of the robust objective, when re-optimised
  std::string optimiser_status;  ///< when re-optimised
  double robust_objective = 0;          ///< at `design`, in units of each subject's baseline (1: no change)
  double nominal_robust_objective = 0;  ///< at the nominal optimum
  double nominal_reduction_percent = 0; ///< the nominal model's objective reduction at `design`
  bool feasible = true;                 ///< the nominal constraints hold at `design`
  Eigen::VectorXd reduction_percent;    ///< per subject: 100 (1 - J_s(x) / J_s(0))
  double helped_fraction = 0;           ///< share of subjects with a reduction >= the threshold
  double harmed_fraction = 0;           ///< share of subjects made worse (reduction < 0)
  double median_percent = 0, p10_percent = 0, p90_percent = 0, mean_percent = 0;
};

/// Quantiles across subjects at each report frequency.
struct PopulationFan {
  std::vector<double> frequencies_hz;
  std::vector<std::string> outputs;  ///< the objective's outputs with non-zero weight (what the tremor sums)
  bool hand = false;                 ///< the output is the hand's displacement (mm), else DOF (rad)
  Eigen::VectorXd without_p10, without_p50, without_p90;  ///< distal tremor (the objective's outputs and weights)
  Eigen::VectorXd with_p10, with_p50, with_p90;
};

struct PopulationResult {
  PopulationProblem spec;            ///< copied without postures' models
  std::vector<std::string> posture_labels;
  std::vector<SubjectParameters> subjects;
  std::size_t redraws = 0;
  std::vector<std::string> redraw_reasons;
  Eigen::VectorXd baseline_objective;   ///< per subject, without intervention
  std::vector<PopulationDesign> designs;  ///< by robust objective, best first (ties: nominal rank)
  /// Position in `designs` of the nominal winner (the nominal ranking's best placement), if judged.
  std::optional<std::size_t> nominal_winner;
  PopulationFan fan;                 ///< without and with designs.front()
  long subject_evaluations = 0;      ///< objective evaluations of one subject (with or without gradient)
  double seconds = 0;
};

/// Quantile q in [0, 1] of `values` by linear interpolation between order statistics (q (n - 1)).
double population_quantile(Eigen::VectorXd values, double q);
/// Fills the shares and quantiles of a design from its reduction_percent.
void population_metrics(PopulationDesign& design, double helped_reduction_percent);

/// The population stage for a problem with a population block, after its nominal search.
PopulationResult run_population_study(const InterventionProblem& problem, const SearchResult& nominal,
                                      std::optional<std::size_t> nominal_best);

}  // namespace tremor
