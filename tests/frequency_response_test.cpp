#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/state_space.hpp"

#include <catch2/catch.hpp>

using namespace tremor;

TEST_CASE("1-DOF response equals its closed form", "[response]") {
  const double i = 0.01, d = 0.05, k = 2.0, r = 0.02, c = 100.0, t1 = 0.03, t2 = 0.04;
  const LimbModel m = test::one_dof_model(i, d, k, r, c, t1, t2);
  for (double f : {0.0, 0.5, 2.25, 8.0, 12.0}) {
    const double w = angular_frequency(f);
    const Complex jw(0, w);
    const Complex expected = c * r / ((1.0 + jw * t1) * (1.0 + jw * t2) * (k - w * w * i + jw * d));
    const Complex got = transfer_matrix(m, f)(0, 0);
    CHECK(std::abs(got - expected) <= 1e-14 * std::abs(expected));
  }
}

TEST_CASE("static limit G(0) = K^-1 M C on every shipped model", "[response]") {
  for (const auto& file : test::shipped_model_files()) {
    const LimbModel m = load_model(file);
    const Eigen::MatrixXd expected = m.stiffness.inverse() * m.moment_arm_m * m.peak_forces_n().asDiagonal();
    const Eigen::MatrixXcd got = transfer_matrix(m, 0.0);
    INFO(file);
    CHECK(test::max_relative_difference(got, expected.cast<Complex>(), 1e-12 * expected.cwiseAbs().maxCoeff()) < 1e-10);
  }
}

TEST_CASE("direct solve, state space and modal sum agree to 1e-9 on every shipped model", "[response]") {
  for (const auto& file : test::shipped_model_files()) {
    const LimbModel m = load_model(file);
    const StateSpace ss = state_space(m);
    const ModalForm mf = modal_form(m);
    for (double f : {0.3, 1.0, 4.0, 6.0, 8.0, 12.0}) {
      const double w = angular_frequency(f);
      const Eigen::MatrixXcd direct = transfer_matrix(m, f);
      const double floor = 1e-9 * direct.cwiseAbs().maxCoeff();
      INFO(file << " at " << f << " Hz");
      CHECK(test::max_relative_difference(state_space_response(ss, w), direct, floor) < 1e-9);
      CHECK(test::max_relative_difference(modal_response(m, mf, w), direct, floor) < 1e-9);
    }
  }
}
