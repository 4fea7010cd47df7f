#include "tremor/response/reflex_loop.hpp"

#include "tremor/response/frequency_response.hpp"

#include <Eigen/LU>

#include <stdexcept>

namespace tremor {

namespace {

const ReflexFeedback& feedback_of(const LimbModel& model) {
  if (!model.feedback) throw std::invalid_argument("model '" + model.name + "' has no reflex feedback");
  return *model.feedback;
}

Complex delay(double omega, double tau) { return std::polar(1.0, -omega * tau); }

}  // namespace

ReflexTerms reflex_terms(const ReflexFeedback& f, const std::vector<Muscle>& muscles, double w, double kp) {
  const auto m = static_cast<Eigen::Index>(muscles.size());
  ReflexTerms t;
  t.tendon_return.resize(m);
  t.spindle_per_force.resize(m);
  t.command_factor.resize(m);
  const Complex pd(kp, w * kp * f.derivative_to_proportional);  // kP + kD s at s = jw
  const double g = f.gto_scale * f.gto_gain_numerator;
  for (Eigen::Index k = 0; k < m; ++k) {
    const Muscle& mu = muscles[static_cast<std::size_t>(k)];
    const Complex h = 1.0 / (Complex(1.0, w * mu.t1_s) * Complex(1.0, w * mu.t2_s));
    const double te = f.efferent_delay_s(k), ta = f.afferent_delay_s(k);
    const Complex wk = 1.0 + g * h * delay(w, te + ta + f.gto_extra_delay_s);
    t.tendon_return(k) = wk;
    t.spindle_per_force(k) = h * delay(w, te + ta) * pd / wk;
    t.command_factor(k) = (f.command == CommandEntry::spinal_cord ? delay(w, te) : Complex(1.0)) / wk;
  }
  return t;
}

ReflexTerms reflex_terms(const LimbModel& model, double w) {
  const ReflexFeedback& f = feedback_of(model);
  return reflex_terms(f, model.muscles, w, f.spindle_scale);
}

Eigen::MatrixXd spindle_stretch_map(const LimbModel& model) {
  return feedback_of(model).spindle_gains * model.moment_arm_m.transpose();
}

Eigen::MatrixXcd reflex_stiffness(const LimbModel& model, double w, double kp) {
  const ReflexTerms t = reflex_terms(feedback_of(model), model.muscles, w, kp);
  const Eigen::VectorXcd scale = model.peak_forces_n().cast<Complex>().cwiseProduct(t.spindle_per_force);
  return model.moment_arm_m.cast<Complex>() * scale.asDiagonal() * spindle_stretch_map(model).cast<Complex>();
}

Eigen::MatrixXcd reflex_stiffness(const LimbModel& model, double w) {
  return reflex_stiffness(model, w, feedback_of(model).spindle_scale);
}

Eigen::MatrixXcd loop_transfer(const LimbModel& model, double w) {
  return dynamic_stiffness(model, w).partialPivLu().solve(reflex_stiffness(model, w));
}

Eigen::MatrixXcd loop_sensitivity(const LimbModel& model, double w) {
  const Eigen::MatrixXcd z = dynamic_stiffness(model, w);
  return (z + reflex_stiffness(model, w)).partialPivLu().solve(z);
}

Eigen::MatrixXcd closed_loop_by_muscles(const LimbModel& model, double w) {
  const ReflexFeedback& f = feedback_of(model);
  const Eigen::Index m = model.muscle_count();
  const Eigen::MatrixXcd m_arm = model.moment_arm_m.cast<Complex>();
  const Eigen::MatrixXcd h = dynamic_stiffness(model, w).partialPivLu().solve(m_arm);  // Z^-1 M, n x m
  const Complex pd(f.spindle_scale, w * f.spindle_scale * f.derivative_to_proportional);
  Eigen::MatrixXcd loop = Eigen::MatrixXcd::Identity(m, m);
  Eigen::VectorXcd a(m);
  const Eigen::MatrixXcd stretch = -m_arm.transpose() * h;  // -M^T Z^-1 M: stretch per force
  for (Eigen::Index k = 0; k < m; ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    a(k) = mu.peak_force_n / (Complex(1.0, w * mu.t1_s) * Complex(1.0, w * mu.t2_s));
    const Complex ade = a(k) * delay(w, f.efferent_delay_s(k));
    // Tendon organs: u_k -= g gamma / C_k exp(-s (ta_k + t_gto)) f_k; the division by C_k written
    // through h_k so that a muscle with C_k = 0 stays defined.
    const Complex h_k = 1.0 / (Complex(1.0, w * mu.t1_s) * Complex(1.0, w * mu.t2_s));
    loop(k, k) += f.gto_scale * f.gto_gain_numerator * h_k * delay(w, f.efferent_delay_s(k)) *
                  delay(w, f.afferent_delay_s(k) + f.gto_extra_delay_s);
    // Spindles: u_k += (kP + kD s) exp(-s ta_k) sum_j S_kj (stretch f)_j.
    loop.row(k) -= ade * pd * delay(w, f.afferent_delay_s(k)) * (f.spindle_gains.row(k).cast<Complex>() * stretch);
  }
  Eigen::VectorXcd command = a;
  if (f.command == CommandEntry::spinal_cord)
    for (Eigen::Index k = 0; k < m; ++k) command(k) *= delay(w, f.efferent_delay_s(k));
  const Eigen::MatrixXcd forces = loop.partialPivLu().solve(Eigen::MatrixXcd(command.asDiagonal()));
  return h * forces;
}

LimbModel with_loop(const LimbModel& model, bool closed, double kp, double g) {
  if (!model.feedback) throw std::invalid_argument("model '" + model.name + "' has no reflex feedback to close");
  LimbModel out = model;
  out.feedback->closed = closed;
  out.feedback->spindle_scale = kp;
  out.feedback->gto_scale = g;
  return out;
}

}  // namespace tremor
