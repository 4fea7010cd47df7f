// The reflex loop in the time domain: the Fourier-series steady state through the exact G(jw)
// against the transient simulations, open loop (simulate) and closed loop (simulate_closed_loop).
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/closed_loop_time.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/time_domain.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

using namespace tremor;

// The helpers and the cases in a namespace of their own: the tests are compiled as unity batches.
namespace closed_loop_time_test {

LimbModel lab_posture_1() { return load_model(test::source_path("problems/models/lab_posture_1.json")); }

// printf into a string, for INFO (printed when a check fails).
template <class... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[400];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

// Distinct amplitudes per muscle, so that a muscle's column mixed up would show.
Eigen::VectorXd amplitudes(Eigen::Index m) {
  Eigen::VectorXd a(m);
  for (Eigen::Index k = 0; k < m; ++k) a(k) = 0.2 + 0.8 * std::cos(0.7 * static_cast<double>(k));
  return a;
}

// The last period (N rows before the closing sample) of a record of whole periods.
Eigen::MatrixXd last_period(const Eigen::MatrixXd& record, Eigen::Index n_samples) {
  return record.middleRows(record.rows() - 1 - n_samples, n_samples);
}

// Largest |a - b| relative to the largest |b|.
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// The change from the second-last to the last period, relative: what is left of the transient.
double transient_left(const Eigen::MatrixXd& record, Eigen::Index n_samples) {
  const Eigen::MatrixXd last = last_period(record, n_samples);
  const Eigen::MatrixXd before = record.middleRows(record.rows() - 1 - 2 * n_samples, n_samples);
  return relative_error(before, last);
}

// The model with every delay moved to the nearest multiple of dt (the central delay to one of
// 2 dt, since each path gets half of it): the loop the simulation at step dt integrates.
LimbModel delays_on_grid(LimbModel model, double dt) {
  ReflexFeedback& f = *model.feedback;
  const auto snap = [dt](double t) { return std::round(t / dt) * dt; };
  f.efferent_s = f.efferent_s.unaryExpr(snap);
  f.afferent_s = f.afferent_s.unaryExpr(snap);
  f.central_delay_s = 2.0 * snap(0.5 * f.central_delay_s);
  f.gto_extra_delay_s = snap(f.gto_extra_delay_s);
  return model;
}

struct Agreement {
  double error = 0;      // steady state vs simulation's last period, relative
  double transient = 0;  // change between the simulation's last two periods, relative
  double rounding_s = 0;
  bool exact = false;
};

Agreement closed_loop_agreement(const LimbModel& model, const PulseTrain& train, Eigen::Index per_period, Eigen::Index periods) {
  const Eigen::MatrixXd one = periodic_input(train, amplitudes(model.muscle_count()), per_period);
  const double period = 1.0 / train.frequency_hz;
  const PeriodicSteadyState ss = periodic_steady_state(model, one, period);
  const ClosedLoopSimulation sim = simulate_closed_loop(model, periodic_record(one, periods), period / static_cast<double>(per_period));
  REQUIRE(sim.closed);
  Agreement a;
  a.error = relative_error(last_period(sim.displacement, per_period), ss.displacement);
  a.transient = transient_left(sim.displacement, per_period);
  a.rounding_s = sim.max_delay_rounding_s;
  a.exact = sim.delays_exact;
  return a;
}


TEST_CASE("open loop: the Fourier steady state is simulate()'s last period once the transient has died out", "[reflex][time]") {
  const LimbModel model = with_loop(lab_posture_1(), false, 0.25, 1.0);  // feedback present, loop open
  const double sigma = slowest_decay_rate(model);
  PulseTrain sine;
  sine.shape = PulseShape::sine;
  PulseTrain triangle;  // 5 Hz, 110 ms pulses
  for (const PulseTrain& train : {sine, triangle}) {
    const Eigen::Index per_period = 200;  // 1 ms steps
    const double period = 1.0 / train.frequency_hz;
    const Eigen::MatrixXd one = periodic_input(train, amplitudes(model.muscle_count()), per_period);
    const PeriodicSteadyState ss = periodic_steady_state(model, one, period);
    CHECK_FALSE(ss.closed);
    // Long enough for the slowest mode to fall by 1e-12: what is left is below the comparison's
    // tolerance, which is then the round-off of ~1e4 steps and of the harmonic sum.
    const auto periods = static_cast<Eigen::Index>(std::ceil(std::log(1e12) / sigma / period)) + 1;
    const Simulation sim = simulate(model, periodic_record(one, periods), period / static_cast<double>(per_period));
    const double error = relative_error(last_period(sim.displacement, per_period), ss.displacement);
    INFO(format("open loop %s: %lld periods, K = %lld, truncation %.3g rad (peak %.3g), error %.3g", to_string(train.shape).c_str(),
                static_cast<long long>(periods), static_cast<long long>(ss.harmonics), ss.truncation_estimate_rad,
                ss.displacement.cwiseAbs().maxCoeff(), error));
    CHECK(error < 1e-10);  // seen: 2e-12
    CHECK(ss.truncation_estimate_rad < 1e-12 * ss.displacement.cwiseAbs().maxCoeff());
    // simulate_closed_loop of an open-loop model is simulate().
    const ClosedLoopSimulation same = simulate_closed_loop(model, periodic_record(one, 3), period / static_cast<double>(per_period));
    CHECK_FALSE(same.closed);
    CHECK(same.displacement == simulate(model, periodic_record(one, 3), period / static_cast<double>(per_period)).displacement);
  }
}

TEST_CASE("closed loop, lab posture 1 at kP = 0.25 with tendon organs: the simulation approaches the Fourier steady state as dt shrinks",
          "[reflex][time]") {
  const LimbModel model = with_loop(lab_posture_1(), true, 0.25, 1.0);
  PulseTrain train;  // triangle, 5 Hz
  // The closed loop's slowest mode decays at about 0.65 /s (the change from one period to the
  // next falls from 1e-3 after 8 s to 7e-6 after 16 s): 24 s leave about 1e-8.
  const Agreement coarse = closed_loop_agreement(model, train, 200, 120);  // dt = 1 ms
  const Agreement fine = closed_loop_agreement(model, train, 800, 120);    // dt = 0.25 ms
  INFO(format("lab closed loop: dt 1 ms error %.3g (rounding %.3g s, transient %.3g); 0.25 ms error %.3g (rounding %.3g s, transient %.3g)",
              coarse.error, coarse.rounding_s, coarse.transient, fine.error, fine.rounding_s, fine.transient));
  // The lab's delays are not multiples of either step: the rounding is reported, at most dt / 2.
  CHECK_FALSE(coarse.exact);
  CHECK_FALSE(fine.exact);
  CHECK(coarse.rounding_s > 0.0);
  CHECK(coarse.rounding_s <= 0.5e-3 + 1e-15);
  CHECK(fine.rounding_s > 0.0);
  CHECK(fine.rounding_s <= 0.125e-3 + 1e-15);
  // The transient has died out well below the errors compared.
  CHECK(coarse.transient < 0.01 * coarse.error);
  CHECK(fine.transient < 0.01 * fine.error);
  // The error is first order in the rounding (about 5 times smaller here, not 4 or 16: the
  // roundings of the 45 delays do not scale with dt).
  CHECK(fine.error < 0.5 * coarse.error);
  CHECK(fine.error < 3e-3);
  // What is left is the rounding: the same loop with its delays moved onto the grid agrees with
  // its own steady state at second order (the hold of the reflex signals), without rounding.
  const Agreement grid = closed_loop_agreement(delays_on_grid(model, 0.25e-3), train, 800, 120);
  INFO(format("lab closed loop, delays on the 0.25 ms grid: error %.3g (rounding %.3g s, transient %.3g)", grid.error,
              grid.rounding_s, grid.transient));
  CHECK(grid.exact);
  CHECK(grid.error < 2e-5);  // seen: 4.5e-6, against 1.3e-3 with the delays rounded (6.6e-3 at 1 ms)
}

TEST_CASE("closed loop, one DOF with delays on the grid: no rounding, and second-order agreement with the steady state",
          "[reflex][time]") {
  // te = 8 + 1 ms, ta = 12 + 1 ms, t_gto = 2.5 ms: 22 ms and 24.5 ms, multiples of 0.5 and 0.25 ms.
  for (CommandEntry entry : {CommandEntry::muscle, CommandEntry::spinal_cord}) {
    LimbModel model = with_loop(test::one_dof_reflex_model(0.7, 0.008, 0.012, 0.002, 0.0025), true, 40.0, 1.0);
    model.feedback->command = entry;
    PulseTrain train;
    train.width_s = 0.1;
    const double sigma = slowest_decay_rate(model);  // the open loop's; the closed loop's is checked below
    const auto periods = static_cast<Eigen::Index>(std::ceil(std::log(1e10) / sigma * train.frequency_hz)) + 1;
    const Agreement half = closed_loop_agreement(model, train, 400, periods);     // dt = 0.5 ms
    const Agreement quarter = closed_loop_agreement(model, train, 800, periods);  // dt = 0.25 ms
    INFO(format("one DOF closed loop (%s): %lld periods; dt 0.5 ms error %.3g (transient %.3g); 0.25 ms error %.3g (transient %.3g), ratio %.3f",
                entry == CommandEntry::muscle ? "muscle" : "spinal cord", static_cast<long long>(periods), half.error, half.transient,
                quarter.error, quarter.transient, half.error / quarter.error));
    CHECK(half.exact);
    CHECK(quarter.exact);
    CHECK(half.rounding_s < 1e-15);
    CHECK(quarter.rounding_s < 1e-15);
    CHECK(quarter.transient < 0.01 * quarter.error);
    CHECK(quarter.error < 1e-5);  // seen: 3.4e-6 (0.5 ms: 1.4e-5)
    // Only the first-order hold of the reflex signals is left: halving dt quarters the error.
    CHECK(half.error / quarter.error == Approx(4.0).margin(0.4));
  }
}

TEST_CASE("closed loop at kP = 0 with the tendon organs off is simulate() to rounding", "[reflex][time]") {
  const LimbModel open = lab_posture_1();
  const LimbModel closed = with_loop(open, true, 0.0, 0.0);
  PulseTrain train;
  const Eigen::MatrixXd record = periodic_record(periodic_input(train, amplitudes(open.muscle_count()), 200), 5);
  const ClosedLoopSimulation sim = simulate_closed_loop(closed, record, 1e-3);
  const Simulation reference = simulate(open, record, 1e-3);
  CHECK(sim.closed);
  CHECK_FALSE(sim.delays_exact);
  const double error = relative_error(sim.displacement, reference.displacement);
  INFO(format("kP = 0, g = 0: relative difference from simulate %.3g", error));
  // Round-off only: 1000 steps of a 44-state recursion, whose muscle states here are activations
  // where simulate's are forces (C_k up to ~1e3 N), differ by a few 1e-12.
  CHECK(error < 1e-10);  // seen: 2.3e-12
  CHECK(relative_error(sim.force_n, reference.force_n) < 1e-10);
  CHECK(sim.excitation == record);
}

TEST_CASE("the time-domain loop refuses bad arguments", "[reflex][time]") {
  const LimbModel model = with_loop(lab_posture_1(), true, 0.25, 1.0);
  const Eigen::MatrixXd good = Eigen::MatrixXd::Zero(10, 15);
  CHECK(test::message_of<std::invalid_argument>([&] { simulate_closed_loop(model, Eigen::MatrixXd::Zero(10, 14), 1e-3); }) ==
        "simulate_closed_loop: expected 15 input columns (one per muscle), got 14");
  CHECK(test::message_of<std::invalid_argument>([&] { simulate_closed_loop(model, good, 0.0); }).rfind(
            "simulate_closed_loop: expected a positive finite time step", 0) == 0);
  CHECK(test::message_of<std::invalid_argument>([&] { periodic_steady_state(model, Eigen::MatrixXd::Zero(1, 15), 0.2); }) ==
        "periodic_steady_state: expected at least 2 input samples, got 1");
  CHECK(test::message_of<std::invalid_argument>([&] { periodic_steady_state(model, good, -1.0); }).rfind(
            "periodic_steady_state: expected a positive finite period", 0) == 0);
  LimbModel broken = model;
  broken.feedback->afferent_s.resize(3);
  CHECK(test::message_of<std::invalid_argument>([&] { simulate_closed_loop(broken, good, 1e-3); }) ==
        "simulate_closed_loop: expected 15 afferent delays, got 3");
  PulseTrain late;
  late.start_s = 0.1;
  CHECK(test::message_of<std::invalid_argument>([&] { periodic_input(late, Eigen::VectorXd::Ones(15), 100); }).rfind(
            "periodic_input: expected a train starting at 0 s", 0) == 0);
  // A model without feedback is never closed: it simulates open loop.
  LimbModel bare = lab_posture_1();
  bare.feedback.reset();
  CHECK_FALSE(simulate_closed_loop(bare, good, 1e-3).closed);
}

}  // namespace closed_loop_time_test
