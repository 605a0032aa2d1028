// The element-wise kernels for nn::Isa::kAvx2 (compile options in CMakeLists.txt).
#define SINAV_NN_KERNELS avx2
#include "nn/kernels_impl.h"

namespace sinav::nn {
const Kernels& avx2_kernels() { return avx2::table(); }
}  // namespace sinav::nn
