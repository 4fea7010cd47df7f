#include "tremor/response/stability.hpp"

#include "tremor/response/frequency_response.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/state_space.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tremor {

namespace {

constexpr double pi = 3.14159265358979323846;

const ReflexFeedback& feedback_of(const LimbModel& model, const char* who) {
  if (!model.feedback) throw std::invalid_argument(std::string(who) + ": model '" + model.name + "' has no reflex feedback");
  return *model.feedback;
}

// The numbers of the tail bound (stability.hpp), fixed for one model.
struct TailBound {
  double lmin_i = 0, lmax_k = 0, norm_m = 0, norm_stretch = 0, gto = 0, ratio = 0;
  std::vector<Muscle> muscles;
  double monotone_from = 0;  // every factor of the bound is non-increasing above this (rad/s)

  explicit TailBound(const LimbModel& model) : muscles(model.muscles) {
    const ReflexFeedback& f = *model.feedback;
    lmin_i = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(model.inertia).eigenvalues().minCoeff();
    lmax_k = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(model.stiffness).eigenvalues().maxCoeff();
    norm_m = Eigen::JacobiSVD<Eigen::MatrixXd>(model.moment_arm_m).singularValues()(0);
    norm_stretch = Eigen::JacobiSVD<Eigen::MatrixXd>(spindle_stretch_map(model)).singularValues()(0);
    gto = f.gto_scale * f.gto_gain_numerator;
    ratio = f.derivative_to_proportional;
    monotone_from = std::sqrt(2.0 * std::max(lmax_k, 0.0) / lmin_i);
    for (const Muscle& mu : muscles) monotone_from = std::max(monotone_from, 1.0 / std::sqrt(mu.t1_s * mu.t2_s));
  }
  // |h_k(jw)| = 1 / |(1 + j w t1)(1 + j w t2)|
  static double lag(const Muscle& mu, double w) {
    return 1.0 / std::sqrt((1.0 + w * w * mu.t1_s * mu.t1_s) * (1.0 + w * w * mu.t2_s * mu.t2_s));
  }
  // Largest |w_k - 1| (the tendon-organ loops' own size).
  double tendon(double w) const {
    double worst = 0;
    for (const Muscle& mu : muscles) worst = std::max(worst, gto * lag(mu, w));
    return worst;
  }
  // Bound on |L(jw)|_2 at spindle scale kp (infinity where it does not hold).
  double loop(double w, double kp) const {
    const double z = w * w * lmin_i - lmax_k;
    if (!(z > 0)) return std::numeric_limits<double>::infinity();
    double worst = 0;
    for (const Muscle& mu : muscles) {
      const double h = lag(mu, w), tendon_return = 1.0 - gto * h;
      if (!(tendon_return > 0)) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, mu.peak_force_n * h * (kp + ratio * kp * w) / tendon_return);
    }
    return norm_m * norm_stretch * worst / z;
  }
};

// The return difference F(jw) = det(W) det(Z + Zr) / det(Z) at spindle scale kp.
// (Row-major, for the reason given at unit_loop_eigenvalues.)
Complex return_difference(const LimbModel& model, double w, double kp) {
  using RowMajor = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const ReflexTerms t = reflex_terms(*model.feedback, model.muscles, w, kp);
  const RowMajor z = dynamic_stiffness(model, w), zcl = z + reflex_stiffness(model, w, kp);
  Complex det = Eigen::PartialPivLU<RowMajor>(zcl).determinant() / Eigen::PartialPivLU<RowMajor>(z).determinant();
  for (Eigen::Index k = 0; k < t.tendon_return.size(); ++k) det *= t.tendon_return(k);
  return det;
}

double principal_turn(Complex from, Complex to) { return std::arg(to / from); }

}  // namespace

