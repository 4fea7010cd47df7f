// The one-frequency response kernel (frequency_response.cpp, which describes it): private to the
// response layer. The templates are instantiated for each vector width: SSE2 in
// frequency_response.cpp, AVX2 and AVX-512 in response_kernel_wide.cpp, a file of its own so that
// the sanitized build can compile the wide copies without instrumentation (they take minutes
// under the sanitizers, and touch only the arrays their caller hands them).
#pragma once

#include "tremor/response/frequency_response.hpp"

#include "simd.hpp"

#include <cmath>
#include <cstring>

namespace tremor::response_kernel {

using namespace simd;
using namespace simd;

// 1 / (re + j im). The plain formula (re - j im) / (re^2 + im^2) is 6 flops; std::complex's scaled
// division takes over when the squared magnitude would overflow, underflow or vanish.
TREMOR_ALWAYS_INLINE Complex reciprocal(double re, double im) {
  const double magnitude2 = re * re + im * im;
  if (std::isnormal(magnitude2) && magnitude2 < 1e300) [[likely]] {
    const double scale = 1.0 / magnitude2;
    return {re * scale, -im * scale};
  }
  return Complex(1.0) / Complex(re, im);
}

constexpr int block_lanes = 8;  // doubles per block, whatever the vector width

// Everything one evaluation reads and writes; block-structured arrays are given as double*, in the
// layouts of ResponseWorkspace::Impl's members.
struct KernelArguments {
  int n = 0;           // DOFs
  int columns = 0;     // columns of B
  int z_blocks = 0;    // blocks of a row's Z part
  int rhs_blocks = 0;  // blocks of a row's B part
  int row_blocks = 0;  // blocks from one storage row part to the next (>= z_blocks + rhs_blocks)
  double omega = 0;
  bool apply_gains = false;            // B = M diag(G1) rather than the source rows as they are
  const double* z_source = nullptr;    // row i: K, I, D blocks
  const double* z_columns = nullptr;   // n <= 8: column j: K, I, D blocks, rows in pivot_rows' order
  const double* rhs_source = nullptr;  // row i: rhs_blocks blocks (M or identity)
  const double* muscles = nullptr;     // t1, t2, C blocks, as laid out with the matrices
  double* gains = nullptr;             // out: real then imaginary blocks of G1 (when apply_gains)
  Complex* gains_out = nullptr;        // out: the same as m complex numbers
  double* rows = nullptr;              // work and out: the storage rows, 2 n row_blocks blocks
  int* pivot_rows = nullptr;           // in (order to try) and out: row of Z chosen at step k
  int* storage_rows = nullptr;         // out: storage row of step k
  double* lower = nullptr;             // out: L by steps: real parts of step k's multipliers at
                                       // 2 k lower_stride (by storage row), imaginary ones after
  int lower_stride = 0;
  bool* upper_by_columns = nullptr;    // out: whether `rows` holds U by columns (else by rows)
  double* pivot_inverse = nullptr;     // out: 2 n
  Complex* out = nullptr;              // out: the n x columns solution, column-major
};

enum class Outcome { done, pivots_changed };

// G1 = C / ((1 + j w t1)(1 + j w t2)), with (1 + j x)(1 + j y) = (1 - x y) + j (x + y), into the
// blocks a.gains (real `count` doubles, then imaginary) and as the first a.columns complex numbers
// of a.gains_out. Padding lanes have C = 0 and so gain 0.
template <class V>
TREMOR_ALWAYS_INLINE void excitation_gains_with(const KernelArguments& a, int count) {
  constexpr int W = VectorWidth<V>::value;
  const double w = a.omega;
  for (int o = 0; o < count; o += W) {
    const V x = w * load<V>(a.muscles + o), y = w * load<V>(a.muscles + count + o);
    const V c = load<V>(a.muscles + 2 * count + o);
    const V dr = 1.0 - x * y, di = x + y;
    const V scale = c / (dr * dr + di * di);
    store(a.gains + o, scale * dr);
    store(a.gains + count + o, -(scale * di));
  }
  double* g = reinterpret_cast<double*>(a.gains_out);
  for (int col = 0; col < a.columns; ++col) {
    g[2 * col] = a.gains[col];
    g[2 * col + 1] = a.gains[count + col];
  }
}

// ----- Any size: rows in memory, the pivot searched at every step. --------------------------------
//
// Storage row i is Z's row i; rows never move, pivot_rows records the choice (the largest |z|^2 of
// the column among the rows not yet used). No entry is set to zero on elimination: every row
// operation runs over whole blocks, and what it leaves left of the pivot column is never read.
template <class V>
TREMOR_ALWAYS_INLINE void eliminate_and_solve_searching(const KernelArguments& a) {
  constexpr int W = VectorWidth<V>::value;
  const int n = a.n, zb = a.z_blocks, bb = a.rhs_blocks;
  const int row_doubles = block_lanes * a.row_blocks;  // from one row part to the next
  const int used_doubles = block_lanes * (zb + bb);   // of which in use
  const int z_doubles = block_lanes * zb, rhs_doubles = block_lanes * bb;
  double* const rows = a.rows;
  const auto real_row = [&](int s) { return rows + 2 * s * row_doubles; };
  const auto imag_row = [&](int s) { return rows + (2 * s + 1) * row_doubles; };
  int* const pivot_rows = a.pivot_rows;
  const double w = a.omega, w2 = w * w;

  if (a.apply_gains) excitation_gains_with<V>(a, rhs_doubles);

  // Row i of [Z | B]: Z = K - w^2 I + j w D, B = source (times G1 column by column).
  for (int i = 0; i < n; ++i) {
    const double* source = a.z_source + 3 * i * z_doubles;
    double* re = real_row(i);
    double* im = imag_row(i);
    for (int o = 0; o < z_doubles; o += W) {
      store(re + o, load<V>(source + o) - w2 * load<V>(source + z_doubles + o));
      store(im + o, w * load<V>(source + 2 * z_doubles + o));
    }
    const double* rhs = a.rhs_source + i * rhs_doubles;
    for (int o = 0; o < rhs_doubles; o += W) {
      const V r = load<V>(rhs + o);
      store(re + z_doubles + o, a.apply_gains ? r * load<V>(a.gains + o) : r);
      store(im + z_doubles + o, a.apply_gains ? r * load<V>(a.gains + rhs_doubles + o) : splat<V>(0.0));
    }
  }

  *a.upper_by_columns = false;
  for (int i = 0; i < n; ++i) pivot_rows[i] = i;
  for (int k = 0; k < n; ++k) {
    int best = k;
    double best_score = -1;
    for (int t = k; t < n; ++t) {
      const double zr = real_row(pivot_rows[t])[k], zi = imag_row(pivot_rows[t])[k];
      if (zr * zr + zi * zi > best_score) {
        best_score = zr * zr + zi * zi;
        best = t;
      }
    }
    std::swap(pivot_rows[k], pivot_rows[best]);
    const int p = pivot_rows[k];
    a.storage_rows[k] = p;
    const double* pr_row = real_row(p);
    const double* pi_row = imag_row(p);
    const Complex inverse = reciprocal(pr_row[k], pi_row[k]);
    const double vr = inverse.real(), vi = inverse.imag();
    a.pivot_inverse[2 * k] = vr;
    a.pivot_inverse[2 * k + 1] = vi;
    const int first = k - k % block_lanes;  // blocks left of column k's hold only eliminated entries
    for (int t = k + 1; t < n; ++t) {
      const int i = pivot_rows[t];
      double* re = real_row(i);
      double* im = imag_row(i);
      const double ar = re[k], ai = im[k];
      const double lr = ar * vr - ai * vi, li = ar * vi + ai * vr;
      a.lower[2 * k * a.lower_stride + i] = lr;
      a.lower[(2 * k + 1) * a.lower_stride + i] = li;
      // row_i -= l row_p
      for (int o = first; o < used_doubles; o += W) {
        const V qr = load<V>(pr_row + o), qi = load<V>(pi_row + o);
        store(re + o, load<V>(re + o) - lr * qr + li * qi);
        store(im + o, load<V>(im + o) - lr * qi - li * qr);
      }
    }
  }

  // x_k = (y_k - sum_{j > k} U(k, j) x_j) / U(k, k), from the last row up, one vector of B at a
  // time; the terms' real and imaginary products go to separate accumulators (shorter chains).
  for (int k = n - 1; k >= 0; --k) {
    const int p = pivot_rows[k];
    double* re = real_row(p);
    double* im = imag_row(p);
    const double vr = a.pivot_inverse[2 * k], vi = a.pivot_inverse[2 * k + 1];
    for (int o = z_doubles; o < used_doubles; o += W) {
      V re_a = load<V>(re + o), im_a = load<V>(im + o);
      V re_b = splat<V>(0.0), im_b = splat<V>(0.0);
      for (int j = n - 1; j > k; --j) {
        const int q = pivot_rows[j];
        const double ur = re[j], ui = im[j];
        const V xr = load<V>(real_row(q) + o), xi = load<V>(imag_row(q) + o);
        re_a = re_a - ur * xr;
        re_b = re_b + ui * xi;
        im_a = im_a - ur * xi;
        im_b = im_b - ui * xr;
      }
      const V sr = re_a + re_b, si = im_a + im_b;
      store(re + o, vr * sr - vi * si);
      store(im + o, vi * sr + vr * si);
    }
  }

  // Row k of the solution into row k of the column-major result, one 16-byte (re, im) per entry.
  double* out = reinterpret_cast<double*>(a.out);
  for (int k = 0; k < n; ++k) {
    const double* re = real_row(pivot_rows[k]) + z_doubles;
    const double* im = imag_row(pivot_rows[k]) + z_doubles;
    for (int col = 0; col < a.columns; ++col) {
      const double entry[2] = {re[col], im[col]};
      std::memcpy(out + 2 * (col * n + k), entry, sizeof entry);
    }
  }
}

// ----- Up to 8 DOFs and 16 columns, with the previous pivot order. -------------------------------
//
// Storage row s is Z's row pivot_rows[s], so step k's pivot is row k; the result is
// pivots_changed, and the evaluation is to be redone by eliminate_and_solve_searching, if some
// multiplier exceeds 1 in modulus, i.e. some candidate was larger than its step's pivot. That
// check is off the chain of dependent steps (pivot -> reciprocal -> multipliers -> next pivot)
// that bounds the time at this size.

// Column-major output of 8 rows x 8 columns of the solution, (re, im) interleaved: out_column[c]
// is where entry (0, c) goes; rows below n and columns from `columns` on are not written.
template <class V>
TREMOR_ALWAYS_INLINE void write_columns(const V (&re)[8][8 / VectorWidth<V>::value],
                                        const V (&im)[8][8 / VectorWidth<V>::value], int n, int first_column,
                                        int columns, double* out) {
  constexpr int W = VectorWidth<V>::value;
  const int column_stride = 2 * n;
#if defined(__GNUC__)
  if constexpr (W == 8) {
    // Transpose the real and the imaginary 8 x 8 (24 shuffles each), then interleave each column:
    // 16 doubles per column, of which the first 2 n are its entries. Those 16 are stored whole
    // where the overhang lands on columns written afterwards; the last columns entry by entry.
    Vector8 cr[8], ci[8];
    transpose(&re[0][0], cr);
    transpose(&im[0][0], ci);
    const int whole_until = (column_stride * columns - 16) / column_stride;  // columns < this: whole
    TREMOR_UNROLL for (int c = 0; c < 8; ++c) {
      const int col = first_column + c;
      if (col >= columns) break;
      const Vector8 low = __builtin_shufflevector(cr[c], ci[c], 0, 8, 1, 9, 2, 10, 3, 11);
      const Vector8 high = __builtin_shufflevector(cr[c], ci[c], 4, 12, 5, 13, 6, 14, 7, 15);
      double* to = out + col * column_stride;
      if (col < whole_until) {
        store(to, low);
        store(to + 8, high);
      } else {
        double column[16];
        store(column, low);
        store(column + 8, high);
        for (int k = 0; k < n; ++k) std::memcpy(to + 2 * k, column + 2 * k, 2 * sizeof(double));
      }
    }
    return;
  }
#endif
  // Otherwise rows k and k + 1 together: their entries are adjacent in a column.
  TREMOR_UNROLL for (int k = 0; k < 8; k += 2) {
    if (k >= n) break;
    double* to = out + 2 * k;
    TREMOR_UNROLL for (int c = 0; c < 8; ++c) {
      const int col = first_column + c;
      if (col >= columns) break;
      const double first[2] = {lane_of(re[k][c / W], c % W), lane_of(im[k][c / W], c % W)};
      if (k + 1 < n) {
        const double both[4] = {first[0], first[1], lane_of(re[k + 1][c / W], c % W), lane_of(im[k + 1][c / W], c % W)};
        std::memcpy(to + col * column_stride, both, sizeof both);
      } else {
        std::memcpy(to + col * column_stride, first, sizeof first);
      }
    }
  }
}

// Masks for step k: 8 lanes loaded from offset 7 - k are 1 exactly past lane k (first table) or
// exactly at lane k (second).
alignas(64) constexpr double lanes_after_table[16] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1};
alignas(64) constexpr double lane_at_table[16] = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0};

