#include "tremor/response/input_signals.hpp"

#include <cmath>
#include <stdexcept>

namespace tremor {

namespace {
constexpr double pi = 3.14159265358979323846;
}

PulseShape parse_pulse_shape(const std::string& name) {
  if (name == "triangle") return PulseShape::triangle;
  if (name == "rectangle") return PulseShape::rectangle;
  if (name == "squared_sine") return PulseShape::squared_sine;
  if (name == "double_squared_sine") return PulseShape::double_squared_sine;
  if (name == "sine") return PulseShape::sine;
  throw std::invalid_argument("unknown input shape '" + name +
                              "' (expected triangle, rectangle, squared_sine, double_squared_sine or sine)");
}

std::string to_string(PulseShape shape) {
  switch (shape) {
    case PulseShape::triangle: return "triangle";
    case PulseShape::rectangle: return "rectangle";
    case PulseShape::squared_sine: return "squared_sine";
    case PulseShape::double_squared_sine: return "double_squared_sine";
    case PulseShape::sine: return "sine";
  }
  return "?";
}

void PulseTrain::check() const {
  if (!(std::isfinite(frequency_hz) && frequency_hz > 0))
    throw std::invalid_argument("input frequency must be positive (Hz)");
  if (shape == PulseShape::triangle || shape == PulseShape::rectangle) {
    if (!(std::isfinite(width_s) && width_s > 0 && width_s <= 1.0 / frequency_hz * (1 + 1e-12)))
      throw std::invalid_argument("pulse width must lie in (0, 1/frequency] s");
  }
}

double activity(const PulseTrain& p, double t) {
  const double tau = t - p.start_s;
  if (tau < 0) return 0.0;
  const double period = 1.0 / p.frequency_hz;
  const double phase_t = tau - std::floor(tau / period) * period;  // time since the period began
  switch (p.shape) {
    case PulseShape::triangle: {
      const double half = 0.5 * p.width_s;
      if (phase_t <= half) return p.amplitude * phase_t / half;
      if (phase_t <= p.width_s) return p.amplitude * (p.width_s - phase_t) / half;
      return 0.0;
    }
    case PulseShape::rectangle: return phase_t < p.width_s ? p.amplitude : 0.0;
    case PulseShape::squared_sine: {
      const double s = std::sin(pi * p.frequency_hz * tau);
      return p.amplitude * s * s;
    }
    case PulseShape::double_squared_sine: {
      const double s1 = std::sin(pi * p.frequency_hz * tau), s3 = std::sin(3 * pi * p.frequency_hz * tau);
      return p.amplitude * 0.5 * (s1 * s1 + s3 * s3);
    }
    case PulseShape::sine: return p.amplitude * std::sin(2 * pi * p.frequency_hz * tau);
  }
  return 0.0;
}

Eigen::VectorXd sample(const PulseTrain& p, double dt, Eigen::Index count) {
  Eigen::VectorXd out(count);
  for (Eigen::Index i = 0; i < count; ++i) out(i) = activity(p, static_cast<double>(i) * dt);
  return out;
}

}  // namespace tremor
