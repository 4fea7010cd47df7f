// Modes of the impedance block and the resonance of each pair: closed forms for 1 and 2 DOF,
// the peak of |G| found by an independent route, and identities of the characteristic polynomial.
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/modes.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <vector>

using namespace tremor;

namespace {

using Poly = std::vector<double>;  // coefficients, lowest power first

Poly multiply(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}
Poly derivative(const Poly& a) {
  Poly d;
  for (std::size_t i = 1; i < a.size(); ++i) d.push_back(static_cast<double>(i) * a[i]);
  return d;
}
double evaluate(const Poly& a, double x) {
  double y = 0;
  for (std::size_t i = a.size(); i-- > 0;) y = y * x + a[i];
  return y;
}
// Real roots from the eigenvalues of the companion matrix, polished by Newton's method.
std::vector<double> real_roots(const Poly& a) {
  const auto n = static_cast<Eigen::Index>(a.size()) - 1;
  Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 1; i < n; ++i) comp(i, i - 1) = 1.0;
  for (Eigen::Index i = 0; i < n; ++i) comp(i, n - 1) = -a[static_cast<std::size_t>(i)] / a.back();
  // A row-major copy: the tests compile at -O0, and an EigenSolver<MatrixXd> instantiated here
  // would be the one the linker keeps for the libraries too (the same inline template), slowing
  // their eigenvalue solves (the reflex loop's Pade margins) about fortyfold.
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::VectorXcd ev = Eigen::EigenSolver<RowMajor>(RowMajor(comp), false).eigenvalues();
  std::vector<double> out;
  const Poly da = derivative(a);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::abs(ev(i).imag()) > 1e-9 * std::max(1.0, std::abs(ev(i)))) continue;
    double x = ev(i).real();
    for (int it = 0; it < 20; ++it) {
      const double step = evaluate(a, x) / evaluate(da, x);
      if (!std::isfinite(step)) break;
      x -= step;
    }
    out.push_back(x);
  }
  return out;
}

// Peak frequency (Hz) of |G|^2 = (c r)^2 / P(x), x = w^2, of the 1-DOF model:
// P(x) = (1 + t1^2 x)(1 + t2^2 x)((k - i x)^2 + d^2 x), a quartic; the peak is the positive root of
// the cubic P'(x) = 0 where P is least (0 Hz when P is smallest at x = 0).
double one_dof_peak_hz(double i, double d, double k, double t1, double t2) {
  const Poly p = multiply(multiply({1.0, t1 * t1}, {1.0, t2 * t2}), {k * k, d * d - 2 * i * k, i * i});
  double best_x = 0.0, best_p = evaluate(p, 0.0);
  for (double x : real_roots(derivative(p)))
    if (x > 0 && evaluate(p, x) < best_p) { best_p = evaluate(p, x); best_x = x; }
  return std::sqrt(best_x) / two_pi;
}

}  // namespace

