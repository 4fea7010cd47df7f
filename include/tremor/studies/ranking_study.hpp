// The study behind `tremor optimise`: the placement search on the problem's candidates, the best
// placement by one rule, and the tremor spectra per DOF without intervention and with that best
// placement, so that the ranking report formats numbers and computes none.
#pragma once

#include "tremor/optimise/placement_search.hpp"
#include "tremor/problem/intervention_problem.hpp"
#include "tremor/studies/closed_loop.hpp"
#include "tremor/studies/population_study.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tremor {

/// A tuned absorber of a ranked placement, at its optimum.
struct AbsorberSummary {
  std::size_t placement = 0;   ///< index into RankingStudy::search.placements
  std::string label;           ///< the absorber's intervention label
  double mass_kg = 0, tuning_hz = 0, damping_ratio = 0;
  double tuning_ratio = 0;     ///< tuning_hz / RankingStudy::tremor_frequency_hz
  bool rotational = false;     ///< stroke in degrees (else mm)
  double max_stroke = 0;       ///< the largest stroke over the objective's frequencies (mm or degrees)
};

/// A placement of the closed-loop ranking beside the same placement optimised in open loop.
struct LoopComparison {
  std::string label;
  std::optional<std::size_t> closed;  ///< index into RankingStudy::search.placements
  std::optional<std::size_t> open;    ///< index into RankingStudy::open_loop->placements
  /// The open-loop optimum judged in closed loop: its reduction of the closed-loop objective (%),
  /// NaN when that design destabilises the loop (open_design_stable false).
  double open_design_closed_reduction_percent = 0;
  bool open_design_stable = true;
  /// The closed-loop optimum's spindle-gain margin, and as a factor of the model's own margin.
  double closed_design_margin = 0, margin_ratio = 1;
  /// The benefit changes sign: the open-loop optimum lowers tremor in open loop but raises it in
  /// closed loop, or the other way round.
  bool sign_changes = false;
  /// The closed-loop optimum leaves less spindle-gain margin than the limb without it.
  bool loses_margin = false;
};

struct RankingStudy {
  SearchResult search;
  /// Index into search.placements of the best placement: the first (best-ranked) one that is
  /// ranked (feasible, usable status, finite objective) and not harmful; none when none qualifies.
  /// The report's table, its "Best" line, ranking.json and the command's summary all use it.
  std::optional<std::size_t> best;
  std::vector<double> report_frequencies_hz;  ///< the problem's report band (Hz)
  Eigen::MatrixXd baseline_tremor_rad;  ///< DOF x report frequency, the problem's model without intervention
  Eigen::MatrixXd best_tremor_rad;      ///< the same with the best placement (= baseline without one)
  /// The frequency absorbers' tuning ratios refer to: the objective frequency at which the baseline
  /// objective is largest (the only one for the single aggregation).
  double tremor_frequency_hz = 0;
  /// With a hand Jacobian: the hand's tremor (mm, peak) at tremor_frequency_hz without intervention
  /// and with the best placement (what a patient's hand and a wearable sensor show).
  std::optional<double> baseline_hand_mm, best_hand_mm;
  std::vector<AbsorberSummary> absorbers;  ///< every tuned absorber of the ranked placements, in rank order
  /// When the best placement has tuned absorbers: the limb with it, each absorber an extra DOF
  /// (DesignMap::augmented_model), for the time-domain commands (`tremor optimise` writes it as
  /// best_model.json).
  std::optional<LimbModel> best_model;
  /// Closed loop: the loop, the same search in open loop, and each placement side by side (in the
  /// closed-loop ranking's order, then the placements only the open loop ranked). A closed-loop
  /// optimum that destabilises the loop is not ranked (its status says why).
  LoopSetting loop;
  std::optional<SearchResult> open_loop;
  std::vector<LoopComparison> comparison;
  /// With the problem's population block: every ranked placement judged over the virtual subjects.
  std::optional<PopulationResult> population;

  const PlacementResult* best_placement() const { return best ? &search.placements[*best] : nullptr; }
};

/// Runs the search (search_placements on search_inputs(problem)); `progress(done, total)` as there.
RankingStudy run_ranking_study(const InterventionProblem& problem,
                               const std::function<void(std::size_t, std::size_t)>& progress = {});
/// The best placement and the spectra of an existing search result.
RankingStudy study_of_search(SearchResult search, const InterventionProblem& problem);

}  // namespace tremor
