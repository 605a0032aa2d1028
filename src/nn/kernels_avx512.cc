// The element-wise kernels for nn::Isa::kAvx512 (compile options in CMakeLists.txt).
#define SINAV_NN_KERNELS avx512
#include "nn/kernels_impl.h"

namespace sinav::nn {
const Kernels& avx512_kernels() { return avx512::table(); }
}  // namespace sinav::nn
