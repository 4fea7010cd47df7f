// The batched response kernel (response_batch.cpp, which describes it): private to the response
// layer. Instantiated for SSE2 in response_batch.cpp, and for AVX2 and AVX-512 in
// batch_kernel_wide.cpp, a file of its own so that the sanitized build can compile the wide copies
// without instrumentation (they take minutes under the sanitizers, and touch only the arrays
// their caller hands them).
#pragma once

#include "simd.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tremor::batch_kernel_detail {

using namespace simd;

constexpr int max_batched_dofs = 32;

struct BatchArguments {
  int n = 0, m = 0;
  bool symmetric = false;              // K, I and D exactly symmetric
  const double* stiffness = nullptr;   // n x n, row-major
  const double* inertia = nullptr;
  const double* damping = nullptr;
  const double* moment_arm = nullptr;  // n x m, row-major
  const double* t1 = nullptr;          // m
  const double* t2 = nullptr;
  const double* peak_force = nullptr;
  const double* omega = nullptr;       // W frequencies (rad/s)
  double* z = nullptr;                 // 2 n^2 W
  double* gains = nullptr;             // 2 m W
  double* solution = nullptr;          // 2 n m W
  double* const* destination = nullptr;  // W pointers to 2 n m doubles (each frequency's G)
};

// Pivot k's health and the exchange check of its column, as a lane mask in `exchange`: a pivot
// that is zero, subnormal, huge or not finite (!(tiny < |p|^2 < huge) catches NaN too), or an
// entry below it larger in modulus (partial pivoting would exchange rows). A flagged lane is
// redone by the pivoting kernel, so its values here are moot.
template <class V>
TREMOR_ALWAYS_INLINE void check_pivot(const V& magnitude2, V& exchange) {
  const auto healthy = (magnitude2 > splat<V>(1e-290)) & (magnitude2 < splat<V>(1e290));
  exchange = healthy ? exchange : splat<V>(1.0);
}
template <class V>
TREMOR_ALWAYS_INLINE void check_below(const V& br, const V& bi, const V& magnitude2, V& exchange) {
  exchange = (br * br + bi * bi > magnitude2) ? splat<V>(1.0) : exchange;
}

// Both inversions eliminate without row exchanges in the order of the DOFs. Their pivots are those
// of Gaussian elimination (LU) without exchanges, and so is the column below each pivot (the
// unswept block is LU's Schur complement), which is what check_below tests.
//
// Z symmetric (exactly): the symmetric sweep on the upper triangle, which leaves -Z^-1 there;
// half the work of Gauss-Jordan.
template <class V, int N>
TREMOR_ALWAYS_INLINE V sweep_inverse(double* zr, double* zi, int n) {
  constexpr int W = VectorWidth<V>::value;
  constexpr int capacity = N > 0 ? N : max_batched_dofs;
  auto at = [n](double* base, int i, int j) {
    return base + static_cast<std::ptrdiff_t>(i <= j ? i * n + j : j * n + i) * W;
  };
  V exchange{};
  TREMOR_UNROLL for (int k = 0; k < n; ++k) {
    const V pr = load<V>(at(zr, k, k)), pi = load<V>(at(zi, k, k));
    const V magnitude2 = pr * pr + pi * pi;
    check_pivot(magnitude2, exchange);
    const V scale = splat<V>(1.0) / magnitude2;
    const V ir = pr * scale, ii = -pi * scale;  // 1 / pivot
    V br[capacity], bi[capacity], cr[capacity], ci[capacity];  // column k, and it / pivot
    TREMOR_UNROLL for (int i = 0; i < n; ++i) {
      if (i == k) continue;
      br[i] = load<V>(at(zr, i, k));
      bi[i] = load<V>(at(zi, i, k));
      if (i > k) check_below(br[i], bi[i], magnitude2, exchange);
      cr[i] = br[i] * ir - bi[i] * ii;
      ci[i] = br[i] * ii + bi[i] * ir;
    }
    TREMOR_UNROLL for (int i = 0; i < n; ++i) {
      if (i == k) continue;
      TREMOR_UNROLL for (int j = i; j < n; ++j) {
        if (j == k) continue;
        // Z(i, j) - b_i c_j as two multiply-adds per part (no rounded product in between).
        store(at(zr, i, j), load<V>(at(zr, i, j)) - br[i] * cr[j] + bi[i] * ci[j]);
        store(at(zi, i, j), load<V>(at(zi, i, j)) - br[i] * ci[j] - bi[i] * cr[j]);
      }
    }
    TREMOR_UNROLL for (int i = 0; i < n; ++i) {
      if (i == k) continue;
      store(at(zr, i, k), cr[i]);
      store(at(zi, i, k), ci[i]);
    }
    store(at(zr, k, k), -ir);
    store(at(zi, k, k), -ii);
  }
  return exchange;
}

