#include "tremor/studies/evaluation_study.hpp"

#include "tremor/problem/input_error.hpp"

#include <algorithm>
#include <cmath>

namespace tremor {

namespace {

std::vector<ConstraintCheck> checks_of(const ConstraintValues& c) {
  std::vector<ConstraintCheck> out;
  for (Eigen::Index i = 0; i < c.values.size(); ++i)
    out.push_back({c.names[static_cast<std::size_t>(i)], c.values(i), c.values(i) <= 0.0});
  return out;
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

EvaluationResult evaluate_problem(const InterventionProblem& p) {
  if (p.design.interventions.empty())
    throw InputError(p.path, "/interventions", "an \"interventions\" list with at least one intervention to evaluate", "none");
  EvaluationResult r;
  r.problem_name = p.name;
  r.problem_description = p.description;
  r.problem_path = p.path;
  r.model_name = p.model.name;
  r.model_path = p.model_path;
  r.objective = resolve(p.objective, p.model);
  r.constraint_spec = p.constraints;
  r.dofs = p.model.dof_names;
  r.muscles = p.model.muscle_names();
  r.report_frequencies_hz = p.report_frequencies_hz;
  r.robust = !p.postures.empty();
  r.combine = p.posture_combination;

  const DesignMap map(p.model, p.design);
  const DesignEvaluator ev(map, r.objective, p.constraints);
  const TremorObjectiveSpec per_dof = tremor_at_every_dof(r.objective, p.model);
  const bool hand = p.model.hand_jacobian.has_value();
  const TremorObjectiveSpec per_hand = hand ? tremor_at_hand(r.objective, p.model) : r.objective;
  std::vector<DesignEvaluator> posture_evaluators;
  for (const auto& nm : p.postures) posture_evaluators.emplace_back(DesignMap(nm.model, p.design), r.objective);

  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(map.size());
  r.baseline_objective = ev.objective(x0);
  r.baseline_objective_per_frequency = ev.objective_per_frequency(x0);
  r.baseline_tremor = tremor_per_output(p.model, per_dof, r.report_frequencies_hz);
  if (hand) r.baseline_hand_tremor_mm = tremor_per_output(p.model, per_hand, r.report_frequencies_hz);
  r.baseline_constraints = checks_of(ev.constraints(x0));
  std::vector<double> posture_before;
  for (const auto& pe : posture_evaluators) posture_before.push_back(pe.objective(x0));

  // All interventions together, then each alone when there are several.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> subsets;
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < p.design.interventions.size(); ++i) all.push_back(i);
  subsets.emplace_back("all interventions", all);
  if (all.size() > 1)
    for (std::size_t i : all) {
      const Intervention& iv = p.design.interventions[i];
      std::string label = iv.label() + " alone";
      subsets.emplace_back(label, std::vector<std::size_t>{i});
    }

  const Eigen::VectorXd values = p.design.values();
  for (const auto& [label, members] : subsets) {
    DesignAssessment d;
    d.label = label;
    d.variable_labels = p.design.variable_labels();
    d.x = Eigen::VectorXd::Zero(map.size());
    Eigen::Index j = 0;
    for (std::size_t i = 0; i < p.design.interventions.size(); ++i) {
      const Intervention& iv = p.design.interventions[i];
      const bool on = std::find(members.begin(), members.end(), i) != members.end();
      if (on) d.interventions.push_back(iv.label());
      for (const auto& v : iv.variables) {
        d.variables.push_back(v);
        if (on) d.x(j) = values(j);
        ++j;
      }
    }
    const LimbModel modified = map.apply_checked(d.x);
    d.objective = ev.objective(d.x);
    d.objective_per_frequency = ev.objective_per_frequency(d.x);
    d.tremor = tremor_per_output(modified, per_dof, r.report_frequencies_hz);
    if (hand) d.hand_tremor_mm = tremor_per_output(modified, per_hand, r.report_frequencies_hz);
    d.constraints = checks_of(ev.constraints(d.x));
    d.feasible = std::all_of(d.constraints.begin(), d.constraints.end(), [](const ConstraintCheck& c) { return c.satisfied; });
    d.added_mass_kg = map.added_mass_kg(d.x);
    d.weakness_n = map.weakness_n(d.x);
    std::vector<double> after;
    for (std::size_t k = 0; k < posture_evaluators.size(); ++k) {
      after.push_back(posture_evaluators[k].objective(d.x));
      d.postures.push_back({p.postures[k].label, posture_before[k], after.back()});
    }
    d.robust_before = combine(posture_before, p.posture_combination);
    d.robust_after = combine(after, p.posture_combination);
    r.designs.push_back(std::move(d));
  }
  return r;
}

}  // namespace tremor
