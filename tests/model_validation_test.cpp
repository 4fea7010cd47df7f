// validate(): every refusal with its exact text ("POINTER: expected X, found Y"), the tolerances
// of ValidationOptions, and the small helpers of LimbModel.
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/limb_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace tremor;

namespace {

std::string validation_refusal(const LimbModel& model, const ValidationOptions& options = {}) {
  return test::message_of<ModelError>([&] { validate(model, options); });
}

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

// Smallest over largest-magnitude eigenvalue of a symmetric 2x2 [[a, b], [b, d]], in closed form.
double relative_min_eigenvalue_2x2(double a, double b, double d) {
  const double mean = 0.5 * (a + d), radius = std::hypot(0.5 * (a - d), b);
  const double lo = mean - radius, hi = mean + radius;
  return lo / std::max(std::abs(lo), std::abs(hi));
}

}  // namespace

TEST_CASE("validate accepts the test models and every shipped model", "[model][validation]") {
  CHECK(validation_refusal(test::one_dof_model()) == "(no exception)");
  CHECK(validation_refusal(test::two_dof_model()) == "(no exception)");
  CHECK(validation_refusal(test::two_dof_model(0.0, 0.0)) == "(no exception)");
  LimbModel zero_force = test::two_dof_model();
  zero_force.muscles[1].peak_force_n = 0.0;  // a silent muscle is allowed
  CHECK(validation_refusal(zero_force) == "(no exception)");
  for (const auto& file : test::shipped_model_files()) {
    INFO(file);
    CHECK(validation_refusal(load_model(file)) == "(no exception)");
  }
}

TEST_CASE("validate: empty models and duplicate names", "[model][validation]") {
  LimbModel m = test::two_dof_model();
  m.dof_names.clear();
  CHECK(validation_refusal(m) == "/dofs: expected at least one DOF, found none");

  m = test::two_dof_model();
  m.muscles.clear();
  CHECK(validation_refusal(m) == "/muscles: expected at least one muscle, found none");

  m = test::two_dof_model();
  m.dof_names = {"P", "P"};
  CHECK(validation_refusal(m) == "/dofs/1: expected a name not used before, found 'P' again");

  m = test::two_dof_model();
  m.muscles[2].name = "A";
  CHECK(validation_refusal(m) == "/muscles/2/name: expected a name not used before, found 'A' again");
}

TEST_CASE("validate: time constants must be positive and finite, peak forces non-negative", "[model][validation]") {
  LimbModel m = test::two_dof_model();
  m.muscles[1].t1_s = 0.0;
  CHECK(validation_refusal(m) == "/muscles/1/t1_s: expected a positive time constant (s), found 0");
  m = test::two_dof_model();
  m.muscles[0].t1_s = -0.03;
  CHECK(validation_refusal(m) == "/muscles/0/t1_s: expected a positive time constant (s), found -0.03");
  m = test::two_dof_model();
  m.muscles[0].t2_s = not_a_number;
  CHECK(validation_refusal(m) == "/muscles/0/t2_s: expected a positive time constant (s), found nan");
  m = test::two_dof_model();
  m.muscles[2].t2_s = infinity;
  CHECK(validation_refusal(m) == "/muscles/2/t2_s: expected a positive time constant (s), found inf");
  m = test::two_dof_model();
  m.muscles[2].peak_force_n = -150.0;
  CHECK(validation_refusal(m) == "/muscles/2/peak_force_N: expected a non-negative peak force (N), found -150");
  m = test::two_dof_model();
  m.muscles[1].peak_force_n = not_a_number;
  CHECK(validation_refusal(m) == "/muscles/1/peak_force_N: expected a non-negative peak force (N), found nan");
}

