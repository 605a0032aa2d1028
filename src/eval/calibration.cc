#include "sinav/eval/calibration.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sinav/base/rng.h"
#include "sinav/eval/evaluate.h"
#include "sinav/io/config_yaml.h"
#include "sinav/sim/robot.h"

#include <cmath>

namespace sinav {
namespace {

EnvConfig world_env(const CalibrationWorld& world, const std::string& scenario, bool circle) {
  std::vector<std::string> overrides{"scenario.name=" + scenario};
  overrides.insert(overrides.end(), world.set.begin(), world.set.end());
  if (circle) overrides.insert(overrides.end(), world.circle_set.begin(), world.circle_set.end());
  try {
    return parse_experiment_config("", "calibration world '" + world.name + "'", overrides).env;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("calibration world '" + world.name + "' on " + scenario + ": " +
                                e.what());
  }
}

ScenarioMetrics with_robot(const EnvConfig& env, BaselinePolicy robot, const CalibrationPlan& plan) {
  EvalOptions options;
  options.episodes = plan.episodes;
  options.seed = plan.seed;
  const RobotPolicy policy = baseline_robot_policy(robot);
  return evaluate(eval_env_config(env.scenario, policy), policy, options).summary;
}

ScenarioMetrics humans_only(const EnvConfig& env, const CalibrationPlan& plan) {
  std::vector<EpisodeMetrics> episodes;
  for (int e = 0; e < plan.episodes; ++e) {
    episodes.push_back(run_humans_only_episode(env, mix_seed(plan.seed, static_cast<uint64_t>(e))));
  }
  return aggregate(env.scenario.name, "none", episodes);
}

// One behaviour's episodes under one reward model (robot actions straight from the behaviour; the
// random one is the untrained policy's: the mean 0 plus N(0, e^-1) noise, as log_std_init -1).
RewardProbe probe(EnvConfig env, const std::string& behaviour, RewardModel model,
                  const CalibrationPlan& plan) {
  env.reward_model = model;
  env.observation.history = 0;
  RewardProbe p;
  p.behaviour = behaviour;
  p.reward_model = reward_model_name(model);
  Env e(env);
  std::vector<float> obs(e.obs_size()), mask(e.max_humans());
  AgentScratch scratch;
  for (int k = 0; k < plan.episodes; ++k) {
    const uint64_t seed = mix_seed(plan.seed, static_cast<uint64_t>(k));
    e.reset(seed, obs.data(), mask.data());
    Rng noise(mix_seed(seed, 0xB0B));
    double discount = 1.0;
    while (!e.done()) {
      float a[2] = {-1.0f, 0.0f};  // stand
      if (behaviour == "random") {
        a[0] = static_cast<float>(std::exp(-1.0) * noise.normal());
        a[1] = static_cast<float>(std::exp(-1.0) * noise.normal());
      } else if (behaviour == "straight") {
        const Vec2 v = action_toward(
            e.scene(), e.world(),
            baseline_desired_velocity(BaselinePolicy::kStraight, e.scene(), e.world(), scratch));
        a[0] = static_cast<float>(v.x);
        a[1] = static_cast<float>(v.y);
      }
      const StepResult r = e.step(a, obs.data(), mask.data());
      const RewardTerms& t = e.info().reward;
      p.discounted += discount * r.reward;
      discount *= 0.99;
      p.social += t.social;
      p.velocity += t.velocity;
      p.proxemic += t.proxemic;
      p.navigation += t.terminal + t.progress;
    }
    p.ep_return += e.info().episode.ep_return;
    p.success += e.info().end == EpisodeEnd::kSuccess;
    p.collision += e.info().end == EpisodeEnd::kCollision;
  }
  const double n = plan.episodes;
  for (double* v : {&p.ep_return, &p.discounted, &p.social, &p.velocity, &p.proxemic,
                    &p.navigation, &p.success, &p.collision}) {
    *v /= n;
  }
  return p;
}

std::string pm(const MeanStd& m, const char* format = "%.2f ± %.2f") {
  return mean_pm_std(m, format, "–");
}

std::string num(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

double percent(int count, int episodes) { return episodes > 0 ? 100.0 * count / episodes : 0.0; }

// Violations per 100 episodes (Table II counts them over 100 episodes).
std::string per100(long long count, int episodes) {
  return num(episodes > 0 ? 100.0 * static_cast<double>(count) / episodes : 0.0, "%.0f");
}

std::string robot_cells(const ScenarioMetrics& m) {
  return num(percent(m.success, m.episodes), "%.0f") + " | " +
         num(percent(m.collisions, m.episodes), "%.0f") + " | " +
         per100(m.proxemic_violations, m.episodes) + " | " + pm(m.human_return);
}

std::string passing_cells(const ScenarioMetrics& m) {
  return per100(m.proxemic_violations, m.episodes) + " | " +
         pm(m.closest_approach, "%.2f") + " | " + pm(m.human_return, "%.2f");
}

}  // namespace

std::vector<CalibrationResult> run_calibration(
    const CalibrationPlan& plan, const std::function<void(const std::string&)>& progress) {
  std::vector<CalibrationResult> results;
  for (const CalibrationWorld& world : plan.worlds) {
    if (progress) progress(world.name);
    CalibrationResult r;
    r.world = world;
    const EnvConfig circle = world_env(world, "circle_crossing", true);
    r.humans = scenario_num_humans(circle.scenario);
    r.crowd = humans_only(circle, plan);
    r.straight = with_robot(circle, BaselinePolicy::kStraight, plan);
    r.orca = with_robot(circle, BaselinePolicy::kOrca, plan);
    const EnvConfig prox = world_env(world, "passing_prox", false);
    r.prox_straight = with_robot(prox, BaselinePolicy::kStraight, plan);
    r.prox_orca = with_robot(prox, BaselinePolicy::kOrca, plan);
    const EnvConfig noprox = world_env(world, "passing_noprox", false);
    r.noprox_straight = with_robot(noprox, BaselinePolicy::kStraight, plan);
    r.noprox_orca = with_robot(noprox, BaselinePolicy::kOrca, plan);
    for (RewardModel model : {RewardModel::kSociallyIntegrated, RewardModel::kSociallyAware}) {
      for (const char* behaviour : {"stand", "random", "straight"}) {
        r.probes.push_back(probe(circle, behaviour, model, plan));
      }
    }
    results.push_back(std::move(r));
  }
  return results;
}

std::string calibration_markdown(const CalibrationPlan& plan,
                                 const std::vector<CalibrationResult>& results) {
  std::ostringstream o;
  o << "Episodes per scenario and robot: " << plan.episodes << " (seed " << plan.seed
    << "). Circle crossing: the training mix of HO and HE crowds. Paper (Table II): "
       "human time ratio 1.10 ± 0.13, distance ratio 1.03 ± 0.04.\n\n";
  o << "| world | overrides | what it is |\n|---|---|---|\n";
  for (const CalibrationResult& r : results) {
    std::string overrides;
    for (const std::string& s : r.world.set) overrides += (overrides.empty() ? "" : " ") + s;
    for (const std::string& s : r.world.circle_set) {
      overrides += (overrides.empty() ? "" : " ") + s + " (circle)";
    }
    o << "| " << r.world.name << " | `" << (overrides.empty() ? "(defaults)" : overrides)
      << "` | " << r.world.about << " |\n";
  }

  o << "\n**The crowd alone** (the robot removed) and with each robot, circle crossing: humans' "
       "time and distance ratios (mean ± std over the humans that arrived), arrivals, "
       "human–human violations per episode.\n\n";
  o << "| world | time ratio, alone | distance ratio, alone | arrived | h-h violations / ep "
       "| time ratio, straight | time ratio, orca |\n|---|---|---|---|---|---|---|\n";
  for (const CalibrationResult& r : results) {
    const ScenarioMetrics& c = r.crowd;
    const int humans = c.distance_ratio_human.count;
    const double possible = static_cast<double>(c.episodes) * r.humans;
    o << "| " << r.world.name << " | " << pm(c.time_ratio_human) << " | "
      << pm(c.distance_ratio_human) << " | " << num(100.0 * humans / possible, "%.1f %%")
      << " | " << num(static_cast<double>(c.human_human_violations) / c.episodes, "%.1f") << " | "
      << pm(r.straight.time_ratio_human) << " | " << pm(r.orca.time_ratio_human) << " |\n";
  }

  o << "\n**Robots that ignore personal space**, circle crossing: success %, collision %, "
       "proxemic violations per 100 episodes, human return (mean ± std over episodes).\n\n";
  o << "| world | straight: success | col | viol | human return | orca: success | col | viol "
       "| human return |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const CalibrationResult& r : results) {
    o << "| " << r.world.name << " | " << robot_cells(r.straight) << " | " << robot_cells(r.orca)
      << " |\n";
  }

