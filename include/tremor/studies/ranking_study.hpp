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
#include <vector>

namespace tremor {

struct RankingStudy {
  SearchResult search;
  /// Index into search.placements of the best placement: the first (best-ranked) one that is
  /// ranked (feasible, usable status, finite objective) and not harmful; none when none qualifies.
  /// The report's table, its "Best" line, ranking.json and the command's summary all use it.
  std::optional<std::size_t> best;
  std::vector<double> report_frequencies_hz;  ///< the problem's report band (Hz)
  Eigen::MatrixXd baseline_tremor_rad;  ///< DOF x report frequency, the problem's model without intervention
  Eigen::MatrixXd best_tremor_rad;      ///< the same with the best placement (= baseline without one)

  const PlacementResult* best_placement() const { return best ? &search.placements[*best] : nullptr; }
};

/// Runs the search (search_placements on search_inputs(problem)); `progress(done, total)` as there.
RankingStudy run_ranking_study(const InterventionProblem& problem,
                               const std::function<void(std::size_t, std::size_t)>& progress = {});
/// The best placement and the spectra of an existing search result.
RankingStudy study_of_search(SearchResult search, const InterventionProblem& problem);

}  // namespace tremor
