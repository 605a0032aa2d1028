#include "nn/isa.h"

#include <oneapi/dnnl/dnnl.h>

#include <cstdlib>
#include <stdexcept>

#include "nn/gemm.h"

namespace sinav::nn {
namespace {

// The variable's path; `fallback` when it is unset or empty.
Isa requested_isa(Isa fallback) {
  const char* v = std::getenv("SINAV_NN_ISA");
  if (v == nullptr || *v == '\0') return fallback;
  const std::string s = v;
  if (s == "avx512") return Isa::kAvx512;
  if (s == "avx2") return Isa::kAvx2;
  if (s == "baseline") return Isa::kBaseline;
  throw std::runtime_error("SINAV_NN_ISA: expected avx512, avx2 or baseline, got '" + s + "'");
}

const char* dnnl_isa_name(dnnl_cpu_isa_t isa) {
  switch (isa) {
    case dnnl_cpu_isa_sse41:
      return "sse41";
    case dnnl_cpu_isa_avx:
      return "avx";
    case dnnl_cpu_isa_avx2:
      return "avx2";
    case dnnl_cpu_isa_avx2_vnni:
      return "avx2_vnni";
    case dnnl_cpu_isa_avx512_core:
      return "avx512_core";
    case dnnl_cpu_isa_avx512_core_vnni:
      return "avx512_core_vnni";
    case dnnl_cpu_isa_avx512_core_bf16:
      return "avx512_core_bf16";
    case dnnl_cpu_isa_avx512_core_amx:
      return "avx512_core_amx";
    default:
      return "other";
  }
}

}  // namespace

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::kAvx512:
      return "avx512";
    case Isa::kAvx2:
      return "avx2";
    case Isa::kBaseline:
      return "baseline";
  }
  return "?";
}

Isa detected_isa() {
  // libgcc's CPUID reader also checks that the OS saves the wide registers (XGETBV).
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl")) {
    return Isa::kAvx512;
  }
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Isa::kAvx2;
  return Isa::kBaseline;
}

Isa active_isa() {
  static const Isa detected = detected_isa();
  const Isa requested = requested_isa(detected);
  return requested < detected ? requested : detected;
}

std::string describe_kernels() {
  const dnnl_version_t* v = dnnl_version();
  configure_gemm();  // the products' ISA is fixed on first use
  return std::string("nn kernels: ") + isa_name(active_isa()) + " (oneDNN " +
         std::to_string(v->major) + "." + std::to_string(v->minor) + "." +
         std::to_string(v->patch) + " sgemm, " + dnnl_isa_name(dnnl_get_effective_cpu_isa()) + ")";
}

}  // namespace sinav::nn
