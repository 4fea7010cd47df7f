// Time-domain behaviour: exact discretisation, impulse responses, settling times, simulation.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/grid_error.hpp"
#include "tremor/response/state_space.hpp"

#include <Eigen/Core>

#include <vector>

namespace tremor {

/// Exact first-order-hold discretisation of x' = A x + B u for a step dt: with u linear between
/// samples, x_{k+1} = phi x_k + gamma0 u_k + gamma1 (u_{k+1} - u_k), all three blocks read off
/// exp([[A dt, B dt, 0], [0, 0, 1], [0, 0, 0]]) (Franklin, Powell & Workman, Digital Control, 6.3).
/// Exact for piecewise-linear inputs with breakpoints on the grid.
struct Discretisation {
  double dt_s = 0;
  Eigen::MatrixXd phi;     ///< N x N
  Eigen::MatrixXd gamma0;  ///< N x m
  Eigen::MatrixXd gamma1;  ///< N x m
};
Discretisation discretise_first_order_hold(const StateSpace& ss, double dt_s);

/// 2% settling time of a sampled response: the time after which |y(t) - y_final| stays below
/// `fraction` times the largest |y(t) - y_final| (the definition of MATLAB's stepinfo/lsiminfo),
/// interpolated linearly between samples. NaN if y never leaves y_final; +infinity if the last
/// sample is still outside the band (the record is too short).
double settling_time(const Eigen::VectorXd& time_s, const Eigen::VectorXd& y, double y_final,
                     double fraction = 0.02);

struct ImpulseOptions {
  double dt_s = 1e-3;
  /// Record length (s); 0 chooses 2 ln(1000) / sigma_min, sigma_min the slowest decay rate of
  /// the model, so every response has decayed by a factor of a million.
  double duration_s = 0.0;
  /// Submodel::full: impulses of muscle activity (a.u. s); Submodel::impedance: of joint torque (N m s).
  Submodel input = Submodel::full;
};

/// Refuses, with a GridError, a time record of `duration_s` sampled every `dt_s`: a step or a
/// duration that is not positive and finite, a step longer than the duration (nothing between
/// its ends to compute), or more than defaults::max_time_samples samples (duration / step + 1,
/// counted in floating point before any integer is sized).
void check_time_grid(double duration_s, double dt_s);

/// The record length impulse_responses uses: options.duration_s, or when that is 0 the one
/// chosen from the slowest decay rate of the model.
double impulse_duration_s(const LimbModel& model, const ImpulseOptions& options);

/// Responses of every DOF to a unit impulse in each input (a muscle's activity, or a DOF's torque).
/// A closed-loop model: by simulation with the delays rounded (ImpulseResponses::closed_loop).
struct ImpulseResponses {
  Eigen::VectorXd time_s;                    ///< T samples from 0
  std::vector<Eigen::MatrixXd> displacement; ///< [input]: T x n (rad per a.u. s, or per N m s)
  Eigen::MatrixXd settling_time_s;           ///< n x inputs, 2% settling time of each pair
  /// A closed reflex loop (LimbModel::closed_loop()): each impulse is a triangle of unit area and
  /// width dt, and the delays are rounded to the step (simulate_closed_loop()).
  bool closed_loop = false;
  bool delays_exact = true;          ///< every delay a whole number of steps
  double max_delay_rounding_s = 0;   ///< largest |rounded - exact| delay (s)
};
/// Throws GridError (check_time_grid) for a record it cannot sample.
ImpulseResponses impulse_responses(const LimbModel& model, const ImpulseOptions& options = {});

/// Slowest decay rate of the whole model (1/s): min over muscles of 1/max(t1, t2) and over the
/// impedance poles of -Re(lambda).
double slowest_decay_rate(const LimbModel& model);

/// Time series of a simulation from rest, sampled every dt (T samples from t = 0).
struct Simulation {
  Eigen::VectorXd time_s;        ///< T
  Eigen::MatrixXd activity;      ///< T x inputs: activity (a.u.), or the torque input (N m)
  Eigen::MatrixXd force_n;       ///< T x m (N); T x 0 for a torque-driven simulation
  Eigen::MatrixXd torque_n_m;    ///< T x n (N m)
  Eigen::MatrixXd displacement;  ///< T x n (rad)
  /// A closed reflex loop: simulated by simulate_closed_loop(), the delays rounded to the step.
  bool closed_loop = false;
  bool delays_exact = true;          ///< every delay a whole number of steps
  double max_delay_rounding_s = 0;   ///< largest |rounded - exact| delay (s)
};

/// Response from rest to an input record (T x inputs, samples dt apart, linear in between):
/// muscle activity (input Submodel::full, T x m) or joint torque (Submodel::impedance, T x n).
Simulation simulate(const LimbModel& model, const Eigen::MatrixXd& input, double dt_s, Submodel input_kind = Submodel::full);

}  // namespace tremor
