// The full transfer matrix G(jw) over many frequencies at once: one frequency per vector lane.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/frequency_response.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

namespace tremor {

/// G(jw) of one model at a batch of frequencies, computed W frequencies at a time (W = 8 with
/// AVX-512, 4 with AVX2, 2 on baseline x86-64): lane f of every vector operation belongs to
/// frequency f, so the dependent steps of one elimination (pivot, reciprocal, multipliers) overlap
/// with those of the others. This is the kernel of sweep(model, ..., Submodel::full).
///
/// Each lane inverts Z(w) without row exchanges (the symmetric sweep when K, I, D are exactly
/// symmetric, Gauss-Jordan otherwise) and forms G = Z^-1 M diag(G1). At every step it checks that
/// no entry below the pivot is larger in modulus than the pivot: exactly the case in which partial
/// pivoting would not exchange rows. A lane that fails the check (or meets a zero or non-finite
/// pivot) is redone by ResponseWorkspace, which searches the pivots; pivoted_points() counts them.
/// The model is copied on construction.
class ResponseBatch {
 public:
  explicit ResponseBatch(const LimbModel& model);
  ~ResponseBatch();
  ResponseBatch(ResponseBatch&&) noexcept;
  ResponseBatch& operator=(ResponseBatch&&) noexcept;

  /// G(j omegas[f]) into out[f] (n x m, resized only when its size differs), f < count.
  void full(const double* omegas_rad_s, std::size_t count, Eigen::MatrixXcd* out);
  /// The same into one contiguous buffer of count blocks of n x m, each column-major (block f
  /// starts at out + f n m), as a caller's array laid out (frequency, output, input) with
  /// column-major matrices: the arrays of the Python module are written in place this way.
  void full(const double* omegas_rad_s, std::size_t count, std::complex<double>* out);
  /// The same for a vector of frequencies; `out` is resized to omegas_rad_s.size().
  void full(const std::vector<double>& omegas_rad_s, std::vector<Eigen::MatrixXcd>& out);

  /// Frequencies of the last call that the pivot check sent to the pivoting kernel.
  std::size_t pivoted_points() const { return pivoted_points_; }
  /// Whether Z is inverted by the symmetric sweep (K, I, D exactly symmetric) or by Gauss-Jordan.
  bool uses_symmetric_sweep() const;
  /// Frequencies per vector on this CPU (1 where the compiler has no vector extensions).
  static int lanes();

 private:
  struct Storage;
  template <class Block, class Pivoted>
  std::size_t run_batches(const double* omegas, std::size_t count, Block block, Pivoted pivoted);
  std::unique_ptr<Storage> storage_;
  std::size_t pivoted_points_ = 0;
};

}  // namespace tremor