// Any Z: Gauss-Jordan elimination on the whole matrix, which leaves Z^-1.
template <class V, int N>
TREMOR_ALWAYS_INLINE V gauss_jordan_inverse(double* zr, double* zi, int n) {
  constexpr int W = VectorWidth<V>::value;
  auto at = [n](double* base, int i, int j) { return base + static_cast<std::ptrdiff_t>(i * n + j) * W; };
  V exchange{};
  TREMOR_UNROLL for (int k = 0; k < n; ++k) {
    const V pr = load<V>(at(zr, k, k)), pi = load<V>(at(zi, k, k));
    const V magnitude2 = pr * pr + pi * pi;
    check_pivot(magnitude2, exchange);
    TREMOR_UNROLL for (int i = k + 1; i < n; ++i)
      check_below(load<V>(at(zr, i, k)), load<V>(at(zi, i, k)), magnitude2, exchange);
    const V scale = splat<V>(1.0) / magnitude2;
    const V ir = pr * scale, ii = -pi * scale;  // 1 / pivot
    TREMOR_UNROLL for (int j = 0; j < n; ++j) {  // row k / pivot
      if (j == k) continue;
      const V ur = load<V>(at(zr, k, j)), ui = load<V>(at(zi, k, j));
      store(at(zr, k, j), ur * ir - ui * ii);
      store(at(zi, k, j), ur * ii + ui * ir);
    }
    store(at(zr, k, k), ir);
    store(at(zi, k, k), ii);
    TREMOR_UNROLL for (int i = 0; i < n; ++i) {  // row i - Z(i, k) row k
      if (i == k) continue;
      const V fr = load<V>(at(zr, i, k)), fi = load<V>(at(zi, i, k));
      TREMOR_UNROLL for (int j = 0; j < n; ++j) {
        if (j == k) continue;
        const V ur = load<V>(at(zr, k, j)), ui = load<V>(at(zi, k, j));
        store(at(zr, i, j), load<V>(at(zr, i, j)) - fr * ur + fi * ui);
        store(at(zi, i, j), load<V>(at(zi, i, j)) - fr * ui - fi * ur);
      }
      store(at(zr, i, k), -(fr * ir - fi * ii));
      store(at(zi, i, k), -(fr * ii + fi * ir));
    }
  }
  return exchange;
}

