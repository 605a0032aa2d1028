#include "sinav/eval/adaptation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sinav/base/rng.h"

namespace sinav {
namespace {

// The robot's distance from the line through its start and goal.
double distance_from_line(Vec2 p, Vec2 start, Vec2 goal) {
  const Vec2 d = goal - start;
  const double length = norm(d);
  if (length <= 0.0) return norm(p - start);
  return std::fabs(d.x * (p.y - start.y) - d.y * (p.x - start.x)) / length;
}

std::string short_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// The family's scenario with its two humans' personal spaces set to a and b.
ScenarioSpec with_spaces(const AdaptationFamily& family, double a, double b) {
  ScenarioSpec spec = family.scenario;
  spec.name = family.name + " r_prox " + short_number(a) + "/" + short_number(b);
  if (auto* p = std::get_if<Passing>(&spec.kind)) {
    p->r_prox = a;
    p->r_prox_second = b;
  } else if (auto* f = std::get_if<FileScenario>(&spec.kind); f != nullptr && f->agents.size() >= 3) {
    f->agents[1].r_prox = a;
    f->agents[2].r_prox = b;
  } else {
    throw std::invalid_argument("adaptation family " + family.name +
                                ": a swept family needs a passing scene or a scene file with two "
                                "humans");
  }
  return spec;
}

double clearance_of(ClearanceMeasure m, const HumanClearance& h) {
  switch (m) {
    case ClearanceMeasure::kClosest: return h.closest;
    case ClearanceMeasure::kDeviation: return h.deviation;
    case ClearanceMeasure::kFromStart: return h.from_start;
  }
  return h.closest;
}

size_t nearest_grid_index(const std::vector<double>& grid, double r) {
  size_t best = 0;
  for (size_t k = 1; k < grid.size(); ++k) {
    if (std::fabs(grid[k] - r) < std::fabs(grid[best] - r)) best = k;
  }
  return best;
}

}  // namespace

const NameTable<ClearanceMeasure>& clearance_measure_names() {
  static const NameTable<ClearanceMeasure> names("clearance measure",
                                                 {"closest", "deviation", "from_start"});
  return names;
}

std::vector<HumanClearance> human_clearances(const EpisodeRecord& record) {
  const Scene& scene = record.scene;
  const AgentParams& robot = scene.agents[0];
  std::vector<HumanClearance> out(scene.num_humans());
  for (int i = 1; i < scene.num_agents(); ++i) {
    HumanClearance& h = out[i - 1];
    h.r_prox = scene.agents[i].r_prox;
    h.closest = h.from_start = std::numeric_limits<double>::infinity();
    const double radii = robot.radius + scene.agents[i].radius;
    for (const RecordedStep& s : record.steps) {
      if (!s.robot_active) break;
      if (!agent_present(scene, s.world.step, i)) continue;
      const double d = surface_distance(scene, s.world, 0, i);
      if (d < h.closest) {
        h.closest = d;
        h.deviation = distance_from_line(s.world.pos[0], robot.start, robot.goal);
      }
      h.from_start =
          std::min(h.from_start, norm(s.world.pos[0] - scene.agents[i].start) - radii);
      h.entries += static_cast<int>(
          std::count(s.robot_entries.begin(), s.robot_entries.end(), i));
    }
  }
  return out;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  LineFit f;
  f.n = static_cast<int>(x.size());
  if (f.n == 0) return f;
  double mx = 0.0, my = 0.0;
  for (int k = 0; k < f.n; ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= f.n;
  my /= f.n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int k = 0; k < f.n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  f.intercept = my;
  // Rounding leaves a spread of ~1e-30 in a constant column: below this there is none.
  constexpr double kNoSpread = 1e-18;
  if (sxx <= kNoSpread * f.n || syy <= kNoSpread * f.n) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r2 = sxy * sxy / (sxx * syy);
  return f;
}

std::vector<AdaptationFamily> adaptation_families(
    const std::function<ScenarioSpec(const std::string& name)>& in_world) {
  std::vector<AdaptationFamily> families(3);
  families[0] = {"passing", in_world("passing_prox"), ClearanceMeasure::kDeviation,
                 PassedHumans::kAll, true};
  families[1] = {"standing", in_world("standing_prox"), ClearanceMeasure::kFromStart,
                 PassedHumans::kNearest, true};
  families[2] = {"circle_he", in_world("circle_crossing_he"), ClearanceMeasure::kClosest,
                 PassedHumans::kWithin, false};
  return families;
}

void add_adaptation_episode(const AdaptationFamily& family, const EpisodeRecord& record,
                            const AdaptationOptions& options, AdaptationFamilyResult* result) {
  ++result->episodes;
  if (record.end == EpisodeEnd::kCollision) ++result->collisions;
  const std::vector<HumanClearance> humans = human_clearances(record);
  if (humans.empty()) return;
  std::vector<const HumanClearance*> passed;
  switch (family.passed) {
    case PassedHumans::kAll:
      for (const HumanClearance& h : humans) passed.push_back(&h);
      break;
    case PassedHumans::kNearest:
      passed.push_back(&*std::min_element(
          humans.begin(), humans.end(),
          [](const HumanClearance& a, const HumanClearance& b) { return a.closest < b.closest; }));
      break;
    case PassedHumans::kWithin:
      for (const HumanClearance& h : humans) {
        if (h.closest < options.near) passed.push_back(&h);
      }
      break;
  }
  for (const HumanClearance* h : passed) {
    if (!std::isfinite(h->closest)) continue;  // never present while the robot was active
    result->samples.push_back({h->r_prox, clearance_of(family.measure, *h), h->entries});
  }
}

void finish_adaptation_family(const AdaptationOptions& options, AdaptationFamilyResult* result) {
  result->bins.clear();
  for (double r : options.grid) result->bins.push_back({r, 0, 0.0, 0});
  std::vector<double> x, y;
  for (const AdaptationSample& s : result->samples) {
    x.push_back(s.r_prox);
    y.push_back(s.clearance);
    AdaptationBin& bin = result->bins[nearest_grid_index(options.grid, s.r_prox)];
    bin.clearance += s.clearance;
    ++bin.humans;
    bin.entries += s.entries;
  }
  for (AdaptationBin& bin : result->bins) {
    if (bin.humans > 0) bin.clearance /= bin.humans;
  }
  result->fit = fit_line(x, y);
}

AdaptationResult evaluate_adaptation(const std::vector<AdaptationFamily>& families,
                                     const RobotPolicy& policy, const AdaptationOptions& options) {
  if (options.grid.empty()) throw std::invalid_argument("adaptation: the r_prox grid is empty");
  AdaptationResult result;
  result.policy = policy.name;
  auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  for (const AdaptationFamily& family : families) {
    AdaptationFamilyResult fr;
    fr.name = family.name;
    fr.measure = family.measure;
    EpisodeRecord record;
    const int n = static_cast<int>(options.grid.size());
    const int total = family.sweep ? n * n : options.episodes;
    for (int e = 0; e < total && !stopped(); ++e) {
      if (family.sweep) {  // every pair (a, b) of the grid, a the first human's
        const EnvConfig cfg = eval_env_config(
            with_spaces(family, options.grid[e / n], options.grid[e % n]), policy);
        run_eval_episode(cfg, policy, options.seed, &record);
      } else {
        run_eval_episode(eval_env_config(family.scenario, policy), policy,
                         mix_seed(options.seed, static_cast<uint64_t>(e)), &record);
      }
      add_adaptation_episode(family, record, options, &fr);
      if (options.on_episode) options.on_episode(family.name, e + 1, total);
    }
    finish_adaptation_family(options, &fr);
    result.families.push_back(std::move(fr));
    if (stopped()) {
      result.interrupted = true;
      break;
    }
  }
  return result;
}

}  // namespace sinav
