#include "sinav/sim/oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace sinav {
namespace {

// Where person i is (or is predicted to be) at a step and the clearance to keep from it beyond
// touching; false: nobody to avoid.
using PersonAt = std::function<bool(int i, int64_t step, Vec2* at, double* clearance)>;

// One bit per cell: rows along the start-goal line (u), one row per offset across it (w).
struct Grid {
  int width = 0, height = 0, words = 0;  // cells along u, rows along w, uint64 per row
  int start_u = 0, start_w = 0;          // the start's cell
  Vec2 origin, along, across;            // the start, unit vectors of u and w

  Vec2 position(int u, int w) const {
    return origin + along * (static_cast<double>(u - start_u) * kOracleCell) +
           across * (static_cast<double>(w - start_w) * kOracleCell);
  }
  size_t index(int u, int w) const {
    return static_cast<size_t>(w) * static_cast<size_t>(words) + static_cast<size_t>(u / 64);
  }
};

using Layer = std::vector<uint64_t>;

bool test(const Grid& g, const Layer& l, int u, int w) {
  return (l[g.index(u, w)] >> (u % 64)) & 1u;
}

// Calls f(u, w) for every cell set in the layer, skipping empty words.
template <class F>
void for_each_cell(const Grid& g, const Layer& l, F f) {
  for (int w = 0; w < g.height; ++w) {
    for (int k = 0; k < g.words; ++k) {
      for (uint64_t bits = l[g.index(64 * k, w)]; bits != 0; bits &= bits - 1) {
        f(64 * k + __builtin_ctzll(bits), w);
      }
    }
  }
}

// dst |= src shifted by du cells along u (|du| < 64), row by row.
void or_shifted_row(const uint64_t* src, uint64_t* dst, int words, int du) {
  for (int k = 0; k < words; ++k) {
    uint64_t v = 0;
    if (du > 0) {
      v = src[k] << du;
      if (k > 0) v |= src[k - 1] >> (64 - du);
    } else if (du < 0) {
      v = src[k] >> -du;
      if (k + 1 < words) v |= src[k + 1] << (64 + du);
    } else {
      v = src[k];
    }
    dst[k] |= v;
  }
}

// Clears cells u0..u1 of a row, a word at a time.
void clear_cells(uint64_t* row, int u0, int u1) {
  for (int k = u0 / 64; k <= u1 / 64; ++k) {
    const int lo = std::max(u0, 64 * k) - 64 * k, hi = std::min(u1, 64 * k + 63) - 64 * k;
    const uint64_t ones = hi - lo == 63 ? ~uint64_t{0} : ((uint64_t{1} << (hi - lo + 1)) - 1);
    row[k] &= ~(ones << lo);
  }
}

// The cells nobody is too close to at `step`; adds the words written and the people placed to
// *work.
Layer free_cells(const Scene& scene, const Grid& g, int64_t step, const PersonAt& person_at,
                 int64_t* work) {
  Layer free(static_cast<size_t>(g.height) * g.words, ~uint64_t{0});
  *work += static_cast<int64_t>(free.size()) + scene.num_agents();
  const double robot_radius = scene.agents[0].radius;
  for (int i = 1; i < scene.num_agents(); ++i) {
    Vec2 at;
    double clearance = 0.0;
    if (!person_at(i, step, &at, &clearance)) continue;
    const Vec2 rel = at - g.origin;
    const double pu = dot(rel, g.along) / kOracleCell + g.start_u;
    const double pw = dot(rel, g.across) / kOracleCell + g.start_w;
    const double reach = (robot_radius + scene.agents[i].radius + clearance) / kOracleCell;
    const int w0 = std::max(0, static_cast<int>(std::ceil(pw - reach)));
    const int w1 = std::min(g.height - 1, static_cast<int>(std::floor(pw + reach)));
    *work += std::max(0, w1 - w0 + 1);
    for (int w = w0; w <= w1; ++w) {
      const double dw = static_cast<double>(w) - pw;
      const double half = std::sqrt(std::max(0.0, reach * reach - dw * dw));
      const int u0 = std::max(0, static_cast<int>(std::ceil(pu - half)));
      const int u1 = std::min(g.width - 1, static_cast<int>(std::floor(pu + half)));
      if (u0 <= u1) {
        clear_cells(&free[g.index(0, w)], u0, u1);
        *work += u1 / 64 - u0 / 64 + 1;
      }
    }
  }
  return free;
}

constexpr int kEscapeDirections = 16;  // moves tried when every planned path is blocked

struct Offset {  // a move, in cells
  int du, dw;
};

struct Cell {
  int u, w;
};

// The earliest collision-free arrival from `from` at from_step, people where person_at says.
// After `known_until` nobody is where person_at could say (the predictive robot's horizon): the
// search stops there and the plan goes on in a straight line from the reachable cell that reaches
// the goal first.
//
// The band ends where the robot can get to in the steps searched (at most reach cells a step), so
// a search to a horizon costs the same whether the goal is 10 m or 100 km away; the reachable
// cells, and so the plan, are those of the whole band.
OraclePlan plan_crossing(const Scene& scene, Vec2 from, int64_t from_step,
                         const PersonAt& person_at, int64_t known_until) {
  const AgentParams& robot = scene.agents[0];
  const double dt = scene.config.dt;
  check_planner_step(robot.v_pref, dt);
  const double length = norm(robot.goal - from);
  const int64_t last_step = static_cast<int64_t>(std::floor(scene.time_limit / dt + 1e-9));
  const int64_t searched = std::max<int64_t>(0, std::min(last_step, known_until) - from_step);

  // Every move of at most v_pref dt (in cells), the stay first.
  const double step_cells = robot.v_pref * dt / kOracleCell;
  const int reach = static_cast<int>(std::floor(step_cells + 1e-9));
  std::vector<Offset> moves = {{0, 0}};
  for (int dw = -reach; dw <= reach; ++dw) {
    for (int du = -reach; du <= reach; ++du) {
      if ((du != 0 || dw != 0) && du * du + dw * dw <= step_cells * step_cells + 1e-9) {
        moves.push_back({du, dw});
      }
    }
  }

  Grid g;
  g.origin = from;
  g.along = length > 0.0 ? (robot.goal - from) / length : Vec2{1.0, 0.0};
  g.across = {-g.along.y, g.along.x};
  g.start_u = static_cast<int>(std::ceil(kOracleBehind / kOracleCell));
  g.start_w = static_cast<int>(std::ceil(kOracleHalfWidth / kOracleCell));
  const int64_t band = static_cast<int64_t>(std::ceil((length + kOracleBeyond) / kOracleCell));
  g.width = g.start_u + static_cast<int>(std::min(band, searched * reach)) + 1;
  g.height = 2 * g.start_w + 1;
  g.words = (g.width + 63) / 64;

  // The goal's cells: within the tolerance (a little inside it, for float drift), searched in
  // the box around the goal (at u = start_u + length / cell, w = start_w).
  std::vector<Cell> goal_cells;
  const int box = static_cast<int>(std::ceil(scene.config.goal_tolerance / kOracleCell)) + 1;
  const int goal_u = g.start_u + static_cast<int>(std::lround(length / kOracleCell));
  for (int w = std::max(0, g.start_w - box); w <= std::min(g.height - 1, g.start_w + box); ++w) {
    for (int u = std::max(0, goal_u - box); u <= std::min(g.width - 1, goal_u + box); ++u) {
      if (norm(g.position(u, w) - robot.goal) <= scene.config.goal_tolerance - 1e-3) {
        goal_cells.push_back({u, w});
      }
    }
  }

  OraclePlan plan;
  std::vector<Layer> reached;  // reached[k]: the cells reachable at step from_step + k
  reached.emplace_back(static_cast<size_t>(g.height) * g.words, 0);
  reached[0][g.index(g.start_u, g.start_w)] |= uint64_t{1} << (g.start_u % 64);
  const uint64_t tail = g.width % 64 == 0 ? ~uint64_t{0} : (uint64_t{1} << (g.width % 64)) - 1;
  bool arrived = false;
  Cell end{g.start_u, g.start_w};
  int64_t end_step = from_step;  // the step of the last layer searched
  for (int64_t step = from_step + 1; step <= last_step && !arrived; ++step) {
    const Layer& before = reached.back();
    Layer next(before.size(), 0);
    for (const Offset& m : moves) {
      for (int w = std::max(0, m.dw); w < std::min(g.height, g.height + m.dw); ++w) {
        or_shifted_row(&before[g.index(0, w - m.dw)], &next[g.index(0, w)], g.words, m.du);
      }
    }
    plan.work += static_cast<int64_t>(moves.size()) * static_cast<int64_t>(next.size()) +
                 static_cast<int64_t>(next.size() + goal_cells.size());
    const Layer free = free_cells(scene, g, step, person_at, &plan.work);
    bool any = false;
    for (size_t x = 0; x < next.size(); ++x) {
      next[x] &= free[x];
      if (x % g.words == static_cast<size_t>(g.words - 1)) next[x] &= tail;
      any = any || next[x] != 0;
    }
    if (!any) break;  // hemmed in everywhere: nothing later is reachable either
    reached.push_back(std::move(next));
    end_step = step;
    for (const Cell& c : goal_cells) {
      if (test(g, reached.back(), c.u, c.w)) {
        arrived = true;
        end = c;
        break;
      }
    }
    if (step == known_until) break;
  }
  // Stopped at the horizon: the reachable cell from which a straight line at v_pref reaches the
  // goal first (the closer on a tie), if that is within the time limit.
  const double step_len = robot.v_pref * dt;
  const double within = scene.config.goal_tolerance - 1e-3;
  int64_t straight_steps = 0;
  const int64_t layer_words = static_cast<int64_t>(reached.back().size());
  if (!arrived && end_step == known_until && reached.size() > 1) {
    plan.work += layer_words;
    double best_d = std::numeric_limits<double>::infinity();
    int64_t best_n = std::numeric_limits<int64_t>::max();
    for_each_cell(g, reached.back(), [&](int u, int w) {
      ++plan.work;
      const double d = norm(g.position(u, w) - robot.goal);
      const auto n = static_cast<int64_t>(std::ceil(std::max(0.0, d - within) / step_len - 1e-9));
      if (n < best_n || (n == best_n && d < best_d)) {
        best_n = n;
        best_d = d;
        end = {u, w};
      }
    });
    if (end_step + best_n <= last_step) {
      arrived = true;
      straight_steps = best_n;
    }
  }
  // No arrival: the reachable cell of the last step reached that is closest to the goal.
  if (!arrived) {
    plan.work += layer_words;
    double best = std::numeric_limits<double>::infinity();
    for_each_cell(g, reached.back(), [&](int u, int w) {
      ++plan.work;
      const double d = norm(g.position(u, w) - robot.goal);
      if (d < best) {
        best = d;
        end = {u, w};
      }
    });
  }

  // Back to the start: any move whose origin was reached one step earlier (the stay first).
  std::vector<Cell> cells(reached.size());
  cells.back() = end;
  plan.work += static_cast<int64_t>(reached.size() * moves.size());
  for (size_t k = reached.size() - 1; k > 0; --k) {
    const Cell c = cells[k];
    for (const Offset& m : moves) {
      const int u = c.u - m.du, w = c.w - m.dw;
      if (u < 0 || u >= g.width || w < 0 || w >= g.height) continue;
      if (test(g, reached[k - 1], u, w)) {
        cells[k - 1] = {u, w};
        break;
      }
    }
  }
  plan.first_step = from_step;
  plan.positions.push_back(from);
  for (size_t k = 1; k < cells.size(); ++k) {
    plan.positions.push_back(g.position(cells[k].u, cells[k].w));
  }
  const Vec2 last = plan.positions.back();
  const double to_goal = norm(robot.goal - last);
  for (int64_t k = 1; k <= straight_steps; ++k) {
    plan.positions.push_back(last +
                             (robot.goal - last) *
                                 (std::min(static_cast<double>(k) * step_len, to_goal) / to_goal));
  }
  plan.work += static_cast<int64_t>(plan.positions.size());
  plan.arrives = arrived;
  return plan;
}

// The people present now as predict_person foresees them.
PersonAt predicted_people(const Scene& scene, const World& world, double growth) {
  return [&scene, &world, growth](int i, int64_t step, Vec2* at, double* clearance) {
    return predict_person(scene, world, i, step - world.step, growth, at, clearance);
  };
}

// Who a scene's people are, for the oracles' check.
ScenePeople people_of(const Scene& scene) {
  if (scene.num_humans() == 0) return ScenePeople::kNobody;
  if (scene.tracks.empty()) return ScenePeople::kSimulated;
  for (int i = 1; i < scene.num_agents(); ++i) {
    if (scene.agents[i].policy != HumanPolicy::kReplay) return ScenePeople::kReactive;
  }
  return ScenePeople::kReplayed;
}

void check_oracle_scene(const Scene& scene) {
  check_oracle_applies(scene.config.kinematics, people_of(scene), "scene '" + scene.name + "'");
}

// Where recorded person i is at `step`, if it is present then, with the oracles' clearance.
bool recorded_person_at(const Scene& scene, int i, int64_t step, Vec2* at, double* clearance) {
  if (!agent_present(scene, step, i)) return false;
  const Track& t = scene.tracks[i];
  *at = t.pos[step - t.first_step];
  *clearance = kOracleClearance;
  return true;
}

}  // namespace