TEST_CASE("validate: matrix sizes", "[model][validation]") {
  LimbModel m = test::two_dof_model();
  m.moment_arm_m = Eigen::MatrixXd::Constant(3, 2, 0.01);
  CHECK(validation_refusal(m) == "/moment_arm_m: expected a DOF x muscle matrix of size 2x3, found size 3x2");
  m = test::two_dof_model();
  m.inertia = Eigen::MatrixXd::Identity(2, 3);
  CHECK(validation_refusal(m) == "/inertia_kg_m2: expected a square DOF x DOF inertia matrix of size 2x2, found size 2x3");
  m = test::two_dof_model();
  m.damping = Eigen::MatrixXd::Identity(3, 3);
  CHECK(validation_refusal(m) == "/damping_N_m_s_per_rad: expected a square DOF x DOF damping matrix of size 2x2, found size 3x3");
  m = test::two_dof_model();
  m.stiffness = Eigen::MatrixXd::Identity(1, 1);
  CHECK(validation_refusal(m) == "/stiffness_N_m_per_rad: expected a square DOF x DOF stiffness matrix of size 2x2, found size 1x1");
  m = test::two_dof_model();
  m.posture_rad = Eigen::VectorXd::Zero(3);
  CHECK(validation_refusal(m) == "/posture_rad: expected one angle per DOF (2), found 3 angles");
  m.posture_rad = Eigen::VectorXd::Zero(2);
  CHECK(validation_refusal(m) == "(no exception)");
  m.hand_jacobian = Eigen::MatrixXd::Zero(5, 2);
  CHECK(validation_refusal(m) == "/hand_jacobian: expected a 6 x DOF matrix of size 6x2, found size 5x2");
  m.hand_jacobian = Eigen::MatrixXd::Zero(6, 2);
  CHECK(validation_refusal(m) == "(no exception)");
}

TEST_CASE("validate: non-finite entries are named by their pointer", "[model][validation]") {
  LimbModel m = test::two_dof_model();
  m.moment_arm_m(1, 2) = not_a_number;
  CHECK(validation_refusal(m) == "/moment_arm_m/1/2: expected a finite number, found nan");
  m = test::two_dof_model();
  m.inertia(1, 0) = not_a_number;
  CHECK(validation_refusal(m) == "/inertia_kg_m2/1/0: expected a finite number, found nan");
  m = test::two_dof_model();
  m.damping(0, 1) = m.damping(1, 0) = infinity;
  CHECK(validation_refusal(m) == "/damping_N_m_s_per_rad/0/1: expected a finite number, found inf");
  m = test::two_dof_model();
  m.stiffness(1, 1) = -infinity;
  CHECK(validation_refusal(m) == "/stiffness_N_m_per_rad/1/1: expected a finite number, found -inf");
  m = test::two_dof_model();
  m.hand_jacobian = Eigen::MatrixXd::Zero(6, 2);
  (*m.hand_jacobian)(3, 1) = not_a_number;
  CHECK(validation_refusal(m) == "/hand_jacobian/3/1: expected a finite number, found nan");
}

TEST_CASE("validate: symmetry of I, D, K relative to the largest entry", "[model][validation]") {
  LimbModel m = test::two_dof_model(0.004);
  m.inertia(0, 1) = 0.005;
  CHECK(validation_refusal(m) == "/inertia_kg_m2/0/1: expected a symmetric matrix (entry equal to /1/0 = 0.004), found 0.005");
  m = test::two_dof_model();
  m.damping(1, 0) = 0.01;
  CHECK(validation_refusal(m) == "/damping_N_m_s_per_rad/0/1: expected a symmetric matrix (entry equal to /1/0 = 0.01), found 0");
  m = test::two_dof_model();
  m.stiffness(0, 1) = -0.5;
  CHECK(validation_refusal(m) == "/stiffness_N_m_per_rad/0/1: expected a symmetric matrix (entry equal to /1/0 = 0), found -0.5");

  // The tolerance is 1e-9 of the largest |entry| (0.05 for I): 4e-11 passes, 6e-11 does not.
  m = test::two_dof_model(0.004);
  m.inertia(0, 1) = 0.004 + 4e-11;
  CHECK(validation_refusal(m) == "(no exception)");
  m.inertia(0, 1) = 0.004 + 6e-11;
  CHECK(validation_refusal(m) == "/inertia_kg_m2/0/1: expected a symmetric matrix (entry equal to /1/0 = 0.004), found 0.004");
  ValidationOptions loose;
  loose.symmetry_tolerance = 2e-9;
  CHECK(validation_refusal(m, loose) == "(no exception)");
  // Relative, not absolute: the same relative asymmetry in I scaled by 1e6 passes and fails alike.
  m = test::two_dof_model(0.004);
  m.inertia *= 1e6;
  m.inertia(0, 1) = 4000.0 + 4e-5;
  CHECK(validation_refusal(m) == "(no exception)");
  m.inertia(0, 1) = 4000.0 + 6e-5;
  CHECK(validation_refusal(m) == "/inertia_kg_m2/0/1: expected a symmetric matrix (entry equal to /1/0 = 4000), found 4000");
}

