// Stability of the closed reflex loop and the spindle-gain margin (issue "reflex loop"): a scalar
// loop with one delay against its phase equation, a loop without delays against the eigenvalues
// of its state matrix, and the exact delays against their Pade approximations.
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/stability.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

using namespace tremor;

namespace {

constexpr double half_turn = 3.14159265358979323846;  // pi

LimbModel lab_posture_model(int i) { return load_model(test::source_path("problems/models/lab_posture_" + std::to_string(i) + ".json")); }

// One DOF, one muscle, the spindle loop with a single (afferent) delay tau.
LimbModel scalar_loop(double tau, double spindle) { return test::one_dof_reflex_model(spindle, 0.0, tau); }

}  // namespace

TEST_CASE("a 1-DOF, 1-muscle loop with one delay: the margin solves the scalar phase equation", "[reflex][stability]") {
  const double tau = 0.02;
  const LimbModel m = scalar_loop(tau, 0.8);
  const double i = m.inertia(0, 0), d = m.damping(0, 0), k = m.stiffness(0, 0), r = m.moment_arm_m(0, 0);
  const double c = m.muscles[0].peak_force_n;
  // L1(jw) = r^2 c s h(jw) (1 + 0.1 jw) exp(-jw tau) / (k - w^2 i + jw d); its phase, unwrapped
  // from 0 at w = 0, falls through -pi, -3 pi, ...: at each crossing the loop needs gain 1 / |L1|.
  auto l1 = [&](double w) {
    const Complex jw(0, w);
    return r * r * c * 0.8 * (1.0 + 0.1 * jw) * std::exp(-jw * tau) / ((1.0 + 0.03 * jw) * (1.0 + 0.04 * jw) * (k - w * w * i + jw * d));
  };
  auto phase = [&](double w) {  // unwrapped by following w from 0 in small steps
    double p = 0, w0 = 0;
    for (int s = 1; s <= 4000; ++s) {
      const double w1 = w * s / 4000.0;
      p += std::arg(l1(w1) / l1(w0));
      w0 = w1;
    }
    return p;
  };
  double best_gain = std::numeric_limits<double>::infinity(), best_w = 0;
  for (int crossing = 0; crossing < 3; ++crossing) {
    const double target = -half_turn - 2 * half_turn * crossing;
    double lo = 1.0, hi = 2000.0;
    REQUIRE(phase(hi) < target);
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (phase(mid) > target ? lo : hi) = mid;
    }
    const double gain = 1.0 / std::abs(l1(lo));
    if (gain < best_gain) {
      best_gain = gain;
      best_w = lo;
    }
  }
  const SpindleMargin s = spindle_margin(m);
  CHECK(s.margin == Approx(best_gain).epsilon(1e-7));
  CHECK(s.frequency_hz == Approx(best_w / two_pi).epsilon(1e-7));
  CHECK(s.confirmed());
  CHECK(s.below.unstable_poles == 0);
  CHECK(s.above.unstable_poles == 2);  // a complex pair crosses into the right half-plane
}

TEST_CASE("without delays the margin is the one from the eigenvalues of the closed-loop state matrix", "[reflex][stability]") {
  for (double g : {0.0, 1.0}) {
    LimbModel m = with_loop(lab_posture_model(1), true, 0.0, g);
    m.feedback->efferent_s.setZero();
    m.feedback->afferent_s.setZero();
    m.feedback->central_delay_s = 0;
    m.feedback->gto_extra_delay_s = 0;
    const SpindleMargin s = spindle_margin(m);
    REQUIRE(std::isfinite(s.margin));
    CHECK(s.margin == Approx(pade_margin(m, 0)).epsilon(1e-7));
    CHECK(s.confirmed());
    // At the margin the state matrix has a pair of eigenvalues on the imaginary axis at the
    // crossing frequency.
    const Eigen::VectorXcd ev = pade_poles(with_loop(m, true, s.margin, g), 0);
    Eigen::Index at = 0;
    ev.real().maxCoeff(&at);
    CHECK(std::abs(ev(at).real()) < 1e-6);
    CHECK(std::abs(ev(at).imag()) / two_pi == Approx(s.frequency_hz).epsilon(1e-6));
  }
}

TEST_CASE("the exact-delay margin of lab posture 1, and its Pade approximations converging to it", "[reflex][stability]") {
  for (double g : {0.0, 1.0}) {
    const LimbModel m = with_loop(lab_posture_model(1), true, 0.0, g);
    const SpindleMargin s = spindle_margin(m);
    CHECK(s.confirmed());
    CHECK(s.tendon_loop_stable);
    const double first = pade_margin(m, 1, 1e3, s.margin), second = pade_margin(m, 2, 1e3, s.margin);
    CHECK(std::abs(second - s.margin) < std::abs(first - s.margin));
    CHECK(std::abs(second / s.margin - 1) < 1e-3);
    CHECK(std::abs(first / s.margin - 1) < 0.05);
    // Near the tremor band, as the source finds (its instability is a 5-6 Hz oscillation).
    CHECK(s.frequency_hz > 4.5);
    CHECK(s.frequency_hz < 6.0);
  }
  // With tendon organs the margin is the source's c_max within 2%.
  const SpindleMargin on = spindle_margin(with_loop(lab_posture_model(1), true, 0.0, 1.0));
  CHECK(std::abs(on.margin / 0.5648820567630239 - 1) < 0.02);
}

TEST_CASE("the Nyquist count: no encirclement in open loop, a pair of unstable poles beyond the margin", "[reflex][stability]") {
  const LimbModel open = with_loop(lab_posture_model(2), true, 0.0, 0.0);
  const NyquistCount none = nyquist_count(open);
  CHECK(none.stable());
  CHECK(std::abs(none.turn_rad) < 1e-12);
  const double margin = spindle_margin(with_loop(lab_posture_model(2), true, 0.0, 1.0)).margin;
  CHECK(nyquist_count(with_loop(lab_posture_model(2), true, 0.5 * margin, 1.0)).stable());
  const NyquistCount beyond = nyquist_count(with_loop(lab_posture_model(2), true, 1.5 * margin, 1.0));
  CHECK_FALSE(beyond.stable());
  CHECK(beyond.unstable_poles % 2 == 0);
  CHECK(beyond.unstable_poles >= 2);
  // The same answer from the second-order Pade state matrix.
  const Eigen::VectorXcd ev = pade_poles(with_loop(lab_posture_model(2), true, 1.5 * margin, 1.0), 2);
  CHECK((ev.real().array() > 0).count() == beyond.unstable_poles);
}
