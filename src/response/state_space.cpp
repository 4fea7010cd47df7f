#include "tremor/response/state_space.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <stdexcept>

namespace tremor {

namespace {

StateSpace torque_driven_state_space(const LimbModel& model) {
  const Eigen::Index n = model.dof_count();
  const Eigen::MatrixXd inv_i = model.inertia.inverse();
  StateSpace ss;
  ss.a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  ss.a.topRightCorner(n, n).setIdentity();
  ss.a.bottomLeftCorner(n, n) = -inv_i * model.stiffness;
  ss.a.bottomRightCorner(n, n) = -inv_i * model.damping;
  ss.b = Eigen::MatrixXd::Zero(2 * n, n);
  ss.b.bottomRows(n) = inv_i;
  ss.displacement = Eigen::MatrixXd::Zero(n, 2 * n);
  ss.displacement.leftCols(n).setIdentity();
  ss.force = Eigen::MatrixXd::Zero(0, 2 * n);
  ss.torque = Eigen::MatrixXd::Zero(n, 2 * n);  // the torque is the input itself
  return ss;
}

}  // namespace

StateSpace state_space(const LimbModel& model, Submodel input) {
  if (input == Submodel::impedance) return torque_driven_state_space(model);
  if (input != Submodel::full) throw std::invalid_argument("a state-space model is driven by muscle activity (full) or joint torque (impedance)");
  const Eigen::Index n = model.dof_count();
  const Eigen::Index m = model.muscle_count();
  const Eigen::Index N = 2 * m + 2 * n;
  StateSpace ss;
  ss.a = Eigen::MatrixXd::Zero(N, N);
  ss.b = Eigen::MatrixXd::Zero(N, m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    const double tt = mu.t1_s * mu.t2_s;
    ss.a(k, m + k) = 1.0;
    ss.a(m + k, k) = -1.0 / tt;
    ss.a(m + k, m + k) = -(mu.t1_s + mu.t2_s) / tt;
    ss.b(m + k, k) = mu.peak_force_n / tt;
  }
  const Eigen::MatrixXd inv_i = model.inertia.inverse();
  const Eigen::Index q0 = 2 * m, v0 = 2 * m + n;
  ss.a.block(q0, v0, n, n).setIdentity();
  ss.a.block(v0, 0, n, m) = inv_i * model.moment_arm_m;
  ss.a.block(v0, q0, n, n) = -inv_i * model.stiffness;
  ss.a.block(v0, v0, n, n) = -inv_i * model.damping;
  ss.displacement = Eigen::MatrixXd::Zero(n, N);
  ss.displacement.block(0, q0, n, n).setIdentity();
  ss.force = Eigen::MatrixXd::Zero(m, N);
  ss.force.leftCols(m).setIdentity();
  ss.torque = Eigen::MatrixXd::Zero(n, N);
  ss.torque.leftCols(m) = model.moment_arm_m;
  return ss;
}

Eigen::MatrixXcd state_space_response(const StateSpace& ss, double omega) {
  Eigen::MatrixXcd sia = -ss.a.cast<std::complex<double>>();
  sia.diagonal().array() += std::complex<double>(0.0, omega);
  Eigen::MatrixXcd x = sia.partialPivLu().solve(ss.b.cast<std::complex<double>>());
  return ss.displacement.cast<std::complex<double>>() * x;
}

ModalForm modal_form(const LimbModel& model) {
  const Eigen::Index n = model.dof_count();
  const StateSpace joint = torque_driven_state_space(model);
  const Eigen::MatrixXd& b = joint.b;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(joint.a, true);
  ModalForm mf;
  mf.poles = eig.eigenvalues();
  const Eigen::MatrixXcd v = eig.eigenvectors();
  mf.output_modes = v.topRows(n);
  mf.input_modes = v.partialPivLu().solve(b.cast<std::complex<double>>());
  return mf;
}

Eigen::MatrixXcd modal_response(const LimbModel& model, const ModalForm& mf, double omega) {
  const std::complex<double> s(0.0, omega);
  const Eigen::VectorXcd w = (s - mf.poles.array()).inverse().matrix();
  const Eigen::MatrixXcd g3 = mf.output_modes * w.asDiagonal() * mf.input_modes;
  Eigen::VectorXcd g1(model.muscle_count());
  for (Eigen::Index k = 0; k < g1.size(); ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    g1(k) = mu.peak_force_n / ((1.0 + s * mu.t1_s) * (1.0 + s * mu.t2_s));
  }
  return g3 * model.moment_arm_m.cast<std::complex<double>>() * g1.asDiagonal();
}

}  // namespace tremor
