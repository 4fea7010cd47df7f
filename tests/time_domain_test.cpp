// Time domain: impulse responses against the inverse Laplace transform by residues, settling
// times against independent answers, the first-order hold against exact ramp responses, and the
// steady state of a simulated sine against G(jw).
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/input_signals.hpp"
#include "tremor/response/time_domain.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <iomanip>

using namespace tremor;

namespace {

constexpr double pi = 3.14159265358979323846;

// The 1-DOF model H(s) = c r / ((t1 s + 1)(t2 s + 1)(i s^2 + d s + k)) in partial fractions:
// four simple poles p_j with residues R_j = c r / (t1 t2 i prod_{l != j} (p_j - p_l)).
struct OneDofClosedForm {
  double i, d, k, r, c, t1, t2;
  std::array<Complex, 4> poles, residues;

  OneDofClosedForm(double i_, double d_, double k_, double r_, double c_, double t1_, double t2_)
      : i(i_), d(d_), k(k_), r(r_), c(c_), t1(t1_), t2(t2_) {
    const Complex root = std::sqrt(Complex(d * d - 4 * i * k, 0.0));
    poles = {Complex(-1 / t1, 0), Complex(-1 / t2, 0), (-d + root) / (2 * i), (-d - root) / (2 * i)};
    for (int j = 0; j < 4; ++j) {
      Complex prod = t1 * t2 * i;
      for (int l = 0; l < 4; ++l)
        if (l != j) prod *= poles[j] - poles[l];
      residues[j] = c * r / prod;
    }
  }
  LimbModel model() const { return test::one_dof_model(i, d, k, r, c, t1, t2); }

  // Impulse response h(t) = sum_j R_j exp(p_j t).
  double impulse(double t) const {
    Complex y = 0;
    for (int j = 0; j < 4; ++j) y += residues[j] * std::exp(poles[j] * t);
    return y.real();
  }
  // Response to the unit ramp t H(t): Y = H(s) / s^2, whose double pole at 0 contributes
  // H(0) t + H'(0), H'(0) = -c r P'(0) / P(0)^2 with P(0) = k, P'(0) = (t1 + t2) k + d.
  double ramp(double t) const {
    if (t <= 0) return 0.0;
    Complex y = 0;
    for (int j = 0; j < 4; ++j) y += residues[j] * std::exp(poles[j] * t) / (poles[j] * poles[j]);
    return y.real() + c * r / k * t - c * r * ((t1 + t2) * k + d) / (k * k);
  }
};

// Root of f in [a, b] (f(a), f(b) of opposite signs) by bisection to machine precision.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int it = 0; it < 200 && b - a > 1e-15 * std::max(1.0, std::abs(b)); ++it) {
    const double mid = 0.5 * (a + b), fm = f(mid);
    if ((fm > 0) == (fa > 0)) { a = mid; fa = fm; } else { b = mid; }
  }
  return 0.5 * (a + b);
}

// Complex amplitude A + j B of the fit y = A sin(w t) + B cos(w t) over the last `per` samples
// (exactly one period): the discrete Fourier coefficient, exact for a pure sinusoid.
Complex last_period_phasor(const Eigen::VectorXd& y, double dt, double omega, Eigen::Index per) {
  const Eigen::Index n = y.size();
  double a = 0, b = 0;
  for (Eigen::Index j = n - per; j < n; ++j) {
    const double t = static_cast<double>(j) * dt;
    a += y(j) * std::sin(omega * t);
    b += y(j) * std::cos(omega * t);
  }
  return Complex(2.0 * a / static_cast<double>(per), 2.0 * b / static_cast<double>(per));
}

}  // namespace