NyquistCount nyquist_count(const LimbModel& model) {
  const ReflexFeedback& f = feedback_of(model, "nyquist_count");
  const double kp = f.spindle_scale;
  const TailBound bound(model);
  NyquistCount out;
  double tail = std::max(bound.monotone_from, 1.0);
  while (!(bound.loop(tail, kp) < 0.5 && bound.tendon(tail) < 0.5)) {
    tail *= 2.0;
    if (tail > 1e12) throw std::logic_error("nyquist_count: no frequency where the loop's bound falls below 1/2");
  }
  out.tail_rad_s = tail;
  auto value = [&](double w) {
    ++out.samples;
    return return_difference(model, w, kp);
  };
  // [0, tail] in 200 intervals to start with, each refined until its turn is small and its
  // midpoint agrees (stability.hpp).
  const int intervals = 200;
  const double narrowest = 1e-9 * tail;
  double turn = 0;
  Complex previous = value(0.0);
  struct Piece { double a, b; Complex fa, fb; };
  std::vector<Piece> stack;
  for (int i = 0; i < intervals; ++i) {
    const double a = tail * i / intervals, b = tail * (i + 1) / intervals;
    const Complex fb = value(b);
    stack.push_back({a, b, previous, fb});
    previous = fb;
    while (!stack.empty()) {
      const Piece p = stack.back();
      stack.pop_back();
      const double direct = principal_turn(p.fa, p.fb);
      const double size = std::abs(p.fb) / std::abs(p.fa);
      const double mid = 0.5 * (p.a + p.b);
      const Complex fm = value(mid);
      const double halves = principal_turn(p.fa, fm) + principal_turn(fm, p.fb);
      const bool fine = std::abs(direct) < pi / 8 && size < 2.0 && size > 0.5 && std::abs(halves - direct) < 1e-3;
      if (fine) {
        turn += direct;
      } else if (p.b - p.a < narrowest || !(std::abs(fm) > 0)) {
        out.marginal = true;
        turn += halves;
      } else {
        // Right half first on the stack, so that the left is taken next (turns add in order).
        stack.push_back({mid, p.b, fm, p.fb});
        stack.push_back({p.a, mid, p.fa, fm});
      }
    }
  }
  // The tail: every factor stays in |z - 1| < 1/2 and returns to 1.
  const double w = tail;
  const ReflexTerms t = reflex_terms(f, model.muscles, w, kp);
  for (Eigen::Index k = 0; k < t.tendon_return.size(); ++k) turn -= std::arg(t.tendon_return(k));
  const Eigen::MatrixXcd l = loop_transfer(with_loop(model, true, kp, f.gto_scale), w);
  const Eigen::VectorXcd lambda = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(
                                      Eigen::MatrixXcd::Identity(l.rows(), l.cols()) + l, false).eigenvalues();
  for (Eigen::Index i = 0; i < lambda.size(); ++i) turn -= std::arg(lambda(i));
  out.turn_rad = turn;
  const double count = -turn / pi;
  out.unstable_poles = static_cast<int>(std::lround(count));
  if (std::abs(count - out.unstable_poles) > 0.1) out.marginal = true;
  return out;
}

namespace {

// The loci's solves use row-major matrices, a type of their own: a program that instantiates
// Eigen's LU or eigenvalue solvers for MatrixXcd in code compiled without optimisation (the unit
// tests) would otherwise lend the library those slow copies of the same inline templates.
using RowMajorComplex = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::VectorXcd unit_loop_eigenvalues(const LimbModel& model, double w) {
  const RowMajorComplex z = dynamic_stiffness(model, w), zr = reflex_stiffness(model, w, 1.0);
  const RowMajorComplex l1 = Eigen::PartialPivLU<RowMajorComplex>(z).solve(zr);
  return Eigen::ComplexEigenSolver<RowMajorComplex>(l1, false).eigenvalues();
}

// The eigenvalue of `set` nearest to `target`.
Complex nearest(const Eigen::VectorXcd& set, Complex target) {
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < set.size(); ++i)
    if (std::abs(set(i) - target) < std::abs(set(best) - target)) best = i;
  return set(best);
}

