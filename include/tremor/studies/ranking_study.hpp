// The study behind `tremor optimise`: the placement search on the problem's candidates, the best
// placement by one rule, and the tremor spectra per DOF without intervention and with that best
// placement, so that the ranking report formats numbers and computes none.
#pragma once

#include "tremor/optimise/placement_search.hpp"
#include "tremor/problem/intervention_problem.hpp"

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
  std::vector<AbsorberSummary> absorbers;  ///< every tuned absorber of the ranked placements, in rank order
  /// When the best placement has tuned absorbers: the limb with it, each absorber an extra DOF
  /// (DesignMap::augmented_model), for the time-domain commands (`tremor optimise` writes it as
  /// best_model.json).
  std::optional<LimbModel> best_model;

  const PlacementResult* best_placement() const { return best ? &search.placements[*best] : nullptr; }
};

/// Runs the search (search_placements on search_inputs(problem)); `progress(done, total)` as there.
RankingStudy run_ranking_study(const InterventionProblem& problem,
                               const std::function<void(std::size_t, std::size_t)>& progress = {});
/// The best placement and the spectra of an existing search result.
RankingStudy study_of_search(SearchResult search, const InterventionProblem& problem);

}  // namespace tremor