// One batch: Z(w) of W frequencies, its inverse, G = Z^-1 M diag(G1), stored to the W
// destinations. Returns the lanes whose elimination needed a row exchange, as bits.
template <class V, int N, bool Symmetric>
TREMOR_ALWAYS_INLINE unsigned batch_with(const BatchArguments& a) {
  constexpr int W = VectorWidth<V>::value;
  constexpr int capacity = N > 0 ? N : max_batched_dofs;
  const int n = N > 0 ? N : a.n;
  const int m = a.m;
  const V w = load<V>(a.omega);
  const V w2 = w * w;
  double* const zr = a.z;
  double* const zi = a.z + static_cast<std::ptrdiff_t>(n * n) * W;
  auto at = [](double* base, int index) { return base + static_cast<std::ptrdiff_t>(index) * W; };
  // Index of entry (i, j) of the inverse; the sweep keeps only the upper triangle.
  auto inverse_index = [n](int i, int j) { return Symmetric && i > j ? j * n + i : i * n + j; };

  for (int i = 0; i < n; ++i)
    for (int j = Symmetric ? i : 0; j < n; ++j) {
      const int e = i * n + j;
      store(at(zr, e), splat<V>(a.stiffness[e]) - w2 * a.inertia[e]);
      store(at(zi, e), w * a.damping[e]);
    }
  const V exchange = Symmetric ? sweep_inverse<V, N>(zr, zi, n) : gauss_jordan_inverse<V, N>(zr, zi, n);

  // The gains G1 = C / ((1 + j w t1)(1 + j w t2)) of every muscle, real then imaginary; negated
  // after the sweep, which leaves -Z^-1.
  const double sign = Symmetric ? -1.0 : 1.0;
  for (int c = 0; c < m; ++c) {
    const V x1 = w * a.t1[c], x2 = w * a.t2[c];
    const V dr = splat<V>(1.0) - x1 * x2, di = x1 + x2;  // (1 + j x1)(1 + j x2)
    const V s = sign * a.peak_force[c] / (dr * dr + di * di);
    store(at(a.gains, 2 * c), s * dr);
    store(at(a.gains, 2 * c + 1), -s * di);
  }
  // G a row of Z^-1 at a time (held in registers): entry (i, c) is a sum of products with the
  // real M(j, c), real and imaginary apart, times the gain of muscle c.
  TREMOR_UNROLL for (int i = 0; i < n; ++i) {
    V rr[capacity], ri[capacity];
    TREMOR_UNROLL for (int j = 0; j < n; ++j) {
      rr[j] = load<V>(at(zr, inverse_index(i, j)));
      ri[j] = load<V>(at(zi, inverse_index(i, j)));
    }
    for (int c = 0; c < m; ++c) {
      V sr{}, si{};
      TREMOR_UNROLL for (int j = 0; j < n; ++j) {
        // Most muscles cross a few joints: a zero moment arm adds nothing (exactly), and the
        // branch goes the same way for every batch.
        const double arm = a.moment_arm[j * m + c];
        if (arm == 0.0) continue;
        sr += rr[j] * arm;
        si += ri[j] * arm;
      }
      const V gr = load<V>(at(a.gains, 2 * c)), gi = load<V>(at(a.gains, 2 * c + 1));
      double* const out = at(a.solution, 2 * (n * c + i));
      store(out, sr * gr - si * gi);
      store(out + W, sr * gi + si * gr);
    }
  }

  // W solution rows at a time, transposed: vector f is W consecutive doubles of frequency f.
  const int rows = 2 * n * m;
  int r = 0;
  for (; r + W <= rows; r += W) {
    V in[W], t[W];
    TREMOR_UNROLL for (int l = 0; l < W; ++l) in[l] = load<V>(at(a.solution, r + l));
    transpose(in, t);
    TREMOR_UNROLL for (int f = 0; f < W; ++f) store(a.destination[f] + r, t[f]);
  }
  for (; r < rows; ++r)
    for (int f = 0; f < W; ++f) a.destination[f][r] = a.solution[static_cast<std::ptrdiff_t>(r) * W + f];

  unsigned lanes = 0;
  for (int f = 0; f < W; ++f)
    if (lane_of(exchange, f) != 0.0) lanes |= 1u << f;
  return lanes;
}

template <class V, bool Symmetric>
TREMOR_ALWAYS_INLINE unsigned batch_sized(const BatchArguments& a) {
  switch (a.n) {
    case 1: return batch_with<V, 1, Symmetric>(a);
    case 2: return batch_with<V, 2, Symmetric>(a);
    case 3: return batch_with<V, 3, Symmetric>(a);
    case 4: return batch_with<V, 4, Symmetric>(a);
    case 5: return batch_with<V, 5, Symmetric>(a);
    case 6: return batch_with<V, 6, Symmetric>(a);
    case 7: return batch_with<V, 7, Symmetric>(a);
    case 8: return batch_with<V, 8, Symmetric>(a);
    default: return batch_with<V, 0, Symmetric>(a);
  }
}

template <class V>
TREMOR_ALWAYS_INLINE unsigned batch_any(const BatchArguments& a) {
  return a.symmetric ? batch_sized<V, true>(a) : batch_sized<V, false>(a);
}

#if defined(__GNUC__) && defined(__x86_64__)
[[TREMOR_AVX512]] unsigned batch_avx512(const BatchArguments& a);
[[TREMOR_AVX2]] unsigned batch_avx2(const BatchArguments& a);
#endif

}  // namespace tremor::batch_kernel_detail
