#include "sinav/plan/crossing_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sinav {
namespace {

// One bit per cell: rows along the start-goal line (u), one row per offset across it (w).
struct Grid {
  int width = 0, height = 0, words = 0;  // cells along u, rows along w, uint64 per row
  int start_u = 0, start_w = 0;          // the start's cell
  Vec2 origin, along, across;            // the start, unit vectors of u and w

  Vec2 position(int u, int w) const {
    return origin + along * (static_cast<double>(u - start_u) * kPlanCell) +
           across * (static_cast<double>(w - start_w) * kPlanCell);
  }
  size_t index(int u, int w) const {
    return static_cast<size_t>(w) * static_cast<size_t>(words) + static_cast<size_t>(u / 64);
  }
};

using Layer = std::vector<uint64_t>;

struct Offset {  // a move, in cells
  int du, dw;
};

struct Cell {
  int u, w;
};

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
    const double pu = dot(rel, g.along) / kPlanCell + g.start_u;
    const double pw = dot(rel, g.across) / kPlanCell + g.start_w;
    const double reach = (robot_radius + scene.agents[i].radius + clearance) / kPlanCell;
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

// Stage 1: every move of at most step_cells (reach = its floor), the stay first.
std::vector<Offset> moves_within(double step_cells, int reach) {
  std::vector<Offset> moves = {{0, 0}};
  for (int dw = -reach; dw <= reach; ++dw) {
    for (int du = -reach; du <= reach; ++du) {
      if ((du != 0 || dw != 0) && du * du + dw * dw <= step_cells * step_cells + 1e-9) {
        moves.push_back({du, dw});
      }
    }
  }
  return moves;
}

// Stage 2: the band around the line from `from` to the goal, as long as the robot gets in the
// steps searched (at most `reach` cells a step).
Grid band(Vec2 from, Vec2 goal, double length, int64_t searched, int reach) {
  Grid g;
  g.origin = from;
  g.along = length > 0.0 ? (goal - from) / length : Vec2{1.0, 0.0};
  g.across = {-g.along.y, g.along.x};
  g.start_u = static_cast<int>(std::ceil(kPlanBehind / kPlanCell));
  g.start_w = static_cast<int>(std::ceil(kPlanHalfWidth / kPlanCell));
  const int64_t cells = static_cast<int64_t>(std::ceil((length + kPlanBeyond) / kPlanCell));
  g.width = g.start_u + static_cast<int>(std::min(cells, searched * reach)) + 1;
  g.height = 2 * g.start_w + 1;
  g.words = (g.width + 63) / 64;
  return g;
}

// Stage 3: the goal's cells, within the tolerance (a little inside it, for float drift), searched
// in the box around the goal (at u = start_u + length / cell, w = start_w).
std::vector<Cell> goal_cells(const Scene& scene, const Grid& g, double length) {
  std::vector<Cell> cells;
  const Vec2 goal = scene.agents[0].goal;
  const double tolerance = scene.config.goal_tolerance;
  const int box = static_cast<int>(std::ceil(tolerance / kPlanCell)) + 1;
  const int goal_u = g.start_u + static_cast<int>(std::lround(length / kPlanCell));
  for (int w = std::max(0, g.start_w - box); w <= std::min(g.height - 1, g.start_w + box); ++w) {
    for (int u = std::max(0, goal_u - box); u <= std::min(g.width - 1, goal_u + box); ++u) {
      if (norm(g.position(u, w) - goal) <= tolerance - 1e-3) cells.push_back({u, w});
    }
  }
  return cells;
}

// What the sweep found: the reachable cells per step, and where the plan ends.
struct Sweep {
  std::vector<Layer> reached;  // reached[k]: the cells reachable at step from_step + k
  bool arrived = false;
  Cell end;          // the plan's last cell
  int64_t end_step;  // the step of the last layer searched
};

// Stage 4: the reachable cells step by step, until a goal cell is reached, everything is hemmed
// in, the time limit or `known_until`.
Sweep sweep(const Scene& scene, const Grid& g, const std::vector<Offset>& moves,
            const std::vector<Cell>& goals, int64_t from_step, int64_t last_step,
            int64_t known_until, const PersonAt& person_at, int64_t* work) {
  Sweep s;
  s.end = {g.start_u, g.start_w};
  s.end_step = from_step;
  s.reached.emplace_back(static_cast<size_t>(g.height) * g.words, 0);
  s.reached[0][g.index(g.start_u, g.start_w)] |= uint64_t{1} << (g.start_u % 64);
  const uint64_t tail = g.width % 64 == 0 ? ~uint64_t{0} : (uint64_t{1} << (g.width % 64)) - 1;
  for (int64_t step = from_step + 1; step <= last_step && !s.arrived; ++step) {
    const Layer& before = s.reached.back();
    Layer next(before.size(), 0);
    for (const Offset& m : moves) {
      for (int w = std::max(0, m.dw); w < std::min(g.height, g.height + m.dw); ++w) {
        or_shifted_row(&before[g.index(0, w - m.dw)], &next[g.index(0, w)], g.words, m.du);
      }
    }
    *work += static_cast<int64_t>(moves.size()) * static_cast<int64_t>(next.size()) +
             static_cast<int64_t>(next.size() + goals.size());
    const Layer free = free_cells(scene, g, step, person_at, work);
    bool any = false;
    for (size_t x = 0; x < next.size(); ++x) {
      next[x] &= free[x];
      if (x % g.words == static_cast<size_t>(g.words - 1)) next[x] &= tail;
      any = any || next[x] != 0;
    }
    if (!any) break;  // hemmed in everywhere: nothing later is reachable either
    s.reached.push_back(std::move(next));
    s.end_step = step;
    for (const Cell& c : goals) {
      if (test(g, s.reached.back(), c.u, c.w)) {
        s.arrived = true;
        s.end = c;
        break;
      }
    }
    if (step == known_until) break;
  }
  return s;
}

// Stage 5, a sweep stopped at the horizon: the reachable cell from which a straight line at
// v_pref reaches the goal first (the closer on a tie), if that is within the time limit. Returns
// the straight line's steps.
int64_t end_at_horizon(const Scene& scene, const Grid& g, int64_t last_step, Sweep* s,
                       int64_t* work) {
  const AgentParams& robot = scene.agents[0];
  const double step_len = robot.v_pref * scene.config.dt;
  const double within = scene.config.goal_tolerance - 1e-3;
  *work += static_cast<int64_t>(s->reached.back().size());
  double best_d = std::numeric_limits<double>::infinity();
  int64_t best_n = std::numeric_limits<int64_t>::max();
  for_each_cell(g, s->reached.back(), [&](int u, int w) {
    ++*work;
    const double d = norm(g.position(u, w) - robot.goal);
    const auto n = static_cast<int64_t>(std::ceil(std::max(0.0, d - within) / step_len - 1e-9));
    if (n < best_n || (n == best_n && d < best_d)) {
      best_n = n;
      best_d = d;
      s->end = {u, w};
    }
  });
  if (s->end_step + best_n > last_step) return 0;
  s->arrived = true;
  return best_n;
}

// Stage 5, no arrival: the reachable cell of the last step reached closest to the goal.
void end_closest(const Scene& scene, const Grid& g, Sweep* s, int64_t* work) {
  *work += static_cast<int64_t>(s->reached.back().size());
  double best = std::numeric_limits<double>::infinity();
  for_each_cell(g, s->reached.back(), [&](int u, int w) {
    ++*work;
    const double d = norm(g.position(u, w) - scene.agents[0].goal);
    if (d < best) {
      best = d;
      s->end = {u, w};
    }
  });
}

// Stage 6: back to the start, by any move whose origin was reached one step earlier (the stay
// first).
std::vector<Cell> trace_back(const Grid& g, const Sweep& s, const std::vector<Offset>& moves,
                             int64_t* work) {
  std::vector<Cell> cells(s.reached.size());
  cells.back() = s.end;
  *work += static_cast<int64_t>(s.reached.size() * moves.size());
  for (size_t k = s.reached.size() - 1; k > 0; --k) {
    const Cell c = cells[k];
    for (const Offset& m : moves) {
      const int u = c.u - m.du, w = c.w - m.dw;
      if (u < 0 || u >= g.width || w < 0 || w >= g.height) continue;
      if (test(g, s.reached[k - 1], u, w)) {
        cells[k - 1] = {u, w};
        break;
      }
    }
  }
  return cells;
}

// Stage 7: the cells' positions from `from`, then the straight line's.
std::vector<Vec2> plan_positions(const Scene& scene, const Grid& g, Vec2 from,
                                 const std::vector<Cell>& cells, int64_t straight_steps) {
  std::vector<Vec2> positions{from};
  for (size_t k = 1; k < cells.size(); ++k) positions.push_back(g.position(cells[k].u, cells[k].w));
  const Vec2 goal = scene.agents[0].goal;
  const double step_len = scene.agents[0].v_pref * scene.config.dt;
  const Vec2 last = positions.back();
  const double to_goal = norm(goal - last);
  for (int64_t k = 1; k <= straight_steps; ++k) {
    positions.push_back(
        last + (goal - last) * (std::min(static_cast<double>(k) * step_len, to_goal) / to_goal));
  }
  return positions;
}

}  // namespace

