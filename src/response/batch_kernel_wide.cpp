// The AVX-512 and AVX2 copies of the batched response kernel (batch_kernel.hpp).
#include "batch_kernel.hpp"

namespace tremor::batch_kernel_detail {

#if defined(__GNUC__) && defined(__x86_64__)
[[TREMOR_AVX512]] unsigned batch_avx512(const BatchArguments& a) { return batch_any<Vector8>(a); }
[[TREMOR_AVX2]] unsigned batch_avx2(const BatchArguments& a) { return batch_any<Vector4>(a); }
#endif

}  // namespace tremor::batch_kernel_detail
