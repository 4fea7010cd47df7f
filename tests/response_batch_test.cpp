#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/response_batch.hpp"

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <random>

using namespace tremor;

namespace {

// G(jw) by Eigen's partial-pivoting LU of Z, independent of both kernels.
Eigen::MatrixXcd eigen_response(const LimbModel& m, double omega) {
  const Eigen::MatrixXcd g3m = dynamic_stiffness(m, omega).partialPivLu().solve(m.moment_arm_m.cast<Complex>());
  return g3m * excitation_gains(m, omega).asDiagonal();
}

double worst_difference(const LimbModel& m, const std::vector<double>& omegas, const std::vector<Eigen::MatrixXcd>& got) {
  double worst = 0;
  for (std::size_t f = 0; f < omegas.size(); ++f) {
    const Eigen::MatrixXcd expected = eigen_response(m, omegas[f]);
    worst = std::max(worst, test::max_relative_difference(got[f], expected, 1e-12 * expected.cwiseAbs().maxCoeff()));
  }
  return worst;
}

std::vector<double> omega_grid(double lo_hz, double hi_hz, std::size_t count) {
  std::vector<double> w(count);
  for (std::size_t i = 0; i < count; ++i)
    w[i] = angular_frequency(count == 1 ? lo_hz : lo_hz + (hi_hz - lo_hz) * static_cast<double>(i) / static_cast<double>(count - 1));
  return w;
}

// n DOFs, m muscles: random symmetric positive definite I and K, positive semi-definite D (rank
// n/2), random moment arms; fixed seed.
LimbModel random_model(int n, int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_matrix = [&](int rows, int cols) {
    Eigen::MatrixXd a(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) a(i, j) = u(rng);
    return a;
  };
  LimbModel model;
  model.name = "random";
  for (int i = 0; i < n; ++i) model.dof_names.push_back("q" + std::to_string(i));
  for (int k = 0; k < m; ++k) model.muscles.push_back(Muscle{"u" + std::to_string(k), 0.02 + 0.01 * (k % 3), 0.04, 50.0 + k});
  const Eigen::MatrixXd a = random_matrix(n, n), b = random_matrix(n, n), c = random_matrix(n, n / 2 + 1);
  model.inertia = 0.01 * (a * a.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n));
  model.stiffness = b * b.transpose() + Eigen::MatrixXd::Identity(n, n);
  model.damping = 0.05 * c * c.transpose();
  model.moment_arm_m = 0.02 * random_matrix(n, m);
  return model;
}

}  // namespace

TEST_CASE("ResponseBatch equals Eigen's pivoted LU on every shipped model, without row exchanges", "[response][batch]") {
  // 4-12 Hz (the benchmark's band) and 0-20 Hz through the resonances; 1001 and 203 points, so
  // the last batch is short for every vector width. The default and lab-posture models are
  // exactly symmetric, the default also with its reflex loop (the symmetric sweep runs); the averaged postures are symmetric only to
  // rounding (Gauss-Jordan runs): both inversions are covered.
  int swept = 0, gauss_jordan = 0;
  for (const auto& file : test::shipped_model_files()) {
    const LimbModel m = load_model(file);
    ResponseBatch batch(m);
    ++(batch.uses_symmetric_sweep() ? swept : gauss_jordan);
    for (const auto& omegas : {omega_grid(4, 12, 1001), omega_grid(0, 20, 203)}) {
      std::vector<Eigen::MatrixXcd> got;
      batch.full(omegas, got);
      INFO(file << ", " << omegas.size() << " points, " << ResponseBatch::lanes() << " lanes");
      REQUIRE(got.size() == omegas.size());
      CHECK(worst_difference(m, omegas, got) < 1e-12);
      // In the tremor band no point needs a row exchange: all ran in the batched kernel. Below 4 Hz
      // a few points near the resonances do (3 to 6 of the 203 on these models).
      if (omegas.size() == 1001) CHECK(batch.pivoted_points() == 0);
      else CHECK(batch.pivoted_points() <= 10);
    }
  }
  CHECK(swept == 6);
  CHECK(gauss_jordan == 7);
}