TEST_CASE("1-DOF impulse response equals the inverse Laplace transform by residues", "[time]") {
  for (const auto& cf : {OneDofClosedForm(0.01, 0.05, 2.0, 0.02, 100.0, 0.03, 0.04),    // underdamped, zeta 0.18
                         OneDofClosedForm(0.01, 1.0, 2.0, 0.02, 100.0, 0.015, 0.08),     // overdamped impedance
                         OneDofClosedForm(0.002, 0.01, 5.0, 0.015, 300.0, 0.03, 0.04)}) {  // 8 Hz, lightly damped
    ImpulseOptions opt;
    opt.dt_s = 1e-3;
    opt.duration_s = 3.0;
    const ImpulseResponses ir = impulse_responses(cf.model(), opt);
    REQUIRE(ir.time_s.size() == 3001);
    REQUIRE(ir.displacement.size() == 1);
    REQUIRE(ir.displacement[0].rows() == 3001);
    REQUIRE(ir.displacement[0].cols() == 1);
    double peak = 0, worst = 0;
    for (Eigen::Index j = 0; j < ir.time_s.size(); ++j) {
      CHECK(ir.time_s(j) == Approx(1e-3 * static_cast<double>(j)).margin(1e-12));
      peak = std::max(peak, std::abs(cf.impulse(ir.time_s(j))));
      worst = std::max(worst, std::abs(ir.displacement[0](j, 0) - cf.impulse(ir.time_s(j))));
    }
    INFO("d = " << cf.d << ": peak " << peak << ", worst error " << worst);
    CHECK(peak > 0);
    CHECK(worst < 1e-12 * peak);  // observed 1e-14
    // Relative degree 4: h(0) = 0 exactly.
    CHECK(std::abs(ir.displacement[0](0, 0)) < 1e-15 * peak);
  }
}

TEST_CASE("1-DOF impulse settling time equals the last 2% band crossing of the closed form", "[time]") {
  const OneDofClosedForm cf(0.01, 0.05, 2.0, 0.02, 100.0, 0.03, 0.04);
  ImpulseOptions opt;  // default duration: 2 ln(1000) / sigma, sigma = d / (2 i) = 2.5 1/s
  const ImpulseResponses ir = impulse_responses(cf.model(), opt);
  const auto expected_steps = static_cast<Eigen::Index>(std::ceil(2.0 * std::log(1000.0) / 2.5 / 1e-3)) + 1;
  CHECK(ir.time_s.size() == expected_steps);

  // True peak of |h|: a fine scan, then bisection on h'(t) = sum_j R_j p_j exp(p_j t).
  const double fine = 1e-4;
  double t_peak = 0, h_peak = 0;
  for (double t = 0; t < 2.0; t += fine)
    if (std::abs(cf.impulse(t)) > h_peak) { h_peak = std::abs(cf.impulse(t)); t_peak = t; }
  auto dh = [&](double t) {
    Complex y = 0;
    for (int j = 0; j < 4; ++j) y += cf.residues[j] * cf.poles[j] * std::exp(cf.poles[j] * t);
    return y.real();
  };
  t_peak = bisect(dh, t_peak - fine, t_peak + fine);
  h_peak = std::abs(cf.impulse(t_peak));
  // Last crossing of |h| = 0.02 h_peak: scan back from far in the tail, then bisect.
  const double band = 0.02 * h_peak;
  double t_last = 5.0;
  while (std::abs(cf.impulse(t_last)) <= band) t_last -= fine;
  const double settle = bisect([&](double t) { return std::abs(cf.impulse(t)) - band; }, t_last, t_last + fine);
  INFO("closed-form settling time " << std::setprecision(12) << settle << " s, library " << ir.settling_time_s(0, 0) << " s");
  CHECK(settle > 1.0);
  // Sampling at 1 ms with linear interpolation: dt^2 w / 8 ~ 2e-6 s (observed 0.9e-6 s).
  CHECK(ir.settling_time_s(0, 0) == Approx(settle).margin(3e-6));
}

TEST_CASE("settling_time of an exponential is tau ln(1/fraction)", "[time]") {
  const double tau = 0.1, dt = 1e-4;
  const Eigen::Index n = 10001;  // 1 s
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
  const Eigen::VectorXd y = (-t.array() / tau).exp().matrix();
  // Linear interpolation of exp between samples errs by at most dt^2 / (8 tau) in time.
  CHECK(settling_time(t, y, 0.0) == Approx(tau * std::log(50.0)).margin(dt * dt / tau));
  CHECK(settling_time(t, y, 0.0, 0.05) == Approx(tau * std::log(20.0)).margin(dt * dt / tau));
  // A step response 1 - exp(-t / tau) settling to 1: the same time.
  const Eigen::VectorXd step = 1.0 - y.array();
  CHECK(settling_time(t, step, 1.0) == Approx(tau * std::log(50.0)).margin(dt * dt / tau));
  // Scaled and negative: the band is relative to the largest deviation.
  CHECK(settling_time(t, Eigen::VectorXd(-3.0 * y), 0.0) == Approx(tau * std::log(50.0)).margin(dt * dt / tau));
}

