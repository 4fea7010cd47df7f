#include "tremor/response/closed_loop_time.hpp"

#include "tremor/response/frequency_response.hpp"
#include "tremor/response/state_space.hpp"
#include "tremor/response/time_domain.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tremor {

namespace {

constexpr double pi = 3.14159265358979323846;

std::string count(Eigen::Index value) { return std::to_string(static_cast<long long>(value)); }

void check_activity(const char* who, const Eigen::MatrixXd& input, Eigen::Index min_rows, Eigen::Index m) {
  if (input.rows() < min_rows)
    throw std::invalid_argument(std::string(who) + ": expected at least " + count(min_rows) + " input samples, got " +
                                count(input.rows()));
  if (input.cols() != m)
    throw std::invalid_argument(std::string(who) + ": expected " + count(m) + " input columns (one per muscle), got " +
                                count(input.cols()));
  if (!input.allFinite()) throw std::invalid_argument(std::string(who) + ": expected finite input samples, got a NaN or infinity");
}

/// exp(-j 2 pi p / N) for p = 0..N-1: the DFT's twiddle factors, indexed by (r i) mod N.
std::vector<Complex> twiddles(Eigen::Index n_samples) {
  std::vector<Complex> tw(static_cast<std::size_t>(n_samples));
  for (Eigen::Index p = 0; p < n_samples; ++p)
    tw[static_cast<std::size_t>(p)] = std::polar(1.0, -2.0 * pi * static_cast<double>(p) / static_cast<double>(n_samples));
  return tw;
}

std::size_t wrap(Eigen::Index a, Eigen::Index b, Eigen::Index n_samples) {
  return static_cast<std::size_t>((static_cast<std::int64_t>(a) * static_cast<std::int64_t>(b)) % n_samples);
}

/// sinc^2(pi k / N): the weight of harmonic k of a piecewise-linear interpolant (0 at the
/// nonzero multiples of N, exactly).
double hold_weight(Eigen::Index k, Eigen::Index n_samples) {
  if (k == 0) return 1.0;
  if (k % n_samples == 0) return 0.0;
  const double x = pi * static_cast<double>(k) / static_cast<double>(n_samples);
  const double s = std::sin(x) / x;
  return s * s;
}

void check_feedback(const LimbModel& model) {
  const ReflexFeedback& f = *model.feedback;
  const Eigen::Index m = model.muscle_count();
  if (f.spindle_gains.rows() != m || f.spindle_gains.cols() != m)
    throw std::invalid_argument("simulate_closed_loop: expected " + count(m) + "x" + count(m) + " spindle gains, got " +
                                count(f.spindle_gains.rows()) + "x" + count(f.spindle_gains.cols()));
  if (f.efferent_s.size() != m)
    throw std::invalid_argument("simulate_closed_loop: expected " + count(m) + " efferent delays, got " + count(f.efferent_s.size()));
  if (f.afferent_s.size() != m)
    throw std::invalid_argument("simulate_closed_loop: expected " + count(m) + " afferent delays, got " + count(f.afferent_s.size()));
}

/// A delay rounded to whole steps.
struct RoundedDelay {
  Eigen::Index steps = 0;
  double error_s = 0;  ///< |steps dt - delay|
};

RoundedDelay round_delay(double delay_s, double dt) {
  if (!(std::isfinite(delay_s) && delay_s >= 0))
    throw std::invalid_argument("simulate_closed_loop: expected a finite non-negative delay (s), got " + std::to_string(delay_s));
  RoundedDelay r;
  r.steps = static_cast<Eigen::Index>(std::llround(delay_s / dt));
  r.error_s = std::abs(static_cast<double>(r.steps) * dt - delay_s);
  return r;
}

}  // namespace

Eigen::MatrixXd periodic_input(const PulseTrain& train, const Eigen::VectorXd& amplitudes, Eigen::Index samples) {
  train.check();
  if (train.start_s != 0.0)
    throw std::invalid_argument("periodic_input: expected a train starting at 0 s, got " + std::to_string(train.start_s));
  if (samples < 2) throw std::invalid_argument("periodic_input: expected at least 2 samples per period, got " + count(samples));
  const double dt = 1.0 / train.frequency_hz / static_cast<double>(samples);
  const Eigen::VectorXd one = sample(train, dt, samples);
  return one * amplitudes.transpose();
}

Eigen::MatrixXd periodic_record(const Eigen::MatrixXd& one_period, Eigen::Index periods) {
  if (periods < 1) throw std::invalid_argument("periodic_record: expected at least 1 period, got " + count(periods));
  const Eigen::Index n_samples = one_period.rows();
  if (n_samples == 0) throw std::invalid_argument("periodic_record: expected at least 1 sample per period, got 0");
  Eigen::MatrixXd out(periods * n_samples + 1, one_period.cols());
  for (Eigen::Index p = 0; p < periods; ++p) out.middleRows(p * n_samples, n_samples) = one_period;
  out.row(periods * n_samples) = one_period.row(0);
  return out;
}

