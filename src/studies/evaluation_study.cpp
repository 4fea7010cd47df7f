#include "tremor/studies/evaluation_study.hpp"

#include "tremor/problem/input_error.hpp"
#include "tremor/studies/closed_loop.hpp"

#include <algorithm>
#include <cmath>

namespace tremor {

namespace {

/// Each constraint against the problem's one tolerance (the optimiser's too).
std::vector<ConstraintCheck> checks_of(const ConstraintValues& c, double tolerance) {
  std::vector<ConstraintCheck> out;
  for (Eigen::Index i = 0; i < c.values.size(); ++i)
    out.push_back({c.names[static_cast<std::size_t>(i)], c.values(i), constraint_state(c.values(i), tolerance)});
  return out;
}

/// What every design of one evaluation is measured with: the problem's objective and constraints
/// on its model, the per-DOF (and, with a hand Jacobian, hand) tremor over the report band, and
/// the objective in each posture.
struct Evaluators {
  Evaluators(const InterventionProblem& p, const TremorObjectiveSpec& objective)
      : map(p.model, p.design),
        design(map, objective, p.constraints),
        per_dof(tremor_at_every_dof(objective, p.model)),
        hand(p.model.hand_jacobian.has_value()),
        per_hand(hand ? tremor_at_hand(objective, p.model) : objective) {
    for (const auto& nm : p.postures) postures.emplace_back(DesignMap(nm.model, p.design), objective);
  }