TEST_CASE("settling_time of a damped sinusoid equals its last band crossing", "[time]") {
  const double sigma = 2.0, omega = 2 * pi * 3.0, dt = 1e-4;
  auto y = [&](double t) { return std::exp(-sigma * t) * std::cos(omega * t); };
  const Eigen::Index n = 30001;  // 3 s
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, 3.0);
  const Eigen::VectorXd ys = t.unaryExpr(y);
  // The largest |y| is y(0) = 1. Extrema of y: tan(w t) = -sigma / w, t_n = (atan(-sigma / w) + n pi) / w.
  // The last extremum above the band, then the crossing before the next zero of cos(w t).
  const double band = 0.02;
  int last = 0;
  for (int k = 1; k < 100; ++k) {
    const double tk = (std::atan(-sigma / omega) + k * pi) / omega;
    if (std::abs(y(tk)) > band) last = k;
  }
  const double t_ext = (std::atan(-sigma / omega) + last * pi) / omega;
  const double t_zero = (std::floor(omega * t_ext / pi - 0.5) + 1.5) * pi / omega;  // next zero of cos
  REQUIRE(t_zero > t_ext);
  const double expected = bisect([&](double s) { return std::abs(y(s)) - band; }, t_ext, t_zero);
  INFO("expected " << expected << " s (envelope alone: " << std::log(50.0) / sigma << " s)");
  CHECK(expected < std::log(50.0) / sigma);  // the crossing precedes the envelope's
  // Linear interpolation near the crossing errs by about dt^2 w / 8 = 2.4e-8 s.
  CHECK(settling_time(t, ys, 0.0) == Approx(expected).margin(5e-8));
}

TEST_CASE("settling_time: too short a record, a flat record, edge cases", "[time]") {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  const Eigen::VectorXd decaying = (-t.array()).exp().matrix();  // still at e^-1 > 2% at the end
  CHECK(std::isinf(settling_time(t, decaying, 0.0)));
  CHECK(settling_time(t, decaying, 0.0) > 0);
  CHECK(std::isnan(settling_time(t, Eigen::VectorXd::Constant(11, 0.7), 0.7)));
  CHECK(std::isnan(settling_time(Eigen::VectorXd(0), Eigen::VectorXd(0), 0.0)));
  // One sample out of the band, then exactly on the final value: the crossing is interpolated
  // at 98% of the first step.
  Eigen::VectorXd spike = Eigen::VectorXd::Zero(11);
  spike(0) = 1.0;
  CHECK(settling_time(t, spike, 0.0) == Approx(0.098).epsilon(1e-12));
  CHECK(test::message_of<std::invalid_argument>([&] { (void)settling_time(t, Eigen::VectorXd::Zero(3), 0.0); }) ==
        "settling_time: expected 11 samples, got 3");
}

TEST_CASE("slowest_decay_rate in closed form", "[time]") {
  // Underdamped: sigma = d / (2 i) = 2.5 1/s, slower than the muscles' 1/t2 = 25 1/s.
  CHECK(slowest_decay_rate(test::one_dof_model(0.01, 0.05, 2.0)) == Approx(2.5).epsilon(1e-12));
  // Overdamped: the slower real root of i s^2 + d s + k.
  const double i = 0.01, d = 1.0, k = 2.0;
  CHECK(slowest_decay_rate(test::one_dof_model(i, d, k)) == Approx((d - std::sqrt(d * d - 4 * i * k)) / (2 * i)).epsilon(1e-12));
  // A very stiff, heavily damped joint: the slow muscle (t2 = 0.2 s) decides.
  CHECK(slowest_decay_rate(test::one_dof_model(0.01, 2.0, 2000.0, 0.02, 100.0, 0.03, 0.2)) == Approx(5.0).epsilon(1e-12));
}

