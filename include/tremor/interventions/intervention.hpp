// Interventions: bounded, named design variables mapped to a modified limb model.
//
// Every intervention here is affine in its variables, so a design is a base model plus
//   I(x) = I0 + sum_j x_j dI_j,  D(x) = D0 + sum_j x_j dD_j,  K(x) = K0 + sum_j x_j dK_j,
//   C(x) = C0 + sum_j x_j dC_j,
// and the derivative of the model with respect to x_j is the constant (dI_j, dD_j, dK_j, dC_j).
#pragma once

#include "tremor/model/limb_model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tremor {

enum class InterventionKind {
  joint_impedance,  ///< added inertia (kg m^2), damping (N m s/rad), stiffness (N m/rad) at one DOF
  point_mass,       ///< a mass (kg) at the hand: dI = m (Jv^T Jv + rho^2 Jw^T Jw)
  muscle_gain,      ///< C_k scaled by (1 - r): toxin, or the tremorogenic share removed by stimulation
};
std::string to_string(InterventionKind kind);
InterventionKind parse_intervention_kind(const std::string& name);  ///< throws std::invalid_argument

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
  /// point_mass only: radius of gyration (m) of the object about its centre, so that its
  /// rotational inertia m rho^2 adds through the angular rows of the Jacobian.
  double radius_of_gyration_m = 0.0;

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
  bool provably_physical(const Eigen::VectorXd& x) const;
};

}  // namespace tremor