// A locus' sign change of Im between two frequencies (rad/s) and its eigenvalues there.
struct Bracket {
  double lo, hi;
  Complex at_lo, at_hi;
  double middle_hz() const { return 0.5 * (lo + hi) / two_pi; }
};

// The crossing by false position on Im(lambda) (the Illinois variant: an end kept twice has its
// value halved, so that both ends close in), following the eigenvalue nearest to the last one seen
// on each side, until Im is below 1e-13 of |lambda| or the bracket is 1e-10 Hz wide (a dozen solves
// where bisection takes thirty); returns the end nearer the real axis.
Complex bisect_crossing(const LimbModel& model, Bracket& b) {
  double f_lo = b.at_lo.imag(), f_hi = b.at_hi.imag();
  int kept = 0;  // +1: the low end was kept last time, -1: the high end
  for (int it = 0; it < 80 && b.hi - b.lo > angular_frequency(1e-10); ++it) {
    double w = b.lo - f_lo * (b.hi - b.lo) / (f_hi - f_lo);
    if (!(w > b.lo && w < b.hi)) w = 0.5 * (b.lo + b.hi);
    const double t = (w - b.lo) / (b.hi - b.lo);
    const Complex c = nearest(unit_loop_eigenvalues(model, w), (1.0 - t) * b.at_lo + t * b.at_hi);
    if (std::abs(c.imag()) <= 1e-13 * std::abs(c)) {
      b.lo = b.hi = w;
      b.at_lo = b.at_hi = c;
      break;
    }
    if ((c.imag() > 0) == (b.at_lo.imag() > 0)) {
      b.lo = w;
      b.at_lo = c;
      f_lo = c.imag();
      if (kept == -1) f_hi *= 0.5;
      kept = -1;
    } else {
      b.hi = w;
      b.at_hi = c;
      f_hi = c.imag();
      if (kept == 1) f_lo *= 0.5;
      kept = 1;
    }
  }
  return std::abs(b.at_lo.imag()) < std::abs(b.at_hi.imag()) ? b.at_lo : b.at_hi;
}

}  // namespace

