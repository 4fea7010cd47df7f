// State-space form of the whole limb model, built from the same data as the direct response.
//
// State x = [f (m), f' (m), q (n), q' (n)], 2 states per muscle and 2 per DOF:
//   f''  = (C u - f - (t1 + t2) f') / (t1 t2)
//   q''  = I^-1 (M f - D q' - K q)
// Outputs are the displacement q (rad); force f (N) and torque M f (N m) are offered too.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/frequency_response.hpp"

#include <Eigen/Core>

#include <complex>

namespace tremor {

struct StateSpace {
  Eigen::MatrixXd a;             ///< N x N, N = 2 m + 2 n
  Eigen::MatrixXd b;             ///< N x inputs (activity in a.u., or torque in N m)
  Eigen::MatrixXd displacement;  ///< n x N output map to q (rad)
  Eigen::MatrixXd force;         ///< m x N output map to f (N)
  Eigen::MatrixXd torque;        ///< n x N output map to tau = M f (N m)
  Eigen::Index state_count() const { return a.rows(); }
};

/// `input` chooses what drives the model: Submodel::full (muscle activity, the default, states as
/// above) or Submodel::impedance (joint torque in N m straight into the impedance block, the
/// Davidson & Charles 2017 study: states [q, q'], b = [0; I^-1], force and torque maps empty and
/// the identity respectively).
StateSpace state_space(const LimbModel& model, Submodel input = Submodel::full);

/// G(jw) = C (jw I - A)^-1 B for the displacement output: an independent route to the
/// direct solve, used by the tests.
Eigen::MatrixXcd state_space_response(const StateSpace& ss, double omega_rad_s);

/// Modal (partial-fraction) form of the impedance block, G3(s) = sum_r c_r b_r^T / (s - lambda_r),
/// from the eigenvectors of its 2n x 2n companion matrix [0 1; -I^-1 K  -I^-1 D]. Its 2n poles are
/// distinct for the shipped models, so the expansion is exact; the muscles' identical poles are
/// kept out of the eigenproblem (they are applied as the scalar gains of G1).
struct ModalForm {
  Eigen::VectorXcd poles;         ///< lambda_r (1/s), 2n of them
  Eigen::MatrixXcd output_modes;  ///< n x 2n: displacement rows of the eigenvectors V
  Eigen::MatrixXcd input_modes;   ///< 2n x n: V^-1 [0; I^-1]
};
ModalForm modal_form(const LimbModel& model);
/// G(jw) (n x m) as the modal sum of G3 times M diag(G1): a third route to the direct solve.
Eigen::MatrixXcd modal_response(const LimbModel& model, const ModalForm& modes, double omega_rad_s);

}  // namespace tremor