void check_oracle_applies(Kinematics kinematics, ScenePeople people, const std::string& where) {
  // The oracle plans once and follows its plan without replanning: only the holonomic robot can
  // follow its sharp turns exactly.
  if (kinematics != Kinematics::kHolonomic) {
    throw std::invalid_argument(
        "the oracle robots (oracle, oracle_seen) move holonomically: evaluate them with "
        "sim.kinematics=holonomic (e.g. --set sim.kinematics=holonomic)");
  }
  if (people == ScenePeople::kReplayed) return;
  const char* why = people == ScenePeople::kNobody ? " has nobody in it"
                    : people == ScenePeople::kSimulated
                        ? " holds simulated people, not recorded ones"
                        : " holds people who react to the robot";
  throw std::invalid_argument(
      "the oracle robots (oracle, oracle_seen) plan among recorded people who replay their "
      "tracks (eth, hotel, univ, zara1, zara2); " +
      where + why);
}

void check_planner_step(double v_pref, double dt) {
  const double step = v_pref * dt;
  if (std::floor(step / kOracleCell + 1e-9) >= kMaxPlannerStepCells) {
    std::ostringstream s;
    s << "the planning robots (oracle, oracle_seen, predictive and the shield's plan) move less "
         "than "
      << kMaxPlannerStepCells * kOracleCell << " m a step; the robot's v_pref * sim.dt is " << step
      << " m (lower scenario.robot.v_pref or sim.dt)";
    throw std::invalid_argument(s.str());
  }
}

