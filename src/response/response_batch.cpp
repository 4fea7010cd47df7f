#include "tremor/response/response_batch.hpp"

#include "batch_kernel.hpp"
#include "simd.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

// The batched kernel. A vector of W doubles holds one number of W frequencies; every operation on
// Z(w) = K - w^2 I + j w D and on G = Z^-1 M diag(G1) is then one vector operation for W
// frequencies at once, and no step waits on the one before it as the one-frequency kernel's
// pivot, reciprocal and multipliers do. Real and imaginary parts are kept in separate vectors.
//
//   Z          2 n^2 vectors (row-major, real then imaginary), inverted in place: by the
//              symmetric sweep on the upper triangle when K, I, D are exactly symmetric (as the
//              published models are), by Gauss-Jordan elimination otherwise.
//   gains      G1 of every muscle, 2 m vectors.
//   solution   2 n m vectors in the order of the output (column-major n x m, real and imaginary
//              interleaved), so that W of them transposed in registers are W consecutive doubles
//              of each frequency's G, stored with one vector store per frequency.
//
// An explicit inverse, against the usual advice, because it turns the 15 right-hand sides into a
// product with independent sums (no chain of dependent substitutions) and skips the zeros of M.
// Its accuracy is checked against Eigen's pivoted LU on every shipped model (to 1e-12) in the
// tests, and lanes whose pivots partial pivoting would not take never use it.
//
// Sizes up to 8 DOFs are compiled with the size known (loops unrolled, a row of the inverse in
// registers); larger ones up to max_batched_dofs run the same code with the size at run time;
// larger still go to ResponseWorkspace one frequency at a time.

