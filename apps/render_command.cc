// `sinav render`: draw one episode (PNG/SVG/PDF figure, or an HTML replay page).
#include <algorithm>
#include <iostream>
#include <memory>

#include "commands.h"
#include "policy_arg.h"
#include "sinav/base/files.h"
#include "sinav/base/rng.h"
#include "sinav/eval/evaluate.h"
#include "sinav/viz/figure.h"
#include "sinav/viz/image.h"
#include "sinav/viz/replay_html.h"
#include "world_args.h"

namespace sinav::cli {
namespace {

struct RenderArgs {
  PolicyArgs policy;
  WorldArgs world{"passing_prox"};
  int episode = 0;
  std::string out;
  int frame = -1;  // >= 0: one replay frame (the HTML replay's view at that step) as a PNG
};

bool has_extension(const std::string& path, const std::string& ext) {
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

int run_render(const RenderArgs& args) {
  if (!(has_extension(args.out, ".png") || has_extension(args.out, ".svg") ||
        has_extension(args.out, ".pdf") || has_extension(args.out, ".html"))) {
    throw UsageError("--out must end in .png, .svg, .pdf or .html (got '" + args.out + "')");
  }
  const ScenarioSpec spec = scenario_arg(args.world.scenario, args.world);
  check_planners_apply("--policy", args.policy.policy, args.policy.shield, spec);
  const RobotPolicy policy = load_robot_policy(args.policy);
  const OutputFileLock lock(args.out);  // one writer per output file
  const EnvConfig cfg = eval_env_config(spec, policy);
  // The same episode `sinav eval --seed S` evaluates as its episode number `--episode`.
  EpisodeRecord rec;
  const EpisodeMetrics m = run_eval_episode(
      cfg, policy, mix_seed(args.world.seed, static_cast<uint64_t>(args.episode)), &rec);
  if (args.frame >= 0) {
    if (!has_extension(args.out, ".png")) throw UsageError("--frame draws a .png");
    const int step = std::min<int>(args.frame, static_cast<int>(rec.steps.size()) - 1);
    write_png({900, 560, render_rgb(rec, step, 900, 560)}, args.out);
  } else if (has_extension(args.out, ".html")) {
    write_replay_html(rec, args.out);
  } else {
    RenderOptions opt;
    opt.title = spec.name + " — " + policy.name;
    render_episode(rec, args.out, opt);
  }
  std::cout << args.out << ": " << spec.name << ", " << policy.name << ", "
            << episode_end_name(m.end) << " after " << m.steps << " steps, "
            << m.proxemic_violations << " proxemic violations\n";
  return 0;
}

}  // namespace

void add_render(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Draw one episode as a figure or an HTML replay");
  add_policy_options(sub, &args->policy);
  add_world_options(sub, &args->world, "scenario name or FILE.yaml (docs/scenarios.md)");
  sub->add_option("--episode", args->episode, "which episode of that seed's sequence (as for eval)")
      ->check(CLI::Range(0, kMaxEpisodes - 1))
      ->capture_default_str();
  add_path_option(sub, "--out", &args->out, "FILE.png, .svg, .pdf or .html")->required();
  sub->add_option("--frame", args->frame,
                  "draw the replay's frame at this step (the last one if the episode is shorter) "
                  "as a PNG, instead of the whole-episode figure")
      ->check(CLI::Range(0, 1000000));
  register_command(sub, [args] { return run_render(*args); });
}

}  // namespace sinav::cli