SpindleMargin spindle_margin(const LimbModel& model, bool confirm) {
  const ReflexFeedback& f = feedback_of(model, "spindle_margin");
  SpindleMargin out;
  out.tendon_loop_stable = !confirm || nyquist_count(with_loop(model, true, 0.0, f.gto_scale)).stable();
  const double inf = std::numeric_limits<double>::infinity();
  if (!out.tendon_loop_stable) {
    out.margin = 0.0;
    return out;
  }
  const TailBound bound(model);
  const double step = angular_frequency(0.005);
  // A crossing of gain k needs |lambda| = 1/k <= |L1|_2; the scan ends where the bound on |L1|_2
  // is below 1 / (the smallest gain found), or below 1e-3 (a margin above 1000 is reported as none).
  auto best_gain = [&] {
    double g = inf;
    for (const LocusCrossing& c : out.crossings) g = std::min(g, c.gain);
    return g;
  };
  // At w = 0 L1 is real: a real negative eigenvalue is a crossing (a static instability).
  Eigen::VectorXcd previous = unit_loop_eigenvalues(model, 0.0);
  for (Eigen::Index i = 0; i < previous.size(); ++i)
    if (previous(i).real() < 0 && std::abs(previous(i).imag()) <= 1e-12 * std::abs(previous(i)))
      out.crossings.push_back({0.0, -1.0 / previous(i).real()});
  double w_prev = 0.0;
  // The step adapts: a step is taken when every eigenvalue moves by less than 5% of its size (or
  // of a thousandth of the largest) and by less than a third of its distance to the others, so
  // that "the nearest one" follows each locus; it is halved until it does (down to 1e-4 Hz) and
  // grown by half again after an easy step, up to 0.25 Hz.
  double h = step;
  const double h_min = angular_frequency(1e-4), h_max = angular_frequency(0.25);
  for (long i = 1;; ++i) {
    Eigen::VectorXcd now;
    double w = w_prev + h;
    double worst = 0;
    for (;;) {
      w = w_prev + h;
      now = unit_loop_eigenvalues(model, w);
      const double largest = previous.cwiseAbs().maxCoeff();
      worst = 0;
      bool ambiguous = false;
      for (Eigen::Index e = 0; e < previous.size(); ++e) {
        const Complex a = previous(e), b = nearest(now, a);
        double other = std::numeric_limits<double>::infinity();
        for (Eigen::Index d = 0; d < previous.size(); ++d)
          if (d != e) other = std::min(other, std::abs(previous(d) - a));
        const double move = std::abs(b - a);
        worst = std::max(worst, move / std::max(std::abs(a), 1e-3 * largest));
        if (move > other / 3) ambiguous = true;
      }
      if ((worst < 0.05 && !ambiguous) || h <= h_min) break;
      h = std::max(0.5 * h, h_min);
    }
    // Each eigenvalue of the previous frequency continues as the nearest one now.
    for (Eigen::Index e = 0; e < previous.size(); ++e) {
      const Complex a = previous(e), b = nearest(now, a);
      if (!((a.imag() > 0) != (b.imag() > 0))) continue;
      if (a.real() >= 0 && b.real() >= 0) continue;
      Bracket bracket{w_prev, w, a, b};
      const Complex c = bisect_crossing(model, bracket);
      if (c.real() < 0) out.crossings.push_back({bracket.middle_hz(), -1.0 / c.real()});
    }
    previous = now;
    w_prev = w;
    if (worst < 0.01) h = std::min(1.5 * h, h_max);
    if (w > bound.monotone_from) {
      const double b = bound.loop(w, 1.0);
      if (b < 1e-3 || b * best_gain() < 1.0) break;
    }
    if (i > 100000000) throw std::logic_error("spindle_margin: the loop's bound does not fall");
  }
  std::sort(out.crossings.begin(), out.crossings.end(), [](const LocusCrossing& a, const LocusCrossing& b) { return a.gain < b.gain; });
  if (out.crossings.empty() || out.crossings.front().gain > 1e3) {
    out.margin = inf;
    return out;
  }
  out.margin = out.crossings.front().gain;
  out.frequency_hz = out.crossings.front().frequency_hz;
  if (!confirm) return out;
  out.below = nyquist_count(with_loop(model, true, 0.98 * out.margin, f.gto_scale));
  out.above = nyquist_count(with_loop(model, true, 1.02 * out.margin, f.gto_scale));
  return out;
}

LocusCrossing follow_crossing(const LimbModel& model, const LocusCrossing& near) {
  feedback_of(model, "follow_crossing");
  const Complex target(-1.0 / near.gain, 0.0);
  auto at = [&](double hz, Complex guess) { return nearest(unit_loop_eigenvalues(model, angular_frequency(hz)), guess); };
  if (near.frequency_hz == 0.0) {
    const Complex c = at(0.0, target);
    if (!(c.real() < 0)) throw std::runtime_error("follow_crossing: the static crossing has left the negative real axis");
    return {0.0, -1.0 / c.real()};
  }
  // A bracket around the previous frequency, widened step by step up to 2 Hz either side.
  double lo = near.frequency_hz, hi = near.frequency_hz;
  Complex at_lo = at(lo, target), at_hi = at_lo;
  for (double half = 0.01; half <= 2.0 && (at_lo.imag() > 0) == (at_hi.imag() > 0); half *= 2.0) {
    lo = std::max(near.frequency_hz - half, 0.0);
    hi = near.frequency_hz + half;
    at_lo = at(lo, target);
    at_hi = at(hi, target);
  }
  if ((at_lo.imag() > 0) == (at_hi.imag() > 0))
    throw std::runtime_error("follow_crossing: the locus no longer crosses the real axis within 2 Hz of " + std::to_string(near.frequency_hz) + " Hz");
  Bracket bracket{angular_frequency(lo), angular_frequency(hi), at_lo, at_hi};
  const Complex c = bisect_crossing(model, bracket);
  if (!(c.real() < 0)) throw std::runtime_error("follow_crossing: the locus now crosses the positive real axis");
  return {bracket.middle_hz(), -1.0 / c.real()};
}