// The larger of x and y, lane by lane for vectors.
template <class V>
TREMOR_ALWAYS_INLINE V larger(const V& x, const V& y) {
  return x > y ? x : y;
}

template <class V>
TREMOR_ALWAYS_INLINE Outcome eliminate_and_solve_small(const KernelArguments& a) {
  constexpr int W = VectorWidth<V>::value;
  constexpr int R = 8;                 // rows and columns unrolled to
  constexpr int PV = block_lanes / W;  // vectors per block (8 rows of a column, 8 columns of B)
  const int n = a.n, source_doubles = block_lanes * a.rhs_blocks;  // rhs_blocks is 1 or 2
  const int stride = block_lanes * a.row_blocks;  // one part of a storage row to the next
  const double w = a.omega, w2 = w * w;
  const int* const pivot_rows = a.pivot_rows;
  double* const lower = a.lower;
  double* const rows = a.rows;

  // B = M diag(G1) (or M, or I) in the same row order, 16 columns (zeros past the source's),
  // into the storage rows' B parts. It does not wait for the elimination below and is issued
  // first, so that its division and loads overlap the elimination's chain.
  if (a.apply_gains) excitation_gains_with<V>(a, source_doubles);
  TREMOR_UNROLL for (int s = 0; s < R; ++s) {
    if (s >= n) break;
    const double* source = a.rhs_source + pivot_rows[s] * source_doubles;
    double* re = rows + 2 * s * stride + block_lanes;
    double* im = re + stride;
    TREMOR_UNROLL for (int o = 0; o < 2 * block_lanes; o += W) {
      const bool used = o < source_doubles;
      const V r = used ? load<V>(source + o) : splat<V>(0.0);
      store(re + o, a.apply_gains && used ? r * load<V>(a.gains + o) : r);
      store(im + o, a.apply_gains && used ? r * load<V>(a.gains + source_doubles + o) : splat<V>(0.0));
    }
  }

  // Z by columns, its rows in the order to try (lane s of a column is Z's row pivot_rows[s]), in
  // registers: a column operation of the elimination then updates every row at once, and the
  // multipliers of a step are one vector. Every loop over columns is unrolled to 8 and skips those
  // past n, so that every index is a constant.
  V cr[R][PV] = {}, ci[R][PV] = {};
  TREMOR_UNROLL for (int j = 0; j < R; ++j) {
    if (j >= n) break;
    const double* source = a.z_columns + 3 * j * block_lanes;
    TREMOR_UNROLL for (int v = 0; v < PV; ++v) {
      cr[j][v] = load<V>(source + v * W) - w2 * load<V>(source + block_lanes + v * W);
      ci[j][v] = w * load<V>(source + 2 * block_lanes + v * W);
    }
  }

  // Step k: multipliers l = column k / U(k, k) below the pivot (zero above), then every later
  // column j -= l Z(k, j). The chain from one pivot to the next bounds the time, so the next
  // pivot is computed at once as a scalar, u' = z(k+1, k+1) - (z(k+1, k) z(k, k+1)) conj(u) /
  // |u|^2: the product of the two entries and its product with conj(u) are ready by the time the
  // division is, leaving one multiply-add after it. (Its lane of the column update is the same
  // quantity, rounded differently, and is never read.)
  V worst[PV] = {}, inverse_re[PV] = {}, inverse_im[PV] = {};
  double next_ur = lane_of(cr[0][0], 0), next_ui = lane_of(ci[0][0], 0);
  TREMOR_UNROLL for (int k = 0; k < R; ++k) {
    if (k >= n) break;
    const double ur = next_ur, ui = next_ui;
    const double magnitude2 = ur * ur + ui * ui;
    if (!(std::isnormal(magnitude2) && magnitude2 < 1e300)) [[unlikely]]
      return Outcome::pivots_changed;  // the searching kernel's scaled division deals with it
    const double scale = 1.0 / magnitude2;
    const double vr = ur * scale, vi = -ui * scale;
    a.pivot_inverse[2 * k] = vr;
    a.pivot_inverse[2 * k + 1] = vi;
    if (k + 1 < R && k + 1 < n) {
      const int j = k + 1;
      const double zr = lane_of(cr[k][j / W], j % W), zi = lane_of(ci[k][j / W], j % W);  // z(k+1, k)
      const double yr = lane_of(cr[j][k / W], k % W), yi = lane_of(ci[j][k / W], k % W);  // z(k, k+1)
      const double pr = zr * yr - zi * yi, pi = zr * yi + zi * yr;
      const double qr = pr * ur + pi * ui, qi = pi * ur - pr * ui;
      next_ur = lane_of(cr[j][j / W], j % W) - qr * scale;
      next_ui = lane_of(ci[j][j / W], j % W) - qi * scale;
    }
    V lr[PV], li[PV];
    TREMOR_UNROLL for (int v = 0; v < PV; ++v) {
      const V below = load<V>(lanes_after_table + 7 - k + v * W);
      lr[v] = (cr[k][v] * vr - ci[k][v] * vi) * below;
      li[v] = (cr[k][v] * vi + ci[k][v] * vr) * below;
      store(lower + 2 * k * block_lanes + v * W, lr[v]);
      store(lower + (2 * k + 1) * block_lanes + v * W, li[v]);
      worst[v] = larger(worst[v], lr[v] * lr[v] + li[v] * li[v]);
      const V at = load<V>(lane_at_table + 7 - k + v * W);
      inverse_re[v] = inverse_re[v] + vr * at;
      inverse_im[v] = inverse_im[v] + vi * at;
    }
    TREMOR_UNROLL for (int j = k + 1; j < R; ++j) {
      if (j >= n) break;
      const double zr = lane_of(cr[j][k / W], k % W), zi = lane_of(ci[j][k / W], k % W);  // Z(k, j)
      TREMOR_UNROLL for (int v = 0; v < PV; ++v) {
        const V nr = cr[j][v] - lr[v] * zr + li[v] * zi;
        ci[j][v] = ci[j][v] - lr[v] * zi - li[v] * zr;
        cr[j][v] = nr;
      }
    }
  }
  // The work below does not wait for that chain and, coming after it in the program, runs in its
  // shadow. First whether the pivots held: every |l| <= 1 (up to rounding), i.e. no candidate was
  // larger than its step's pivot.
  bool pivots_hold = true;
  TREMOR_UNROLL for (int v = 0; v < PV; ++v)
    TREMOR_UNROLL for (int c = 0; c < W; ++c) pivots_hold &= lane_of(worst[v], c) <= 1.0 + 1e-12;
  if (!pivots_hold) return Outcome::pivots_changed;

  // U by columns as it is, for solve() (column j's real part at 2 j stride, row k of U in lane k;
  // storage row s is step s), and divided by its diagonal for the back substitution below.
  *a.upper_by_columns = true;
  double scaled_upper[R][2][block_lanes];
  TREMOR_UNROLL for (int j = 0; j < R; ++j) {
    if (j >= n) break;
    a.storage_rows[j] = j;
    TREMOR_UNROLL for (int v = 0; v < PV; ++v) {
      store(rows + 2 * j * stride + v * W, cr[j][v]);
      store(rows + (2 * j + 1) * stride + v * W, ci[j][v]);
      store(scaled_upper[j][0] + v * W, inverse_re[v] * cr[j][v] - inverse_im[v] * ci[j][v]);
      store(scaled_upper[j][1] + v * W, inverse_im[v] * cr[j][v] + inverse_re[v] * ci[j][v]);
    }
  }

  // B, all 16 columns at once (two independent chains in flight): the elimination's row operations
  // (the multipliers read back as broadcasts), then the back substitution, then the columns out.
  constexpr int BV = 2 * PV;
  V br[R][BV] = {}, bi[R][BV] = {};
  TREMOR_UNROLL for (int s = 0; s < R; ++s) {
    if (s >= n) break;
    TREMOR_UNROLL for (int v = 0; v < BV; ++v) {
      br[s][v] = load<V>(rows + 2 * s * stride + block_lanes + v * W);
      bi[s][v] = load<V>(rows + (2 * s + 1) * stride + block_lanes + v * W);
    }
  }
  TREMOR_UNROLL for (int k = 0; k < R; ++k) {
    if (k >= n) break;
    TREMOR_UNROLL for (int t = k + 1; t < R; ++t) {
      if (t >= n) break;
      const double lr = lower[2 * k * block_lanes + t], li = lower[(2 * k + 1) * block_lanes + t];
      TREMOR_UNROLL for (int v = 0; v < BV; ++v) {
        const V nr = br[t][v] - lr * br[k][v] + li * bi[k][v];
        bi[t][v] = bi[t][v] - lr * bi[k][v] - li * br[k][v];
        br[t][v] = nr;
      }
    }
  }
  // x_k = y_k / U(k, k) - sum_{j > k} (U(k, j) / U(k, k)) x_j from the last row up. With y_k and
  // U's row divided beforehand, the chain from x_{k+1} to x_k is one multiply-add; the newest
  // x_{k+1} comes last, and the real and imaginary products go to separate accumulators.
  TREMOR_UNROLL for (int k = R - 1; k >= 0; --k) {
    if (k >= n) continue;
    const double vr = a.pivot_inverse[2 * k], vi = a.pivot_inverse[2 * k + 1];
    V re_a[BV], im_a[BV], re_b[BV], im_b[BV];
    TREMOR_UNROLL for (int v = 0; v < BV; ++v) {
      re_a[v] = vr * br[k][v] - vi * bi[k][v];
      im_a[v] = vi * br[k][v] + vr * bi[k][v];
      re_b[v] = splat<V>(0.0);
      im_b[v] = splat<V>(0.0);
    }
    TREMOR_UNROLL for (int j = R - 1; j > k; --j) {
      if (j >= n) continue;
      const double ur = scaled_upper[j][0][k], ui = scaled_upper[j][1][k];
      TREMOR_UNROLL for (int v = 0; v < BV; ++v) {
        re_a[v] = re_a[v] - ur * br[j][v];
        re_b[v] = re_b[v] + ui * bi[j][v];
        im_a[v] = im_a[v] - ur * bi[j][v];
        im_b[v] = im_b[v] - ui * br[j][v];
      }
    }
    TREMOR_UNROLL for (int v = 0; v < BV; ++v) {
      br[k][v] = re_a[v] + re_b[v];
      bi[k][v] = im_a[v] + im_b[v];
    }
  }
  TREMOR_UNROLL for (int half = 0; half < 2; ++half) {
    if (half * block_lanes >= a.columns) break;
    V xr[R][PV], xi[R][PV];
    TREMOR_UNROLL for (int s = 0; s < R; ++s)
      TREMOR_UNROLL for (int v = 0; v < PV; ++v) {
        xr[s][v] = br[s][half * PV + v];
        xi[s][v] = bi[s][half * PV + v];
      }
    write_columns<V>(xr, xi, n, half * block_lanes, a.columns, reinterpret_cast<double*>(a.out));
  }
  return Outcome::done;
}