TEST_CASE("1-DOF modes in closed form: underdamped and overdamped", "[modes]") {
  const double i = 0.01, d = 0.05, k = 2.0;
  ImpedanceModes md = impedance_modes(test::one_dof_model(i, d, k));
  REQUIRE(md.poles.size() == 1);  // one conjugate pair, listed once
  const double wn = std::sqrt(k / i), zeta = d / (2 * std::sqrt(k * i));
  CHECK(md.poles(0).real() == Approx(-d / (2 * i)).epsilon(1e-12));
  CHECK(md.poles(0).imag() == Approx(wn * std::sqrt(1 - zeta * zeta)).epsilon(1e-12));
  CHECK(md.natural_frequencies_hz(0) == Approx(wn / two_pi).epsilon(1e-12));
  CHECK(md.damping_ratios(0) == Approx(zeta).epsilon(1e-12));

  // Overdamped: two real poles, each its own "mode" with damping ratio 1, sorted by |lambda|.
  const double dd = 1.0, disc = std::sqrt(dd * dd - 4 * i * k);
  md = impedance_modes(test::one_dof_model(i, dd, k));
  REQUIRE(md.poles.size() == 2);
  CHECK(md.poles(0).real() == Approx((-dd + disc) / (2 * i)).epsilon(1e-12));
  CHECK(md.poles(1).real() == Approx((-dd - disc) / (2 * i)).epsilon(1e-12));
  CHECK(md.poles(0).imag() == 0.0);
  CHECK(md.poles(1).imag() == 0.0);
  CHECK(md.natural_frequencies_hz(0) == Approx((dd - disc) / (2 * i) / two_pi).epsilon(1e-12));
  CHECK(md.natural_frequencies_hz(1) == Approx((dd + disc) / (2 * i) / two_pi).epsilon(1e-12));
  CHECK(md.damping_ratios(0) == Approx(1.0).epsilon(1e-12));
  CHECK(md.damping_ratios(1) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("uncoupled 2-DOF modes are the two joints' own, sorted by natural frequency", "[modes]") {
  // two_dof_model without inertial coupling: DOF P: 0.05, 0.3, 6; DOF Q: 0.008, 0.05, 1.5.
  const ImpedanceModes md = impedance_modes(test::two_dof_model(0.0));
  REQUIRE(md.poles.size() == 2);
  const double wp = std::sqrt(6.0 / 0.05), wq = std::sqrt(1.5 / 0.008);  // 10.95 and 13.69 rad/s
  CHECK(md.natural_frequencies_hz(0) == Approx(wp / two_pi).epsilon(1e-12));
  CHECK(md.natural_frequencies_hz(1) == Approx(wq / two_pi).epsilon(1e-12));
  CHECK(md.damping_ratios(0) == Approx(0.3 / (2 * std::sqrt(6.0 * 0.05))).epsilon(1e-12));
  CHECK(md.damping_ratios(1) == Approx(0.05 / (2 * std::sqrt(1.5 * 0.008))).epsilon(1e-12));
}

TEST_CASE("modes satisfy det(I s^2 + D s + K) = 0 and the polynomial's trace and determinant", "[modes]") {
  // For 2n roots of det(I) prod (s - lambda): sum lambda = -tr(I^-1 D), prod lambda = det K / det I.
  std::vector<LimbModel> models{test::two_dof_model(), test::two_dof_model(0.015, 0.0)};
  for (const auto& file : test::shipped_model_files()) models.push_back(load_model(file));
  for (const LimbModel& m : models) {
    INFO(m.name);
    const ImpedanceModes md = impedance_modes(m);
    Complex sum = 0, prod = 1;
    Eigen::Index count = 0;
    for (Eigen::Index r = 0; r < md.poles.size(); ++r) {
      const Complex p = md.poles(r);
      CHECK(p.real() < 0);
      CHECK(p.imag() >= 0);
      CHECK(md.natural_frequencies_hz(r) == Approx(std::abs(p) / two_pi).epsilon(1e-14));
      CHECK(md.damping_ratios(r) == Approx(-p.real() / std::abs(p)).epsilon(1e-14));
      if (r > 0) CHECK(md.natural_frequencies_hz(r) >= md.natural_frequencies_hz(r - 1));
      const bool pair = p.imag() > 0;
      sum += pair ? 2.0 * p.real() : p;
      prod *= pair ? std::norm(p) : p;
      count += pair ? 2 : 1;
      // The quadratic pencil is singular at the pole.
      const Eigen::MatrixXcd z = m.inertia.cast<Complex>() * p * p + m.damping.cast<Complex>() * p + m.stiffness.cast<Complex>();
      const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(z).singularValues();
      CHECK(sv(sv.size() - 1) < 1e-11 * sv(0));
    }
    CHECK(count == 2 * m.dof_count());
    const double trace = (m.inertia.inverse() * m.damping).trace();
    CHECK(sum.real() == Approx(-trace).epsilon(1e-11));
    CHECK(prod.real() == Approx(m.stiffness.determinant() / m.inertia.determinant()).epsilon(1e-9));
  }
}

TEST_CASE("1-DOF resonance equals the root of d|G|^2/dw = 0 (full, force and impedance)", "[modes]") {
  struct Case { double i, d, k, t1, t2; };
  for (const Case c : {Case{0.01, 0.05, 2.0, 0.03, 0.04}, Case{0.002, 0.01, 5.0, 0.03, 0.04},
                       Case{0.01, 0.1, 2.0, 0.015, 0.08}, Case{0.05, 0.3, 6.0, 0.03, 0.04}}) {
    const LimbModel m = test::one_dof_model(c.i, c.d, c.k, 0.02, 100.0, c.t1, c.t2);
    const double expected = one_dof_peak_hz(c.i, c.d, c.k, c.t1, c.t2);
    INFO("i " << c.i << " d " << c.d << " k " << c.k << ": peak of |G| at " << expected << " Hz");
    REQUIRE(expected > 0.1);
    CHECK(resonance_frequencies(m)(0, 0) == Approx(expected).margin(2e-6));
    // Without the muscles' low-pass: |G3|^2 peaks at w^2 = k / i - d^2 / (2 i^2).
    const double imp = std::sqrt(c.k / c.i - c.d * c.d / (2 * c.i * c.i)) / two_pi;
    CHECK(resonance_frequencies(m, Submodel::impedance)(0, 0) == Approx(imp).margin(2e-6));
    CHECK(resonance_frequencies(m, Submodel::force)(0, 0) == Approx(imp).margin(2e-6));
    // The muscles' low-pass pulls the peak down.
    CHECK(expected < imp);
  }
}

TEST_CASE("resonance: no peak gives 0 Hz, a silent pair NaN, other submodels are refused", "[modes]") {
  // Heavily damped: P(x) increases for x > 0, the magnitude is largest at 0 Hz.
  const LimbModel damped = test::one_dof_model(0.01, 1.0, 2.0);
  REQUIRE(one_dof_peak_hz(0.01, 1.0, 2.0, 0.03, 0.04) == 0.0);
  CHECK(resonance_frequencies(damped)(0, 0) == 0.0);
  CHECK(resonance_frequencies(damped, Submodel::impedance)(0, 0) == 0.0);

  // No inertial coupling: muscle A (DOF P only) never reaches DOF Q, and a zero peak force
  // silences muscle B's whole column.
  LimbModel m = test::two_dof_model(0.0, 0.01);
  m.muscles[1].peak_force_n = 0.0;
  const Eigen::MatrixXd res = resonance_frequencies(m);
  CHECK(std::isnan(res(1, 0)));
  CHECK(std::isnan(res(0, 1)));
  CHECK(std::isnan(res(1, 1)));
  CHECK(res(0, 0) == Approx(one_dof_peak_hz(0.05, 0.3, 6.0, 0.03, 0.04)).margin(2e-6));
  CHECK(std::isfinite(res(0, 2)));
  CHECK(std::isfinite(res(1, 2)));

  for (Submodel s : {Submodel::excitation, Submodel::geometry})
    CHECK(test::message_of<std::invalid_argument>([&] { (void)resonance_frequencies(m, s); }) ==
          "resonance needs the full, force or impedance submodel");
}

TEST_CASE("resonance of every pair of the default model is the root of d|G_ik|^2/dw", "[modes]") {
  // An independent route: G and its analytic derivative built here,
  //   G = Z^-1 M diag(g1),  G' = -Z^-1 Z' G + Z^-1 M diag(g1'),  Z' = -2 w I + j D,
  //   g1_k' = g1_k (-j t1 / (1 + j w t1) - j t2 / (1 + j w t2)),
  // the largest |G_ik| on a 10 mHz grid up to 30 Hz, then bisection on d|G_ik|^2/dw = 2 Re(conj(G) G')
  // across the neighbouring cells.
  const LimbModel m = load_model(test::source_path("problems/models/corie2019_default.json"));
  const Eigen::Index n = m.dof_count(), nm = m.muscle_count();
  const Complex j(0, 1);
  auto response = [&](double w, Eigen::MatrixXcd* derivative) {
    const Eigen::MatrixXcd z = m.stiffness.cast<Complex>() - w * w * m.inertia.cast<Complex>() + j * w * m.damping.cast<Complex>();
    const Eigen::MatrixXcd zinv = z.inverse();
    Eigen::VectorXcd g1(nm), dg1(nm);
    for (Eigen::Index k = 0; k < nm; ++k) {
      const Muscle& mu = m.muscles[static_cast<std::size_t>(k)];
      g1(k) = mu.peak_force_n / ((1.0 + j * w * mu.t1_s) * (1.0 + j * w * mu.t2_s));
      dg1(k) = g1(k) * (-j * mu.t1_s / (1.0 + j * w * mu.t1_s) - j * mu.t2_s / (1.0 + j * w * mu.t2_s));
    }
    const Eigen::MatrixXcd zm = zinv * m.moment_arm_m.cast<Complex>();
    const Eigen::MatrixXcd g = zm * g1.asDiagonal();
    if (derivative) {
      const Eigen::MatrixXcd dz = -2.0 * w * m.inertia.cast<Complex>() + j * m.damping.cast<Complex>();
      *derivative = -zinv * dz * g + zm * dg1.asDiagonal();
    }
    return g;
  };
  const double h = 0.01;
  const std::vector<double> grid = frequency_grid(0.0, 30.0, h);
  std::vector<Eigen::MatrixXd> mags;
  for (double f : grid) mags.push_back(response(two_pi * f, nullptr).cwiseAbs());
  Eigen::MatrixXd expected(n, nm);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < nm; ++k) {
      std::size_t best = 0;
      for (std::size_t f = 1; f < grid.size(); ++f)
        if (mags[f](i, k) > mags[best](i, k)) best = f;
      if (best == 0) { expected(i, k) = 0.0; continue; }
      auto slope = [&](double f) {
        Eigen::MatrixXcd dg;
        const Eigen::MatrixXcd g = response(two_pi * f, &dg);
        return 2.0 * (std::conj(g(i, k)) * dg(i, k)).real();
      };
      double lo = grid[best - 1], hi = grid[best + 1];
      REQUIRE(slope(lo) > 0);
      REQUIRE(slope(hi) < 0);
      while (hi - lo > 1e-10) {
        const double mid = 0.5 * (lo + hi);
        (slope(mid) > 0 ? lo : hi) = mid;
      }
      expected(i, k) = 0.5 * (lo + hi);
    }
  const Eigen::MatrixXd res = resonance_frequencies(m);
  INFO("library\n" << res << "\nroots of the derivative\n" << expected);
  // The golden-section search stops at 1e-6 Hz.
  CHECK((res - expected).cwiseAbs().maxCoeff() < 2e-6);
  // The two pairs without a peak (WRUD from FCU and from ECU) are exactly 0 in both.
  CHECK(res(m.dof_index("WRUD"), m.muscle_index("FCU")) == 0.0);
  CHECK(res(m.dof_index("WRUD"), m.muscle_index("ECU")) == 0.0);
  CHECK((res.array() == 0.0).count() == 2);
}
