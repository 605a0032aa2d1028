// Loading a model for inference (src/rl/policy_file.cc): a model trained on another layout or
// kinematics is refused naming each difference; a missing, corrupt or foreign file is a clear
// error naming it.
#include "sinav/rl/policy_file.h"

#include <gtest/gtest.h>
#include <torch/script.h>

#include <fstream>
#include <memory>
#include <string>

#include "rl/policy_fixtures.h"

namespace sinav::rl {
namespace {

using test::make_model;
using test::temp_path;

TEST(TorchScript, RunnerRejectsOtherLayouts) {
  ActorCritic model = make_model();
  const std::string path = temp_path("policy_layout.pt");
  export_torchscript(model, PolicyModelInfo{}, path);
  std::unique_ptr<PolicyRunner> runner = load_policy_runner(path);
  ObservationConfig ok;
  EXPECT_NO_THROW(runner->check_compatible(ok, Kinematics::kUnicycle));
  ObservationConfig k0;
  k0.history = 0;
  try {
    runner->check_compatible(k0, Kinematics::kHolonomic);
    FAIL() << "expected a layout error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("history k: expected 15, got 0"), std::string::npos) << what;
    EXPECT_NE(what.find("row size: expected 88, got 13"), std::string::npos) << what;
    EXPECT_NE(what.find("kinematics: expected unicycle, got holonomic"), std::string::npos) << what;
  }
}

TEST(TorchScript, MissingOrCorruptModelIsAClearError) {
  const std::string missing = temp_path("does_not_exist.pt");
  try {
    load_policy_runner(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string corrupt = temp_path("corrupt.pt");
  std::ofstream(corrupt) << "this is not a model";
  try {
    load_policy_runner(corrupt);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(corrupt), std::string::npos) << e.what();
  }
  // A TorchScript file that is not a sinav policy.
  torch::jit::Module other("Other");
  other.define("def forward(self, x: Tensor) -> Tensor:\n    return x\n");
  const std::string foreign = temp_path("foreign.pt");
  other.save(foreign);
  try {
    load_policy_runner(foreign);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a sinav policy"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinav::rl
