// A tuned vibration absorber: a mass m_a on a spring k_a and a damper c_a, attached to the limb at
// one coordinate y of the limb (a point's displacement along a direction, or a joint angle; y = r q
// with r a row of an attachment Jacobian). Eliminating the absorber's own coordinate z from
//   m_a z'' + c_a (z' - y') + k_a (z - y) = 0
// leaves the exact, frequency-dependent dynamic stiffness that it adds at y,
//   z_a(jw) = -w^2 m_a (k_a + j w c_a) / (k_a - w^2 m_a + j w c_a),
// so the limb's Z(jw) gains r^T z_a(jw) r, with no extra state. Far below its tuning it is the
// plain mass (-w^2 m_a); at its tuning, undamped, it is infinitely stiff (Frahm's absorber).
//
// Designers set the mass, the tuning frequency f_a = sqrt(k_a / m_a) / (2 pi) and the damping
// ratio zeta_a = c_a / (2 sqrt(k_a m_a)), both referred to the absorber's own natural frequency.
#pragma once

#include <complex>

namespace tremor {

struct AbsorberParameters {
  double mass_kg = 0;        ///< m_a (kg, or kg m^2 for a rotational absorber about a joint axis)
  double stiffness = 0;      ///< k_a (N/m, or N m/rad)
  double damping = 0;        ///< c_a (N s/m, or N m s/rad)
};

/// k_a and c_a from the mass, the tuning frequency (Hz) and the damping ratio (of the absorber's
/// own frequency). Throws std::invalid_argument for a non-positive mass or frequency, or a
/// negative or non-finite damping ratio.
AbsorberParameters tuned_absorber(double mass_kg, double tuning_hz, double damping_ratio);

/// z_a(jw) above, at angular frequency w (rad/s).
std::complex<double> absorber_dynamic_stiffness(const AbsorberParameters& a, double w);

/// The absorber's displacement relative to its attachment, per unit displacement of the
/// attachment: (z - y) / y = w^2 m_a / (k_a - w^2 m_a + j w c_a) (its stroke transfer).
std::complex<double> absorber_relative_motion(const AbsorberParameters& a, double w);

}  // namespace tremor