  o << "\n**Passing** (deterministic layout): violations per 100 episodes, closest robot–human "
       "surface distance (m), human return.\n\n";
  o << "| world | prox, straight: viol | closest | return | prox, orca: viol | closest | return "
       "| noprox, straight: closest | noprox, orca: closest |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const CalibrationResult& r : results) {
    o << "| " << r.world.name << " | " << passing_cells(r.prox_straight) << " | "
      << passing_cells(r.prox_orca) << " | " << pm(r.noprox_straight.closest_approach, "%.2f")
      << " | " << pm(r.noprox_orca.closest_approach, "%.2f") << " |\n";
  }
  o << "\n**What a learner sees first**, circle crossing: the return of a robot that stands, "
       "moves like the untrained policy (random) or drives straight to its goal, under the "
       "socially integrated (SI) and socially aware (SA) rewards — undiscounted (discounted with "
       "gamma 0.99 from the first step) | the sum of R_SA (SI) or of the velocity / proxemic terms "
       "(SA) | success %, collision %.\n\n";
  o << "| world | reward | stand: return | terms | succ, col | random: return | terms | succ, col "
       "| straight: return | terms | succ, col |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CalibrationResult& r : results) {
    for (const char* model : {"socially_integrated", "socially_aware"}) {
      const bool si = std::string(model) == "socially_integrated";
      o << "| " << r.world.name << " | " << (si ? "SI" : "SA");
      for (const RewardProbe& p : r.probes) {
        if (p.reward_model != model) continue;
        o << " | " << num(p.ep_return, "%.2f") << " (" << num(p.discounted, "%.2f") << ") | "
          << (si ? num(p.social, "%.2f")
                 : num(p.velocity, "%.2f") + " / " + num(p.proxemic, "%.2f"))
          << " | "
          << num(100.0 * p.success, "%.0f") << ", " << num(100.0 * p.collision, "%.0f");
      }
      o << " |\n";
    }
  }
  return o.str();
}

}  // namespace sinav
