#include "tremor/interventions/sweep.hpp"

#include "tremor/response/frequency_response.hpp"

namespace tremor {

SweepResult run_sweep(const LimbModel& model, const TremorObjectiveSpec& objective, const SweepSpec& spec) {
  SweepResult r;
  r.dofs = model.dof_names;
  r.scales = spec.scales;
  r.frequencies_hz = spec.frequencies_hz.empty() ? frequency_grid(4.0, 12.0, 0.5) : spec.frequencies_hz;
  const TremorObjectiveSpec obj = resolve(objective, model);
  TremorObjectiveSpec per_dof = obj;  // tremor measured at every DOF, whatever the objective's output
  per_dof.hand_output = false;
  per_dof.output_weights.resize(0);  // the objective's weights may be the hand's three axes
  per_dof = resolve(per_dof, model);
  r.baseline_tremor = tremor_per_output(model, per_dof, r.frequencies_hz);
  const Design empty;
  const DesignEvaluator base_eval(DesignMap(model, empty), obj);
  r.baseline_objective = base_eval.objective(Eigen::VectorXd());
  r.kinds = {"inertia", "damping", "stiffness"};
  const bool hand = spec.include_hand_mass && model.hand_jacobian.has_value();
  if (hand) r.kinds.push_back("hand_mass");
  const auto nf = static_cast<Eigen::Index>(r.frequencies_hz.size());
  for (std::size_t kind = 0; kind < r.kinds.size(); ++kind) {
    const bool is_mass = r.kinds[kind] == "hand_mass";
    std::vector<std::string> where = is_mass ? std::vector<std::string>{"hand"} : model.dof_names;
    std::vector<std::vector<double>> amounts_k;
    std::vector<std::vector<std::vector<std::vector<double>>>> ratio_k;
    std::vector<std::vector<double>> obj_k;
    for (std::size_t w = 0; w < where.size(); ++w) {
      Intervention iv;
      if (is_mass) {
        iv.kind = InterventionKind::point_mass;
        iv.where = "hand";
        iv.radius_of_gyration_m = spec.radius_of_gyration_m;
        iv.variables.push_back({"mass", "kg", 0.0, 1e300, 0.0});
      } else {
        iv.kind = InterventionKind::joint_impedance;
        iv.where = where[w];
        iv.variables.push_back({r.kinds[kind], "", 0.0, 1e300, 0.0});
      }
      Design design;
      design.interventions = {iv};
      const DesignMap map(model, design);
      const DesignEvaluator ev(map, obj);
      const auto i = static_cast<Eigen::Index>(w);
      const double own = is_mass ? spec.reference_mass_kg
                                 : (kind == 0 ? model.inertia(i, i) : kind == 1 ? model.damping(i, i) : model.stiffness(i, i));
      std::vector<double> amounts_w;
      std::vector<std::vector<std::vector<double>>> ratio_w;
      std::vector<double> obj_w;
      for (double s : spec.scales) {
        Eigen::VectorXd x(1);
        x << s * own;
        amounts_w.push_back(x(0));
        const LimbModel modified = map.apply_checked(x);
        const Eigen::MatrixXd t = tremor_per_output(modified, per_dof, r.frequencies_hz);
        std::vector<std::vector<double>> per_f;
        for (Eigen::Index f = 0; f < nf; ++f) {
          std::vector<double> per_d;
          for (Eigen::Index d = 0; d < model.dof_count(); ++d) per_d.push_back(t(d, f) / r.baseline_tremor(d, f));
          per_f.push_back(std::move(per_d));
        }
        ratio_w.push_back(std::move(per_f));
        obj_w.push_back(ev.objective(x) / r.baseline_objective);
      }
      amounts_k.push_back(std::move(amounts_w));
      ratio_k.push_back(std::move(ratio_w));
      obj_k.push_back(std::move(obj_w));
    }
    r.where.push_back(where);
    r.amounts.push_back(std::move(amounts_k));
    r.tremor_ratio.push_back(std::move(ratio_k));
    r.objective_ratio.push_back(std::move(obj_k));
  }
  return r;
}

}  // namespace tremor
