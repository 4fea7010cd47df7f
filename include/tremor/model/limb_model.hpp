// The linear upper-limb tremor model of Corie & Charles (2019): an immutable description.
//
// Three submodels in series map tremorogenic muscle activity u (a.u., one per muscle) to joint
// displacement q (rad, one per degree of freedom):
//   excitation-contraction  t1 t2 f'' + (t1 + t2) f' + f = C u      (per muscle, N)
//   geometry                tau = M f                               (N m)
//   impedance               I q'' + D q' + K q = tau                (Davidson & Charles 2017)
// The model knows nothing of files, optimisers or reports.
#pragma once

#include "tremor/model/kinematics.hpp"

#include <Eigen/Core>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tremor {

/// Thrown when a model (or a modified model) is unphysical or inconsistent. `pointer` is a JSON
/// pointer into the model's file format ("/inertia_kg_m2/2/3"), so that the io layer can name the
/// offending entry; `expected` and `found` are short human-readable phrases.
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string pointer, std::string expected, std::string found);
  const std::string& pointer() const noexcept { return pointer_; }
  const std::string& expected() const noexcept { return expected_; }
  const std::string& found() const noexcept { return found_; }

 private:
  std::string pointer_, expected_, found_;
};

/// Tolerances used by validate(). Symmetry is relative to the largest |entry| of the matrix.
struct ValidationOptions {
  double symmetry_tolerance = 1e-9;
  /// Eigenvalues of I must exceed this times its largest eigenvalue; D and K may not fall below
  /// -this times their largest eigenvalue (positive semi-definite up to round-off).
  double definiteness_tolerance = 1e-12;
  /// Every pole of the impedance block must have real part below -this (1/s).
  double stability_margin = 1e-9;
};

/// One muscle's excitation-contraction dynamics and gain.
struct Muscle {
  std::string name;
  double t1_s = 0.030;        ///< first activation time constant (s)
  double t2_s = 0.040;        ///< second activation time constant (s)
  double peak_force_n = 0.0;  ///< C_k: gain from activity (a.u.) to force (N)
};

/// Where the command (the tremorogenic input) enters a closed loop: at the muscle, after the
/// efferent delay (so that with no feedback the closed loop is the open-loop model exactly), or
/// at the spinal cord, before it (the source's structure: each muscle's column then carries the
/// extra factor exp(-j w efferent_delay_k), a phase that changes no single pair's magnitude).
enum class CommandEntry { muscle, spinal_cord };

/// The reflex loop of the lab's closed-loop model (Syndergaard, Free, Farina & Charles 2025, PLOS
/// Comput Biol 21(6):e1013183). With u_k the drive of muscle k, f_k its force and q = Z^-1 M f:
///   f_k = C_k / ((1 + s t1)(1 + s t2)) exp(-s te_k) u_k            (efferent path)
///   u_k -= g (gamma / C_k) exp(-s (ta_k + t_gto)) f_k              (tendon organs, per muscle)
///   u_i += (kP + kD s) exp(-s ta_i) sum_j S_ij (-M^T q)_j          (spindles, kD = r kP)
/// with te_k = efferent_k + central / 2, ta_k = afferent_k + central / 2. Sizes: m muscles.
struct ReflexFeedback {
  Eigen::MatrixXd spindle_gains;     ///< S, m x m: row i the drive changed, column j the stretch sensed (a.u. per m)
  double derivative_to_proportional = 0.1;  ///< r = kD / kP (s)
  Eigen::VectorXd efferent_s;        ///< m efferent conduction delays (s), without the central share
  Eigen::VectorXd afferent_s;        ///< m afferent conduction delays (s), without the central share
  double central_delay_s = 0.0;      ///< split equally between the efferent and afferent paths
  double gto_gain_numerator = 1.27;  ///< gamma: the tendon-organ gain is gamma / C_k (a.u. per N)
  double gto_extra_delay_s = 0.0;    ///< t_gto, added to the afferent delay of the tendon-organ path
  std::string provenance;
  // The loop's state, which a problem sets (a model file may carry it too):
  bool closed = false;               ///< whether responses close the loop (false: the open-loop model)
  double spindle_scale = 0.0;        ///< kP (a.u. per a.u. of S)
  double gto_scale = 0.0;            ///< g: 0 tendon organs off, 1 on
  CommandEntry command = CommandEntry::muscle;

  double efferent_delay_s(Eigen::Index k) const { return efferent_s(k) + 0.5 * central_delay_s; }
  double afferent_delay_s(Eigen::Index k) const { return afferent_s(k) + 0.5 * central_delay_s; }
};

/// A limb model in one posture. Sizes: n = dof_names.size(), m = muscles.size().
struct LimbModel {
  std::string name;
  std::string provenance;
  std::vector<std::string> dof_names;  ///< n names, in the order of q
  std::vector<Muscle> muscles;         ///< m muscles, in the order of u
  Eigen::MatrixXd moment_arm_m;        ///< M, n x m (m): tau = M f
  Eigen::MatrixXd inertia;             ///< I, n x n (kg m^2), symmetric positive definite
  Eigen::MatrixXd damping;             ///< D, n x n (N m s/rad), symmetric positive semi-definite
  Eigen::MatrixXd stiffness;           ///< K, n x n (N m/rad), symmetric positive semi-definite
  Eigen::VectorXd posture_rad;         ///< n joint angles (rad), or empty when not known
  std::optional<Eigen::MatrixXd> hand_jacobian;  ///< 6 x n: hand linear (m/rad) then angular rows
  std::string hand_jacobian_provenance;
  /// The upper-limb chain's segment lengths (m), when known. With the joint axes (the hand
  /// Jacobian's angular rows) they give the Jacobian of any point on the arm, so that devices can be
  /// attached anywhere (attachment_jacobian()); validate() checks that they reproduce the hand
  /// Jacobian's linear rows.
  std::optional<UpperLimbLengths> segment_lengths;
  /// The reflex loop, when known; its `closed` decides whether responses are open- or closed-loop.
  std::optional<ReflexFeedback> feedback;

  /// Whether responses of this model close the reflex loop.
  bool closed_loop() const { return feedback && feedback->closed; }

  Eigen::Index dof_count() const { return static_cast<Eigen::Index>(dof_names.size()); }
  Eigen::Index muscle_count() const { return static_cast<Eigen::Index>(muscles.size()); }

  /// Index of a DOF or muscle by name; throws std::invalid_argument naming the candidates.
  Eigen::Index dof_index(const std::string& dof) const;
  Eigen::Index muscle_index(const std::string& muscle) const;
  std::vector<std::string> muscle_names() const;

  Eigen::VectorXd peak_forces_n() const;  ///< C as an m-vector (N)
};

/// Checks dimensions, finiteness, symmetry and definiteness of I, D, K, positive time constants
/// and asymptotic stability of the impedance block. Throws ModelError for the first failure.
void validate(const LimbModel& model, const ValidationOptions& options = {});

/// Smallest eigenvalue of a symmetric matrix relative to its largest |eigenvalue| (0 for a zero
/// matrix). Used by validate() and by the intervention layer to explain a refusal.
double relative_min_eigenvalue(const Eigen::MatrixXd& symmetric);

}  // namespace tremor