template <class V>
TREMOR_ALWAYS_INLINE Outcome evaluate_response_with(const KernelArguments& a, bool try_previous_order) {
  if (try_previous_order && a.z_blocks == 1 && a.rhs_blocks <= 2) {
    const Outcome outcome = eliminate_and_solve_small<V>(a);
    if (outcome != Outcome::pivots_changed) return outcome;
  }
  eliminate_and_solve_searching<V>(a);
  return Outcome::done;
}

/// A closed loop's reflex stiffness Zr = M diag(C gamma) (S M^T) added to the layout's K rows
/// (real part) and D rows (imaginary part times 1/w), in blocks of 8 columns: plain loops of a
/// fixed length, vectorised by the compiler for each instruction set (frequency_response.cpp).
struct ReflexArguments {
  int n = 0, m = 0, blocks = 0;      // DOFs, muscles, blocks of 8 columns per row
  const double* moment_arm = nullptr;  // M, n x m, row-major
  const double* weight_re = nullptr;   // C_k gamma_k, m
  const double* weight_im = nullptr;
  const std::size_t* active = nullptr;  // the muscles that add to Zr
  int active_count = 0;
  const double* stretch = nullptr;     // S M^T, m rows of 8 blocks
  const double* stiffness = nullptr;   // K, n rows of 8 blocks
  const double* damping = nullptr;     // D, n rows of 8 blocks
  double inverse_omega = 0;            // 1/w (0 at w = 0, where Zr is real)
  double* z_source = nullptr;          // the layout's rows: K, I, D blocks per row
};

