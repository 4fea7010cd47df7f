// The reflex loop closed around the limb: exact delays, the push-through form, the loop transfer.
//
// With the feedback of ReflexFeedback (limb_model.hpp), A = diag(C_k h_k), h_k = 1 / ((1 + s t1)(1 + s t2)),
// De = diag(exp(-s te_k)), the tendon-organ return w_k = 1 + g gamma h_k exp(-s (te_k + ta_k + t_gto))
// (C_k cancels) and P = (kP + kD s) diag(exp(-s ta)) S, the muscle forces obey
//   (W + A De P M^T Z^-1 M) f = A u,         u the command at the muscle,
// an m x m loop. Pushing M through it (Y (I + X Y)^-1 = (I + Y X)^-1 Y) leaves an n x n one:
//   q = Z_cl^-1 M diag(C_k h_k c_k) u,   Z_cl = Z + Zr,   Zr = M diag(C_k gamma_k) S M^T,
//   gamma_k = h_k exp(-s (te_k + ta_k)) (kP + kD s) / w_k,   c_k = 1 / w_k
// (c_k times exp(-s te_k) with the command at the spinal cord). The reflexes act as a dynamic
// stiffness Zr(jw), complex and not symmetric, added to the limb's. The loop transfer is
// L = Z^-1 Zr (n x n, at the DOF) and the sensitivity (I + L)^-1 = Z_cl^-1 Z; the whole loop's
// return difference is det(W) det(I + L) (Sylvester's determinant identity).
#pragma once

#include "tremor/model/limb_model.hpp"

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace tremor {

/// The loop's diagonal terms at one frequency (each an m-vector); see the header comment.
struct ReflexTerms {
  Eigen::VectorXcd tendon_return;      ///< w_k (1 when the tendon organs are off)
  Eigen::VectorXcd spindle_per_force;  ///< gamma_k at the model's kP (per N of peak force)
  Eigen::VectorXcd command_factor;     ///< c_k
};

/// The terms of `feedback` on muscles `muscles` at w (rad/s) with spindle scale kP (kD = r kP).
ReflexTerms reflex_terms(const ReflexFeedback& feedback, const std::vector<Muscle>& muscles, double omega_rad_s,
                         double spindle_scale);
/// The same for a model with feedback (its own kP); throws std::invalid_argument without feedback.
ReflexTerms reflex_terms(const LimbModel& model, double omega_rad_s);

/// S M^T (m x n): the spindle drive per unit joint displacement at unit scale and no delay.
Eigen::MatrixXd spindle_stretch_map(const LimbModel& model);

/// Zr(jw) = M diag(C_k gamma_k) S M^T (n x n, N m/rad) at the model's kP, or at `spindle_scale`.
Eigen::MatrixXcd reflex_stiffness(const LimbModel& model, double omega_rad_s);
Eigen::MatrixXcd reflex_stiffness(const LimbModel& model, double omega_rad_s, double spindle_scale);

/// L(jw) = Z^-1 Zr (n x n, dimensionless) at the model's kP.
Eigen::MatrixXcd loop_transfer(const LimbModel& model, double omega_rad_s);
/// (I + L(jw))^-1 = Z_cl^-1 Z (n x n): how much of a disturbance at the DOF the reflexes leave.
Eigen::MatrixXcd loop_sensitivity(const LimbModel& model, double omega_rad_s);

/// The closed-loop G (n x m) through the muscle-space loop (W + A De P M^T Z^-1 M) f = A u, an
/// m x m solve: the route without push-through, for tests and as the reference of the n x n one.
Eigen::MatrixXcd closed_loop_by_muscles(const LimbModel& model, double omega_rad_s);

/// The model with its loop closed at spindle scale kP and tendon-organ scale g (a copy; the model
/// needs feedback: std::invalid_argument otherwise). Not checked for stability (stability.hpp).
LimbModel with_loop(const LimbModel& model, bool closed, double spindle_scale, double gto_scale);

}  // namespace tremor
