// The element-wise kernels for nn::Isa::kBaseline (compile options in CMakeLists.txt).
#define SINAV_NN_KERNELS baseline
#include "nn/kernels_impl.h"

namespace sinav::nn {
const Kernels& baseline_kernels() { return baseline::table(); }
}  // namespace sinav::nn
