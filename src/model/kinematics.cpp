#include "tremor/model/kinematics.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace tremor {

namespace {

constexpr double axis_norm_tolerance = 1e-6;

void check_axes(const Eigen::Matrix3Xd& axes) {
  if (!axes.allFinite()) throw std::invalid_argument("joint axes: expected finite entries");
  for (Eigen::Index i = 0; i < axes.cols(); ++i) {
    const double norm = axes.col(i).norm();
    if (std::abs(norm - 1.0) > axis_norm_tolerance)
      throw std::invalid_argument("joint axis " + std::to_string(i) + ": expected a unit vector, found norm " +
                                  std::to_string(norm));
  }
}

}  // namespace

Eigen::MatrixXd serial_chain_jacobian(const Eigen::Matrix3Xd& axes, const Eigen::Matrix3Xd& joint_points,
                                      const Eigen::Vector3d& hand_point) {
  if (axes.cols() != joint_points.cols())
    throw std::invalid_argument("serial chain: " + std::to_string(axes.cols()) + " axes but " +
                                std::to_string(joint_points.cols()) + " joint points");
  check_axes(axes);
  if (!joint_points.allFinite() || !hand_point.allFinite())
    throw std::invalid_argument("serial chain: expected finite joint and hand points");
  const Eigen::Index n = axes.cols();
  Eigen::MatrixXd jacobian(6, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d axis = axes.col(i);
    const Eigen::Vector3d lever = hand_point - joint_points.col(i);
    jacobian.block<3, 1>(0, i) = axis.cross(lever);
    jacobian.block<3, 1>(3, i) = axis;
  }
  return jacobian;
}

const std::vector<std::string>& upper_limb_dof_names() {
  static const std::vector<std::string> names{"SFE", "SAA", "SIER", "EFE", "FPS", "WFE", "WRUD"};
  return names;
}

UpperLimbChain upper_limb_chain(const Eigen::Matrix3Xd& axes, const UpperLimbLengths& lengths) {
  if (axes.cols() != 7)
    throw std::invalid_argument("upper-limb chain: expected 7 joint axes (SFE SAA SIER EFE FPS WFE WRUD), found " +
                                std::to_string(axes.cols()));
  check_axes(axes);
  for (double length : {lengths.upper_arm_m, lengths.forearm_m, lengths.wrist_to_hand_m})
    if (!(length > 0.0) || !std::isfinite(length))
      throw std::invalid_argument("upper-limb chain: segment lengths must be positive and finite, found " +
                                  std::to_string(length));
  enum { SFE, SAA, SIER, EFE, FPS, WFE, WRUD };
  UpperLimbChain chain;
  chain.upper_arm_dir = -axes.col(SIER);
  chain.forearm_dir = -axes.col(FPS);
  const Eigen::Vector3d hand = axes.col(WRUD).cross(axes.col(WFE));
  if (hand.norm() < 1e-6) throw std::invalid_argument("upper-limb chain: the WFE and WRUD axes are parallel");
  chain.hand_dir = hand.normalized();
  chain.shoulder = Eigen::Vector3d::Zero();
  chain.elbow = chain.shoulder + lengths.upper_arm_m * chain.upper_arm_dir;
  chain.wrist = chain.elbow + lengths.forearm_m * chain.forearm_dir;
  chain.hand = chain.wrist + lengths.wrist_to_hand_m * chain.hand_dir;
  chain.joint_points.resize(3, 7);
  chain.joint_points.col(SFE) = chain.shoulder;
  chain.joint_points.col(SAA) = chain.shoulder;
  chain.joint_points.col(SIER) = chain.shoulder;
  chain.joint_points.col(EFE) = chain.elbow;
  chain.joint_points.col(FPS) = chain.elbow;
  chain.joint_points.col(WFE) = chain.wrist;
  chain.joint_points.col(WRUD) = chain.wrist;
  return chain;
}

Eigen::MatrixXd upper_limb_hand_jacobian(const Eigen::Matrix3Xd& axes, const UpperLimbLengths& lengths) {
  const UpperLimbChain chain = upper_limb_chain(axes, lengths);
  return serial_chain_jacobian(axes, chain.joint_points, chain.hand);
}

}  // namespace tremor
