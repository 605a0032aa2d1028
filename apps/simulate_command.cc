// `sinav simulate`: run episodes of a scenario with a robot policy that needs no learning.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "policy_arg.h"
#include "sinav/base/files.h"
#include "sinav/base/rng.h"
#include "sinav/env/episode.h"
#include "sinav/env/scenario.h"
#include "sinav/io/trajectory_csv.h"
#include "world_args.h"

namespace sinav::cli {
namespace {

struct SimulateArgs {
  WorldArgs world{"circle_crossing_ho"};
  std::string robot = "orca";
  int episodes = 10;
  bool json = false;
  std::string trajectories;
};

int run_simulate(const SimulateArgs& args) {
  BaselinePolicy policy;
  try {
    policy = baseline_policy_names().parse(args.robot);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const ScenarioSpec spec = scenario_arg(args.world.scenario, args.world);
  check_planners_apply("--robot", args.robot, false, spec);

  std::unique_ptr<OutputFileLock> lock;  // one writer per output file
  std::unique_ptr<TrajectoryWriter> traj;
  if (!args.trajectories.empty()) {
    lock = std::make_unique<OutputFileLock>(args.trajectories);
    traj = std::make_unique<TrajectoryWriter>(args.trajectories);
  }

  SimWorkspace ws;
  int success = 0, collisions = 0, timeouts = 0;
  long long violations = 0, entries = 0, hh_collisions = 0, hh_violations = 0;
  double success_time_sum = 0.0;
  for (int e = 0; e < args.episodes; ++e) {
    const Scene scene = make_scene(spec, mix_seed(args.world.seed, static_cast<uint64_t>(e)));
    StepObserver observer;
    if (traj) observer = [&](const World& w, const StepEvents*) { traj->write(scene, w, e); };
    const EpisodeLedger s = run_baseline_episode(scene, policy, ws, observer);
    success += s.end == EpisodeEnd::kSuccess;
    collisions += s.end == EpisodeEnd::kCollision;
    timeouts += s.end == EpisodeEnd::kTimeout;
    if (s.end == EpisodeEnd::kSuccess) success_time_sum += s.robot_time;
    violations += s.proxemic_violations;
    entries += s.proxemic_entries;
    hh_collisions += s.human_human_collisions;
    hh_violations += s.human_human_violations;
  }
  if (traj) traj->close();
  const double time_mean = success > 0 ? success_time_sum / success : 0.0;

  if (args.json) {
    nlohmann::json j = {{"scenario", args.world.scenario},
                        {"robot", args.robot},
                        {"episodes", args.episodes},
                        {"seed", args.world.seed},
                        {"humans", scenario_num_humans(spec)},
                        {"success", success},
                        {"collisions", collisions},
                        {"timeouts", timeouts},
                        {"proxemic_violations", violations},
                        {"proxemic_entries", entries},
                        {"human_human_collisions", hh_collisions},
                        {"human_human_violations", hh_violations},
                        {"robot_time_mean", time_mean}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("scenario %s, robot %s, %d episodes, seed %llu, %d humans\n",
                args.world.scenario.c_str(), args.robot.c_str(), args.episodes,
                static_cast<unsigned long long>(args.world.seed), scenario_num_humans(spec));
    std::printf("  success              %d\n", success);
    std::printf("  collisions           %d\n", collisions);
    std::printf("  timeouts             %d\n", timeouts);
    std::printf("  proxemic violations  %lld  (robot into a human's personal space, step x human)\n",
                violations);
    std::printf("  proxemic entries     %lld  (the same, each intrusion counted once)\n", entries);
    std::printf("  human-human          %lld collisions, %lld violations (step x pair)\n",
                hh_collisions, hh_violations);
    std::printf("  robot time (success) %.2f s mean\n", time_mean);
  }
  return 0;
}

}  // namespace

void add_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Run episodes with a non-learning robot policy");
  add_world_options(sub, &args->world,
                    "a built-in or recorded scene, a mixture, or FILE.yaml (docs/scenarios.md)");
  sub->add_option("--robot", args->robot,
                  "orca, straight, still, predictive, or (holonomic, among replayed people) "
                  "oracle, oracle_seen")
      ->capture_default_str();
  add_episodes_option(sub, &args->episodes, "number of episodes")->capture_default_str();
  sub->add_flag("--json", args->json, "print one JSON object");
  add_path_option(sub, "--trajectories", &args->trajectories,
                  "write step,episode,agent,x,y,vx,vy,r_prox to this CSV");
  register_command(sub, [args] { return run_simulate(*args); });
}

}  // namespace sinav::cli
