// The reflex loop (reflex_loop.hpp) in the time domain: the periodic steady state through the
// exact G(jw), and a transient simulation from rest with the delays on the time grid.
//
// Two routes, so that each checks the other:
//  - periodic_steady_state: one period of muscle activity, sampled on N points and taken as
//    piecewise linear between them, expanded in its Fourier series and sent through the model's
//    own G(jw) (open or closed loop, ResponseWorkspace::full) harmonic by harmonic. The delays
//    enter as exp(-j w tau), exactly; the only approximation is the truncation of the series.
//  - simulate_closed_loop: the plant integrated exactly over each step for an excitation linear
//    between samples (the first-order hold of time_domain.hpp), with the reflexes' signals read
//    from the stored past samples of the state, each path's delay rounded to the nearest whole
//    number of steps.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/input_signals.hpp"

#include <Eigen/Core>

namespace tremor {

/// One period of activity for every muscle: the train's period 1/f sampled at t_i = i T / N,
/// i = 0..N-1 (the sample at T would repeat the one at 0), column k scaled by amplitudes(k).
/// Sizes: N x m, m = amplitudes.size(). Every muscle gets the same train, in phase (muscles out
/// of phase are a matter of building the N x m record by hand). The train must start at 0
/// (start_s == 0: a steady state has no start) and pass PulseTrain::check(); N >= 2. Throws
/// std::invalid_argument otherwise.
Eigen::MatrixXd periodic_input(const PulseTrain& train, const Eigen::VectorXd& amplitudes, Eigen::Index samples);

/// `periods` repetitions of one period (N x m) followed by the first sample again, so that the
/// record ((periods N + 1) x m, samples T / N apart) is the periodic input from t = 0 to
/// t = periods T: the input record of simulate() or simulate_closed_loop() whose last periods
/// approach the periodic steady state. Throws std::invalid_argument for periods < 1 or N = 0.
Eigen::MatrixXd periodic_record(const Eigen::MatrixXd& one_period, Eigen::Index periods);

struct SteadyStateOptions {
  /// Highest harmonic K summed; 0 chooses it: harmonics are added in blocks of N (block b holds
  /// k = b N .. b N + N - 1) until, from the second block on, the estimated remainder (see
  /// PeriodicSteadyState::truncation_estimate_rad) falls below relative_tolerance times the first
  /// block's sum (a bound on its |q|), or max_blocks blocks are used.
  Eigen::Index harmonics = 0;
  double relative_tolerance = 1e-12;
  Eigen::Index max_blocks = 256;
};

/// The steady state of one period, at the input's sample times.
struct PeriodicSteadyState {
  double period_s = 0;
  Eigen::VectorXd time_s;        ///< N: t_i = i T / N, i = 0..N-1
  Eigen::MatrixXd displacement;  ///< N x n (rad)
  bool closed = false;           ///< whether the model's reflex loop was closed (its delays exact)
  Eigen::Index harmonics = 0;    ///< K: harmonics 0..K summed
  /// Estimated size of the omitted harmonics k > K (rad, a bound over DOF and time): the sum over
  /// the last block of N harmonics of each term's largest |entry|, times (K + 1) / (5 N); with a
  /// fixed K, the same for the last N harmonics summed. Beyond the sampled band the input's harmonics
  /// are the images of its DFT weighted by sinc^2 (~ k^-2) and G falls as k^-4 past its poles
  /// (two activation lags and the second-order impedance; the reflexes' Zr falls relative to Z),
  /// so the terms fall as k^-6 and the remainder of a block sum B at K is about B K / (5 N).
  double truncation_estimate_rad = 0;
};

/// Periodic steady state of the model (open loop, or closed loop when model.closed_loop()) to
/// one period of muscle activity `one_period` (N x m, a.u., samples T / N apart, t_i = i T / N),
/// of period `period_s` (s).
///
/// The input is the periodic piecewise-linear function through the samples (the input
/// simulate() assumes). Its Fourier coefficients are exact: with X_r the N-point DFT of the
/// samples, u(t) = sum_k c_k exp(j k w0 t), c_k = X_(k mod N) / N sinc^2(pi k / N), for every
/// integer k (the triangle kernel of linear interpolation, transformed), w0 = 2 pi / T. Then
///   q(t) = Re( G(0) c_0 + 2 sum_{k=1..K} G(j k w0) c_k exp(j k w0 t) )
/// with G from ResponseWorkspace::full (so the closed loop's delays are exact). The sum is taken
/// at the sample times, where harmonics k and k + N coincide, by folding it into N coefficients
/// and one inverse DFT. Throws std::invalid_argument for a period that is not positive and finite,
/// fewer than 2 samples, a column count other than m, or a non-finite sample.
PeriodicSteadyState periodic_steady_state(const LimbModel& model, const Eigen::MatrixXd& one_period, double period_s,
                                          const SteadyStateOptions& options = {});

/// A transient simulation from rest, open or closed loop.
struct ClosedLoopSimulation {
  Eigen::VectorXd time_s;        ///< T samples from 0, dt apart
  Eigen::MatrixXd displacement;  ///< T x n (rad)
  Eigen::MatrixXd force_n;       ///< T x m (N)
  Eigen::MatrixXd excitation;    ///< T x m (a.u.): what reaches the muscles, command plus reflexes
  bool closed = false;           ///< whether the loop was closed (false: simulate(), open loop)
  /// Whether every delay was a whole number of steps (to 1e-9 of a step), so nothing was rounded.
  bool delays_exact = true;
  double max_delay_rounding_s = 0;  ///< largest |rounded - exact| over all delays (s), <= dt / 2
  /// The delays used (s), each a multiple of dt, per muscle (m; empty in open loop):
  Eigen::VectorXd spindle_delay_s;  ///< te_k + ta_k rounded: spindle stretch to the muscle
  Eigen::VectorXd tendon_delay_s;   ///< te_k + ta_k + t_gto rounded: own force back to the muscle
  Eigen::VectorXd command_delay_s;  ///< te_k rounded with the command at the spinal cord, else 0
};

/// Response from rest to the command u_c (`input`, T x m, a.u., samples dt_s apart, linear in
/// between), entering as the model's ReflexFeedback::command says.
///
/// Open loop (!model.closed_loop(), with or without feedback): simulate() itself.
///
/// Closed loop: the muscles' drive is, with a_k = f_k / C_k the activation (so that C_k = 0 stays
/// defined) and s = -M^T q the muscles' stretch (m),
///   e_k(t) = u_c,k(t [- te_k]) - g gamma a_k(t - te_k - ta_k - t_gto)
///            + sum_j S_kj (kP s_j + kD s_j')(t - te_k - ta_k)
/// (the bracket with the command at the spinal cord), and the plant t1 t2 a'' + (t1 + t2) a' + a = e,
/// I q'' + D q' + K q = M diag(C) a, is the state space of state_space.hpp in the states
/// [a, a', q, q'].
/// What is exact: the plant over each step for e linear between samples (the first-order hold's
/// exact discretisation), and s' = -M^T q' read from the state (no differencing).
/// What is not: (1) each delay (te_k + ta_k, te_k + ta_k + t_gto, te_k) is rounded to the nearest
/// whole number of steps, an error of at most dt / 2, returned; (2) the delayed reflex signals
/// are known at the samples and held linear between them (a first-order hold, the same hold as
/// the command's), an error O(dt^2) in a signal that is smooth. A delay that rounds to zero steps
/// is solved implicitly within the step. Throws std::invalid_argument for a step that is not
/// positive and finite, an input without rows, with a column count other than m, or a non-finite
/// sample, and for a feedback block whose sizes do not match the model's.
ClosedLoopSimulation simulate_closed_loop(const LimbModel& model, const Eigen::MatrixXd& input, double dt_s);

}  // namespace tremor
