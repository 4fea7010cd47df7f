#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/state_space.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <stdexcept>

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

TEST_CASE("impedance block alone equals the explicit 2x2 inverse of K - w^2 I + j w D", "[response]") {
  LimbModel m = test::two_dof_model(0.004);
  m.damping << 0.3, 0.02, 0.02, 0.05;  // coupling in all three matrices
  m.stiffness << 6.0, -0.4, -0.4, 1.5;
  for (double f : {0.0, 0.9, 2.0, 8.0, 30.0}) {
    const double w = angular_frequency(f);
    const Complex jw(0, w);
    const Complex a = m.stiffness(0, 0) - w * w * m.inertia(0, 0) + jw * m.damping(0, 0);
    const Complex b = m.stiffness(0, 1) - w * w * m.inertia(0, 1) + jw * m.damping(0, 1);
    const Complex d = m.stiffness(1, 1) - w * w * m.inertia(1, 1) + jw * m.damping(1, 1);
    const Complex det = a * d - b * b;
    Eigen::MatrixXcd expected(2, 2);
    expected << d / det, -b / det, -b / det, a / det;
    INFO(f << " Hz");
    const Eigen::MatrixXcd g3 = transfer_matrix(m, f, Submodel::impedance);
    CHECK(test::max_relative_difference(g3, expected, 1e-14 * expected.cwiseAbs().maxCoeff()) < 1e-13);
    // The chain: force = G3 M, full = G3 M diag(G1), geometry = M, excitation = diag(G1).
    Eigen::VectorXcd g1(3);
    for (int k = 0; k < 3; ++k) {
      const Muscle& mu = m.muscles[static_cast<std::size_t>(k)];
      g1(k) = mu.peak_force_n / ((1.0 + jw * mu.t1_s) * (1.0 + jw * mu.t2_s));
    }
    const Eigen::MatrixXcd force = expected * m.moment_arm_m.cast<Complex>();
    CHECK(test::max_relative_difference(transfer_matrix(m, f, Submodel::force), force, 1e-14 * force.cwiseAbs().maxCoeff()) < 1e-13);
    const Eigen::MatrixXcd full = force * g1.asDiagonal();
    CHECK(test::max_relative_difference(transfer_matrix(m, f), full, 1e-14 * full.cwiseAbs().maxCoeff()) < 1e-13);
    CHECK(transfer_matrix(m, f, Submodel::geometry) == m.moment_arm_m.cast<Complex>());
    const Eigen::MatrixXcd exc = transfer_matrix(m, f, Submodel::excitation);
    CHECK(exc.rows() == 3);
    CHECK(test::max_relative_difference(exc, Eigen::MatrixXcd(g1.asDiagonal()), 1e-300) < 1e-15);
    CHECK(test::max_relative_difference(excitation_gains(m, w), g1) < 1e-15);
  }
}

