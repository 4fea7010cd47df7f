// The AVX-512 and AVX2 copies of the one-frequency response kernel (response_kernel.hpp).
#include "response_kernel.hpp"

namespace tremor::response_kernel {

#if defined(__GNUC__) && defined(__x86_64__)
[[TREMOR_AVX512]] Outcome evaluate_avx512(const KernelArguments& a, bool t) { return evaluate_response_with<Vector8>(a, t); }
[[TREMOR_AVX2]] Outcome evaluate_avx2(const KernelArguments& a, bool t) { return evaluate_response_with<Vector4>(a, t); }
[[TREMOR_AVX512]] void accumulate_reflex_avx512(const ReflexArguments& a) { accumulate_reflex_with<Vector8>(a); }
[[TREMOR_AVX2]] void accumulate_reflex_avx2(const ReflexArguments& a) { accumulate_reflex_with<Vector4>(a); }
#endif

}  // namespace tremor::response_kernel
