// Interventions: bounded, named design variables mapped to a modified limb model.
//
// Every kind but the tuned absorber is affine in its variables, so a design is a base model plus
//   I(x) = I0 + sum_j x_j dI_j,  D(x) = D0 + sum_j x_j dD_j,  K(x) = K0 + sum_j x_j dK_j,
//   C(x) = C0 + sum_j x_j dC_j,
// and the derivative of the model with respect to x_j is the constant (dI_j, dD_j, dK_j, dC_j).
// A device attached at a point acts through that point's Jacobian J (attachment_jacobian()): a
// mass adds m (Jv^T Jv + Jw^T T Jw) to I, a link adds k r^T r to K and c r^T r to D, r being the
// row that maps q to the link's stretch. A tuned absorber adds the frequency-dependent
//   Z(jw) += r^T z_a(jw) r   (absorber.hpp)
// on the coordinate y = r q it is attached to: the exact effect of its own degree of freedom, with
// no extra state. DesignMap::dynamic_stiffness() gives that term and augmented_model() the same
// absorbers as extra DOF (for modes and the time domain).
#pragma once

#include "tremor/interventions/absorber.hpp"
#include "tremor/model/kinematics.hpp"
#include "tremor/model/limb_model.hpp"

#include <Eigen/Core>

#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace tremor {

enum class InterventionKind {
  joint_impedance,  ///< added inertia (kg m^2), damping (N m s/rad), stiffness (N m/rad) at one DOF
  point_mass,       ///< a mass (kg) at the hand: dI = m (Jv^T Jv + rho^2 Jw^T Jw)
  muscle_gain,      ///< C_k scaled by (1 - r): toxin, or the tremorogenic share removed by stimulation
  attached_mass,    ///< a rigid mass (kg) at a point on the arm, with its rotational inertia
  tuned_absorber,   ///< a mass on a spring and damper, along a direction at a point or about an axis
  viscoelastic_link,  ///< a spring and damper between two points on the arm, or across one joint
};
std::string to_string(InterventionKind kind);
InterventionKind parse_intervention_kind(const std::string& name);  ///< throws std::invalid_argument

/// Where a device acts (attached_mass, tuned_absorber, viscoelastic_link).
enum class SiteKind {
  dof,       ///< on one DOF's coordinate q_i (rotational; needs no kinematics)
  point,     ///< at a point on a segment; a translational device acts along `direction`
  rotation,  ///< about a joint's axis, on the segment that joint turns (the segment's absolute rotation)
  span,      ///< between two points, along the line joining them
};
std::string to_string(SiteKind kind);

struct DeviceSite {
  SiteKind kind = SiteKind::dof;
  std::string dof;            ///< dof: the DOF; rotation: the joint whose axis (the segment it turns)
  AttachmentPoint point;      ///< point, and span's first end
  AttachmentPoint second;     ///< span's second end
  /// point, translational devices: a unit vector, in the world frame (kinematics.hpp) or, with
  /// segment_frame, in the segment's frame (x along the segment from its proximal joint, y along
  /// its proximal flexion axis SFE, EFE or WFE made orthogonal to x, z = x cross y).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  bool segment_frame = false;
  bool directed = false;      ///< point: whether the device acts along `direction` (an absorber), or at the point as a whole (a mass)
  /// "FPS", "forearm 0.200 m", "forearm 0.200 m along x", "forearm 0.050 m to hand 0.040 m", ...
  std::string label() const;
};

/// The row r of the coordinate y = r q that a device at `site` acts on, on `model` (m per rad for a
/// point or a link, rad per rad for a rotation or a DOF). Throws DesignError, prefixed by `who`,
/// for a site the model cannot place: no hand Jacobian or segment lengths (for a site on a
/// segment), an unknown DOF, a distance beyond the segment, a direction that is not a unit vector,
/// a link whose ends coincide, or a coordinate that no joint moves.
Eigen::RowVectorXd device_row(const LimbModel& model, const DeviceSite& site, const std::string& who);

