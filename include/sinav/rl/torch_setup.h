// Process-wide libtorch settings for training and inference on a small CPU machine. Torch-free
// header.
#pragma once

#include <string>

namespace sinav::rl {

// One intra-op and one inter-op torch thread and a single-threaded OpenBLAS: the network's
// matrices are small, and extra BLAS threads make the update ~3x slower on 2 cores. Idempotent.
void configure_torch_threads(int torch_threads = 1);

struct BlasInfo {
  std::string library;     // path of the BLAS shared library mapped into the process ("" if none)
  bool reference = false;  // the slow reference BLAS (Debian's /usr/lib/.../blas/libblas.so.3)
  bool openblas = false;
  std::string describe() const;  // one line for the log
};

// Runs a small matmul (so libtorch loads its BLAS) and reads /proc/self/maps.
BlasInfo detect_blas();

}  // namespace sinav::rl