namespace {

// A SISO realisation (a, b, c, d) of the Pade approximation of exp(-s tau).
struct Delay {
  Eigen::MatrixXd a;
  Eigen::VectorXd b, c;
  double d = 1.0;
};

Delay pade(double tau, int order) {
  Delay r;
  if (order == 0 || tau == 0.0) {
    r.a.resize(0, 0);
    r.b.resize(0);
    r.c.resize(0);
    r.d = 1.0;
    return r;
  }
  if (order == 1) {
    // (1 - s tau/2) / (1 + s tau/2) = -1 + 2 / (1 + s tau/2)
    r.a = Eigen::MatrixXd::Constant(1, 1, -2.0 / tau);
    r.b = Eigen::VectorXd::Constant(1, 2.0 / tau);
    r.c = Eigen::VectorXd::Constant(1, 2.0);
    r.d = -1.0;
    return r;
  }
  if (order == 2) {
    // (1 - s tau/2 + s^2 tau^2/12) / (1 + s tau/2 + s^2 tau^2/12) = 1 - (12 s / tau) / (s^2 + 6 s / tau + 12 / tau^2),
    // realised with every entry of order 1/tau (the companion form's 12/tau^2 next to the limb's
    // entries leaves the eigenvalue solver spurious unstable eigenvalues):
    //   a = [0, r; -r, -6] / tau, r = sqrt(12), b = (0, r / tau), c = (0, -r).
    const double root = std::sqrt(12.0);
    r.a.resize(2, 2);
    r.a << 0, root / tau, -root / tau, -6.0 / tau;
    r.b = Eigen::Vector2d(0, root / tau);
    r.c = Eigen::Vector2d(0, -root);
    r.d = 1.0;
    return r;
  }
  throw std::invalid_argument("pade_state_matrix: expected a Pade order 0, 1 or 2, got " + std::to_string(order));
}

}  // namespace

Eigen::MatrixXd pade_state_matrix(const LimbModel& model, int order) {
  const ReflexFeedback& f = feedback_of(model, "pade_state_matrix");
  const StateSpace plant = state_space(model);  // x = [f, f', q, q'], input muscle activity
  const Eigen::Index m = model.muscle_count(), n = model.dof_count(), np = plant.state_count();
  // Signals into the delays, as rows over the plant's states: the spindle drive of each muscle
  // (kP S (-M^T) (q + r q')) and the tendon-organ drive (g gamma / C_k f_k).
  const double kp = f.spindle_scale;
  Eigen::MatrixXd spindle = Eigen::MatrixXd::Zero(m, np), tendon = Eigen::MatrixXd::Zero(m, np);
  const Eigen::MatrixXd drive = -kp * f.spindle_gains * model.moment_arm_m.transpose();
  spindle.middleCols(2 * m, n) = drive;
  spindle.middleCols(2 * m + n, n) = f.derivative_to_proportional * drive;
  for (Eigen::Index k = 0; k < m; ++k) {
    const double c = model.muscles[static_cast<std::size_t>(k)].peak_force_n;
    if (c > 0) tendon(k, k) = f.gto_scale * f.gto_gain_numerator / c;
  }
  std::vector<Delay> afferent, organ, efferent;
  Eigen::Index states = np;
  for (Eigen::Index k = 0; k < m; ++k) {
    afferent.push_back(pade(f.afferent_delay_s(k), order));
    organ.push_back(pade(f.afferent_delay_s(k) + f.gto_extra_delay_s, order));
    efferent.push_back(pade(f.efferent_delay_s(k), order));
    states += afferent.back().a.rows() + organ.back().a.rows() + efferent.back().a.rows();
  }
  // Every delay's output y = c x_d + d v with v a row over the whole state (no algebraic loop:
  // the plant's outputs read states only). The efferent delay's input is the feedback drive
  // (spindle out - tendon out); the plant's input is the efferent delay's output.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(states, states);
  a.topLeftCorner(np, np) = plant.a;
  Eigen::Index at = np;
  for (Eigen::Index k = 0; k < m; ++k) {
    auto place = [&](const Delay& d, const Eigen::RowVectorXd& input) {
      // Returns the row of the delay's output over the state.
      const Eigen::Index s = d.a.rows();
      Eigen::RowVectorXd output = d.d * input;
      if (s > 0) {
        a.block(at, at, s, s) += d.a;
        a.middleRows(at, s) += d.b * input;
        output.segment(at, s) += d.c.transpose();
      }
      at += s;
      return output;
    };
    Eigen::RowVectorXd spindle_row = Eigen::RowVectorXd::Zero(states), tendon_row = Eigen::RowVectorXd::Zero(states);
    spindle_row.head(np) = spindle.row(k);
    tendon_row.head(np) = tendon.row(k);
    const Eigen::RowVectorXd spindle_out = place(afferent[static_cast<std::size_t>(k)], spindle_row);
    const Eigen::RowVectorXd tendon_out = place(organ[static_cast<std::size_t>(k)], tendon_row);
    const Eigen::RowVectorXd drive_out = place(efferent[static_cast<std::size_t>(k)], spindle_out - tendon_out);
    a.topRows(np) += plant.b.col(k) * drive_out;
  }
  return a;
}

