#include "tremor/studies/ranking_study.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/objectives/tremor_objective.hpp"

namespace tremor {

RankingStudy study_of_search(SearchResult search, const InterventionProblem& problem) {
  RankingStudy st;
  st.search = std::move(search);
  for (std::size_t k = 0; k < st.search.placements.size(); ++k) {
    const PlacementResult& p = st.search.placements[k];
    if (p.ranked() && !p.harmful) {
      st.best = k;
      break;
    }
  }
  st.report_frequencies_hz = problem.report_frequencies_hz;
  const TremorObjectiveSpec per_dof = tremor_at_every_dof(problem.objective, problem.model);
  st.baseline_tremor_rad = tremor_per_output(problem.model, per_dof, st.report_frequencies_hz);
  st.best_tremor_rad = st.baseline_tremor_rad;
  if (const PlacementResult* b = st.best_placement())
    st.best_tremor_rad = tremor_per_output(DesignMap(problem.model, b->design), b->design.values(), per_dof, st.report_frequencies_hz);
  return st;
}

RankingStudy run_ranking_study(const InterventionProblem& problem, const std::function<void(std::size_t, std::size_t)>& progress) {
  return study_of_search(search_placements(search_inputs(problem), progress), problem);
}

}  // namespace tremor