TEST_CASE("first-order hold of a scalar system in closed form", "[time]") {
  StateSpace ss;
  const double a = -3.0, b = 2.0, dt = 0.05;
  ss.a = Eigen::MatrixXd::Constant(1, 1, a);
  ss.b = Eigen::MatrixXd::Constant(1, 1, b);
  const Discretisation d = discretise_first_order_hold(ss, dt);
  const double e = std::exp(a * dt);
  CHECK(d.dt_s == dt);
  CHECK(d.phi(0, 0) == Approx(e).epsilon(1e-14));
  // gamma0 = int_0^dt e^{a s} b ds; gamma1 = int_0^dt e^{a (dt - s)} b s / dt ds.
  CHECK(d.gamma0(0, 0) == Approx(b * (e - 1) / a).epsilon(1e-13));
  CHECK(d.gamma1(0, 0) == Approx(b * (e - 1 - a * dt) / (a * a * dt)).epsilon(1e-12));
  CHECK(test::message_of<std::invalid_argument>([&] { (void)discretise_first_order_hold(ss, 0.0); }) ==
        "time step must be positive (s)");
  CHECK(test::message_of<std::invalid_argument>([&] { (void)discretise_first_order_hold(ss, std::nan("")); }) ==
        "time step must be positive (s)");
}

TEST_CASE("simulate is exact for a triangle train: superposition of closed-form ramp responses", "[time]") {
  const OneDofClosedForm cf(0.01, 0.05, 2.0, 0.02, 100.0, 0.03, 0.04);
  PulseTrain train;  // 5 Hz, width 110 ms: breakpoints at multiples of 5 ms, on the 1 ms grid
  train.shape = PulseShape::triangle;
  train.frequency_hz = 5.0;
  train.width_s = 0.110;
  train.amplitude = 0.7;
  const double dt = 1e-3;
  const Eigen::Index steps = 1501;
  const Simulation sim = simulate(cf.model(), sample(train, dt, steps), dt);
  REQUIRE(sim.displacement.rows() == steps);
  // Each pulse is (2 a / w) [r(t - t0) - 2 r(t - t0 - w / 2) + r(t - t0 - w)], r the unit ramp.
  double worst = 0, peak = 0;
  const double w = train.width_s, slope = 2 * train.amplitude / w;
  for (Eigen::Index j = 0; j < steps; ++j) {
    const double t = static_cast<double>(j) * dt;
    double y = 0;
    for (int p = 0; p * 0.2 <= t; ++p) {
      const double t0 = p * 0.2;
      y += slope * (cf.ramp(t - t0) - 2 * cf.ramp(t - t0 - w / 2) + cf.ramp(t - t0 - w));
    }
    peak = std::max(peak, std::abs(y));
    worst = std::max(worst, std::abs(sim.displacement(j, 0) - y));
  }
  INFO("peak " << peak << " rad, worst error " << worst);
  CHECK(peak > 0.1);
  CHECK(worst < 2e-12 * peak);  // observed 2e-13
  // Force and torque are the filtered activity and M f.
  CHECK((sim.torque_n_m - sim.force_n * cf.r).cwiseAbs().maxCoeff() < 1e-15 * sim.torque_n_m.cwiseAbs().maxCoeff());
  CHECK(sim.activity == sample(train, dt, steps));
}