void check_plan_step(double v_pref, double dt) {
  const double step = v_pref * dt;
  if (std::floor(step / kPlanCell + 1e-9) >= kMaxPlanStepCells) {
    std::ostringstream s;
    s << "the planning robots (oracle, oracle_seen, predictive and the shield's plan) move less "
         "than "
      << kMaxPlanStepCells * kPlanCell << " m a step; the robot's v_pref * sim.dt is " << step
      << " m (lower scenario.robot.v_pref or sim.dt)";
    throw std::invalid_argument(s.str());
  }
}

RobotPlan search_crossing(const Scene& scene, Vec2 from, int64_t from_step,
                          const PersonAt& person_at, int64_t known_until) {
  const AgentParams& robot = scene.agents[0];
  const double dt = scene.config.dt;
  check_plan_step(robot.v_pref, dt);
  const double length = norm(robot.goal - from);
  const int64_t last_step = static_cast<int64_t>(std::floor(scene.time_limit / dt + 1e-9));
  const int64_t searched = std::max<int64_t>(0, std::min(last_step, known_until) - from_step);
  const double step_cells = robot.v_pref * dt / kPlanCell;
  const int reach = static_cast<int>(std::floor(step_cells + 1e-9));

  RobotPlan plan;
  const std::vector<Offset> moves = moves_within(step_cells, reach);
  const Grid g = band(from, robot.goal, length, searched, reach);
  const std::vector<Cell> goals = goal_cells(scene, g, length);
  Sweep s = sweep(scene, g, moves, goals, from_step, last_step, known_until, person_at, &plan.work);
  int64_t straight_steps = 0;
  if (!s.arrived && s.end_step == known_until && s.reached.size() > 1) {
    straight_steps = end_at_horizon(scene, g, last_step, &s, &plan.work);
  }
  if (!s.arrived) end_closest(scene, g, &s, &plan.work);
  plan.first_step = from_step;
  plan.positions =
      plan_positions(scene, g, from, trace_back(g, s, moves, &plan.work), straight_steps);
  plan.work += static_cast<int64_t>(plan.positions.size());
  plan.arrives = s.arrived;
  return plan;
}

}  // namespace sinav
