// Stability of the closed reflex loop and its spindle-gain margin, with exact delays.
//
// The open loop (limb, muscles, delays) is stable, so the closed loop is stable exactly when its
// return difference F(jw) = det(W(jw)) det(I + L(jw)) (reflex_loop.hpp) does not encircle the
// origin as w runs over the whole imaginary axis (generalised Nyquist criterion; with delays F is
// analytic and bounded in the closed right half-plane and tends to 1 there, so the criterion
// holds as for rational loops). F(-jw) is the conjugate of F(jw): the number of closed-loop poles
// in the right half-plane is -(the change of arg F over w in [0, inf)) / pi.
//
// How no encirclement is missed:
//  - The tail. For w >= w_tail, a computable bound on |L(jw)|_2 (spectral norm) stays below 1/2
//    and every |w_k - 1| below 1/2: there every eigenvalue of I + L and every w_k lies in the disc
//    |z - 1| < 1/2, so no factor can turn around the origin, and the rest of the turn to w = inf
//    (where all are 1) is exactly minus their principal arguments at w_tail. The bound is
//      |Z^-1|_2 <= 1 / (w^2 lmin(I) - lmax(K))  (the numerical range of Z = K - w^2 I + j w D),
//      |Zr|_2 <= |M|_2 |S M^T|_2 max_k C_k |h_k| (kP + kD w) / (1 - g gamma |h_k|),
//    each factor non-increasing beyond max_k 1/sqrt(t1 t2) and sqrt(2 lmax(K) / lmin(I)).
//  - [0, w_tail]. F is sampled and each interval is halved until the turn between its ends (the
//    principal argument of F_b / F_a) is below pi/8, |F| changes by less than a factor of 2, and the
//    turn through its midpoint agrees with the direct one to 1e-3 rad; an interval narrower than
//    1e-9 w_tail that still fails is a (near-)zero of F on the axis: the loop is then reported as
//    marginal (unstable). A curve that winds around the origin inside one interval would have to
//    turn by 2 pi while both halves of the interval show less than pi/8 each.
#pragma once

#include "tremor/model/limb_model.hpp"

#include <Eigen/Core>

#include <vector>

namespace tremor {

/// The Nyquist count of the loop at the model's kP and tendon-organ scale (the model needs feedback).
struct NyquistCount {
  int unstable_poles = 0;       ///< closed-loop poles in the right half-plane (0: stable)
  bool marginal = false;        ///< F (near) zero on the imaginary axis
  double turn_rad = 0;          ///< change of arg F over w in [0, inf)
  double tail_rad_s = 0;        ///< w_tail (above it the bound holds)
  std::size_t samples = 0;      ///< frequencies evaluated
  bool stable() const { return unstable_poles == 0 && !marginal; }
};
NyquistCount nyquist_count(const LimbModel& model);

/// Where an eigenvalue locus of the unit-gain loop L1(jw) = L(jw) / kP (kD = r kP, the tendon
/// organs at the model's scale) crosses the negative real axis: at -1/gain, so that the loop at
/// spindle scale `gain` has a pole at s = j w.
struct LocusCrossing {
  double frequency_hz = 0;
  double gain = 0;  ///< kP = -1 / lambda
};

/// The spindle-gain margin: the largest kP for which the loop stays stable, and where it is lost.
struct SpindleMargin {
  double margin = 0;            ///< kP at the first crossing (infinity when no locus crosses)
  double frequency_hz = 0;      ///< frequency of that crossing (Hz)
  bool tendon_loop_stable = true;  ///< the tendon-organ loops alone (kP = 0); margin 0 if not
  std::vector<LocusCrossing> crossings;  ///< every crossing found, by gain
  NyquistCount below, above;    ///< the Nyquist count at 0.98 and 1.02 times the margin
  bool confirmed() const { return below.stable() && !above.stable(); }
};
/// Needs feedback; the model's own kP is ignored (its tendon-organ scale is used). The loci are
/// followed with an adaptive step (from 1e-4 to 0.25 Hz, each eigenvalue moving by less than 5%
/// of its size and less than a third of its distance to the others between samples) up to where the bound on |L1|_2 falls below the largest
/// crossing found (no later crossing can be first), each crossing refined by bisection to 1e-10 Hz.
/// With `confirm` false the Nyquist counts are skipped (below, above and the tendon-organ loops
/// alone, which a design does not change): the loci's margin only, for many designs of one limb
/// whose stability at their kP is checked on its own.
SpindleMargin spindle_margin(const LimbModel& model, bool confirm = true);

/// The crossing of a slightly changed loop (a design of the model `near` was found on) that
/// continues `near`: the eigenvalue of L1 nearest to -1/near.gain is followed in frequency, from a
/// bracket of its sign change of Im found within 2 Hz of near.frequency_hz, by bisection to 1e-10 Hz.
/// About 50 eigenvalue solves of n x n, so cheap enough for a constraint inside an optimisation;
/// it follows one locus and does not look for new ones (spindle_margin() does). Throws
/// std::runtime_error when the locus no longer crosses the negative real axis near there.
LocusCrossing follow_crossing(const LimbModel& model, const LocusCrossing& near);

/// The closed loop's state matrix with every delay replaced by its Pade approximation of the
/// given order (0: no delays, 1 or 2), the states those of state_space() followed by the delays':
/// an independent, approximate route (the source's scripts approximate delays this way).
Eigen::MatrixXd pade_state_matrix(const LimbModel& model, int pade_order);
/// The eigenvalues of pade_state_matrix() (1/s): the closed loop's poles under that approximation.
Eigen::VectorXcd pade_poles(const LimbModel& model, int pade_order);
/// The largest kP for which pade_state_matrix() has every eigenvalue in the open left half-plane,
/// where the spectral abscissa crosses 0, by false position (Illinois) to a relative 1e-9 (kP up
/// to `highest`; infinity if stable there). `near`, when positive, is where to look first (the
/// exact margin: the bracket starts within 10% of it, then within a factor of 2).
double pade_margin(const LimbModel& model, int pade_order, double highest = 1e3, double near = 0.0);

}  // namespace tremor