  DesignMap map;
  DesignEvaluator design;
  TremorObjectiveSpec per_dof;
  bool hand;
  TremorObjectiveSpec per_hand;  ///< the objective itself when the model has no hand
  std::vector<DesignEvaluator> postures;
};

/// The problem and its model as the reports name them, with the objective resolved.
EvaluationResult describe_problem(const InterventionProblem& p) {
  EvaluationResult r;
  r.problem_name = p.name;
  r.problem_description = p.description;
  r.problem_path = p.path;
  r.model_name = p.model.name;
  r.model_path = p.model_path;
  r.objective = resolve(p.objective, p.model);
  r.input_scaling = p.input_scaling;
  if (p.measurement) r.measurement_path = p.measurement->path;
  r.statistic = p.report_statistic;
  r.constraint_spec = p.constraints;
  r.dofs = p.model.dof_names;
  r.muscles = p.model.muscle_names();
  r.report_frequencies_hz = p.report_frequencies_hz;
  r.robust = !p.postures.empty();
  r.combine = p.posture_combination;
  return r;
}

/// Fills the baseline (x = 0) of `r` and returns the objective in each posture before any design.
std::vector<double> assess_baseline(const InterventionProblem& p, const Evaluators& e, EvaluationResult& r) {
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(e.map.size());
  r.baseline_objective = e.design.objective(x0);
  r.baseline_objective_per_frequency = e.design.objective_per_frequency(x0);
  r.baseline_tremor = tremor_per_output(p.model, e.per_dof, r.report_frequencies_hz);
  if (e.hand) r.baseline_hand_tremor_mm = tremor_per_output(p.model, e.per_hand, r.report_frequencies_hz);
  r.baseline_constraints = checks_of(e.design.constraints(x0), p.constraints.tolerance);
  std::vector<double> posture_before;
  for (const auto& pe : e.postures) posture_before.push_back(pe.objective(x0));
  return posture_before;
}

/// A design to assess: a subset of the problem's interventions (indices into its list).
struct DesignSubset {
  std::string label;
  std::vector<std::size_t> members;
};

/// All interventions together, then each alone when there are several.
std::vector<DesignSubset> design_subsets(const Design& design) {
  std::vector<DesignSubset> subsets;
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < design.interventions.size(); ++i) all.push_back(i);
  subsets.push_back({"all interventions", all});
  if (all.size() > 1)
    for (std::size_t i : all) subsets.push_back({design.interventions[i].label() + " alone", {i}});
  return subsets;
}

/// The subset's design vector: the problem's values for the variables of the interventions in
/// it, zero (no change to the model) for the others, as a vector of `size` (the map's variables);
/// records which interventions are on and every variable.
void switch_on(const Design& design, const DesignSubset& subset, Eigen::Index size, DesignAssessment& d) {
  const Eigen::VectorXd values = design.values();
  d.x = Eigen::VectorXd::Zero(size);
  Eigen::Index j = 0;
  for (std::size_t i = 0; i < design.interventions.size(); ++i) {
    const Intervention& iv = design.interventions[i];
    const bool on = std::find(subset.members.begin(), subset.members.end(), i) != subset.members.end();
    if (on) d.interventions.push_back(iv.label());
    for (const auto& v : iv.variables) {
      d.variables.push_back(v);
      if (on) d.x(j) = values(j);
      ++j;
    }
  }
}

DesignAssessment assess_design(const InterventionProblem& p, const Evaluators& e, const DesignSubset& subset,
                               const std::vector<double>& posture_before) {
  DesignAssessment d;
  d.label = subset.label;
  d.variable_labels = p.design.variable_labels();
  switch_on(p.design, subset, e.map.size(), d);
  if (p.model.closed_loop()) {
    // A design that destabilises the loop is refused before anything of it is evaluated.
    const LimbModel loop = design_loop_model(e.map, d.x);
    refuse_unstable_loop(loop, "design '" + d.label + "'");
    const SpindleMargin margin = spindle_margin(loop);
    d.reflex_margin = margin.margin;
    d.reflex_margin_hz = margin.frequency_hz;
  }
  d.objective = e.design.objective(d.x);
  d.objective_per_frequency = e.design.objective_per_frequency(d.x);
  d.tremor = tremor_per_output(e.map, d.x, e.per_dof, p.report_frequencies_hz);
  if (e.hand) d.hand_tremor_mm = tremor_per_output(e.map, d.x, e.per_hand, p.report_frequencies_hz);
  d.constraints = checks_of(e.design.constraints(d.x), p.constraints.tolerance);
  d.feasible = std::all_of(d.constraints.begin(), d.constraints.end(), [](const ConstraintCheck& c) { return c.met(); });
  d.added_mass_kg = e.map.added_mass_kg(d.x);
  d.weakness_n = e.map.weakness_n(d.x);
  std::vector<double> after;
  for (std::size_t k = 0; k < e.postures.size(); ++k) {
    after.push_back(e.postures[k].objective(d.x));
    d.postures.push_back({p.postures[k].label, posture_before[k], after.back()});
  }
  d.robust_before = combine(posture_before, p.posture_combination);
  d.robust_after = combine(after, p.posture_combination);
  return d;
}

}  // namespace

double combine(const std::vector<double>& v, PostureCombination how) {
  if (v.empty()) return 0.0;
  if (how == PostureCombination::worst) return *std::max_element(v.begin(), v.end());
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double reduction_percent(double before, double after) { return before != 0 ? 100.0 * (1.0 - after / before) : std::nan(""); }

EvaluationResult evaluate_problem(const InterventionProblem& problem) {
  if (problem.design.interventions.empty())
    throw InputError(problem.path, "/interventions", "an \"interventions\" list with at least one intervention to evaluate", "none");
  InterventionProblem p = problem;
  const LoopSetting loop = close_loop(p);
  EvaluationResult r = describe_problem(p);
  r.loop = loop;
  const Evaluators evaluators(p, r.objective);
  const std::vector<double> posture_before = assess_baseline(p, evaluators, r);
  for (const DesignSubset& subset : design_subsets(p.design)) r.designs.push_back(assess_design(p, evaluators, subset, posture_before));
  if (!evaluators.map.absorbers().empty()) r.designed_model = evaluators.map.augmented_model(p.design.values());
  return r;
}

}  // namespace tremor
