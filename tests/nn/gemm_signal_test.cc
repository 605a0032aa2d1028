// Products under a storm of signals. oneDNN 2.6's JIT sgemm kernels point rsp into a heap buffer
// while they run (oneDNN issue 4845, fixed in 3.x), so a signal handled on that thread then writes
// its frame into the heap: a Ctrl-C or `kill` during training corrupted memory. nn::gemm holds
// the asynchronous signals for the length of a product; here the paper network's minibatch
// gradient runs while another thread signals the computing one as fast as it can.
#include <gtest/gtest.h>
#include <pthread.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <numeric>
#include <thread>
#include <vector>

#include "nn/actor_critic.h"
#include "nn/nn_fixtures.h"
#include "nn/ppo_update.h"
#include "sinav/base/rng.h"
#include "sinav/base/thread_pool.h"

namespace sinav::nn {
namespace {

using test::random_vector;

std::atomic<int> g_handled{0};
extern "C" void count_signal(int) { g_handled.fetch_add(1, std::memory_order_relaxed); }

TEST(GemmSignals, AProductInterruptedBySignalsGivesTheSameBits) {
  const ActorCritic net{NetShape{}};  // the paper's network
  const NetShape& shape = net.shape();
  const std::vector<float> params = net.initial_params(1, -1.0);
  const int n = 64;  // a minibatch
  Rng rng(4);
  const std::vector<float> obs = random_vector(rng, size_t{n} * shape.rows * shape.row_size, 2.0);
  const std::vector<float> mask(size_t{n} * shape.rows, 1.0f);
  const std::vector<float> actions = random_vector(rng, 2 * n, 0.5);
  const std::vector<float> logp = random_vector(rng, n, 0.3);
  const std::vector<float> adv = random_vector(rng, n, 1.0);
  const std::vector<float> ret = random_vector(rng, n, 1.0);
  const std::vector<float> values(n, 0.0f);
  const RolloutView view{n,           shape.rows,     shape.row_size, obs.data(),
                         mask.data(), actions.data(), logp.data(),    adv.data(),
                         ret.data(),  values.data()};
  std::vector<int64_t> index(n);
  std::iota(index.begin(), index.end(), 0);
  ThreadPool pool(1);
  PpoUpdate update(net, PpoConfig{}, &pool);
  auto gradient = [&] {
    std::vector<float> grad(net.num_params());
    update.minibatch_gradient(view, index.data(), n, params.data(), grad.data());
    return grad;
  };
  // The rollout's inference too (16 and 4 envs): other shapes, other kernels.
  Workspace ws;
  auto inference = [&](int batch) {
    net.forward(params.data(), obs.data(), mask.data(), batch, &ws);
    return std::vector<float>(ws.mean.begin(), ws.mean.begin() + 2 * batch);
  };
  const std::vector<float> quiet = gradient(), quiet16 = inference(16), quiet4 = inference(4);

  struct sigaction action {
  }, before{};
  action.sa_handler = count_signal;
  sigemptyset(&action.sa_mask);
  ASSERT_EQ(sigaction(SIGUSR1, &action, &before), 0);
  g_handled = 0;
  std::atomic<bool> done{false};
  const pthread_t target = pthread_self();
  std::thread storm([&] {
    while (!done.load()) {
      pthread_kill(target, SIGUSR1);
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
  });
  int differing = 0;
  for (int i = 0; i < 300; ++i) {
    const std::vector<float> grad = gradient();
    if (std::memcmp(grad.data(), quiet.data(), grad.size() * sizeof(float)) != 0) ++differing;
    for (int k = 0; k < 4; ++k) {
      if (inference(16) != quiet16 || inference(4) != quiet4) ++differing;
    }
  }
  done = true;
  storm.join();
  sigaction(SIGUSR1, &before, nullptr);
  EXPECT_EQ(differing, 0)
      << "of 300 rounds (a gradient, 8 forwards) computed while signals arrived";
  EXPECT_GT(g_handled.load(), 300) << "the storm must reach the thread between products";
}

}  // namespace
}  // namespace sinav::nn