TEST_CASE("validate: definiteness of I, D and K, with the eigenvalue ratio in the message", "[model][validation]") {
  LimbModel m = test::two_dof_model();
  m.inertia << 0.05, 0.03, 0.03, 0.008;  // det < 0: indefinite
  const double ratio = relative_min_eigenvalue_2x2(0.05, 0.03, 0.008);
  REQUIRE(ratio < -0.1);
  CHECK(validation_refusal(m) == "/inertia_kg_m2: expected a positive definite inertia matrix, found smallest eigenvalue " +
                          test::six_digits(ratio) + " times the largest");

  m.inertia << 0.05, 0.0, 0.0, 0.0;  // singular
  CHECK(validation_refusal(m) == "/inertia_kg_m2: expected a positive definite inertia matrix, found smallest eigenvalue 0 times the largest");
  m.inertia << -0.05, 0.0, 0.0, -0.01;  // negative definite
  CHECK(validation_refusal(m) == "/inertia_kg_m2: expected a positive definite inertia matrix, found smallest eigenvalue -1 times the largest");
  // Positive definite, but below the default definiteness tolerance of 1e-12 (relative).
  m.inertia << 1.0, 0.0, 0.0, 1e-13;
  CHECK(validation_refusal(m) == "/inertia_kg_m2: expected a positive definite inertia matrix, found smallest eigenvalue 1e-13 times the largest");
  ValidationOptions opt;
  opt.definiteness_tolerance = 1e-14;
  CHECK(validation_refusal(m, opt) == "(no exception)");

  m = test::two_dof_model();
  m.damping << 0.3, 0.0, 0.0, -0.05;
  CHECK(validation_refusal(m) == "/damping_N_m_s_per_rad: expected a positive semi-definite damping matrix, found smallest eigenvalue -0.166667 times the largest");
  m = test::two_dof_model();
  m.damping << 0.3, 0.2, 0.2, 0.1;  // det = 0.03 - 0.04 < 0
  CHECK(validation_refusal(m) == "/damping_N_m_s_per_rad: expected a positive semi-definite damping matrix, found smallest eigenvalue " +
                          test::six_digits(relative_min_eigenvalue_2x2(0.3, 0.2, 0.1)) + " times the largest");
  m = test::two_dof_model();
  m.stiffness << 6.0, 0.0, 0.0, -1.5;
  CHECK(validation_refusal(m) == "/stiffness_N_m_per_rad: expected a positive semi-definite stiffness matrix, found smallest eigenvalue -0.25 times the largest");
}

TEST_CASE("validate: the impedance must be asymptotically stable (K = 0 and D = 0 are marginal)", "[model][validation]") {
  const std::string prefix = "/stiffness_N_m_per_rad: expected an asymptotically stable impedance (every pole with negative real part), found a pole with real part ";
  // K = 0: a pole at s = 0 (a free joint drifts).
  CHECK(validation_refusal(test::one_dof_model(0.01, 0.05, 0.0)) == prefix + "0 1/s");
  LimbModel m = test::two_dof_model();
  m.stiffness.setZero();
  CHECK(validation_refusal(m) == prefix + "0 1/s");
  // D = 0: an undamped oscillator, poles +-j sqrt(k/i).
  CHECK(validation_refusal(test::one_dof_model(0.01, 0.0, 2.0)) == prefix + "0 1/s");
  // One undamped DOF in a 2-DOF model without coupling: its pair of poles is marginal.
  m = test::two_dof_model(0.0, 0.01);
  m.damping(1, 1) = 0.0;
  CHECK(validation_refusal(m).rfind(prefix, 0) == 0);
  // Nearly undamped: real part -d / (2 i) = -5e-10 1/s misses the default margin of 1e-9 1/s.
  const LimbModel weak = test::one_dof_model(0.01, 1e-11, 2.0);
  CHECK(validation_refusal(weak) == prefix + "-5e-10 1/s");
  ValidationOptions opt;
  opt.stability_margin = 1e-10;
  CHECK(validation_refusal(weak, opt) == "(no exception)");
}

