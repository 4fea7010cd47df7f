#include "tremor/studies/ranking_study.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/response/stability.hpp"

#include <algorithm>
#include <cmath>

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
  if (problem.model.hand_jacobian) {
    const TremorObjectiveSpec hand = tremor_at_hand(problem.objective, problem.model);
    const std::vector<double> f{st.tremor_frequency_hz};
    st.baseline_hand_mm = tremor_per_output(problem.model, hand, f)(0, 0);
    st.best_hand_mm = st.baseline_hand_mm;
    if (const PlacementResult* b = st.best_placement())
      st.best_hand_mm = tremor_per_output(DesignMap(problem.model, b->design), b->design.values(), hand, f)(0, 0);
  }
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

namespace {

// Closed loop: a placement whose optimum destabilises the loop is not ranked (it is moved after
// the ranked ones, keeping the order otherwise).
void unrank_unstable(const InterventionProblem& closed, SearchResult& search) {
  for (PlacementResult& p : search.placements) {
    if (!p.ranked()) continue;
    const DesignMap map(closed.model, p.design);
    if (nyquist_count(design_loop_model(map, p.design.values())).stable()) continue;
    p.feasible = false;
    p.harmful = false;
    p.tightest_constraint = "closed reflex loop unstable";
  }
  std::stable_partition(search.placements.begin(), search.placements.end(), [](const PlacementResult& p) { return p.ranked(); });
}

std::vector<LoopComparison> compare_loops(const InterventionProblem& closed, const LoopSetting& loop, const SearchResult& closed_search,
                                          const SearchResult& open_search) {
  std::vector<LoopComparison> out;
  auto find = [](const SearchResult& s, const std::string& label) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < s.placements.size(); ++k)
      if (s.placements[k].label == label) return k;
    return std::nullopt;
  };
  const SearchInputs inputs = search_inputs(closed);
  // The open-loop optimum's objective in closed loop needs no constraints (the reflex-margin one
  // would compute a margin per evaluator built).
  ConstraintSpec none;
  none.tolerance = inputs.constraints.tolerance;
  auto add = [&](const std::string& label) {
    LoopComparison c;
    c.label = label;
    c.closed = find(closed_search, label);
    c.open = find(open_search, label);
    if (c.open) {
      const PlacementResult& o = open_search.placements[*c.open];
      const Eigen::VectorXd x = o.design.values();
      const DesignMap map(closed.model, o.design);
      c.open_design_stable = nyquist_count(design_loop_model(map, x)).stable();
      if (c.open_design_stable) {
        const PostureSetEvaluator ev(inputs.models, o.design, inputs.objective, none, inputs.worst_case);
        c.open_design_closed_reduction_percent = 100.0 * (1.0 - ev.objective(x) / closed_search.baseline_objective);
        c.sign_changes = (o.reduction_percent > 0) != (c.open_design_closed_reduction_percent > 0);
      } else {
        c.open_design_closed_reduction_percent = std::nan("");
      }
    }
    if (c.closed) {
      const PlacementResult& p = closed_search.placements[*c.closed];
      const DesignMap map(closed.model, p.design);
      // The loci's margin alone: this design's stability at kP was counted by unrank_unstable.
      c.closed_design_margin = spindle_margin(design_loop_model(map, p.design.values()), false).margin;
      c.margin_ratio = c.closed_design_margin / loop.margin.margin;
      c.loses_margin = c.margin_ratio < 1.0;
    }
    out.push_back(c);
  };
  for (const PlacementResult& p : closed_search.placements)
    if (p.ranked()) add(p.label);
  for (const PlacementResult& p : open_search.placements)
    if (p.ranked() && !find(closed_search, p.label).has_value()) add(p.label);
  for (const PlacementResult& p : open_search.placements)
    if (p.ranked() && find(closed_search, p.label) && !closed_search.placements[*find(closed_search, p.label)].ranked()) add(p.label);
  return out;
}

}  // namespace

RankingStudy run_ranking_study(const InterventionProblem& problem, const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!problem.loop.closed) {
    RankingStudy st = study_of_search(search_placements(search_inputs(problem), progress), problem);
    if (problem.population) st.population = run_population_study(problem, st.search, st.best);
    return st;
  }
  InterventionProblem closed = problem;
  const LoopSetting loop = close_loop(closed);
  // Twice the placements: the closed loop, then the same search in open loop.
  const std::size_t total = enumerate_placements(*problem.search).size();
  auto closed_progress = [&](std::size_t done, std::size_t) { if (progress) progress(done, 2 * total); };
  auto open_progress = [&](std::size_t done, std::size_t) { if (progress) progress(total + done, 2 * total); };
  SearchResult closed_search = search_placements(search_inputs(closed), closed_progress);
  unrank_unstable(closed, closed_search);
  // The open loop has no reflex margin to keep.
  InterventionProblem open = problem;
  open.constraints.min_reflex_margin.reset();
  SearchResult open_search = search_placements(search_inputs(open), open_progress);
  RankingStudy st = study_of_search(std::move(closed_search), closed);
  st.loop = loop;
  st.comparison = compare_loops(closed, loop, st.search, open_search);
  st.open_loop = std::move(open_search);
  return st;
}

}  // namespace tremor
