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
  std::string kernels;  // what the fused back end runs on (nn::describe_kernels(), nn/isa.h)
  std::string describe() const;  // one line for the log and the report's Machine line
};

// Runs a small matmul (so libtorch loads its BLAS), reads /proc/self/maps and asks src/nn which
// kernels it runs.
BlasInfo detect_blas();

}  // namespace sinav::rl
