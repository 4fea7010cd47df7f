// Tremorogenic activity inputs: pulse trains like measured sEMG envelopes, one pulse per period.
#pragma once

#include <Eigen/Core>

#include <string>

namespace tremor {

/// Shapes of one period of the activity a(t) (a.u., peak 1 unless scaled), period T = 1/f:
///  triangle             rises linearly to 1 over width/2, falls to 0 at width, then 0
///  rectangle            1 for `width` (the paper's impulse-like 20 ms pulses), then 0
///  squared_sine         sin^2(pi f t)                                  (width unused)
///  double_squared_sine  (sin^2(pi f t) + sin^2(3 pi f t)) / 2, second at 3x the frequency
///  sine                 sin(2 pi f t), zero-mean, for frequency-response checks
enum class PulseShape { triangle, rectangle, squared_sine, double_squared_sine, sine };

PulseShape parse_pulse_shape(const std::string& name);  ///< throws std::invalid_argument
std::string to_string(PulseShape shape);

struct PulseTrain {
  PulseShape shape = PulseShape::triangle;
  double frequency_hz = 5.0;
  double width_s = 0.110;  ///< pulse width for triangle and rectangle
  double amplitude = 1.0;
  double start_s = 0.0;    ///< activity is 0 before this time
  /// Throws std::invalid_argument for a non-positive frequency, or a width not in (0, period].
  void check() const;
};

/// a(t) for one time (s).
double activity(const PulseTrain& train, double t_s);
/// a(t) sampled at t = 0, dt, 2 dt, ..., (count - 1) dt.
Eigen::VectorXd sample(const PulseTrain& train, double dt_s, Eigen::Index count);

}  // namespace tremor
