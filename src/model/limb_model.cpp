#include "tremor/model/limb_model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tremor {

namespace {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string shape(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void check_shape(const Eigen::MatrixXd& a, Eigen::Index rows, Eigen::Index cols,
                 const std::string& pointer, const std::string& what) {
  if (a.rows() != rows || a.cols() != cols)
    throw ModelError(pointer, what + " of size " + shape(rows, cols), "size " + shape(a.rows(), a.cols()));
}

void check_finite(const Eigen::MatrixXd& a, const std::string& pointer) {
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!std::isfinite(a(i, j)))
        throw ModelError(pointer + "/" + std::to_string(i) + "/" + std::to_string(j), "a finite number",
                         number(a(i, j)));
}

void check_symmetric(const Eigen::MatrixXd& a, const std::string& pointer, double tol) {
  const double scale = std::max(a.cwiseAbs().maxCoeff(), 1e-300);
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = i + 1; j < a.cols(); ++j)
      if (std::abs(a(i, j) - a(j, i)) > tol * scale)
        throw ModelError(pointer + "/" + std::to_string(i) + "/" + std::to_string(j),
                         "a symmetric matrix (entry equal to /" + std::to_string(j) + "/" +
                             std::to_string(i) + " = " + number(a(j, i)) + ")",
                         number(a(i, j)));
}

void check_feedback(const ReflexFeedback& f, Eigen::Index m) {
  check_shape(f.spindle_gains, m, m, "/feedback/spindle_gains", "a muscle x muscle matrix");
  check_finite(f.spindle_gains, "/feedback/spindle_gains");
  auto delays = [m](const Eigen::VectorXd& v, const std::string& pointer) {
    if (v.size() != m)
      throw ModelError(pointer, "one delay per muscle (" + std::to_string(m) + ")", std::to_string(v.size()) + " delays");
    for (Eigen::Index k = 0; k < m; ++k)
      if (!(std::isfinite(v(k)) && v(k) >= 0))
        throw ModelError(pointer + "/" + std::to_string(k), "a non-negative delay (ms)", number(1000.0 * v(k)));
  };
  delays(f.efferent_s, "/feedback/efferent_ms");
  delays(f.afferent_s, "/feedback/afferent_ms");
  struct Scalar { double value; const char* pointer; const char* what; };
  const Scalar scalars[] = {{f.derivative_to_proportional, "/feedback/derivative_to_proportional", "a non-negative ratio kD / kP (s)"},
                            {1000.0 * f.central_delay_s, "/feedback/central_delay_ms", "a non-negative delay (ms)"},
                            {f.gto_gain_numerator, "/feedback/gto_gain_numerator", "a non-negative gain"},
                            {1000.0 * f.gto_extra_delay_s, "/feedback/gto_extra_delay_ms", "a non-negative delay (ms)"},
                            {f.spindle_scale, "/feedback/spindle_scale", "a non-negative spindle gain scale kP"},
                            {f.gto_scale, "/feedback/tendon_organ_scale", "a non-negative tendon-organ scale"}};
  for (const Scalar& s : scalars)
    if (!(std::isfinite(s.value) && s.value >= 0)) throw ModelError(s.pointer, s.what, number(s.value));
}

}  // namespace

