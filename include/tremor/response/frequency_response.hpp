// Frequency response of the limb model: the 7x15 transfer matrix and its submodels.
//
//   G(jw) = Z(w)^-1 M diag(C_k / ((1 + j w t1_k)(1 + j w t2_k))),  Z(w) = K - w^2 I + j w D
//
// evaluated by one LU factorisation of the n x n complex Z per frequency, reused for every
// muscle's column (never through polynomial transfer functions, which lose digits at this order).
#pragma once

#include "tremor/model/limb_model.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <complex>
#include <string>
#include <vector>

namespace tremor {

using Complex = std::complex<double>;

/// Which part of the chain a response describes (inputs -> outputs):
///  full        muscle activity (a.u.) -> displacement (rad), n x m   (G = G3 G2 G1)
///  excitation  activity (a.u.) -> force (N), m x m diagonal          (G1)
///  geometry    force (N) -> torque (N m), n x m, real, frequency-independent (G2 = M)
///  impedance   torque (N m) -> displacement (rad), n x n             (G3, Davidson & Charles 2017)
///  force       force (N) -> displacement (rad), n x m                (G3 G2)
enum class Submodel { full, excitation, geometry, impedance, force };

Submodel parse_submodel(const std::string& name);  ///< throws std::invalid_argument
std::string to_string(Submodel submodel);
/// Row and column names of a submodel's matrix.
std::vector<std::string> output_names(const LimbModel& model, Submodel submodel);
std::vector<std::string> input_names(const LimbModel& model, Submodel submodel);

constexpr double two_pi = 6.283185307179586476925286766559;
inline double angular_frequency(double frequency_hz) { return two_pi * frequency_hz; }

/// Diagonal of G1(jw): C_k / ((1 + j w t1_k)(1 + j w t2_k)), an m-vector (N per a.u.).
Eigen::VectorXcd excitation_gains(const LimbModel& model, double omega_rad_s);

/// Dynamic stiffness Z(w) = K - w^2 I + j w D, n x n (N m/rad).
Eigen::MatrixXcd dynamic_stiffness(const LimbModel& model, double omega_rad_s);

/// Preallocated storage for repeated evaluation of one model's (or one size's) response.
/// After full() or force(), lu() holds the factorisation of Z(w) for further solves
/// (the derivative dG = -Z^-1 dZ G of the objectives layer reuses it).
class ResponseWorkspace {
 public:
  explicit ResponseWorkspace(const LimbModel& model);

  /// G(jw) into `out` (n x m). `out` is resized only when its size differs.
  void full(const LimbModel& model, double omega_rad_s, Eigen::MatrixXcd& out);
  /// G3 G2 (force to displacement) into `out` (n x m).
  void force(const LimbModel& model, double omega_rad_s, Eigen::MatrixXcd& out);
  /// G3 (torque to displacement) into `out` (n x n).
  void impedance(const LimbModel& model, double omega_rad_s, Eigen::MatrixXcd& out);

  const Eigen::PartialPivLU<Eigen::MatrixXcd>& lu() const { return lu_; }
  const Eigen::VectorXcd& last_excitation_gains() const { return gains_; }

 private:
  void factorise(const LimbModel& model, double omega_rad_s);
  Eigen::MatrixXcd z_;
  Eigen::MatrixXcd rhs_;
  Eigen::VectorXcd gains_;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
};

/// A submodel's complex matrix at one frequency (Hz).
Eigen::MatrixXcd transfer_matrix(const LimbModel& model, double frequency_hz, Submodel submodel = Submodel::full);

/// A submodel over a frequency grid: values[f] is the matrix at frequencies_hz[f].
struct FrequencySweep {
  Submodel submodel = Submodel::full;
  std::vector<double> frequencies_hz;
  std::vector<Eigen::MatrixXcd> values;
};
FrequencySweep sweep(const LimbModel& model, const std::vector<double>& frequencies_hz,
                     Submodel submodel = Submodel::full);

/// Magnitude and phase of a sweep, indexed [frequency](output, input). Phase in degrees, wrapped
/// to (-180, 180] at the first frequency and unwrapped along frequency after that.
struct MagnitudePhase {
  std::vector<Eigen::MatrixXd> magnitude;
  std::vector<Eigen::MatrixXd> phase_deg;
};
MagnitudePhase magnitude_phase(const FrequencySweep& sweep);

/// lo, lo + step, ..., up to hi inclusive (with a tolerance of step/1000). Throws
/// std::invalid_argument unless 0 <= lo <= hi and step > 0.
std::vector<double> frequency_grid(double lo_hz, double hi_hz, double step_hz);

}  // namespace tremor
