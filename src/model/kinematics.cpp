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

Segment parse_segment(const std::string& name) {
  if (name == "upper_arm") return Segment::upper_arm;
  if (name == "forearm") return Segment::forearm;
  if (name == "hand") return Segment::hand;
  throw std::invalid_argument("unknown segment '" + name + "' (expected upper_arm, forearm or hand)");
}

std::string to_string(Segment segment) {
  switch (segment) {
    case Segment::upper_arm: return "upper_arm";
    case Segment::forearm: return "forearm";
    case Segment::hand: return "hand";
  }
  return "?";
}

Eigen::Vector3d attachment_position(const UpperLimbChain& chain, const AttachmentPoint& point) {
  switch (point.segment) {
    case Segment::upper_arm: return chain.shoulder + point.distance_m * chain.upper_arm_dir + point.offset_m;
    case Segment::forearm: return chain.elbow + point.distance_m * chain.forearm_dir + point.offset_m;
    case Segment::hand: return chain.wrist + point.distance_m * chain.hand_dir + point.offset_m;
  }
  return chain.hand;
}

Eigen::MatrixXd attachment_jacobian(const Eigen::Matrix3Xd& axes, const AttachmentPoint& point, const UpperLimbLengths& lengths) {
  const UpperLimbChain chain = upper_limb_chain(axes, lengths);
  const double length = point.segment == Segment::upper_arm ? lengths.upper_arm_m
                        : point.segment == Segment::forearm ? lengths.forearm_m
                                                            : lengths.wrist_to_hand_m;
  if (!(point.distance_m >= 0.0 && point.distance_m <= length) || !point.offset_m.allFinite())
    throw std::invalid_argument("attachment on the " + to_string(point.segment) + ": expected a distance from 0 to " +
                                std::to_string(length) + " m and a finite offset, found " + std::to_string(point.distance_m) + " m");
  Eigen::MatrixXd jacobian = serial_chain_jacobian(axes, chain.joint_points, attachment_position(chain, point));
  // The joints that carry the segment: the shoulder's three for the upper arm, then the elbow's
  // two for the forearm, then the wrist's two for the hand.
  const Eigen::Index moving = point.segment == Segment::upper_arm ? 3 : point.segment == Segment::forearm ? 5 : 7;
  jacobian.rightCols(7 - moving).setZero();
  return jacobian;
}

}  // namespace tremor
