#include "nn/kernels.h"

namespace sinav::nn {

const Kernels& kernels() {
  static const Kernels& k = []() -> const Kernels& {
    switch (active_isa()) {
      case Isa::kAvx512:
        return avx512_kernels();
      case Isa::kAvx2:
        return avx2_kernels();
      case Isa::kBaseline:
        break;
    }
    return baseline_kernels();
  }();
  return k;
}

}  // namespace sinav::nn
