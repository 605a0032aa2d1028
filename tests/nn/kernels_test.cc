// The element-wise kernels (src/nn/kernels_*.cc): every instruction-set path this CPU has gives
// the baseline path's bits, and SINAV_NN_ISA names the path or is refused.
#include "nn/kernels.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "nn/isa.h"
#include "nn/nn_fixtures.h"

namespace sinav::nn {
namespace {

using test::random_vector;

// Everything each kernel writes, for one table on fixed inputs.
std::vector<float> run_all(const Kernels& k) {
  Rng rng(9);
  const int batch = 5, H = 19, G = 4 * H;  // odd sizes: the vector loops' tails too
  std::vector<float> out;
  auto keep_all = [&](const std::vector<float>& v) { out.insert(out.end(), v.begin(), v.end()); };
  std::vector<float> g = random_vector(rng, batch * G, 3.0);
  const std::vector<float> c = random_vector(rng, batch * H, 1.0);
  const std::vector<float> h = random_vector(rng, batch * H, 1.0);
  const std::vector<float> keep{1, 0, 1, 1, 0};
  std::vector<float> c_out(batch * H), h_out(batch * H), tanh_c(batch * H);
  k.cell_forward(g.data(), c.data(), h.data(), keep.data(), batch, H, c_out.data(), h_out.data(),
                 tanh_c.data());
  keep_all(g);
  keep_all(c_out);
  keep_all(h_out);
  keep_all(tanh_c);
  const std::vector<float> dh = random_vector(rng, batch * H, 1.0);
  std::vector<float> dc = random_vector(rng, batch * H, 1.0), dg(batch * G);
  k.cell_backward(g.data(), c.data(), tanh_c.data(), keep.data(), batch, H, dh.data(), dc.data(),
                  dg.data());
  keep_all(dc);
  keep_all(dg);
  for (bool use_tanh : {false, true}) {
    std::vector<float> x = random_vector(rng, 101, 4.0);
    k.activate(x.data(), x.size(), use_tanh);
    std::vector<float> d = random_vector(rng, 101, 1.0);
    k.activation_grad(d.data(), x.data(), d.size(), use_tanh);
    keep_all(x);
    keep_all(d);
  }
  std::vector<float> x = random_vector(rng, 7 * 37, 1.0), sums(33, 0.0f);
  const std::vector<float> bias = random_vector(rng, 33, 1.0);
  k.add_rows(x.data(), bias.data(), 7, 33, 37);
  k.add_column_sums(x.data(), 7, 33, 37, sums.data());
  keep_all(x);
  keep_all(sums);
  std::vector<float> grad = random_vector(rng, 1001, 1.0), params = random_vector(rng, 1001, 1.0);
  std::vector<float> m = random_vector(rng, 1001, 0.1), v(1001, 0.01f);
  k.add(grad.data(), params.data(), grad.size());
  k.adam(grad.data(), params.data(), m.data(), v.data(), grad.size(), 0.7f, 3e-4f, 0.05f, 1e-5f);
  keep_all(params);
  keep_all(m);
  keep_all(v);
  out.push_back(static_cast<float>(k.sum_of_squares(grad.data(), grad.size())));
  return out;
}

TEST(NnKernels, EveryPathGivesTheBaselineBits) {
  const std::vector<float> baseline = run_all(baseline_kernels());
  const Isa widest = detected_isa();
  if (widest >= Isa::kAvx2) {
    EXPECT_EQ(run_all(avx2_kernels()), baseline);
  }
  if (widest >= Isa::kAvx512) {
    EXPECT_EQ(run_all(avx512_kernels()), baseline);
  }
  if (widest == Isa::kBaseline) GTEST_SKIP() << "this CPU has the baseline path only";
}

TEST(NnKernels, TheActivePathIsTheOneAskedFor) {
  const char* asked = std::getenv("SINAV_NN_ISA");
  const std::string line = describe_kernels();
  std::printf("%s\n", line.c_str());
  EXPECT_NE(line.find(isa_name(active_isa())), std::string::npos);
  Isa expected = detected_isa();
  for (Isa isa : {Isa::kBaseline, Isa::kAvx2}) {  // a wider path than the CPU's is capped
    if (asked != nullptr && isa_name(isa) == std::string(asked) && isa < expected) expected = isa;
  }
  EXPECT_EQ(active_isa(), expected);
  EXPECT_EQ(&kernels(), expected == Isa::kAvx512 ? &avx512_kernels()
                        : expected == Isa::kAvx2 ? &avx2_kernels()
                                                 : &baseline_kernels());
  // oneDNN's products run capped at the same path.
  const char* dnnl = expected == Isa::kAvx512 ? "sgemm, avx512"
                     : expected == Isa::kAvx2 ? "sgemm, avx2)"
                                              : "sgemm, sse41)";
  EXPECT_NE(line.find(dnnl), std::string::npos) << line;
}

TEST(NnKernels, AnUnknownPathIsRefusedByName) {
  const char* before = std::getenv("SINAV_NN_ISA");
  const std::string saved = before != nullptr ? before : "";
  setenv("SINAV_NN_ISA", "avx9000", 1);
  try {
    active_isa();
    ADD_FAILURE() << "SINAV_NN_ISA=avx9000 was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("SINAV_NN_ISA"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("avx9000"), std::string::npos) << e.what();
  }
  if (before != nullptr) {
    setenv("SINAV_NN_ISA", saved.c_str(), 1);
  } else {
    unsetenv("SINAV_NN_ISA");
  }
}

}  // namespace
}  // namespace sinav::nn
