#include "tremor/studies/patient_input.hpp"

#include "tremor/studies/fit_input_study.hpp"

#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/problem/input_error.hpp"
#include "tremor/studies/closed_loop.hpp"

#include <cmath>
#include <numbers>

namespace tremor {

std::vector<double> baseline_in_units_of(const InterventionProblem& problem, const PatientTremor& target) {
  InterventionProblem p = problem;
  close_loop(p);  // nothing for an open loop
  const bool hand = target.quantity != TremorQuantity::dof_angle;
  const TremorObjectiveSpec spec = hand ? tremor_at_hand(p.objective, p.model) : tremor_at_every_dof(p.objective, p.model);
  const Eigen::MatrixXd t = tremor_per_output(p.model, spec, target.frequencies_hz);
  const Eigen::Index row = hand ? 0 : static_cast<Eigen::Index>(p.model.dof_index(target.dof));
  std::vector<double> out;
  for (std::size_t f = 0; f < target.frequencies_hz.size(); ++f) {
    double v = t(row, static_cast<Eigen::Index>(f));  // rad, or mm at the hand; a peak amplitude
    if (target.quantity == TremorQuantity::dof_angle) v *= 180.0 / std::numbers::pi;
    if (target.quantity == TremorQuantity::hand_acceleration) {
      const double w = 2.0 * std::numbers::pi * target.frequencies_hz[f];
      v *= w * w / 1000.0;  // mm -> m/s^2
    }
    out.push_back(v * from_peak(target.statistic));
  }
  return out;
}

void scale_input_to_patient(InterventionProblem& problem) {
  if (!problem.patient_tremor) return;
  const PatientTremor& target = *problem.patient_tremor;
  const std::vector<double> model = baseline_in_units_of(problem, target);
  double mt = 0, tt = 0, mm = 0;
  for (std::size_t f = 0; f < model.size(); ++f) {
    mt += target.amplitudes[f] * model[f];
    tt += model[f] * model[f];
    mm += target.amplitudes[f] * target.amplitudes[f];
  }
  if (!(tt > 0) || !std::isfinite(tt))
    throw InputError(problem.path, "/objective/input/match", "a measured tremor where the model has tremor with this input",
                     "no model tremor at the measured " + std::string(target.quantity == TremorQuantity::dof_angle ? "DOF" : "hand") +
                         " and frequencies");
  InputScaling sc;
  sc.target = target;
  sc.scale = mt / tt;
  double misfit = 0;
  for (std::size_t f = 0; f < model.size(); ++f) {
    sc.model_amplitudes.push_back(sc.scale * model[f]);
    misfit += std::pow(sc.scale * model[f] - target.amplitudes[f], 2);
  }
  sc.misfit_percent = mm > 0 ? 100.0 * std::sqrt(misfit / mm) : 0.0;
  const Eigen::Index m = static_cast<Eigen::Index>(problem.model.muscle_count());
  if (problem.objective.input_amplitude.size() == 0) problem.objective.input_amplitude = Eigen::VectorXd::Ones(m);
  problem.objective.input_amplitude *= sc.scale;
  problem.input_scaling = sc;
}

void apply_patient_input(InterventionProblem& problem) {
  apply_measured_input(problem);
  scale_input_to_patient(problem);
}

}  // namespace tremor