TEST_CASE("ResponseBatch and ResponseWorkspace agree point by point; short and empty batches", "[response][batch]") {
  const LimbModel m = load_model(test::source_path("problems/models/corie2019_default.json"));
  ResponseBatch batch(m);
  ResponseWorkspace ws(m);
  for (std::size_t count : {0, 1, 2, 3, 7, 8, 9, 17}) {
    const std::vector<double> omegas = omega_grid(3.0, 9.0, count);
    std::vector<Eigen::MatrixXcd> got(count, Eigen::MatrixXcd::Zero(2, 2));  // wrong size: resized
    batch.full(omegas, got);
    REQUIRE(got.size() == count);
    Eigen::MatrixXcd one;
    for (std::size_t f = 0; f < count; ++f) {
      ws.full(omegas[f], one);
      INFO(count << " points, point " << f);
      CHECK(got[f].rows() == 7);
      CHECK(got[f].cols() == 15);
      CHECK(test::max_relative_difference(got[f], one, 1e-12 * one.cwiseAbs().maxCoeff()) < 1e-12);
    }
  }
}

TEST_CASE("ResponseBatch hands the lanes that need a row exchange to the pivoting kernel", "[response][batch]") {
  // Above about 2 Hz the inertial term dominates Z, and in column 0 |Z10| ~ 0.05 w^2 exceeds the
  // pivot |Z00| ~ 0.01 w^2: partial pivoting exchanges rows there, not at low frequency.
  LimbModel m = test::two_dof_model(0.004);
  m.inertia << 0.01, 0.05, 0.05, 1.0;
  const std::vector<double> low = omega_grid(0.0, 0.3, 11), high = omega_grid(6.0, 12.0, 11);
  ResponseBatch batch(m);
  std::vector<Eigen::MatrixXcd> got;
  batch.full(low, got);
  CHECK(batch.pivoted_points() == 0);
  CHECK(worst_difference(m, low, got) < 1e-12);
  batch.full(high, got);
  CHECK(batch.pivoted_points() == high.size());
  CHECK(worst_difference(m, high, got) < 1e-12);
  // A singular Z (no stiffness, at w = 0) is not divided by zero in the batch: the point goes to
  // the pivoting kernel, whatever that kernel then makes of it.
  LimbModel free = test::two_dof_model(0.004);
  free.stiffness.setZero();
  ResponseBatch free_batch(free);
  const std::vector<double> zero_then_more{0.0, 10.0, 20.0};
  free_batch.full(zero_then_more, got);
  CHECK(free_batch.pivoted_points() == 1);
  CHECK(worst_difference(free, {10.0, 20.0}, {got[1], got[2]}) < 1e-12);
}

TEST_CASE("ResponseBatch into one contiguous buffer equals the matrices, lanes exchanged and closed loop included", "[response][batch]") {
  // Each frequency's block column-major at out + f n m, the matrices overload's G: on the lanes the
  // batch computes, on the lanes it hands to the pivoting kernel, and point by point in closed loop
  // (to rounding only: the pivoting kernel first tries the pivot order of its previous call).
  LimbModel exchanging = test::two_dof_model(0.004);
  exchanging.inertia << 0.01, 0.05, 0.05, 1.0;
  LimbModel arm = load_model(test::source_path("problems/models/corie2019_default.json"));
  LimbModel closed = load_model(test::source_path("problems/models/lab_posture_1.json"));
  closed.feedback->closed = true;
  closed.feedback->spindle_scale = 0.1;
  closed.feedback->gto_scale = 1.0;
  const std::vector<double> omegas = omega_grid(0.0, 12.0, 13);
  for (const LimbModel* m : {&exchanging, &arm, &closed}) {
    ResponseBatch batch(*m);
    std::vector<Eigen::MatrixXcd> matrices;
    batch.full(omegas, matrices);
    const std::size_t pivoted = batch.pivoted_points();
    const auto block = static_cast<std::size_t>(m->dof_count() * m->muscle_count());
    std::vector<Complex> buffer(omegas.size() * block, Complex(-1, -1));
    batch.full(omegas.data(), omegas.size(), buffer.data());
    CHECK(batch.pivoted_points() == pivoted);
    for (std::size_t f = 0; f < omegas.size(); ++f) {
      const Eigen::Map<const Eigen::MatrixXcd> got(buffer.data() + f * block, m->dof_count(), m->muscle_count());
      CHECK(test::max_relative_difference(got, matrices[f], 1e-13 * matrices[f].cwiseAbs().maxCoeff()) < 1e-12);
    }
  }
  ResponseBatch exchanging_batch(exchanging);
  std::vector<Complex> buffer(omegas.size() * static_cast<std::size_t>(exchanging.dof_count() * exchanging.muscle_count()));
  exchanging_batch.full(omegas.data(), omegas.size(), buffer.data());
  CHECK(exchanging_batch.pivoted_points() > 0);  // the pivoting kernel's path was taken
}