TEST_CASE("simulate of a triangle train on the default model does not depend on the step", "[time]") {
  // Exact for piecewise-linear input: 1 ms and 0.5 ms agree to round-off at the common samples,
  // which a zero-order hold (error O(dt)) would not.
  const LimbModel m = load_model(test::source_path("problems/models/corie2019_default.json"));
  PulseTrain train;
  const Eigen::Index coarse = 801, fine = 1601;  // 0.8 s
  Eigen::MatrixXd u1 = Eigen::MatrixXd::Zero(coarse, m.muscle_count());
  Eigen::MatrixXd u2 = Eigen::MatrixXd::Zero(fine, m.muscle_count());
  const Eigen::Index tri = m.muscle_index("TRIlong"), fcr = m.muscle_index("FCR");
  u1.col(tri) = sample(train, 1e-3, coarse);
  u2.col(tri) = sample(train, 5e-4, fine);
  train.amplitude = 0.5;
  train.width_s = 0.05;
  u1.col(fcr) = sample(train, 1e-3, coarse);
  u2.col(fcr) = sample(train, 5e-4, fine);
  const Simulation s1 = simulate(m, u1, 1e-3), s2 = simulate(m, u2, 5e-4);
  double worst = 0;
  const double peak = s1.displacement.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < coarse; ++j)
    worst = std::max(worst, (s1.displacement.row(j) - s2.displacement.row(2 * j)).cwiseAbs().maxCoeff());
  INFO("peak " << peak << " rad, worst difference " << worst);
  CHECK(peak > 1e-3);
  CHECK(worst < 1e-12 * peak);  // observed 4e-14
  CHECK(s1.time_s(coarse - 1) == Approx(0.8).margin(1e-12));
  // Torque = M f at every sample.
  const Eigen::MatrixXd torque = s1.force_n * m.moment_arm_m.transpose();
  CHECK((s1.torque_n_m - torque).cwiseAbs().maxCoeff() < 1e-12 * torque.cwiseAbs().maxCoeff());
}

TEST_CASE("steady state of a simulated sine equals G(jw) times the hold's sinc^2, per DOF", "[time]") {
  // The simulation is exact for the piecewise-linear interpolant of the sampled sine, whose
  // component at w is sinc^2(w dt / 2) = (sin(w dt / 2) / (w dt / 2))^2 times the sine's (the
  // triangle kernel's transform; its images at w + 2 pi k / dt are filtered away by the model).
  // So the last period's phasor is G(jw) sinc^2(w dt / 2): amplitude low by (w dt)^2 / 12
  // (2.1e-4 at 8 Hz, 1 ms), phase exact.
  const LimbModel m = load_model(test::source_path("problems/models/corie2019_default.json"));
  const Eigen::Index muscle = m.muscle_index("TRIlong");
  for (const double dt : {1e-3, 2.5e-3}) {  // 125 and 50 samples per period
    const double f = 8.0, omega = angular_frequency(f);
    PulseTrain sine;
    sine.shape = PulseShape::sine;
    sine.frequency_hz = f;
    // 30 s: the slowest mode (0.62 1/s) has decayed by exp(-18.5) = 1e-8.
    const auto steps = static_cast<Eigen::Index>(std::llround(30.0 / dt)) + 1;
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(steps, m.muscle_count());
    u.col(muscle) = sample(sine, dt, steps);
    const Simulation sim = simulate(m, u, dt);
    const Eigen::MatrixXcd g = transfer_matrix(m, f);
    const double x = omega * dt / 2, sinc2 = std::pow(std::sin(x) / x, 2);
    const auto per = static_cast<Eigen::Index>(std::llround(1.0 / (f * dt)));
    double worst_amplitude = 0, worst_phase = 0, worst_raw = 0;
    for (Eigen::Index i = 0; i < m.dof_count(); ++i) {
      const Complex phasor = last_period_phasor(sim.displacement.col(i), dt, omega, per);
      const Complex expected = g(i, muscle);
      worst_amplitude = std::max(worst_amplitude, std::abs(std::abs(phasor) / (std::abs(expected) * sinc2) - 1.0));
      worst_phase = std::max(worst_phase, std::abs(std::arg(phasor / expected)));
      worst_raw = std::max(worst_raw, std::abs(std::abs(phasor) / std::abs(expected) - 1.0));
    }
    INFO("dt " << dt << ": amplitude error after the sinc^2 factor " << worst_amplitude << ", phase error "
               << worst_phase << " rad, amplitude error without it " << worst_raw);
    // Observed 2.1e-9 and 3e-10 rad, the remains of the start transient.
    CHECK(worst_amplitude < 5e-9);
    CHECK(worst_phase < 1e-9);
    // Without the factor the discrepancy is the hold's 1 - sinc^2 ~ (w dt)^2 / 12: 2.1e-4 at 1 ms.
    CHECK(worst_raw == Approx(1.0 - sinc2).epsilon(1e-4));
  }
}