ModelError::ModelError(std::string pointer, std::string expected, std::string found)
    : std::runtime_error(pointer + ": expected " + expected + ", found " + found),
      pointer_(std::move(pointer)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

Eigen::Index LimbModel::dof_index(const std::string& dof) const {
  auto it = std::find(dof_names.begin(), dof_names.end(), dof);
  if (it == dof_names.end())
    throw std::invalid_argument("unknown DOF '" + dof + "' (the model has " + join_names(dof_names) + ")");
  return it - dof_names.begin();
}

Eigen::Index LimbModel::muscle_index(const std::string& muscle) const {
  for (std::size_t k = 0; k < muscles.size(); ++k)
    if (muscles[k].name == muscle) return static_cast<Eigen::Index>(k);
  throw std::invalid_argument("unknown muscle '" + muscle + "' (the model has " + join_names(muscle_names()) + ")");
}

std::vector<std::string> LimbModel::muscle_names() const {
  std::vector<std::string> out;
  out.reserve(muscles.size());
  for (const auto& m : muscles) out.push_back(m.name);
  return out;
}

Eigen::VectorXd LimbModel::peak_forces_n() const {
  Eigen::VectorXd c(muscle_count());
  for (Eigen::Index k = 0; k < c.size(); ++k) c(k) = muscles[static_cast<std::size_t>(k)].peak_force_n;
  return c;
}

double relative_min_eigenvalue(const Eigen::MatrixXd& symmetric) {
  if (symmetric.size() == 0) return 0.0;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(symmetric, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& ev = eig.eigenvalues();
  const double scale = ev.cwiseAbs().maxCoeff();
  if (scale == 0.0) return 0.0;
  return ev.minCoeff() / scale;
}

namespace {

// How closely the segment lengths must rebuild the stored hand Jacobian's linear rows (m per rad):
// the shipped Jacobians are written to about 1e-9 m.
constexpr double segment_length_tolerance_m = 1e-6;

// The segment lengths must describe the model's own chain: the seven upper-limb DOF, the joint
// axes of a hand Jacobian, and lengths that rebuild that Jacobian's linear rows.
void check_segment_lengths(const LimbModel& model) {
  const UpperLimbLengths& l = *model.segment_lengths;
  const std::pair<double, const char*> lengths[] = {
      {l.upper_arm_m, "upper_arm"}, {l.forearm_m, "forearm"}, {l.wrist_to_hand_m, "wrist_to_hand"}};
  for (const auto& [value, key] : lengths)
    if (!(std::isfinite(value) && value > 0))
      throw ModelError(std::string("/segment_lengths_m/") + key, "a positive length (m)", number(value));
  if (model.dof_names != upper_limb_dof_names()) {
    std::string names;
    for (const auto& d : upper_limb_dof_names()) names += (names.empty() ? "" : ", ") + d;
    throw ModelError("/segment_lengths_m", "the upper-limb DOF " + names + " in that order (the chain the lengths describe)",
                     std::to_string(model.dof_count()) + " DOF starting '" + model.dof_names.front() + "'");
  }
  if (!model.hand_jacobian)
    throw ModelError("/segment_lengths_m", "a hand_jacobian beside the segment lengths (its angular rows are the joint axes)", "none");
  Eigen::MatrixXd rebuilt;
  try {
    rebuilt = upper_limb_hand_jacobian(model.hand_jacobian->bottomRows(3), l);
  } catch (const std::invalid_argument& e) {
    throw ModelError("/hand_jacobian", "joint axes (angular rows) that form an upper-limb chain", e.what());
  }
  Eigen::Index row = 0, col = 0;
  const double gap = (rebuilt.topRows(3) - model.hand_jacobian->topRows(3)).cwiseAbs().maxCoeff(&row, &col);
  if (!(gap <= segment_length_tolerance_m))
    throw ModelError("/segment_lengths_m", "lengths that rebuild the hand Jacobian's linear rows from its axes (within " +
                                               number(segment_length_tolerance_m) + " m)",
                     "a difference of " + number(gap) + " m at /hand_jacobian/" + std::to_string(row) + "/" + std::to_string(col));
}

}  // namespace

void validate(const LimbModel& model, const ValidationOptions& options) {
  const Eigen::Index n = model.dof_count();
  const Eigen::Index m = model.muscle_count();
  if (n == 0) throw ModelError("/dofs", "at least one DOF", "none");
  if (m == 0) throw ModelError("/muscles", "at least one muscle", "none");
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < i; ++j)
      if (model.dof_names[static_cast<std::size_t>(i)] == model.dof_names[static_cast<std::size_t>(j)])
        throw ModelError("/dofs/" + std::to_string(i), "a name not used before",
                         "'" + model.dof_names[static_cast<std::size_t>(i)] + "' again");
  for (Eigen::Index k = 0; k < m; ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    const std::string p = "/muscles/" + std::to_string(k);
    for (Eigen::Index j = 0; j < k; ++j)
      if (model.muscles[static_cast<std::size_t>(j)].name == mu.name)
        throw ModelError(p + "/name", "a name not used before", "'" + mu.name + "' again");
    if (!(std::isfinite(mu.t1_s) && mu.t1_s > 0)) throw ModelError(p + "/t1_s", "a positive time constant (s)", number(mu.t1_s));
    if (!(std::isfinite(mu.t2_s) && mu.t2_s > 0)) throw ModelError(p + "/t2_s", "a positive time constant (s)", number(mu.t2_s));
    if (!(std::isfinite(mu.peak_force_n) && mu.peak_force_n >= 0))
      throw ModelError(p + "/peak_force_N", "a non-negative peak force (N)", number(mu.peak_force_n));
  }
  check_shape(model.moment_arm_m, n, m, "/moment_arm_m", "a DOF x muscle matrix");
  check_finite(model.moment_arm_m, "/moment_arm_m");
  struct Named { const Eigen::MatrixXd* a; const char* pointer; const char* what; };
  const Named blocks[] = {{&model.inertia, "/inertia_kg_m2", "inertia"},
                          {&model.damping, "/damping_N_m_s_per_rad", "damping"},
                          {&model.stiffness, "/stiffness_N_m_per_rad", "stiffness"}};
  for (const auto& b : blocks) {
    check_shape(*b.a, n, n, b.pointer, std::string("a square DOF x DOF ") + b.what + " matrix");
    check_finite(*b.a, b.pointer);
    check_symmetric(*b.a, b.pointer, options.symmetry_tolerance);
  }
  const double tol = options.definiteness_tolerance;
  const double li = relative_min_eigenvalue(model.inertia);
  if (!(li > tol))
    throw ModelError("/inertia_kg_m2", "a positive definite inertia matrix",
                     "smallest eigenvalue " + number(li) + " times the largest");
  const double ld = relative_min_eigenvalue(model.damping);
  if (ld < -tol)
    throw ModelError("/damping_N_m_s_per_rad", "a positive semi-definite damping matrix",
                     "smallest eigenvalue " + number(ld) + " times the largest");
  const double lk = relative_min_eigenvalue(model.stiffness);
  if (lk < -tol)
    throw ModelError("/stiffness_N_m_per_rad", "a positive semi-definite stiffness matrix",
                     "smallest eigenvalue " + number(lk) + " times the largest");

  // Poles of I s^2 + D s + K = 0 from the first-order companion form.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  const Eigen::MatrixXd inv_i = model.inertia.inverse();
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -inv_i * model.stiffness;
  a.bottomRightCorner(n, n) = -inv_i * model.damping;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(a, false);
  const double worst = eig.eigenvalues().real().maxCoeff();
  if (!(worst < -options.stability_margin))
    throw ModelError("/stiffness_N_m_per_rad", "an asymptotically stable impedance (every pole with negative real part)",
                     "a pole with real part " + number(worst) + " 1/s");

  if (model.posture_rad.size() != 0 && model.posture_rad.size() != n)
    throw ModelError("/posture_rad", "one angle per DOF (" + std::to_string(n) + ")", std::to_string(model.posture_rad.size()) + " angles");
  if (model.hand_jacobian) {
    check_shape(*model.hand_jacobian, 6, n, "/hand_jacobian", "a 6 x DOF matrix");
    check_finite(*model.hand_jacobian, "/hand_jacobian");
  }
  if (model.segment_lengths) check_segment_lengths(model);
  if (model.feedback) check_feedback(*model.feedback, m);
}

}  // namespace tremor
