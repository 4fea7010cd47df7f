// Achievable double-precision peak of one core: independent chains of multiply-adds, one benchmark
// per instruction set the CPU supports. The widest one is the machine's floor for the response
// benchmark; the narrower ones show what a build for an older instruction set could reach.
//
// Each chain computes acc = acc * scale + shift with scale just below 1, so values stay finite and
// the compiler cannot fold the loop (floating-point multiply-adds do not reassociate). There are
// more chains than (latency x issue ports), so throughput, not latency, is measured.
#include <benchmark/benchmark.h>

#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

namespace {

constexpr std::int64_t rounds_per_call = 1 << 15;

[[gnu::target("avx512f")]] double multiply_add_chains_avx512(std::int64_t rounds) {
  constexpr int chains = 16;  // FMA latency 4 cycles x 2 ports = 8 needed; 16 leaves margin
  __m512d acc[chains];
  for (int c = 0; c < chains; ++c) acc[c] = _mm512_set1_pd(1.0 + c);
  const __m512d scale = _mm512_set1_pd(0.999999999);
  const __m512d shift = _mm512_set1_pd(1e-9);
  for (std::int64_t r = 0; r < rounds; ++r)
    for (int c = 0; c < chains; ++c) acc[c] = _mm512_fmadd_pd(acc[c], scale, shift);
  __m512d sum = acc[0];
  for (int c = 1; c < chains; ++c) sum = _mm512_add_pd(sum, acc[c]);
  alignas(64) double lanes[8];
  _mm512_store_pd(lanes, sum);
  double total = 0;
  for (double lane : lanes) total += lane;
  return total;
}

[[gnu::target("avx2,fma")]] double multiply_add_chains_avx2(std::int64_t rounds) {
  constexpr int chains = 12;  // 16 ymm registers: 12 accumulators + 2 constants
  __m256d acc[chains];
  for (int c = 0; c < chains; ++c) acc[c] = _mm256_set1_pd(1.0 + c);
  const __m256d scale = _mm256_set1_pd(0.999999999);
  const __m256d shift = _mm256_set1_pd(1e-9);
  for (std::int64_t r = 0; r < rounds; ++r)
    for (int c = 0; c < chains; ++c) acc[c] = _mm256_fmadd_pd(acc[c], scale, shift);
  __m256d sum = acc[0];
  for (int c = 1; c < chains; ++c) sum = _mm256_add_pd(sum, acc[c]);
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, sum);
  return lanes[0] + lanes[1] + lanes[2] + lanes[3];
}

// The baseline x86-64 instruction set (what the core is compiled for without TREMOR_NATIVE): no
// FMA, so a multiply and an add per lane.
double multiply_add_chains_sse2(std::int64_t rounds) {
  constexpr int chains = 12;
  __m128d acc[chains];
  for (int c = 0; c < chains; ++c) acc[c] = _mm_set1_pd(1.0 + c);
  const __m128d scale = _mm_set1_pd(0.999999999);
  const __m128d shift = _mm_set1_pd(1e-9);
  for (std::int64_t r = 0; r < rounds; ++r)
    for (int c = 0; c < chains; ++c) acc[c] = _mm_add_pd(_mm_mul_pd(acc[c], scale), shift);
  __m128d sum = acc[0];
  for (int c = 1; c < chains; ++c) sum = _mm_add_pd(sum, acc[c]);
  alignas(16) double lanes[2];
  _mm_store_pd(lanes, sum);
  return lanes[0] + lanes[1];
}

void run_peak(benchmark::State& state, double (*kernel)(std::int64_t), double flops_per_round) {
  for (auto _ : state) benchmark::DoNotOptimize(kernel(rounds_per_call));
  state.counters["flops_per_second"] = benchmark::Counter(
      flops_per_round * static_cast<double>(rounds_per_call) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

// Registered at start-up, and only for the instruction sets this CPU executes.
[[maybe_unused]] const bool peak_benchmarks_registered = [] {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f"))
    benchmark::RegisterBenchmark("peak/fma_avx512", run_peak, multiply_add_chains_avx512, 16.0 * 8 * 2);
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    benchmark::RegisterBenchmark("peak/fma_avx2", run_peak, multiply_add_chains_avx2, 12.0 * 4 * 2);
  benchmark::RegisterBenchmark("peak/mul_add_sse2", run_peak, multiply_add_chains_sse2, 12.0 * 2 * 2);
  return true;
}();

}  // namespace

#endif
