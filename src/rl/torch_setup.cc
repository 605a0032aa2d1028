#include "sinav/rl/torch_setup.h"

#include <dlfcn.h>
#include <torch/torch.h>

#include <fstream>
#include <mutex>

#include "nn/isa.h"

namespace sinav::rl {

void configure_torch_threads(int torch_threads) {
  static std::once_flag interop_once;
  std::call_once(interop_once, [] {
    try {
      at::set_num_interop_threads(1);  // may only be called once, before any inter-op work
    } catch (const std::exception&) {
    }
  });
  torch::set_num_threads(torch_threads < 1 ? 1 : torch_threads);
  // OpenBLAS, when libtorch uses it, keeps its own thread pool.
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
    f(1);
  }
}

std::string BlasInfo::describe() const {
  std::string s = kernels.empty() ? "" : kernels + "; ";
  if (library.empty()) return s + "BLAS: no separate BLAS library mapped (libtorch's own kernels)";
  s += "libtorch's BLAS: " + library;
  if (openblas) s += " (OpenBLAS)";
  if (reference) s += " (REFERENCE BLAS)";
  return s;
}

BlasInfo detect_blas() {
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor a = torch::ones({64, 64});
    (void)torch::mm(a, a).sum().item<float>();
  }
  BlasInfo info;
  info.kernels = nn::describe_kernels();
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const size_t slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    const size_t base = path.rfind('/');
    const std::string name = path.substr(base + 1);
    const bool is_openblas = path.find("openblas") != std::string::npos;
    const bool is_blas = is_openblas || name.rfind("libblas", 0) == 0 ||
                         name.rfind("libmkl_rt", 0) == 0 || name.rfind("libblis", 0) == 0;
    if (!is_blas) continue;
    info.library = path;
    info.openblas = is_openblas;
    info.reference = !is_openblas && path.find("/blas/libblas") != std::string::npos;
    if (is_openblas || info.reference) break;
  }
  return info;
}

}  // namespace sinav::rl
