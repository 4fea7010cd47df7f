#include "tremor/response/time_domain.hpp"

#include "tremor/response/closed_loop_time.hpp"

#include "tremor/model/defaults.hpp"

#include "tremor/response/modes.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tremor {

Discretisation discretise_first_order_hold(const StateSpace& ss, double dt) {
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("time step must be positive (s)");
  const Eigen::Index N = ss.state_count(), m = ss.b.cols();
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(N + 2 * m, N + 2 * m);
  big.topLeftCorner(N, N) = ss.a * dt;
  big.block(0, N, N, m) = ss.b * dt;
  big.block(N, N + m, m, m).setIdentity();
  const Eigen::MatrixXd e = big.exp();
  Discretisation d;
  d.dt_s = dt;
  d.phi = e.topLeftCorner(N, N);
  d.gamma0 = e.block(0, N, N, m);
  d.gamma1 = e.block(0, N + m, N, m);
  return d;
}

double settling_time(const Eigen::VectorXd& t, const Eigen::VectorXd& y, double y_final, double fraction) {
  if (t.size() != y.size())
    throw std::invalid_argument("settling_time: expected " + std::to_string(t.size()) + " samples, got " +
                                std::to_string(y.size()));
  if (y.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::ArrayXd err = (y.array() - y_final).abs();
  const double peak = err.maxCoeff();
  if (peak == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double band = fraction * peak;
  Eigen::Index last = -1;
  for (Eigen::Index i = err.size() - 1; i >= 0; --i)
    if (err(i) > band) { last = i; break; }
  if (last < 0) return t(0);
  if (last == err.size() - 1) return std::numeric_limits<double>::infinity();
  // |e| falls through the band between samples last and last + 1.
  const double e0 = err(last), e1 = err(last + 1);
  return t(last) + (e0 - band) / (e0 - e1) * (t(last + 1) - t(last));
}

namespace {

// The closed loop's impulse responses: each muscle's activity a triangle of unit area and width
// dt at t = 0 (2/dt at the first sample, linear to 0 at the second), simulated with the delays
// rounded to the step (simulate_closed_loop()).
ImpulseResponses closed_loop_impulses(const LimbModel& model, const ImpulseOptions& opt, Eigen::Index steps) {
  if (opt.input != Submodel::full)
    throw std::invalid_argument("impulse_responses: a closed reflex loop is driven by muscle activity (full), not by joint torque");
  const Eigen::Index n = model.dof_count(), m = model.muscle_count();
  ImpulseResponses out;
  out.closed_loop = true;
  out.displacement.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(steps, n));
  for (Eigen::Index k = 0; k < m; ++k) {
    Eigen::MatrixXd input = Eigen::MatrixXd::Zero(steps, m);
    input(0, k) = 2.0 / opt.dt_s;
    ClosedLoopSimulation c = simulate_closed_loop(model, input, opt.dt_s);
    if (k == 0) {
      out.time_s = c.time_s;
      out.delays_exact = c.delays_exact;
      out.max_delay_rounding_s = c.max_delay_rounding_s;
    }
    out.displacement[static_cast<std::size_t>(k)] = std::move(c.displacement);
  }
  out.settling_time_s.resize(n, m);
  for (Eigen::Index k = 0; k < m; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      out.settling_time_s(i, k) = settling_time(out.time_s, out.displacement[static_cast<std::size_t>(k)].col(i), 0.0);
  return out;
}

}  // namespace

ImpulseResponses impulse_responses(const LimbModel& model, const ImpulseOptions& opt) {
  const double duration = impulse_duration_s(model, opt);
  check_time_grid(duration, opt.dt_s);
  const auto steps = static_cast<Eigen::Index>(std::ceil(duration / opt.dt_s)) + 1;
  if (model.closed_loop()) return closed_loop_impulses(model, opt, steps);
  const StateSpace ss = state_space(model, opt.input);
  const Eigen::MatrixXd phi = (ss.a * opt.dt_s).exp();
  const Eigen::Index n = model.dof_count(), m = ss.b.cols();
  ImpulseResponses out;
  out.time_s = Eigen::VectorXd::LinSpaced(steps, 0.0, static_cast<double>(steps - 1) * opt.dt_s);
  out.displacement.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(steps, n));
  // A unit impulse of activity sets x(0+) = B e_k; afterwards x(t_j) = phi^j x(0+).
  Eigen::MatrixXd x = ss.b, next(ss.b.rows(), ss.b.cols());
  for (Eigen::Index j = 0; j < steps; ++j) {
    const Eigen::MatrixXd y = ss.displacement * x;  // n x m
    for (Eigen::Index k = 0; k < m; ++k) out.displacement[static_cast<std::size_t>(k)].row(j) = y.col(k).transpose();
    next.noalias() = phi * x;
    x.swap(next);
  }
  out.settling_time_s.resize(n, m);
  for (Eigen::Index k = 0; k < m; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      out.settling_time_s(i, k) = settling_time(out.time_s, out.displacement[static_cast<std::size_t>(k)].col(i), 0.0);
  return out;
}

Simulation simulate(const LimbModel& model, const Eigen::MatrixXd& activity, double dt, Submodel input_kind) {
  if (model.closed_loop()) {
    if (input_kind != Submodel::full)
      throw std::invalid_argument("simulate: a closed reflex loop is driven by muscle activity (full), not by joint torque");
    ClosedLoopSimulation c = simulate_closed_loop(model, activity, dt);
    Simulation s;
    s.time_s = std::move(c.time_s);
    s.activity = activity;
    s.force_n = std::move(c.force_n);
    s.torque_n_m = s.force_n * model.moment_arm_m.transpose();
    s.displacement = std::move(c.displacement);
    s.closed_loop = true;
    s.delays_exact = c.delays_exact;
    s.max_delay_rounding_s = c.max_delay_rounding_s;
    return s;
  }
  const StateSpace ss = state_space(model, input_kind);
  const Eigen::Index m = ss.b.cols();
  if (activity.cols() != m)
    throw std::invalid_argument("simulate: expected " + std::to_string(m) + " input columns, got " +
                                std::to_string(activity.cols()));
  const Discretisation d = discretise_first_order_hold(ss, dt);
  const Eigen::Index steps = activity.rows();
  Eigen::MatrixXd states(ss.state_count(), steps);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.state_count());
  for (Eigen::Index j = 0; j < steps; ++j) {
    states.col(j) = x;
    if (j + 1 < steps) {
      const Eigen::VectorXd u0 = activity.row(j).transpose();
      const Eigen::VectorXd du = activity.row(j + 1).transpose() - u0;
      x = d.phi * x + d.gamma0 * u0 + d.gamma1 * du;
    }
  }
  Simulation s;
  s.time_s = Eigen::VectorXd::LinSpaced(steps, 0.0, static_cast<double>(steps - 1) * dt);
  s.activity = activity;
  s.force_n = (ss.force * states).transpose();
  s.torque_n_m = input_kind == Submodel::impedance ? activity : Eigen::MatrixXd((ss.torque * states).transpose());
  s.displacement = (ss.displacement * states).transpose();
  return s;
}

}  // namespace tremor