OraclePlan plan_oracle(const Scene& scene) {
  check_oracle_scene(scene);
  return plan_crossing(
      scene, scene.agents[0].start, 0,
      [&](int i, int64_t step, Vec2* at, double* clearance) {
        return recorded_person_at(scene, i, step, at, clearance);
      },
      std::numeric_limits<int64_t>::max());
}

bool someone_appeared(const Scene& scene, int64_t after, int64_t until) {
  for (size_t i = 1; i < scene.tracks.size(); ++i) {
    const int64_t first = scene.tracks[i].first_step;
    if (first > after && first <= until) return true;
  }
  return false;
}

OraclePlan plan_oracle_seen(const Scene& scene, const World& world) {
  check_oracle_scene(scene);
  const int64_t now = world.step;
  return plan_crossing(
      scene, world.pos[0], now,
      [&](int i, int64_t step, Vec2* at, double* clearance) {
        return scene.tracks[i].first_step <= now &&
               recorded_person_at(scene, i, step, at, clearance);
      },
      std::numeric_limits<int64_t>::max());
}

OraclePlan plan_predictive(const Scene& scene, const World& world) {
  const double dt = scene.config.dt;
  auto plan_with = [&](double growth) {
    return plan_crossing(scene, world.pos[0], world.step, predicted_people(scene, world, growth),
                         world.step + predict_horizon_steps(scene));
  };
  // With the wide clearance no way to the goal stays clear of the predicted people: the narrow
  // one, if it finds a way or stays clear longer (a plan ends where it is hemmed in).
  OraclePlan plan = plan_with(kPredictClearanceGrowth);
  if (!plan.arrives) {
    OraclePlan narrow = plan_with(0.0);
    narrow.work += plan.work;
    if (narrow.arrives || narrow.positions.size() > plan.positions.size()) {
      plan = std::move(narrow);
    } else {
      plan.work = narrow.work;
    }
  }
  if (plan.positions.size() > 1) return plan;
  // Hemmed in even so: the move that keeps farthest from everyone predicted at the next step.
  const double step_len = scene.agents[0].v_pref * dt;
  Vec2 best = world.pos[0];
  double best_gap = -std::numeric_limits<double>::infinity();
  plan.work += static_cast<int64_t>(kEscapeDirections + 1) * scene.num_agents();
  for (int k = 0; k <= kEscapeDirections; ++k) {
    const double angle = 2.0 * kPi * k / kEscapeDirections;
    const Vec2 to = k == kEscapeDirections
                        ? world.pos[0]
                        : world.pos[0] + Vec2{std::cos(angle), std::sin(angle)} * step_len;
    double gap = std::numeric_limits<double>::infinity();
    for (int i = 1; i < scene.num_agents(); ++i) {
      Vec2 at;
      double clearance = 0.0;
      if (!predict_person(scene, world, i, 1, 0.0, &at, &clearance)) continue;
      gap = std::min(gap, norm(at - to) - scene.agents[i].radius);
    }
    if (gap > best_gap) {
      best_gap = gap;
      best = to;
    }
  }
  plan.positions.push_back(best);
  return plan;
}

int64_t predict_horizon_steps(const Scene& scene) {
  return static_cast<int64_t>(std::lround(kPredictHorizon / scene.config.dt));
}

bool predict_person(const Scene& scene, const World& world, int i, int64_t ahead, double growth,
                    Vec2* at, double* clearance) {
  if (!agent_present(scene, world.step, i) || ahead > predict_horizon_steps(scene)) return false;
  const double seconds = static_cast<double>(ahead) * scene.config.dt;
  *at = world.pos[i] + world.vel[i] * seconds;
  *clearance = kOracleClearance + growth * seconds;
  if (is_recorded(scene, i) && world.step == scene.tracks[i].first_step) {
    *clearance += kUnseenWalkerSpeed * seconds;
  }
  return true;
}

Vec2 plan_desired_velocity(const OraclePlan& plan, const Scene& scene, const World& world) {
  const int64_t next = world.step + 1 - plan.first_step;
  if (next < 1 || next >= static_cast<int64_t>(plan.positions.size())) return {};
  return (plan.positions[next] - world.pos[0]) / scene.config.dt;
}

}  // namespace sinav