PeriodicSteadyState periodic_steady_state(const LimbModel& model, const Eigen::MatrixXd& u, double period_s,
                                          const SteadyStateOptions& opt) {
  if (!(std::isfinite(period_s) && period_s > 0))
    throw std::invalid_argument("periodic_steady_state: expected a positive finite period (s), got " + std::to_string(period_s));
  const Eigen::Index m = model.muscle_count(), n = model.dof_count();
  check_activity("periodic_steady_state", u, 2, m);
  if (opt.harmonics < 0) throw std::invalid_argument("periodic_steady_state: expected a harmonic count >= 0, got " + count(opt.harmonics));
  const Eigen::Index N = u.rows();
  const std::vector<Complex> tw = twiddles(N);

  // X_r = sum_i u_i exp(-j 2 pi r i / N), r = 0..N-1 (N x m), a direct DFT.
  Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(N, m);
  for (Eigen::Index r = 0; r < N; ++r)
    for (Eigen::Index i = 0; i < N; ++i) x.row(r) += tw[wrap(r, i, N)] * u.row(i).cast<Complex>();

  // Fold the harmonics into the N coefficients seen at the sample times: y_r = sum_{k = r mod N}.
  const double w0 = two_pi / period_s;
  Eigen::MatrixXcd y = Eigen::MatrixXcd::Zero(N, n);
  ResponseWorkspace ws(model);
  Eigen::MatrixXcd g;
  Eigen::VectorXcd term(n);
  const Eigen::Index fixed_last = opt.harmonics;  // 0: automatic
  double first_block = 0, block = 0, estimate = 0;
  Eigen::Index k = 0;
  for (Eigen::Index b = 0;; ++b) {
    block = 0;
    const Eigen::Index end = fixed_last > 0 ? fixed_last + 1 : (b + 1) * N;
    for (; k < end && k < (b + 1) * N; ++k) {
      const Eigen::Index r = k % N;
      const double weight = hold_weight(k, N);
      if (weight == 0.0) continue;
      ws.full(w0 * static_cast<double>(k), g);
      term.noalias() = g * x.row(r).transpose();
      term *= (k == 0 ? 1.0 : 2.0) * weight / static_cast<double>(N);
      y.row(r) += term.transpose();
      block += term.cwiseAbs().maxCoeff();
    }
    if (b == 0) first_block = block;
    estimate = block * static_cast<double>(k) / (5.0 * static_cast<double>(N));
    if (fixed_last > 0) {
      if (k > fixed_last) break;
      continue;
    }
    if (b >= 1 && (estimate <= opt.relative_tolerance * first_block || b + 1 >= opt.max_blocks)) break;
  }
  // A fixed K not a multiple of N leaves a partial last block: its sum stands for the last N
  // harmonics' only approximately, which is what an estimate may do.

  PeriodicSteadyState out;
  out.period_s = period_s;
  out.closed = model.closed_loop();
  out.harmonics = k - 1;
  out.truncation_estimate_rad = estimate;
  out.time_s = Eigen::VectorXd::LinSpaced(N, 0.0, period_s * static_cast<double>(N - 1) / static_cast<double>(N));
  out.displacement.resize(N, n);
  // q_i = Re sum_r y_r exp(+j 2 pi r i / N).
  for (Eigen::Index i = 0; i < N; ++i) {
    Eigen::VectorXcd qi = Eigen::VectorXcd::Zero(n);
    for (Eigen::Index r = 0; r < N; ++r) qi += std::conj(tw[wrap(r, i, N)]) * y.row(r).transpose();
    out.displacement.row(i) = qi.real().transpose();
  }
  return out;
}