namespace tremor {
namespace {

using namespace simd;
using namespace batch_kernel_detail;

struct BatchKernel {
  unsigned (*run)(const BatchArguments&);
  int lanes;
};

#if defined(__GNUC__) && defined(__x86_64__)
unsigned batch_sse2(const BatchArguments& a) { return batch_any<Vector2>(a); }

BatchKernel pick_batch_kernel() {
  switch (widest_instruction_set()) {
    case InstructionSet::avx512: return {batch_avx512, 8};
    case InstructionSet::avx2: return {batch_avx2, 4};
    default: return {batch_sse2, 2};
  }
}
#else
unsigned batch_portable(const BatchArguments& a) { return batch_any<double>(a); }
BatchKernel pick_batch_kernel() { return {batch_portable, 1}; }
#endif

const BatchKernel& batch_kernel() {
  static const BatchKernel kernel = pick_batch_kernel();
  return kernel;
}

struct AlignedDelete {
  void operator()(double* p) const noexcept { ::operator delete[](p, std::align_val_t{64}); }
};
using AlignedDoubles = std::unique_ptr<double[], AlignedDelete>;
AlignedDoubles aligned_doubles(std::size_t count) {
  return AlignedDoubles(new (std::align_val_t{64}) double[std::max<std::size_t>(count, 1)]());
}

// Row-major copy of an Eigen matrix.
void copy_row_major(const Eigen::MatrixXd& from, double* to) {
  for (Eigen::Index i = 0; i < from.rows(); ++i)
    for (Eigen::Index j = 0; j < from.cols(); ++j) to[i * from.cols() + j] = from(i, j);
}

}  // namespace

struct ResponseBatch::Storage {
  ResponseWorkspace pivoting;  // lanes that need a row exchange, and models too large to batch
  int n = 0, m = 0;
  bool symmetric = false;
  bool closed_loop = false;  // the reflexes' Zr(jw) is added per frequency by the workspace
  AlignedDoubles stiffness, inertia, damping, moment_arm, t1, t2, peak_force;
  AlignedDoubles omega, z, gains, solution, spare;  // spare: G of padding lanes, discarded
  explicit Storage(const LimbModel& from) : pivoting(from) {}
};

ResponseBatch::ResponseBatch(const LimbModel& model) : storage_(std::make_unique<Storage>(model)) {
  Storage& s = *storage_;
  s.n = static_cast<int>(model.dof_count());
  s.m = static_cast<int>(model.muscle_count());
  s.closed_loop = model.closed_loop();
  // Validation allows a small asymmetry; only an exactly symmetric Z takes the symmetric sweep.
  s.symmetric = model.stiffness == model.stiffness.transpose() && model.inertia == model.inertia.transpose() &&
                model.damping == model.damping.transpose();
  const auto n = static_cast<std::size_t>(s.n), m = static_cast<std::size_t>(s.m);
  const auto w = static_cast<std::size_t>(batch_kernel().lanes);
  s.stiffness = aligned_doubles(n * n);
  s.inertia = aligned_doubles(n * n);
  s.damping = aligned_doubles(n * n);
  s.moment_arm = aligned_doubles(n * m);
  copy_row_major(model.stiffness, s.stiffness.get());
  copy_row_major(model.inertia, s.inertia.get());
  copy_row_major(model.damping, s.damping.get());
  copy_row_major(model.moment_arm_m, s.moment_arm.get());
  s.t1 = aligned_doubles(m);
  s.t2 = aligned_doubles(m);
  s.peak_force = aligned_doubles(m);
  for (std::size_t k = 0; k < m; ++k) {
    s.t1[k] = model.muscles[k].t1_s;
    s.t2[k] = model.muscles[k].t2_s;
    s.peak_force[k] = model.muscles[k].peak_force_n;
  }
  s.omega = aligned_doubles(w);
  s.z = aligned_doubles(2 * n * n * w);
  s.gains = aligned_doubles(2 * m * w);
  s.solution = aligned_doubles(2 * n * m * w);
  s.spare = aligned_doubles(2 * n * m);
}

ResponseBatch::~ResponseBatch() = default;
ResponseBatch::ResponseBatch(ResponseBatch&&) noexcept = default;
ResponseBatch& ResponseBatch::operator=(ResponseBatch&&) noexcept = default;

int ResponseBatch::lanes() { return batch_kernel().lanes; }

bool ResponseBatch::uses_symmetric_sweep() const { return storage_->symmetric; }

/// The batch loop of both full() overloads: `block(point)` is where G at omegas[point] goes (n x
/// m complex, column-major), `pivoted(point)` computes that point by the pivoting workspace instead.
template <class Block, class Pivoted>
std::size_t ResponseBatch::run_batches(const double* omegas, std::size_t count, Block block, Pivoted pivoted) {
  Storage& s = *storage_;
  std::size_t pivoted_points = 0;
  if (s.closed_loop || s.n > max_batched_dofs || s.n == 0 || s.m == 0) {
    for (std::size_t f = 0; f < count; ++f) pivoted(f);
    return 0;
  }
  const BatchKernel& kernel = batch_kernel();
  const auto w = static_cast<std::size_t>(kernel.lanes);
  BatchArguments a;
  a.n = s.n;
  a.m = s.m;
  a.symmetric = s.symmetric;
  a.stiffness = s.stiffness.get();
  a.inertia = s.inertia.get();
  a.damping = s.damping.get();
  a.moment_arm = s.moment_arm.get();
  a.t1 = s.t1.get();
  a.t2 = s.t2.get();
  a.peak_force = s.peak_force.get();
  a.omega = s.omega.get();
  a.z = s.z.get();
  a.gains = s.gains.get();
  a.solution = s.solution.get();
  double* destination[8];
  a.destination = destination;
  for (std::size_t first = 0; first < count; first += w) {
    // A short last batch repeats its last frequency in the padding lanes, into `spare`.
    const std::size_t used = std::min(w, count - first);
    for (std::size_t f = 0; f < w; ++f) {
      const std::size_t point = first + std::min(f, used - 1);
      s.omega[f] = omegas[point];
      destination[f] = f < used ? block(point) : s.spare.get();
    }
    const unsigned exchanged = kernel.run(a);
    for (std::size_t f = 0; f < used; ++f)
      if (exchanged & (1u << f)) {
        pivoted(first + f);
        ++pivoted_points;
      }
  }
  return pivoted_points;
}

void ResponseBatch::full(const double* omegas, std::size_t count, Eigen::MatrixXcd* out) {
  Storage& s = *storage_;
  for (std::size_t f = 0; f < count; ++f)
    if (out[f].rows() != s.n || out[f].cols() != s.m) out[f].resize(s.n, s.m);
  pivoted_points_ = run_batches(
      omegas, count, [&](std::size_t point) { return reinterpret_cast<double*>(out[point].data()); },
      [&](std::size_t point) { s.pivoting.full(omegas[point], out[point]); });
}

void ResponseBatch::full(const double* omegas, std::size_t count, std::complex<double>* out) {
  Storage& s = *storage_;
  const auto block_size = static_cast<std::size_t>(s.n * s.m);
  Eigen::MatrixXcd g;
  pivoted_points_ = run_batches(
      omegas, count, [&](std::size_t point) { return reinterpret_cast<double*>(out + point * block_size); },
      [&](std::size_t point) {
        s.pivoting.full(omegas[point], g);
        Eigen::Map<Eigen::MatrixXcd>(out + point * block_size, s.n, s.m) = g;
      });
}

void ResponseBatch::full(const std::vector<double>& omegas, std::vector<Eigen::MatrixXcd>& out) {
  out.resize(omegas.size());
  full(omegas.data(), omegas.size(), out.data());
}

}  // namespace tremor
