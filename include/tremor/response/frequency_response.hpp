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
#include <cstddef>
#include <new>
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
/// After full(), force() or impedance(), solve() reuses the factorisation of Z(w) for further
/// right-hand sides (the derivative dG = -Z^-1 dZ G of the objectives layer needs it).
///
/// Z is factorised by Gaussian elimination with partial pivoting and B (M diag(G1), M or I) goes
/// through the same row operations and the back substitution; the numbers are laid out in blocks
/// of 8 doubles so that each row or column operation is a few vector multiply-adds, and the kernel
/// is compiled for AVX-512, AVX2 and baseline x86-64, the CPU's widest picked at first use (GCC
/// and Clang; other compilers get a scalar build). Up to 8 DOFs the previous call's pivot order is
/// tried first (checked, and redone with the search if it no longer holds).
class ResponseWorkspace {
 public:
  explicit ResponseWorkspace(const LimbModel& model);

  /// G(jw) into `out` (n x m). `out` is resized only when its size differs.
  void full(const LimbModel& model, double omega_rad_s, Eigen::MatrixXcd& out);
  /// G3 G2 (force to displacement) into `out` (n x m).
  void force(const LimbModel& model, double omega_rad_s, Eigen::MatrixXcd& out);
  /// G3 (torque to displacement) into `out` (n x n).
  void impedance(const LimbModel& model, double omega_rad_s, Eigen::MatrixXcd& out);

  /// Z(w) X = rhs (n x any) by the factorisation of the last full(), force() or impedance(), into
  /// `out`. Throws std::logic_error before the first of those calls or if rhs has not n rows.
  void solve(const Eigen::MatrixXcd& rhs, Eigen::MatrixXcd& out) const;

  /// Eigen's factorisation of the same Z(w), for code written against PartialPivLU. It is computed
  /// on the first call after each evaluation, a second factorisation: prefer solve().
  const Eigen::PartialPivLU<Eigen::MatrixXcd>& lu() const;
  const Eigen::VectorXcd& last_excitation_gains() const { return gains_; }

 private:
  /// Cache-line-aligned storage, so that no vector load of the kernel splits across two lines.
  template <class T>
  struct CacheLineAllocator {
    using value_type = T;
    static constexpr std::align_val_t alignment{64};
    CacheLineAllocator() = default;
    template <class U>
    CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
    T* allocate(std::size_t count) { return static_cast<T*>(::operator new(count * sizeof(T), alignment)); }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, alignment); }
    template <class U>
    bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
  };
  /// Blocks of 8 doubles (one cache line), the unit of every row and column operation of the kernel.
  using Blocks = std::vector<double, CacheLineAllocator<double>>;
  enum class RightHandSide { moment_arms_times_gains, moment_arms, identity };

  void evaluate(const LimbModel& model, double omega_rad_s, RightHandSide rhs, Eigen::MatrixXcd& out);
  /// Lays the model's matrices and muscle parameters out in blocks and remembers them.
  void refresh_model_layout(const LimbModel& model);

  // The model's matrices as last seen: to notice a change (a workspace may be handed another or a
  // modified model on any call, so every call compares) and to rebuild Z for lu().
  Eigen::MatrixXd seen_stiffness_, seen_inertia_, seen_damping_, seen_moment_arm_;
  // The same in blocks padded with zeros.
  Blocks z_source_rows_;    ///< row i: K, I, D blocks (ceil(n/8) each)
  Blocks z_source_columns_; ///< n <= 8: column j: K, I, D blocks, rows in z_columns_order_
  std::vector<int> z_columns_order_;
  Blocks moment_arm_rows_;  ///< row i: M blocks (ceil(m/8))
  Blocks identity_rows_;    ///< row i: row i of the n x n identity
  Blocks muscle_lanes_;     ///< t1, t2, C blocks (and the muscles' values as last seen)

  // The last evaluation; solve() reuses its factorisation.
  double omega_ = 0;
  bool factorised_ = false;
  bool pivot_order_known_ = false;  ///< pivot_rows_ holds the last pivot order, tried first next time
  std::size_t row_blocks_ = 0;      ///< blocks per row part (real or imaginary): Z then B
  /// The rows of [Z | B]: storage row s has 8 row_blocks_ real doubles from 16 s row_blocks_, then
  /// as many imaginary ones. Afterwards storage row storage_rows_[k] holds row k of U in its
  /// columns >= k (the entries left of k are not used) or, if upper_by_columns_, storage row j
  /// holds column j of U with U(k, j) at column k.
  Blocks rows_;
  bool upper_by_columns_ = false;
  Blocks gain_blocks_;                 ///< real then imaginary blocks of G1's diagonal
  std::vector<int> pivot_rows_;        ///< row of Z chosen as pivot at step k
  std::vector<int> storage_rows_;      ///< storage row of step k
  std::vector<double> lower_;          ///< multipliers of step k: real parts by storage row from
                                       ///< 2 k lower_stride_, then imaginary parts
  std::size_t lower_stride_ = 0;
  std::vector<double> pivot_inverse_;  ///< (real, imaginary) of 1 / U(k, k)
  Eigen::VectorXcd gains_;
  mutable Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
  mutable bool lu_current_ = false;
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