TEST_CASE("sweep and ResponseWorkspace agree with transfer_matrix; names of each submodel", "[response]") {
  const LimbModel m = test::two_dof_model();
  const std::vector<double> grid{0.5, 3.0, 9.0};
  for (Submodel s : {Submodel::full, Submodel::excitation, Submodel::geometry, Submodel::impedance, Submodel::force}) {
    const FrequencySweep sw = sweep(m, grid, s);
    CHECK(sw.submodel == s);
    CHECK(parse_submodel(to_string(s)) == s);
    REQUIRE(sw.values.size() == 3);
    for (std::size_t f = 0; f < grid.size(); ++f) {
      const Eigen::MatrixXcd one = transfer_matrix(m, grid[f], s);
      CHECK(test::max_relative_difference(sw.values[f], one, 1e-14 * one.cwiseAbs().maxCoeff()) < 1e-13);
    }
  }
  CHECK(output_names(m, Submodel::full) == m.dof_names);
  CHECK(input_names(m, Submodel::full) == m.muscle_names());
  CHECK(output_names(m, Submodel::excitation) == m.muscle_names());
  CHECK(input_names(m, Submodel::impedance) == m.dof_names);
  CHECK(input_names(m, Submodel::force) == m.muscle_names());
  CHECK(test::message_of<std::invalid_argument>([] { (void)parse_submodel("muscle"); }) ==
        "unknown submodel 'muscle' (expected full, excitation, geometry, impedance, force, loop or sensitivity)");
  // After an evaluation the workspace offers the factorisation of Z(w).
  ResponseWorkspace ws(m);
  Eigen::MatrixXcd out;
  const double w = angular_frequency(4.0);
  ws.full(w, out);
  const Eigen::MatrixXcd g = transfer_matrix(m, 4.0);
  CHECK(test::max_relative_difference(out, g, 1e-14 * g.cwiseAbs().maxCoeff()) < 1e-13);
  const Eigen::MatrixXcd z = dynamic_stiffness(m, w);
  CHECK((ws.lu().solve(z) - Eigen::MatrixXcd::Identity(2, 2)).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(test::max_relative_difference(ws.last_excitation_gains(), excitation_gains(m, w)) < 1e-15);
}

TEST_CASE("ResponseWorkspace holds its own copy of the model; bind() lays out another of any size", "[response]") {
  const LimbModel arm = load_model(test::source_path("problems/models/corie2019_default.json"));
  const double w = angular_frequency(6.0);
  Eigen::MatrixXcd out;
  // The model may change or go away after construction: the workspace answers for the numbers it
  // was given (the first evaluation of a fresh workspace takes the same path as transfer_matrix).
  auto temporary = std::make_unique<LimbModel>(arm);
  ResponseWorkspace ws(*temporary);
  temporary->stiffness *= 2.0;
  temporary.reset();
  ws.full(w, out);
  CHECK(out == transfer_matrix(arm, 6.0));

  // bind(): a modified model of the same size, then a smaller one, then the first again.
  LimbModel stiffer = arm;
  stiffer.stiffness *= 1.5;
  stiffer.muscles[3].peak_force_n = 0.0;
  ws.bind(stiffer);
  CHECK_THROWS_AS(ws.solve(Eigen::MatrixXcd::Identity(7, 7), out), std::logic_error);
  ws.full(w, out);
  CHECK(out == transfer_matrix(stiffer, 6.0));
  CHECK(out.col(3).isZero(0.0));
  CHECK(test::max_relative_difference(ws.last_excitation_gains(), excitation_gains(stiffer, w)) < 1e-15);
  const LimbModel small = test::two_dof_model();
  ws.bind(small);
  for (Submodel s : {Submodel::full, Submodel::force, Submodel::impedance}) {
    INFO(to_string(s));
    ws.bind(small);
    if (s == Submodel::full) ws.full(w, out);
    if (s == Submodel::force) ws.force(w, out);
    if (s == Submodel::impedance) ws.impedance(w, out);
    CHECK(out == transfer_matrix(small, 6.0, s));
  }
  const Eigen::MatrixXcd z = dynamic_stiffness(small, w);
  CHECK((ws.lu().solve(z) - Eigen::MatrixXcd::Identity(2, 2)).cwiseAbs().maxCoeff() < 1e-14);
  Eigen::MatrixXcd x;
  ws.solve(z, x);
  CHECK((x - Eigen::MatrixXcd::Identity(2, 2)).cwiseAbs().maxCoeff() < 1e-14);
  ws.bind(arm);
  ws.full(w, out);
  CHECK(out == transfer_matrix(arm, 6.0));

  // Copies are independent; a moved-from workspace can be bound again.
  ResponseWorkspace copy = ws;
  copy.bind(small);
  copy.impedance(w, out);
  CHECK(out.rows() == 2);
  ResponseWorkspace moved = std::move(ws);
  moved.full(w, out);  // the second evaluation tries the last pivot order: rounding may differ
  const Eigen::MatrixXcd g = transfer_matrix(arm, 6.0);
  CHECK(test::max_relative_difference(out, g, 1e-14 * g.cwiseAbs().maxCoeff()) < 1e-13);
  ws.bind(small);
  ws.force(w, out);
  CHECK(out == transfer_matrix(small, 6.0, Submodel::force));

  // G1 = C h, and h is defined where C = 0.
  const Eigen::VectorXcd h = activation_dynamics(stiffer, w);
  CHECK(test::max_relative_difference(Eigen::VectorXcd(stiffer.peak_forces_n().cast<Complex>().cwiseProduct(h)),
                                      excitation_gains(stiffer, w), 1e-300) < 4e-15);
  const Complex g1 = excitation_gains(arm, w)(3);
  CHECK(std::abs(arm.muscles[3].peak_force_n * h(3) - g1) < 4e-15 * std::abs(g1));
}

TEST_CASE("unwrapped phase of the 1-DOF model follows its continuous closed form to -360 degrees", "[response]") {
  // arg G = -atan(w t1) - atan(w t2) - atan2(d w, k - i w^2): continuous, from 0 to -360 degrees.
  const double i = 0.01, d = 0.05, k = 2.0, t1 = 0.03, t2 = 0.04;
  const LimbModel m = test::one_dof_model(i, d, k, 0.02, 100.0, t1, t2);
  const std::vector<double> grid = frequency_grid(0.0, 200.0, 0.25);
  const MagnitudePhase mp = magnitude_phase(sweep(m, grid));
  const double deg = 180.0 / 3.14159265358979323846;
  double worst = 0;
  for (std::size_t f = 0; f < grid.size(); ++f) {
    const double w = angular_frequency(grid[f]);
    const double expected = -(std::atan(w * t1) + std::atan(w * t2) + std::atan2(d * w, k - i * w * w)) * deg;
    worst = std::max(worst, std::abs(mp.phase_deg[f](0, 0) - expected));
    CHECK(mp.magnitude[f](0, 0) == Approx(std::abs(transfer_matrix(m, grid[f])(0, 0))).epsilon(1e-15));
  }
  CHECK(worst < 1e-10);
  CHECK(mp.phase_deg.back()(0, 0) < -340.0);
}

TEST_CASE("frequency_grid includes its end within step/1000 and refuses bad bands", "[response]") {
  const auto g = frequency_grid(4.0, 12.0, 0.5);
  REQUIRE(g.size() == 17);
  CHECK(g.front() == 4.0);
  CHECK(g.back() == 12.0);
  CHECK(frequency_grid(0.0, 1.0, 0.1).size() == 11);        // 1.0 / 0.1 rounds below 10
  CHECK(frequency_grid(0.0, 1.0 - 1e-6, 0.1).size() == 11); // within step / 1000 of 1.0
  CHECK(frequency_grid(0.0, 1.0 - 1e-3, 0.1).size() == 10);
  CHECK(frequency_grid(3.0, 3.0, 0.5) == std::vector<double>{3.0});
  CHECK(test::message_of<std::invalid_argument>([] { (void)frequency_grid(5.0, 4.0, 0.5); }) ==
        "expected a band with 0 <= low <= high (Hz), found low 5, high 4");
  CHECK(test::message_of<std::invalid_argument>([] { (void)frequency_grid(-1.0, 4.0, 0.5); }) ==
        "expected a band with 0 <= low <= high (Hz), found low -1, high 4");
  CHECK(test::message_of<GridError>([] { (void)frequency_grid(1.0, 4.0, 0.0); }) == "expected a positive step (Hz), found a step of 0");
  CHECK(test::message_of<GridError>([] { (void)frequency_grid(1.0, 4.0, std::nan("")); }) ==
        "expected a positive step (Hz), found a step of nan");
  // Counted in floating point: no step overflows an integer, and none makes the grid empty.
  CHECK(test::message_of<GridError>([] { (void)frequency_grid(4.0, 12.0, 1e-300); }) ==
        "expected a band of at most 100000 frequencies, found a band of about 8e+300 frequencies");
  CHECK(test::message_of<GridError>([] { (void)frequency_grid(0.5, 1e300, 1e300); }) ==
        "expected a high end of at most 1000000 Hz, found 1e+300 Hz");
  // A step wider than the band would keep only its low end; one too fine for doubles near the
  // high end would repeat frequencies.
  CHECK(test::message_of<GridError>([] { (void)frequency_grid(4.0, 12.0, 100.0); }) ==
        "expected a step of at most the band's width (8 Hz), found a step of 100 Hz");
  CHECK_THAT(test::message_of<GridError>([] { (void)frequency_grid(999999.0, 999999.0000001, 1e-11); }),
             Catch::StartsWith("expected a step that doubles resolve near 999999.0000001 Hz (distinct frequencies), found a step of 1e-11 Hz"));
  CHECK(frequency_grid(1e6, 1e6, 1e-300) == std::vector<double>{1e6});
}