TEST_CASE("check_time_grid counts samples in floating point and refuses records it cannot sample", "[time]") {
  CHECK_NOTHROW(check_time_grid(3.0, 1e-3));
  CHECK_NOTHROW(check_time_grid(999.0, 1e-3));  // 999001 samples
  CHECK(test::message_of<GridError>([] { check_time_grid(3.0, std::nan("")); }) == "expected a positive time step (s), found nan");
  CHECK(test::message_of<GridError>([] { check_time_grid(3.0, -1.0); }) == "expected a positive time step (s), found -1");
  CHECK(test::message_of<GridError>([] { check_time_grid(INFINITY, 1e-3); }) == "expected a positive duration (s), found inf");
  CHECK(test::message_of<GridError>([] { check_time_grid(3.0, 1e300); }) ==
        "expected a time step of at most the duration (3 s), found 1e+300");
  CHECK(test::message_of<GridError>([] { check_time_grid(2000.0, 1e-3); }) ==
        "expected at most 1000000 time samples, found 2000001 samples (2000 s every 0.001 s)");
  CHECK(test::message_of<GridError>([] { check_time_grid(3.0, 1e-300); }) ==
        "expected at most 1000000 time samples, found about 3e+300 samples (3 s every 1e-300 s)");
}

TEST_CASE("simulate and impulse_responses refuse bad arguments", "[time]") {
  const LimbModel m = test::two_dof_model();
  CHECK_THROWS_AS(simulate(m, Eigen::MatrixXd::Zero(10, 2), 1e-3), std::invalid_argument);
  CHECK_THROWS_AS(simulate(m, Eigen::MatrixXd::Zero(10, 3), -1e-3), std::invalid_argument);
  ImpulseOptions opt;
  opt.dt_s = 0.0;
  CHECK(test::message_of<std::invalid_argument>([&] { (void)impulse_responses(m, opt); }) ==
        "expected a positive time step (s), found 0");
  opt.dt_s = 1e-300;  // would overflow an integer while sizing the record
  CHECK(test::message_of<GridError>([&] { (void)impulse_responses(m, opt); }).rfind("expected at most 1000000 time samples", 0) == 0);
  // Zero input from rest stays at rest.
  const Simulation rest = simulate(m, Eigen::MatrixXd::Zero(50, 3), 1e-3);
  CHECK(rest.displacement.cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("impulse responses integrate to the static gain G(0) = K^-1 M C", "[time]") {
  // int_0^inf h dt = G(0). h(0) = h'(0) = h''(0) = 0 (relative degree 4), so the trapezoid rule's
  // Euler-Maclaurin corrections vanish to O(dt^4); 3 decay times of the slowest pole beyond the
  // default record make the truncated tail negligible.
  const LimbModel m = test::two_dof_model();
  ImpulseOptions opt;
  opt.dt_s = 1e-3;
  opt.duration_s = 2.0 * 2.0 * std::log(1000.0) / slowest_decay_rate(m);
  const ImpulseResponses ir = impulse_responses(m, opt);
  const Eigen::MatrixXd g0 = m.stiffness.inverse() * m.moment_arm_m * m.peak_forces_n().asDiagonal();
  Eigen::MatrixXd integral(m.dof_count(), m.muscle_count());
  for (Eigen::Index k = 0; k < m.muscle_count(); ++k) {
    const Eigen::MatrixXd& h = ir.displacement[static_cast<std::size_t>(k)];
    const Eigen::Index t = h.rows();
    integral.col(k) = opt.dt_s * (h.colwise().sum() - 0.5 * (h.row(0) + h.row(t - 1))).transpose();
  }
  INFO("integral\n" << integral << "\nG(0)\n" << g0);
  CHECK((integral - g0).cwiseAbs().maxCoeff() < 1e-9 * g0.cwiseAbs().maxCoeff());
  // Settling times are finite and positive for every pair (the record is long enough).
  CHECK(ir.settling_time_s.allFinite());
  CHECK(ir.settling_time_s.minCoeff() > 0);
}