template <class V>
TREMOR_ALWAYS_INLINE void accumulate_reflex_with(const ReflexArguments& a) {
  constexpr int W = VectorWidth<V>::value, PV = 8 / W;  // vectors per block of 8 columns
  const std::size_t zb = static_cast<std::size_t>(a.blocks), padded = 8 * zb, mm = static_cast<std::size_t>(a.m);
  const V inverse_omega = splat<V>(a.inverse_omega);
  for (std::size_t i = 0; i < static_cast<std::size_t>(a.n); ++i) {
    double* k_row = a.z_source + 8 * 3 * i * zb;
    double* d_row = a.z_source + 8 * (3 * i + 2) * zb;
    for (std::size_t b = 0; b < zb; ++b) {
      V re[PV], im[PV];
      TREMOR_UNROLL for (int v = 0; v < PV; ++v) re[v] = im[v] = splat<V>(0.0);
      for (int e = 0; e < a.active_count; ++e) {
        const std::size_t k = a.active[e];
        const double arm = a.moment_arm[i * mm + k];
        const V wr = splat<V>(arm * a.weight_re[k]), wi = splat<V>(arm * a.weight_im[k]);
        const double* q = a.stretch + k * padded + 8 * b;
        TREMOR_UNROLL for (int v = 0; v < PV; ++v) {
          const V qv = load<V>(q + W * v);
          re[v] += wr * qv;
          im[v] += wi * qv;
        }
      }
      const double* k0 = a.stiffness + i * padded + 8 * b;
      const double* d0 = a.damping + i * padded + 8 * b;
      TREMOR_UNROLL for (int v = 0; v < PV; ++v) {
        store<V>(k_row + 8 * b + W * v, load<V>(k0 + W * v) + re[v]);
        store<V>(d_row + 8 * b + W * v, load<V>(d0 + W * v) + im[v] * inverse_omega);
      }
    }
  }
}

#if defined(__GNUC__) && defined(__x86_64__)
[[TREMOR_AVX512]] Outcome evaluate_avx512(const KernelArguments& a, bool try_previous_order);
[[TREMOR_AVX2]] Outcome evaluate_avx2(const KernelArguments& a, bool try_previous_order);
[[TREMOR_AVX512]] void accumulate_reflex_avx512(const ReflexArguments& a);
[[TREMOR_AVX2]] void accumulate_reflex_avx2(const ReflexArguments& a);
#endif

}  // namespace tremor::response_kernel
