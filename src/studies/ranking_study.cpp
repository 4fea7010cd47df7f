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
  if (const PlacementResult* b = st.best_placement()) {
    const DesignMap best(problem.model, b->design);
    st.best_tremor_rad = tremor_per_output(best, b->design.values(), per_dof, st.report_frequencies_hz);
    if (!best.absorbers().empty()) st.best_model = best.augmented_model(b->design.values());
  }

  // Tuned absorbers: their tuning against the tremor's frequency, and their largest stroke.
  const TremorObjectiveSpec objective = resolve(problem.objective, problem.model);
  const Eigen::VectorXd baseline = objective.output_weights.transpose() * tremor_per_output(problem.model, objective, objective.frequencies_hz);
  Eigen::Index peak = 0;
  baseline.maxCoeff(&peak);
  st.tremor_frequency_hz = objective.frequencies_hz[static_cast<std::size_t>(peak)];
  for (std::size_t k = 0; k < st.search.placements.size(); ++k) {
    const PlacementResult& p = st.search.placements[k];
    if (!p.ranked()) continue;
    const DesignMap map(problem.model, p.design);
    if (map.absorbers().empty()) continue;
    const Eigen::VectorXd x = p.design.values();
    const Eigen::MatrixXd strokes = absorber_strokes(map, x, objective, objective.frequencies_hz);
    for (std::size_t a = 0; a < map.absorbers().size(); ++a) {
      const AbsorberSite& site = map.absorbers()[a];
      AbsorberSummary s;
      s.placement = k;
      s.label = site.label;
      s.mass_kg = x(site.mass);
      s.tuning_hz = x(site.tuning);
      s.damping_ratio = x(site.damping_ratio);
      s.tuning_ratio = s.tuning_hz / st.tremor_frequency_hz;
      s.rotational = site.rotational;
      s.max_stroke = strokes.row(static_cast<Eigen::Index>(a)).maxCoeff();
      st.absorbers.push_back(s);
    }
  }
  return st;
}

RankingStudy run_ranking_study(const InterventionProblem& problem, const std::function<void(std::size_t, std::size_t)>& progress) {
  return study_of_search(search_placements(search_inputs(problem), progress), problem);
}

}  // namespace tremor
