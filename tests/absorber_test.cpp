// The tuned absorber's frequency-dependent dynamic stiffness against an independent route (the
// model augmented with the absorber's coordinate, solved directly) and against the closed forms
// of the classical absorber literature.
#include "tremor/interventions/absorber.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

using namespace tremor;
using C = std::complex<double>;

namespace {

/// A 1-DOF primary (m, c, k) forced by F = 1, carrying the absorber: the primary's and the
/// absorber's displacements from the 2 x 2 augmented dynamic stiffness, solved directly.
Eigen::Vector2cd augmented_response(double m, double c, double k, const AbsorberParameters& a, double w) {
  const C ka(a.stiffness, w * a.damping);
  Eigen::Matrix2cd z;
  z << C(k, w * c) - w * w * m + ka, -ka, -ka, ka - w * w * a.mass_kg;
  return z.partialPivLu().solve(Eigen::Vector2cd(1.0, 0.0));
}

}  // namespace

TEST_CASE("absorber: the eliminated coordinate equals the augmented model, primary and stroke", "[absorber]") {
  const double m = 0.8, c = 0.9, k = 1200.0;
  for (double zeta : {0.0, 0.03, 0.2, 1.5}) {
    const AbsorberParameters a = tuned_absorber(0.03, 5.5, zeta);
    CHECK(std::sqrt(a.stiffness / a.mass_kg) == Approx(2 * M_PI * 5.5).epsilon(1e-14));
    CHECK(a.damping / (2 * std::sqrt(a.stiffness * a.mass_kg)) == Approx(zeta).margin(1e-15));
    for (double hz : {0.5, 3.0, 5.4, 6.0, 12.0}) {
      const double w = 2 * M_PI * hz;
      const Eigen::Vector2cd full = augmented_response(m, c, k, a, w);
      const C primary = 1.0 / (C(k, w * c) - w * w * m + absorber_dynamic_stiffness(a, w));
      INFO("zeta " << zeta << " at " << hz << " Hz");
      CHECK(std::abs(primary - full(0)) <= 1e-12 * std::abs(full(0)));
      const C stroke = absorber_relative_motion(a, w) * primary;
      CHECK(std::abs(stroke - (full(1) - full(0))) <= 1e-12 * std::abs(full(1) - full(0)));
    }
  }
}

TEST_CASE("absorber: far below its tuning it is the plain mass", "[absorber]") {
  const AbsorberParameters a = tuned_absorber(0.03, 20.0, 0.1);
  const double w = 2 * M_PI * 0.2;  // (w / w_a)^2 = 1e-4
  const C plain = -w * w * a.mass_kg;
  CHECK(std::abs(absorber_dynamic_stiffness(a, w) - plain) < 2e-4 * std::abs(plain));
}

TEST_CASE("Frahm: an undamped absorber tuned to the forcing frequency stops the primary there", "[absorber][known-optimum]") {
  const double m = 1.0, k = 4000.0;
  const double forcing_hz = 6.0;
  const AbsorberParameters a = tuned_absorber(0.05, forcing_hz, 0.0);
  const double w = 2 * M_PI * forcing_hz;
  const Eigen::Vector2cd full = augmented_response(m, 0.0, k, a, w);
  CHECK(std::abs(full(0)) < 1e-12 * std::abs(full(1)));
  // The absorber then carries the force: k_a z = -F, so |z| = 1 / k_a.
  CHECK(std::abs(full(1)) == Approx(1.0 / a.stiffness).epsilon(1e-12));
}

TEST_CASE("Den Hartog: at the optimal tuning the two fixed points have height sqrt(1 + 2/mu) whatever the damping",
          "[absorber][known-optimum]") {
  // Undamped primary of natural frequency w_p, mass ratio mu. With the tuning ratio
  // f = w_a / w_p = 1 / (1 + mu), every damping's amplitude curve |x k / F| passes through two
  // points, at g^2 = (w / w_p)^2 = (1 -/+ sqrt(mu / (2 + mu))) / (1 + mu), of equal height
  // sqrt(1 + 2 / mu) (Den Hartog, Mechanical Vibrations, ch. 3): 4.582576 at mu = 0.1.
  const double mu = 0.1, m = 1.0, k = 1.0;
  const double wp = std::sqrt(k / m), tuning = 1.0 / (1.0 + mu);
  CHECK(std::sqrt(1 + 2 / mu) == Approx(4.582576).margin(5e-7));
  for (double sign : {-1.0, 1.0}) {
    const double g = std::sqrt((1 + sign * std::sqrt(mu / (2 + mu))) / (1 + mu));
    for (double zeta : {0.0, 0.05, 0.168, 0.5, 3.0}) {
      const AbsorberParameters a = tuned_absorber(mu * m, tuning * wp / (2 * M_PI), zeta);
      const double w = g * wp;
      const C x = 1.0 / (C(k, 0.0) - w * w * m + absorber_dynamic_stiffness(a, w));
      INFO("g " << g << " zeta " << zeta);
      CHECK(std::abs(x) * k == Approx(std::sqrt(1 + 2 / mu)).epsilon(1e-10));
    }
  }
}

TEST_CASE("absorber: impossible parameters are refused", "[absorber]") {
  CHECK_THROWS_WITH(tuned_absorber(0.0, 6, 0.1), Catch::Contains("absorber mass: expected > 0"));
  CHECK_THROWS_WITH(tuned_absorber(0.03, -1, 0.1), Catch::Contains("tuning frequency"));
  CHECK_THROWS_WITH(tuned_absorber(0.03, 6, std::nan("")), Catch::Contains("damping ratio"));
}