ClosedLoopSimulation simulate_closed_loop(const LimbModel& model, const Eigen::MatrixXd& input, double dt) {
  if (!(std::isfinite(dt) && dt > 0))
    throw std::invalid_argument("simulate_closed_loop: expected a positive finite time step (s), got " + std::to_string(dt));
  const Eigen::Index m = model.muscle_count(), n = model.dof_count();
  check_activity("simulate_closed_loop", input, 1, m);
  const Eigen::Index steps = input.rows();
  ClosedLoopSimulation out;
  if (!model.closed_loop()) {
    Simulation s = simulate(model, input, dt);
    out.time_s = std::move(s.time_s);
    out.displacement = std::move(s.displacement);
    out.force_n = std::move(s.force_n);
    out.excitation = input;
    return out;
  }
  check_feedback(model);
  const ReflexFeedback& f = *model.feedback;

  // The plant in the activations a_k = f_k / C_k: the state space of a copy with unit peak forces,
  // whose force columns are then scaled by C (a change of the muscle states' units; defined for
  // C_k = 0 too).
  LimbModel unit = model;
  unit.feedback.reset();
  for (Muscle& mu : unit.muscles) mu.peak_force_n = 1.0;
  StateSpace ss = state_space(unit);
  const Eigen::VectorXd c = model.peak_forces_n();
  const Eigen::Index q0 = 2 * m, v0 = 2 * m + n, states = ss.state_count();
  ss.a.block(v0, 0, n, m) = ss.a.block(v0, 0, n, m) * c.asDiagonal();
  ss.force.leftCols(m) = c.asDiagonal();
  ss.torque.leftCols(m) = model.moment_arm_m * c.asDiagonal();
  const Discretisation d = discretise_first_order_hold(ss, dt);

  // The reflexes' drive as maps of the state, each read at its own delay:
  // spindles (kP, kD) S (-M^T) [q, q'], tendon organs -g gamma a_k.
  const Eigen::MatrixXd stretch = -f.spindle_gains * model.moment_arm_m.transpose();  // m x n
  Eigen::MatrixXd spindle = Eigen::MatrixXd::Zero(m, states);
  spindle.middleCols(q0, n) = f.spindle_scale * stretch;
  spindle.middleCols(v0, n) = f.spindle_scale * f.derivative_to_proportional * stretch;
  const double tendon_gain = -f.gto_scale * f.gto_gain_numerator;
  const bool spinal = f.command == CommandEntry::spinal_cord;

  std::vector<Eigen::Index> ns(static_cast<std::size_t>(m)), ng(ns), nc(ns);
  out.spindle_delay_s.resize(m);
  out.tendon_delay_s.resize(m);
  out.command_delay_s.resize(m);
  double worst = 0;
  for (Eigen::Index k = 0; k < m; ++k) {
    const double te = f.efferent_delay_s(k), ta = f.afferent_delay_s(k);
    const RoundedDelay s = round_delay(te + ta, dt), t = round_delay(te + ta + f.gto_extra_delay_s, dt),
                       cmd = spinal ? round_delay(te, dt) : RoundedDelay{};
    const auto kk = static_cast<std::size_t>(k);
    ns[kk] = s.steps;
    ng[kk] = t.steps;
    nc[kk] = cmd.steps;
    out.spindle_delay_s(k) = static_cast<double>(s.steps) * dt;
    out.tendon_delay_s(k) = static_cast<double>(t.steps) * dt;
    out.command_delay_s(k) = static_cast<double>(cmd.steps) * dt;
    worst = std::max({worst, s.error_s, t.error_s, cmd.error_s});
  }
  out.closed = true;
  out.max_delay_rounding_s = worst;
  out.delays_exact = worst <= 1e-9 * dt;

  // Paths whose delay rounds to zero steps read the state of the step being computed: with
  // e_{j+1} = a_{j+1} + F0 x_{j+1}, the hold's x_{j+1} = phi x_j + (gamma0 - gamma1) e_j + gamma1 e_{j+1}
  // gives (I - gamma1 F0) x_{j+1} = phi x_j + (gamma0 - gamma1) e_j + gamma1 a_{j+1}.
  Eigen::MatrixXd f0 = Eigen::MatrixXd::Zero(m, states);
  for (Eigen::Index k = 0; k < m; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (ns[kk] == 0) f0.row(k) += spindle.row(k);
    if (ng[kk] == 0) f0(k, k) += tendon_gain;
  }
  const bool implicit = !f0.isZero(0.0);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  if (implicit) lu.compute(Eigen::MatrixXd::Identity(states, states) - d.gamma1 * f0);
  const Eigen::MatrixXd hold0 = d.gamma0 - d.gamma1;

  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(states, steps);  // the state at every sample (from rest)
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(m, steps);       // the excitation at every sample
  // The part of e_j known before x_j: the command and every path delayed by at least a step.
  auto known_drive = [&](Eigen::Index j) {
    Eigen::VectorXd a(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      double v = j - nc[kk] >= 0 ? input(j - nc[kk], k) : 0.0;
      if (ns[kk] > 0 && j - ns[kk] >= 0) v += spindle.row(k).dot(x.col(j - ns[kk]));
      if (ng[kk] > 0 && j - ng[kk] >= 0) v += tendon_gain * x(k, j - ng[kk]);
      a(k) = v;
    }
    return a;
  };
  e.col(0) = known_drive(0);  // x_0 = 0, so the zero-delay paths add nothing
  Eigen::VectorXd rhs(states);
  for (Eigen::Index j = 0; j + 1 < steps; ++j) {
    const Eigen::VectorXd a = known_drive(j + 1);
    rhs.noalias() = d.phi * x.col(j);
    rhs.noalias() += hold0 * e.col(j);
    rhs.noalias() += d.gamma1 * a;
    x.col(j + 1) = implicit ? Eigen::VectorXd(lu.solve(rhs)) : rhs;
    e.col(j + 1) = a;
    if (implicit) e.col(j + 1) += f0 * x.col(j + 1);
  }

  out.time_s = Eigen::VectorXd::LinSpaced(steps, 0.0, static_cast<double>(steps - 1) * dt);
  out.displacement = (ss.displacement * x).transpose();
  out.force_n = (ss.force * x).transpose();
  out.excitation = e.transpose();
  return out;
}

}  // namespace tremor