TEST_CASE("validate reports the first failure in the documented order", "[model][validation]") {
  LimbModel m = test::two_dof_model();
  m.moment_arm_m(0, 0) = not_a_number;   // geometry is checked before the impedance matrices
  m.inertia(0, 1) = 1.0;        // asymmetric
  m.stiffness.setZero();        // unstable
  CHECK(validation_refusal(m) == "/moment_arm_m/0/0: expected a finite number, found nan");
  m.moment_arm_m(0, 0) = 0.03;
  CHECK(validation_refusal(m).rfind("/inertia_kg_m2/0/1: expected a symmetric matrix", 0) == 0);
  m.inertia(0, 1) = m.inertia(1, 0);
  CHECK(validation_refusal(m).rfind("/stiffness_N_m_per_rad: expected an asymptotically stable impedance", 0) == 0);
}

TEST_CASE("ModelError keeps pointer, expected and found apart", "[model][validation]") {
  LimbModel m = test::two_dof_model();
  m.muscles[1].t1_s = -1.0;
  try {
    validate(m);
    FAIL("validate accepted a negative time constant");
  } catch (const ModelError& e) {
    CHECK(e.pointer() == "/muscles/1/t1_s");
    CHECK(e.expected() == "a positive time constant (s)");
    CHECK(e.found() == "-1");
    CHECK(std::string(e.what()) == "/muscles/1/t1_s: expected a positive time constant (s), found -1");
  }
}

TEST_CASE("relative_min_eigenvalue in closed form", "[model]") {
  Eigen::MatrixXd a(2, 2);
  a << 2.0, 0.0, 0.0, -1.0;
  CHECK(relative_min_eigenvalue(a) == Approx(-0.5).epsilon(1e-15));
  a << 2.0, 1.0, 1.0, 2.0;  // eigenvalues 1 and 3
  CHECK(relative_min_eigenvalue(a) == Approx(1.0 / 3.0).epsilon(1e-14));
  a << -4.0, 0.0, 0.0, 1.0;  // scaled by the largest magnitude, 4
  CHECK(relative_min_eigenvalue(a) == Approx(-1.0).epsilon(1e-15));
  CHECK(relative_min_eigenvalue(Eigen::MatrixXd::Zero(3, 3)) == 0.0);
  CHECK(relative_min_eigenvalue(Eigen::MatrixXd(0, 0)) == 0.0);
}

TEST_CASE("LimbModel names, indices and peak forces", "[model]") {
  const LimbModel m = test::two_dof_model();
  CHECK(m.dof_count() == 2);
  CHECK(m.muscle_count() == 3);
  CHECK(m.dof_index("Q") == 1);
  CHECK(m.muscle_index("C") == 2);
  CHECK(m.muscle_names() == std::vector<std::string>{"A", "B", "C"});
  const Eigen::VectorXd c = m.peak_forces_n();
  REQUIRE(c.size() == 3);
  CHECK(c(0) == 200.0);
  CHECK(c(1) == 100.0);
  CHECK(c(2) == 150.0);
  CHECK(test::message_of<std::invalid_argument>([&] { (void)m.dof_index("R"); }) == "unknown DOF 'R' (the model has P, Q)");
  CHECK(test::message_of<std::invalid_argument>([&] { (void)m.muscle_index("a"); }) ==
        "unknown muscle 'a' (the model has A, B, C)");
}
