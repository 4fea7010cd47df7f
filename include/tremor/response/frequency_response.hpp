// Frequency response of the limb model: the 7x15 transfer matrix and its submodels.
//
//   G(jw) = Z(w)^-1 M diag(C_k / ((1 + j w t1_k)(1 + j w t2_k))),  Z(w) = K - w^2 I + j w D
//
// evaluated by one LU factorisation of the n x n complex Z per frequency, reused for every
// muscle's column (never through polynomial transfer functions, which lose digits at this order).
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/grid_error.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <complex>
#include <memory>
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
///  loop        the reflex loop transfer L = Z^-1 Zr at the DOF, n x n (a model with feedback)
///  sensitivity (I + L)^-1, n x n: the share of a disturbance the reflexes leave (with feedback)
/// In closed loop (LimbModel::closed_loop()) full, excitation, impedance and force are the
/// closed-loop G, G1_cl = diag(C h c), G3_cl = (Z + Zr)^-1 and G3_cl M (reflex_loop.hpp).
enum class Submodel { full, excitation, geometry, impedance, force, loop, sensitivity };

Submodel parse_submodel(const std::string& name);  ///< throws std::invalid_argument
std::string to_string(Submodel submodel);
/// Row and column names of a submodel's matrix.
std::vector<std::string> output_names(const LimbModel& model, Submodel submodel);
std::vector<std::string> input_names(const LimbModel& model, Submodel submodel);

constexpr double two_pi = 6.283185307179586476925286766559;
inline double angular_frequency(double frequency_hz) { return two_pi * frequency_hz; }

/// Diagonal of G1(jw): C_k / ((1 + j w t1_k)(1 + j w t2_k)), an m-vector (N per a.u.).
Eigen::VectorXcd excitation_gains(const LimbModel& model, double omega_rad_s);
/// The same without C_k: 1 / ((1 + j w t1_k)(1 + j w t2_k)), the two first-order lags of each
/// muscle's activation (dimensionless), i.e. dG1_k/dC_k. Defined also where C_k = 0 (a muscle
/// weakened fully), where G1 / C is not; the objectives layer's gradient in C needs it.
Eigen::VectorXcd activation_dynamics(const LimbModel& model, double omega_rad_s);

/// Dynamic stiffness Z(w) = K - w^2 I + j w D, n x n (N m/rad).
Eigen::MatrixXcd dynamic_stiffness(const LimbModel& model, double omega_rad_s);

/// Preallocated storage for repeated evaluation of one model's response, the model bound once.
///
/// The constructor (and bind()) lays the model's K, I, D, M and muscle parameters out for the
/// kernel: the workspace keeps its own copy of those numbers and no reference to the model, so
/// the model may be modified or destroyed afterwards without affecting it. A changed model is
/// not noticed: bind() it again (which reuses the storage when the sizes are unchanged, as for a
/// loop over designs of one base model).
///
/// A closed-loop model (LimbModel::closed_loop(), reflex_loop.hpp) is bound with its reflexes:
/// every evaluation adds their dynamic stiffness Zr(jw) to Z and full() scales G1 by the command
/// factor, so that full(), force() and impedance() are the closed-loop G, G3_cl M and G3_cl.
///
/// After full(), force() or impedance(), solve() reuses the factorisation of Z(w) for further
/// right-hand sides (the derivative dG = -Z^-1 dZ G of the objectives layer needs it).
///
/// Z is factorised by Gaussian elimination with partial pivoting and B (M diag(G1), M or I) goes
/// through the same row operations and the back substitution; the numbers are laid out in blocks
/// of 8 doubles so that each row or column operation is a few vector multiply-adds, and the kernel
/// is compiled for AVX-512, AVX2 and baseline x86-64, the CPU's widest picked at first use (GCC
/// and Clang; other compilers get a scalar build). Up to 8 DOFs the previous call's pivot order is
/// tried first (checked, and redone with the search if it no longer holds).
///
/// Copyable and movable; a moved-from workspace may only be bound, assigned to or destroyed.
class ResponseWorkspace {
 public:
  explicit ResponseWorkspace(const LimbModel& model);
  ~ResponseWorkspace();
  ResponseWorkspace(const ResponseWorkspace& other);
  ResponseWorkspace& operator=(const ResponseWorkspace& other);
  ResponseWorkspace(ResponseWorkspace&&) noexcept;
  ResponseWorkspace& operator=(ResponseWorkspace&&) noexcept;

  /// Lays `model` out in place of the bound one (any size), reusing the storage where it is large
  /// enough. Forgets the last evaluation: solve() and lu() need a new one.
  void bind(const LimbModel& model);

  /// G(jw) = G3 G2 G1 (activity to displacement) into `out` (n x m); also sets
  /// last_excitation_gains(). `out` is resized only when its size differs.
  void full(double omega_rad_s, Eigen::MatrixXcd& out);
  /// G3 G2 (force to displacement) into `out` (n x m).
  void force(double omega_rad_s, Eigen::MatrixXcd& out);
  /// G3 (torque to displacement) into `out` (n x n).
  void impedance(double omega_rad_s, Eigen::MatrixXcd& out);

  /// Z(w) X = rhs (n x any) by the factorisation of the last full(), force() or impedance(), into
  /// `out`. Throws std::logic_error before the first of those calls or if rhs has not n rows.
  void solve(const Eigen::MatrixXcd& rhs, Eigen::MatrixXcd& out) const;
  /// Z(w)^T X = rhs by the same factorisation (the adjoint of a closed loop, whose Z is not
  /// symmetric). Throws like solve().
  void solve_transposed(const Eigen::MatrixXcd& rhs, Eigen::MatrixXcd& out) const;

  /// Eigen's factorisation of the same Z(w), for code written against PartialPivLU. It is computed
  /// on the first call after each evaluation, a second factorisation: prefer solve().
  const Eigen::PartialPivLU<Eigen::MatrixXcd>& lu() const;
  /// G1's diagonal (m, N per a.u.) at the frequency of the last full(); force() and impedance()
  /// leave it as it was.
  const Eigen::VectorXcd& last_excitation_gains() const;

 /// The kernel's layout of the bound model and the last evaluation (src/response/).
  struct Impl;

 private:
  const Impl& factorised_impl(const Eigen::MatrixXcd& rhs, const char* who) const;
  std::unique_ptr<Impl> impl_;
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

/// lo, lo + step, ..., up to hi inclusive (with a tolerance of step/1000), counted in floating
/// point before anything is sized. Throws GridError (a std::invalid_argument) unless
/// 0 <= lo <= hi <= defaults::max_frequency_hz, step is positive and finite, the grid has at
/// most defaults::max_grid_points points, a band wider than one point (hi > lo) has a step no
/// wider than the band (else hi would be dropped silently), and every point is distinct in double
/// precision (a step below the resolution of doubles near hi would repeat frequencies).
/// So a grid it returns is never empty.
std::vector<double> frequency_grid(double lo_hz, double hi_hz, double step_hz);

}  // namespace tremor
