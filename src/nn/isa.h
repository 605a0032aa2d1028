// Which vector instructions the fused network's kernels use: the widest the CPU and the OS support
// (read from CPUID at start-up), or a narrower one asked for with SINAV_NN_ISA (avx512, avx2 or
// baseline) so that every path can be tested and compared on one machine. Results are bit for bit
// the same on one path and one thread count; they differ between paths (the matrix products sum
// in another order). Private to src/nn and its users in src/rl.
#pragma once

#include <string>

namespace sinav::nn {

enum class Isa {
  kBaseline,  // x86-64 (SSE2) loops; oneDNN's SSE4.1 products
  kAvx2,      // AVX2 + FMA
  kAvx512,    // AVX-512 F, BW, DQ, VL
};

const char* isa_name(Isa isa);

// The widest path this CPU and OS can run.
Isa detected_isa();

// The path the kernels run: detected_isa(), or SINAV_NN_ISA's when that is narrower. Throws
// std::runtime_error naming the variable when its value is not avx512, avx2 or baseline.
Isa active_isa();

// One line for logs and reports: "nn kernels: avx512 (oneDNN 2.6.3 sgemm, avx512_core_bf16)".
std::string describe_kernels();

}  // namespace sinav::nn