/// The 6 x n Jacobian of a point on the arm of `model` (attachment_jacobian() with the model's
/// joint axes and segment lengths). Throws DesignError, prefixed by `who`, when the model has no
/// hand Jacobian or segment lengths, or the distance lies beyond the segment.
Eigen::MatrixXd device_jacobian(const LimbModel& model, const AttachmentPoint& point, const std::string& who);

/// One continuous design variable with its bounds (both inclusive) and a value (the amount to
/// evaluate, or the optimiser's start).
struct DesignVariable {
  std::string name;  ///< "inertia", "damping", "stiffness", "mass", "reduction"
  std::string unit;  ///< "kg m^2", "N m s/rad", "N m/rad", "kg", "1"
  double lower = 0, upper = 0, value = 0;
};

struct Intervention {
  InterventionKind kind = InterventionKind::joint_impedance;
  /// DOF name (joint_impedance), "hand" (point_mass), or muscle name (muscle_gain).
  std::string where;
  std::vector<DesignVariable> variables;
  /// point_mass, attached_mass: radius of gyration (m) of the object about its centre, so that its
  /// rotational inertia m rho^2 adds through the angular rows of the Jacobian. tuned_absorber on a
  /// rotational site (dof, rotation): the absorber's inertia about its axis is m rho^2 (rho > 0).
  double radius_of_gyration_m = 0.0;
  /// attached_mass: instead of rho, the rotational inertia per kg (m^2, 3 x 3, world frame).
  std::optional<Eigen::Matrix3d> inertia_per_kg_m2;
  /// attached_mass, tuned_absorber, viscoelastic_link: where it acts.
  DeviceSite site;

  std::string label() const;  ///< e.g. "joint_impedance@WFE", "point_mass@hand", "muscle_gain@ECU"
};

/// Thrown when a design cannot be applied (unknown names, no Jacobian, bounds) or makes the model
/// unphysical; `what()` says which intervention and why.
class DesignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A design: interventions whose variables, concatenated in order, form x.
struct Design {
  std::vector<Intervention> interventions;
  Eigen::Index variable_count() const;
  Eigen::VectorXd values() const;        ///< the variables' `value`s
  Eigen::VectorXd lower_bounds() const;
  Eigen::VectorXd upper_bounds() const;
  std::vector<std::string> variable_labels() const;  ///< "joint_impedance@WFE.damping", ...
};

/// The constant derivative of the model with respect to one design variable.
struct ModelDirection {
  Eigen::MatrixXd inertia, damping, stiffness;  ///< n x n
  Eigen::VectorXd peak_force;                   ///< m
  /// Index of the single DOF whose diagonal is touched (joint_impedance), or -1 for a general
  /// direction; lets the objectives use rank-one updates.
  Eigen::Index dof = -1;
};

/// A tuned absorber of a design, resolved on the base model: the row r of the coordinate it acts on
/// and where its variables sit in x.
struct AbsorberSite {
  std::string label;
  Eigen::RowVectorXd row;        ///< y = r q (m, or rad for a rotational absorber)
  bool rotational = false;       ///< y an angle: its inertia is mass * rho^2, its stroke in degrees
  double inertia_per_kg = 1.0;   ///< 1 (translational) or rho^2 (m^2)
  Eigen::Index mass = -1, tuning = -1, damping_ratio = -1;  ///< indices into x
  /// The absorber at x: inertia m_a (kg, or kg m^2), tuning (Hz), damping ratio.
  double inertia(const Eigen::VectorXd& x) const { return inertia_per_kg * x(mass); }
};

/// z_a and its derivatives with respect to the inertia m_a, the tuning f_a (Hz) and the damping
/// ratio, and the stroke transfer rho = (z - y) / y with its derivatives, at w (rad/s).
struct AbsorberTerms {
  std::complex<double> z, dz_dinertia, dz_dtuning, dz_ddamping;
  std::complex<double> stroke, dstroke_dtuning, dstroke_ddamping;
};
AbsorberTerms absorber_terms(double inertia, double tuning_hz, double damping_ratio, double omega);

