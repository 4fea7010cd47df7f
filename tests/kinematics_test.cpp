#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/kinematics.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace tremor;

namespace {

// Segment lengths implied by the averaged (male/female 50th percentile) posture Jacobians:
// P1's linear entries are upper arm (0.26967), forearm + hand (0.33776) and hand (0.07952).
const UpperLimbLengths averaged_lengths{0.26966525152281245, 0.3377558116693713 - 0.07951889930429121,
                                        0.07951889930429121};
const UpperLimbLengths male_lengths{0.2853, 0.2723, 0.069};  // segment_lengths_m.male_50th

Eigen::Matrix3Xd axes_of(const LimbModel& m) { return m.hand_jacobian->bottomRows(3); }

}  // namespace

TEST_CASE("averaged posture-1 hand Jacobian is rebuilt from its own axes with the averaged lengths",
          "[kinematics]") {
  const LimbModel p1 = load_model(test::source_path("problems/models/average_posture_1.json"));
  REQUIRE(p1.hand_jacobian);
  const Eigen::MatrixXd derived = upper_limb_hand_jacobian(axes_of(p1), averaged_lengths);
  CHECK((derived - *p1.hand_jacobian).cwiseAbs().maxCoeff() < 1e-12);

  // The frame: x forward, y up, z lateral; upper arm hanging, forearm and hand forward.
  const UpperLimbChain chain = upper_limb_chain(axes_of(p1), averaged_lengths);
  CHECK((chain.upper_arm_dir - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
  CHECK((chain.forearm_dir - Eigen::Vector3d(1, 0, 0)).norm() < 1e-12);
  CHECK((chain.hand_dir - Eigen::Vector3d(1, 0, 0)).norm() < 1e-12);
  // FPS turns about the forearm's long axis, on which the hand point lies: zero linear column.
  CHECK(derived.block<3, 1>(0, 4).norm() < 1e-12);
}

TEST_CASE("the segment-direction rule reproduces all seven averaged postures", "[kinematics]") {
  for (int k = 1; k <= 7; ++k) {
    const std::string file = test::source_path("problems/models/average_posture_" + std::to_string(k) + ".json");
    const LimbModel p = load_model(file);
    REQUIRE(p.hand_jacobian);
    INFO(file);
    CHECK((upper_limb_hand_jacobian(axes_of(p), averaged_lengths) - *p.hand_jacobian).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("male 50th percentile lengths give the averaged posture-1 Jacobian's zero pattern and signs",
          "[kinematics]") {
  const LimbModel p1 = load_model(test::source_path("problems/models/average_posture_1.json"));
  const Eigen::MatrixXd& reference = *p1.hand_jacobian;
  const Eigen::MatrixXd derived = upper_limb_hand_jacobian(axes_of(p1), male_lengths);
  const double length_difference = std::max({std::abs(male_lengths.upper_arm_m - averaged_lengths.upper_arm_m),
                                             std::abs(male_lengths.forearm_m - averaged_lengths.forearm_m),
                                             std::abs(male_lengths.wrist_to_hand_m - averaged_lengths.wrist_to_hand_m)});
  CHECK(length_difference < 0.016);  // upper arm: 0.2853 against 0.26967
  int nonzero = 0;
  for (Eigen::Index r = 0; r < 6; ++r)
    for (Eigen::Index c = 0; c < 7; ++c) {
      INFO("row " << r << ", column " << c << ": derived " << derived(r, c) << ", averaged " << reference(r, c));
      const bool zero = std::abs(reference(r, c)) < 1e-9;
      CHECK(zero == (std::abs(derived(r, c)) < 1e-9));
      if (!zero) {
        ++nonzero;
        CHECK(std::signbit(derived(r, c)) == std::signbit(reference(r, c)));
      }
      CHECK(std::abs(derived(r, c) - reference(r, c)) <= length_difference + 1e-12);
    }
  CHECK(nonzero == 14);  // 7 linear entries (none in the FPS column) and 7 unit axis components
  // The male entries themselves: upper arm, forearm + hand, hand.
  CHECK(derived(0, 0) == Approx(0.2853).margin(1e-15));
  CHECK(derived(1, 0) == Approx(0.3413).margin(1e-15));
  CHECK(derived(1, 6) == Approx(-0.069).margin(1e-15));
}

TEST_CASE("the shipped default model's hand Jacobian is a fresh derivation", "[kinematics]") {
  const LimbModel def = load_model(test::source_path("problems/models/corie2019_default.json"));
  const LimbModel p1 = load_model(test::source_path("problems/models/average_posture_1.json"));
  REQUIRE(def.hand_jacobian);
  CHECK(def.posture_rad.isApprox(p1.posture_rad, 1e-12));
  const Eigen::MatrixXd fresh = upper_limb_hand_jacobian(axes_of(p1), male_lengths);
  CHECK((*def.hand_jacobian - fresh).cwiseAbs().maxCoeff() < 1e-12);
  CHECK_THAT(def.hand_jacobian_provenance, Catch::Contains("tremor derive-jacobian --model problems/models/corie2019_default.json"
                                                           " --axes-from problems/models/average_posture_1.json"
                                                           " --upper-arm 0.2853 --forearm 0.2723 --hand 0.069"));

  // The command reproduces it and leaves I, D, K and M untouched.
  const std::string dir = test::temp_dir("derive-jacobian");
  const std::string out = dir + "/default.json";
  const auto r = test::run_cli("derive-jacobian --model " + test::source_path("problems/models/corie2019_default.json") +
                               " --axes-from " + test::source_path("problems/models/average_posture_1.json") +
                               " --out " + out);
  REQUIRE(r.exit_code == 0);
  const LimbModel again = load_model(out);
  CHECK((*again.hand_jacobian - fresh).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(again.inertia == def.inertia);
  CHECK(again.damping == def.damping);
  CHECK(again.stiffness == def.stiffness);
  CHECK(again.moment_arm_m == def.moment_arm_m);
  std::filesystem::remove_all(dir);
}

TEST_CASE("planar two-link arm: the Jacobian has its closed form", "[kinematics]") {
  const double l1 = 0.3, l2 = 0.25;
  for (double q1 : {0.0, 0.4, -1.1})
    for (double q2 : {0.0, 0.7, 2.0}) {
      Eigen::Matrix3Xd axes(3, 2), points(3, 2);
      axes << 0, 0, 0, 0, 1, 1;
      points.col(0) = Eigen::Vector3d::Zero();
      points.col(1) = Eigen::Vector3d(l1 * std::cos(q1), l1 * std::sin(q1), 0);
      const Eigen::Vector3d hand = points.col(1) + Eigen::Vector3d(l2 * std::cos(q1 + q2), l2 * std::sin(q1 + q2), 0);
      Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 2);
      expected(0, 0) = -l1 * std::sin(q1) - l2 * std::sin(q1 + q2);
      expected(0, 1) = -l2 * std::sin(q1 + q2);
      expected(1, 0) = l1 * std::cos(q1) + l2 * std::cos(q1 + q2);
      expected(1, 1) = l2 * std::cos(q1 + q2);
      expected(5, 0) = expected(5, 1) = 1;
      INFO("q1 " << q1 << ", q2 " << q2);
      CHECK((serial_chain_jacobian(axes, points, hand) - expected).cwiseAbs().maxCoeff() < 1e-15);
    }
  Eigen::Matrix3Xd bad = Eigen::Matrix3Xd::Zero(3, 1);
  bad(2, 0) = 2;
  CHECK_THROWS_AS(serial_chain_jacobian(bad, Eigen::Matrix3Xd::Zero(3, 1), Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST_CASE("derive-jacobian refuses an axes source without a Jacobian or with other DOF names", "[kinematics][cli]") {
  const std::string dir = test::temp_dir("derive-jacobian-refusal");
  const std::string model = test::source_path("problems/models/corie2019_default.json");
  LimbModel source = load_model(test::source_path("problems/models/average_posture_1.json"));
  source.segment_lengths.reset();  // what is refused here is the axes, before any lengths
  const std::string out = dir + "/out.json";

  LimbModel no_jacobian = source;
  no_jacobian.hand_jacobian.reset();
  const std::string no_jacobian_file = dir + "/no_jacobian.json";
  test::write_text(no_jacobian_file, model_to_json(no_jacobian));
  auto r = test::run_cli("derive-jacobian --model " + model + " --axes-from " + no_jacobian_file + " --out " + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: " + no_jacobian_file +
                     ": /hand_jacobian: expected a hand Jacobian whose angular rows give the joint axes, found none\n");
  CHECK_FALSE(std::filesystem::exists(out));

  LimbModel renamed = source;
  renamed.dof_names.back() = "WDEV";
  const std::string renamed_file = dir + "/renamed.json";
  test::write_text(renamed_file, model_to_json(renamed));
  r = test::run_cli("derive-jacobian --model " + model + " --axes-from " + renamed_file + " --out " + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: " + renamed_file + ": /dofs: expected the DOF names of " + model +
                     " (SFE, SAA, SIER, EFE, FPS, WFE, WRUD), found SFE, SAA, SIER, EFE, FPS, WFE, WDEV\n");
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST_CASE("attachment-point Jacobians: the hand's end is the hand Jacobian, proximal points move with fewer joints", "[kinematics]") {
  const LimbModel p1 = load_model(test::source_path("problems/models/average_posture_1.json"));
  const Eigen::Matrix3Xd axes = axes_of(p1);
  // At the end of the hand segment: the hand Jacobian itself, to rounding.
  const Eigen::MatrixXd at_hand = attachment_jacobian(axes, {Segment::hand, averaged_lengths.wrist_to_hand_m}, averaged_lengths);
  CHECK((at_hand - *p1.hand_jacobian).cwiseAbs().maxCoeff() < 1e-12);
  // Half-way along the forearm (x forward, the elbow at (0, -0.2697, 0)): the wrist's joints do
  // not move it, FPS turns it about its own axis (no linear velocity), and EFE (axis +z) moves it
  // up by the lever: +z x (s, 0, 0) = (0, s, 0).
  const double s = 0.5 * averaged_lengths.forearm_m;
  const Eigen::MatrixXd mid = attachment_jacobian(axes, {Segment::forearm, s}, averaged_lengths);
  CHECK(mid.rightCols(2).norm() == 0.0);
  CHECK(mid.block<3, 1>(0, 4).norm() < 1e-12);
  CHECK((mid.block<3, 1>(0, 3) - Eigen::Vector3d(0, s, 0)).norm() < 1e-12);
  CHECK((mid.bottomRows(3).leftCols(5) - axes.leftCols(5)).norm() == 0.0);
  // A point on the upper arm moves only with the shoulder; at the shoulder centre, not at all.
  const Eigen::MatrixXd upper = attachment_jacobian(axes, {Segment::upper_arm, 0.1}, averaged_lengths);
  CHECK(upper.rightCols(4).norm() == 0.0);
  CHECK(attachment_jacobian(axes, {Segment::upper_arm, 0.0}, averaged_lengths).topRows(3).norm() < 1e-15);
  // An offset off the forearm's axis makes pronation move the point: +(-x) x offset.
  const Eigen::Vector3d offset(0, 0, 0.03);
  const Eigen::MatrixXd off = attachment_jacobian(axes, {Segment::forearm, s, offset}, averaged_lengths);
  CHECK((off.block<3, 1>(0, 4) - axes.col(4).cross(offset)).norm() < 1e-12);
  // The velocity field of a rigid body: for every joint that carries the segment,
  // J_v(p2) - J_v(p1) = axis x (p2 - p1) for two points of it.
  const Eigen::MatrixXd a = attachment_jacobian(axes, {Segment::forearm, 0.05}, averaged_lengths);
  const Eigen::MatrixXd b = attachment_jacobian(axes, {Segment::forearm, 0.2}, averaged_lengths);
  const Eigen::Vector3d dp = 0.15 * upper_limb_chain(axes, averaged_lengths).forearm_dir;
  for (Eigen::Index i = 0; i < 5; ++i)
    CHECK((b.block<3, 1>(0, i) - a.block<3, 1>(0, i) - axes.col(i).cross(dp)).norm() < 1e-12);
  // Refused: beyond the segment, negative, non-finite.
  CHECK_THROWS_WITH(attachment_jacobian(axes, {Segment::forearm, 0.3}, averaged_lengths), Catch::Contains("expected a distance from 0 to"));
  CHECK_THROWS(attachment_jacobian(axes, {Segment::hand, -0.01}, averaged_lengths));
  CHECK_THROWS(attachment_jacobian(axes, {Segment::hand, std::nan("")}, averaged_lengths));
  CHECK(parse_segment("forearm") == Segment::forearm);
  CHECK_THROWS(parse_segment("thigh"));
}
