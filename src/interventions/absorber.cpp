#include "tremor/interventions/absorber.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tremor {

AbsorberParameters tuned_absorber(double mass_kg, double tuning_hz, double damping_ratio) {
  if (!(mass_kg > 0) || !std::isfinite(mass_kg)) throw std::invalid_argument("absorber mass: expected > 0, found " + std::to_string(mass_kg));
  if (!(tuning_hz > 0) || !std::isfinite(tuning_hz))
    throw std::invalid_argument("absorber tuning frequency: expected > 0 Hz, found " + std::to_string(tuning_hz));
  if (!(damping_ratio >= 0) || !std::isfinite(damping_ratio))
    throw std::invalid_argument("absorber damping ratio: expected >= 0, found " + std::to_string(damping_ratio));
  const double wa = 2.0 * M_PI * tuning_hz;
  AbsorberParameters a;
  a.mass_kg = mass_kg;
  a.stiffness = mass_kg * wa * wa;
  a.damping = 2.0 * damping_ratio * std::sqrt(a.stiffness * mass_kg);
  return a;
}

std::complex<double> absorber_dynamic_stiffness(const AbsorberParameters& a, double w) {
  const std::complex<double> spring(a.stiffness, w * a.damping);  // k_a + j w c_a
  return -w * w * a.mass_kg * spring / (spring - w * w * a.mass_kg);
}

std::complex<double> absorber_relative_motion(const AbsorberParameters& a, double w) {
  const std::complex<double> spring(a.stiffness, w * a.damping);
  return w * w * a.mass_kg / (spring - w * w * a.mass_kg);
}

}  // namespace tremor