/// A design bound to one base model: the directions, and the modified model for any x.
class DesignMap {
 public:
  /// Throws DesignError naming the intervention for unknown DOF or muscle, a point mass on a
  /// model without a hand Jacobian, reversed or negative bounds, or a reduction bound above 1.
  DesignMap(const LimbModel& base, Design design);

  const LimbModel& base() const { return base_; }
  const Design& design() const { return design_; }
  Eigen::Index size() const { return static_cast<Eigen::Index>(directions_.size()); }
  const ModelDirection& direction(Eigen::Index j) const { return directions_[static_cast<std::size_t>(j)]; }

  /// The modified model (not validated).
  LimbModel apply(const Eigen::VectorXd& x) const;
  /// The modified model, validated: throws DesignError if it is unphysical (I indefinite, the
  /// system unstable, a negative gain) with the reason. validate()'s eigen-decompositions cost
  /// more than the objective, so they are skipped where they provably pass: x within the bounds
  /// (every direction adds a positive semi-definite term, or removes at most a whole gain) of a
  /// base with I, D and K positive definite, where the bounds
  ///   lambda_min(X(x)) >= lambda_min(X0),  lambda_max(X(x)) <= lambda_max(X0) + sum_j x_j |dX_j|_2
  /// keep I's relative smallest eigenvalue above validate()'s tolerance, and every pole's real
  /// part below -min(lambda_min(D) / (2 lambda_max(I)), lambda_min(K) / lambda_max(D)) (the
  /// Rayleigh-quotient bound for the quadratic eigenproblem with I, D, K PD) stays below
  /// -stability_margin; each with a safety factor of 10.
  LimbModel apply_checked(const Eigen::VectorXd& x) const;

  /// The tuned absorbers of the design, in order.
  const std::vector<AbsorberSite>& absorbers() const { return absorbers_; }
  /// sum over absorbers of r^T z_a(jw) r at x (n x n): what they add to Z(jw). Zero without absorbers.
  Eigen::MatrixXcd dynamic_stiffness(const Eigen::VectorXd& x, double omega) const;
  /// `applied` (apply(x) or apply_checked(x)) as the absorbers make it look at one frequency: their
  /// term's real part added to K and its imaginary part over w to D. G of this model at w is G of
  /// the design at w; at other frequencies it means nothing. `applied` itself when there are none.
  LimbModel at_frequency(const LimbModel& applied, const Eigen::VectorXd& x, double omega) const;
  /// The design with each absorber as an extra DOF "absorber: <label>" (its displacement, m or rad),
  /// coupled through its spring and damper; zero moment arms and hand Jacobian columns there, no
  /// segment lengths. Its G on the limb's DOF equals the design's (Schur complement); it has the
  /// modes, impulse response and time-domain behaviour of the limb with its absorbers.
  LimbModel augmented_model(const Eigen::VectorXd& x) const;

  /// Added mass (kg) and weakness (sum of r_k times peak force, N) of a design vector; both affine.
  double added_mass_kg(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) const;
  double weakness_n(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) const;

 private:
  LimbModel base_;
  Design design_;
  std::vector<ModelDirection> directions_;
  Eigen::VectorXd mass_per_unit_, weakness_per_unit_;
  Eigen::VectorXd lower_, upper_;
  bool base_definite_ = false;  ///< I, D and K of the base model positive definite
  double lmin_i_ = 0, lmax_i_ = 0, lmin_d_ = 0, lmax_d_ = 0, lmin_k_ = 0;
  Eigen::VectorXd norm_di_, norm_dd_;  ///< spectral norms of each direction's dI, dD
  std::vector<AbsorberSite> absorbers_;
  bool provably_physical(const Eigen::VectorXd& x) const;
};

}  // namespace tremor