TEST_CASE("ResponseBatch on other sizes: 1 DOF, 10 DOFs (size at run time) and 40 DOFs (point by point)", "[response][batch]") {
  const std::vector<double> omegas = omega_grid(0.5, 15.0, 37);
  std::vector<Eigen::MatrixXcd> got;
  {
    const LimbModel one = test::one_dof_model();
    ResponseBatch batch(one);
    batch.full(omegas, got);
    CHECK(worst_difference(one, omegas, got) < 1e-13);
  }
  for (const auto& [n, m] : {std::pair{10, 12}, std::pair{40, 5}}) {
    const LimbModel model = random_model(n, m, 2026u + static_cast<unsigned>(n));
    ResponseBatch batch(model);
    batch.full(omegas, got);
    INFO(n << " DOFs, " << m << " muscles, " << batch.pivoted_points() << " points pivoted");
    REQUIRE(got.size() == omegas.size());
    CHECK(got[0].rows() == n);
    CHECK(got[0].cols() == m);
    CHECK(worst_difference(model, omegas, got) < 1e-10);
  }
}

TEST_CASE("ResponseBatch: a model symmetric to rounding only takes Gauss-Jordan and gives the same G", "[response][batch]") {
  LimbModel symmetric = load_model(test::source_path("problems/models/corie2019_default.json"));
  REQUIRE(symmetric.inertia == symmetric.inertia.transpose());
  LimbModel skewed = symmetric;
  skewed.damping(0, 1) *= 1.0 + 4e-16;  // one entry off by about an ulp
  REQUIRE(skewed.damping != skewed.damping.transpose());
  const std::vector<double> omegas = omega_grid(4, 12, 41);
  std::vector<Eigen::MatrixXcd> a, b;
  ResponseBatch sweep_batch(symmetric), gauss_jordan_batch(skewed);
  CHECK(sweep_batch.uses_symmetric_sweep());
  CHECK_FALSE(gauss_jordan_batch.uses_symmetric_sweep());
  sweep_batch.full(omegas, a);
  gauss_jordan_batch.full(omegas, b);
  CHECK(worst_difference(skewed, omegas, b) < 1e-12);
  for (std::size_t f = 0; f < omegas.size(); ++f)
    CHECK(test::max_relative_difference(b[f], a[f], 1e-12 * a[f].cwiseAbs().maxCoeff()) < 1e-12);
}

TEST_CASE("sweep of the full model is the batch, point for point", "[response][batch]") {
  const LimbModel m = load_model(test::source_path("problems/models/corie2019_default.json"));
  const std::vector<double> hz = frequency_grid(0.0, 12.0, 0.25);
  const FrequencySweep s = sweep(m, hz, Submodel::full);
  REQUIRE(s.values.size() == hz.size());
  for (std::size_t f = 0; f < hz.size(); ++f) {
    const Eigen::MatrixXcd expected = transfer_matrix(m, hz[f]);
    INFO(hz[f] << " Hz");
    CHECK(test::max_relative_difference(s.values[f], expected, 1e-12 * expected.cwiseAbs().maxCoeff()) < 1e-12);
  }
}
