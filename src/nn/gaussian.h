// The diagonal Gaussian of the paper's policy head (state-independent log std, SB3's
// DiagGaussianDistribution): log N(a; mean, diag(exp(log_std))^2) =
// sum_k (-z_k^2 / 2 - log_std_k - log sqrt(2 pi)), z = (a - mean) / std.
// Three places evaluate it: the rollout's sampling (rl/trainer.cc), the fused PPO update
// (ppo_update.cc) and the torch reference (rl/policy.cc). They share this constant; the first two
// keep their own summation order, because changing either changes the last bits of every training
// run (and so the runs on record in docs/results.md).
#pragma once

namespace sinav::nn {

constexpr double kLogSqrt2Pi = 0.91893853320467274178;  // log(sqrt(2 pi))

}  // namespace sinav::nn
