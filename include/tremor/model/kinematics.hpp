// Hand Jacobians from the kinematic chain: what a point mass at the hand adds to the coupled
// inertia (dI = m Jv^T Jv) needs the hand's linear Jacobian Jv in the model's posture.
//
// Frame (found by reading the averaged posture-1 Jacobian of limb-parameters.json, and confirmed
// on all seven averaged postures): a right arm, origin at the shoulder centre, ISB-like axes
//   x anterior (forward), y superior (up), z lateral (to the right, away from the trunk).
// In the published default posture (shoulder angles 0, elbow flexed 90 deg, forearm mid
// pronation-supination, wrist neutral) the upper arm hangs along -y, the forearm and the hand
// point forward along +x (thumb up, palm facing medially, -z), and the joint axes (the angular
// rows of the Jacobian, positive in the direction listed first in each DOF name) are
//   SFE +z, SAA +x, SIER +y, EFE +z, FPS -x, WFE +y, WRUD -z.
// For example, flexion about +z swings the hanging upper arm forward (+z x -y = +x); pronation
// about -x turns the medial palm downwards; ulnar deviation about -z lowers the hand.
//
// In every averaged posture the segments lie along these axes: the humerus along the internal-
// rotation axis (upper arm direction = -SIER axis), the forearm along the pronation axis
// (forearm direction = -FPS axis) and the hand perpendicular to both wrist axes
// (hand direction = WRUD axis x WFE axis, normalised). The hand point is on the forearm's long axis
// when the wrist is neutral, so the FPS column of the linear Jacobian is zero there, as it is in the
// averaged P1 Jacobian.
//
// Lengths: the averaged (male/female 50th percentile) postures' Jacobians imply upper arm
// 0.269665 m, forearm 0.258237 m and wrist to hand point 0.079519 m (P1: linear entries 0.26967 =
// upper arm, 0.33776 = forearm + hand, 0.07952 = hand; all seven postures agree to 4e-16 m with
// these). Upper arm and forearm lie between the female (0.2558, 0.2457) and male (0.2853, 0.2723)
// values, 47% of the way from female to male; the hand length lies above both (0.0725 female,
// 0.069 male), so that source's hand point is not the hand centre of mass of these tables.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tremor {

/// The 6 x n Jacobian of a point on a serial chain of n revolute joints: column i is
/// [axis_i x (hand_point - joint_point_i); axis_i], i.e. hand linear velocity (m/s per rad/s) in
/// rows 0-2, angular velocity (rad/s per rad/s) in rows 3-5. `axes` holds n unit axis vectors
/// (3 x n, the angular rows, taken as given), `joint_points` any point on each axis (3 x n, m).
/// Throws std::invalid_argument for mismatched sizes, non-finite entries or an axis whose norm
/// differs from 1 by more than 1e-6.
Eigen::MatrixXd serial_chain_jacobian(const Eigen::Matrix3Xd& axes, const Eigen::Matrix3Xd& joint_points,
                                      const Eigen::Vector3d& hand_point);

/// Segment lengths of the upper limb (m). The defaults are the male 50th percentile of
/// limb-parameters.json (segment_lengths_m.male_50th), as used by the published default model.
struct UpperLimbLengths {
  double upper_arm_m = 0.2853;       ///< shoulder centre to elbow
  double forearm_m = 0.2723;         ///< elbow to wrist
  double wrist_to_hand_m = 0.069;    ///< wrist to the hand point (hand centre of mass)
};

/// The DOF order the upper-limb chain expects: SFE, SAA, SIER, EFE, FPS, WFE, WRUD.
const std::vector<std::string>& upper_limb_dof_names();

/// The chain's points and segment directions in the posture the axes describe (frame above).
struct UpperLimbChain {
  Eigen::Vector3d shoulder, elbow, wrist, hand;               ///< positions (m), shoulder at 0
  Eigen::Vector3d upper_arm_dir, forearm_dir, hand_dir;       ///< unit segment directions
  Eigen::Matrix3Xd joint_points;                              ///< 3 x 7: where each joint's axis passes
};

/// Builds the chain from the 3 x 7 joint axes (DOF order of upper_limb_dof_names()):
/// upper_arm_dir = -axis(SIER), forearm_dir = -axis(FPS), hand_dir = axis(WRUD) x axis(WFE)
/// (normalised); elbow = shoulder + upper_arm * upper_arm_dir, wrist = elbow + forearm *
/// forearm_dir, hand = wrist + wrist_to_hand * hand_dir. SFE, SAA and SIER act at the shoulder
/// centre, EFE and FPS at the elbow, WFE and WRUD at the wrist. Throws std::invalid_argument
/// for a wrong size, non-unit axes, parallel wrist axes or non-positive lengths.
UpperLimbChain upper_limb_chain(const Eigen::Matrix3Xd& axes, const UpperLimbLengths& lengths = {});

/// The 6 x 7 hand Jacobian of the upper limb: serial_chain_jacobian() over upper_limb_chain().
/// Its angular rows are `axes` unchanged.
Eigen::MatrixXd upper_limb_hand_jacobian(const Eigen::Matrix3Xd& axes, const UpperLimbLengths& lengths = {});

/// The segments of the upper-limb chain a device can be attached to.
enum class Segment { upper_arm, forearm, hand };
Segment parse_segment(const std::string& name);  ///< "upper_arm", "forearm", "hand"; throws std::invalid_argument
std::string to_string(Segment segment);

/// A point on a segment: `distance_m` along the segment from its proximal joint (shoulder centre,
/// elbow, wrist), plus an optional `offset_m` in the world frame (above) of the posture.
struct AttachmentPoint {
  Segment segment = Segment::hand;
  double distance_m = 0.0;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
};

/// Where the point is in the posture the axes describe (m, shoulder centre at the origin).
Eigen::Vector3d attachment_position(const UpperLimbChain& chain, const AttachmentPoint& point);

/// The 6 x 7 Jacobian of an attachment point: the columns of the joints proximal to its segment
/// are serial_chain_jacobian()'s, the others zero (a joint beyond the point does not move it).
/// At the hand segment's end (distance = wrist_to_hand_m) it is upper_limb_hand_jacobian().
/// Throws std::invalid_argument for a negative or non-finite distance, or one beyond the segment's
/// length, besides upper_limb_chain()'s errors.
Eigen::MatrixXd attachment_jacobian(const Eigen::Matrix3Xd& axes, const AttachmentPoint& point, const UpperLimbLengths& lengths = {});

}  // namespace tremor
