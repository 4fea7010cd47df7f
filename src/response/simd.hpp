// The vector types and helpers shared by the response kernels (frequency_response.cpp, one
// frequency at a time, and response_batch.cpp, one frequency per lane). Private to src/response.
//
// A kernel is written once over a vector type V of W doubles and compiled for AVX-512 (W = 8),
// AVX2 (4) and baseline x86-64 (SSE2, 2); the CPU's widest is picked at first use. GCC and Clang
// vector extensions give arithmetic on V without intrinsics. Elsewhere V is plain double.
#pragma once

#include <cstdlib>
#include <cstring>
#include <string>

namespace tremor::simd {

template <class V>
struct VectorWidth;
template <>
struct VectorWidth<double> {
  static constexpr int value = 1;
};
#if defined(__GNUC__)
typedef double Vector2 __attribute__((vector_size(16)));
typedef double Vector4 __attribute__((vector_size(32)));
typedef double Vector8 __attribute__((vector_size(64)));
template <>
struct VectorWidth<Vector2> {
  static constexpr int value = 2;
};
template <>
struct VectorWidth<Vector4> {
  static constexpr int value = 4;
};
template <>
struct VectorWidth<Vector8> {
  static constexpr int value = 8;
};
#define TREMOR_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define TREMOR_ALWAYS_INLINE inline
#endif

// Loops over a compile-time size of at most 16 are unrolled whole: their indices become constants,
// so the arrays they index stay in registers.
#if defined(__clang__)
#define TREMOR_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define TREMOR_UNROLL _Pragma("GCC unroll 16")
#else
#define TREMOR_UNROLL
#endif

// Everything here is always inlined into a function compiled for V's instruction set, so the
// calling convention of vector arguments (what -Wpsabi warns about) never matters. (Not popped:
// GCC reports these at the end of the including file.)
#pragma GCC diagnostic ignored "-Wpsabi"

// memcpy keeps the aliasing rules (the storage is double) and compiles to one vector move.
template <class V>
TREMOR_ALWAYS_INLINE V load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
TREMOR_ALWAYS_INLINE void store(double* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}
template <class V>
TREMOR_ALWAYS_INLINE V splat(double s) {
  return V{} + s;
}

// Lane `lane` of a vector (the vector itself when V is double).
template <class V>
TREMOR_ALWAYS_INLINE double lane_of(const V& v, int lane) {
  if constexpr (VectorWidth<V>::value == 1) {
    (void)lane;
    return v;
  } else {
    return v[lane];
  }
}

#if defined(__GNUC__)
/// out[c] lane r = in[r] lane c: a W x W block of doubles transposed in registers (pairs, then
/// pairs of pairs, then halves exchanged).
TREMOR_ALWAYS_INLINE void transpose(const Vector2* in, Vector2* out) {
  out[0] = __builtin_shufflevector(in[0], in[1], 0, 2);
  out[1] = __builtin_shufflevector(in[0], in[1], 1, 3);
}
TREMOR_ALWAYS_INLINE void transpose(const Vector4* in, Vector4* out) {
  Vector4 t[4];
  for (int i = 0; i < 4; i += 2) {
    t[i] = __builtin_shufflevector(in[i], in[i + 1], 0, 4, 2, 6);
    t[i + 1] = __builtin_shufflevector(in[i], in[i + 1], 1, 5, 3, 7);
  }
  for (int j = 0; j < 2; ++j) {
    out[j] = __builtin_shufflevector(t[j], t[j + 2], 0, 1, 4, 5);
    out[j + 2] = __builtin_shufflevector(t[j], t[j + 2], 2, 3, 6, 7);
  }
}
TREMOR_ALWAYS_INLINE void transpose(const Vector8* in, Vector8* out) {
  Vector8 t[8], u[8];
  for (int i = 0; i < 8; i += 2) {
    t[i] = __builtin_shufflevector(in[i], in[i + 1], 0, 8, 2, 10, 4, 12, 6, 14);
    t[i + 1] = __builtin_shufflevector(in[i], in[i + 1], 1, 9, 3, 11, 5, 13, 7, 15);
  }
  for (int i = 0; i < 8; i += 4)
    for (int j = 0; j < 2; ++j) {
      u[i + j] = __builtin_shufflevector(t[i + j], t[i + j + 2], 0, 1, 8, 9, 4, 5, 12, 13);
      u[i + j + 2] = __builtin_shufflevector(t[i + j], t[i + j + 2], 2, 3, 10, 11, 6, 7, 14, 15);
    }
  for (int j = 0; j < 4; ++j) {
    out[j] = __builtin_shufflevector(u[j], u[j + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    out[j + 4] = __builtin_shufflevector(u[j], u[j + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
}
#endif
TREMOR_ALWAYS_INLINE void transpose(const double* in, double* out) { out[0] = in[0]; }

enum class InstructionSet { baseline, avx2, avx512 };

#if defined(__GNUC__) && defined(__x86_64__)
#define TREMOR_AVX512 gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")
#define TREMOR_AVX2 gnu::target("avx2,fma")


/// The widest instruction set this CPU runs: AVX-512 (F, DQ, VL), AVX2 with FMA, or SSE2. The
/// environment variable TREMOR_INSTRUCTION_SET (baseline, avx2 or avx512) lowers it, so that the
/// tests can run the narrower kernels on a wider CPU; it never raises it past the CPU.
inline InstructionSet widest_instruction_set() {
  __builtin_cpu_init();
  InstructionSet cpu = InstructionSet::baseline;
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
    cpu = InstructionSet::avx512;
  else if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    cpu = InstructionSet::avx2;
  const char* asked = std::getenv("TREMOR_INSTRUCTION_SET");
  if (asked == nullptr) return cpu;
  const std::string name(asked);
  const InstructionSet wanted = name == "baseline" ? InstructionSet::baseline
                                : name == "avx2"   ? InstructionSet::avx2
                                                   : InstructionSet::avx512;
  return static_cast<int>(wanted) < static_cast<int>(cpu) ? wanted : cpu;
}
#endif

}  // namespace tremor::simd