Eigen::VectorXcd pade_poles(const LimbModel& model, int order) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(pade_state_matrix(model, order), false).eigenvalues();
}

double pade_margin(const LimbModel& model, int order, double highest, double near) {
  const ReflexFeedback& f = feedback_of(model, "pade_margin");
  // The spectral abscissa of the Pade model at kP: negative while it is stable.
  auto abscissa = [&](double kp) { return pade_poles(with_loop(model, true, kp, f.gto_scale), order).real().maxCoeff(); };
  double f_lo = abscissa(0.0);
  if (!(f_lo < 0)) return 0.0;
  double f_hi = abscissa(highest);
  if (f_hi < 0) return std::numeric_limits<double>::infinity();
  double lo = 0.0, hi = highest;
  // A bracket: within 10% of `near` when it holds one (a Pade margin is within a few percent of the
  // exact one), else within a factor of 2, else found from below by doubling.
  bool bracketed = false;
  for (double factor : {1.1, 2.0}) {
    if (!(near > 0 && near * factor < highest)) break;
    const double a = abscissa(near / factor);
    if (!(a < 0)) continue;
    const double b = abscissa(near * factor);
    if (b < 0) continue;
    lo = near / factor, f_lo = a, hi = near * factor, f_hi = b;
    bracketed = true;
    break;
  }
  if (!bracketed) {
    for (double k = 1e-3; k < highest; k *= 2.0) {
      const double a = abscissa(k);
      if (!(a < 0)) {
        hi = k, f_hi = a;
        break;
      }
      lo = k, f_lo = a;
    }
  }
  // The crossing of the abscissa through 0 by false position with the Illinois rule (the value at
  // an end kept twice is halved, so both ends close in): a dozen eigenvalue solves where bisection
  // to the same width takes thirty.
  int kept = 0;  // +1: the low end was kept last time, -1: the high end
  for (int it = 0; it < 100 && hi - lo > 1e-9 * hi; ++it) {
    double mid = lo - f_lo * (hi - lo) / (f_hi - f_lo);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const double a = abscissa(mid);
    if (a < 0) {
      lo = mid, f_lo = a;
      if (kept == -1) f_hi *= 0.5;
      kept = -1;
    } else {
      hi = mid, f_hi = a;
      if (kept == 1) f_lo *= 0.5;
      kept = 1;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace tremor
