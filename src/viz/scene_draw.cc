#include "scene_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "draw.h"

namespace sinav::viz {

int robot_last_step(const EpisodeRecord& rec, int last) {
  int k = 0;
  for (int s = 0; s <= last; ++s) {
    if (rec.steps[s].robot_active) k = s;
  }
  return k;
}

std::vector<int> disc_steps(const EpisodeRecord& rec, double interval, int last) {
  std::vector<int> out;
  if (last < 0) return out;
  out.push_back(0);
  const double t0 = rec.steps[0].world.time;
  for (int s = 1; s <= last; ++s) {
    const double a = std::floor((rec.steps[s - 1].world.time - t0) / interval + 1e-9);
    const double b = std::floor((rec.steps[s].world.time - t0) / interval + 1e-9);
    if (b > a) out.push_back(s);
  }
  if (out.back() != last) out.push_back(last);
  return out;
}

double robot_heading(const EpisodeRecord& rec, const World& w) {
  if (rec.scene.config.kinematics == Kinematics::kUnicycle) return w.robot_heading;
  const Vec2 v = w.vel[0];
  if (abs_sq(v) > 1e-12) return std::atan2(v.y, v.x);
  const Vec2 g = rec.scene.agents[0].goal - w.pos[0];
  return std::atan2(g.y, g.x);
}

Rgb agent_color(int agent) { return agent == 0 ? kRobotColor : human_color(agent - 1); }

Vec2 contact_point(const EpisodeRecord& rec, const World& w, int i) {
  const Vec2 p0 = w.pos[0], pi = w.pos[i];
  const double d = norm(pi - p0);
  if (d < 1e-9) return p0;
  const Vec2 u = (pi - p0) / d;
  const double r0 = rec.scene.agents[0].radius, ri = rec.scene.agents[i].radius;
  const double gap = std::max(0.0, d - r0 - ri);
  return p0 + u * std::min(d, r0 + gap / 2.0);
}

namespace {

int last_drawn_step(const EpisodeRecord& rec, const SceneStyle& style) {
  const int n = static_cast<int>(rec.steps.size());
  int last = style.last_step < 0 ? n - 1 : std::min(style.last_step, n - 1);
  if (!style.after_robot_end) last = robot_last_step(rec, last);
  return last;
}

void circle(cairo_t* cr, double x, double y, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * M_PI);
}

// A disc of agent `a` at step s with fill alpha `alpha`; the robot gets a heading tick.
void agent_disc(cairo_t* cr, const EpisodeRecord& rec, const View& v, int a, int s, double alpha,
                bool solid_outline) {
  const World& w = rec.steps[s].world;
  const double x = v.x(w.pos[a].x), y = v.y(w.pos[a].y);
  const double r = rec.scene.agents[a].radius * v.scale;
  const Rgb c = agent_color(a);
  circle(cr, x, y, r);
  set_color(cr, c, alpha);
  cairo_fill_preserve(cr);
  set_color(cr, c, solid_outline ? 1.0 : std::min(1.0, alpha + kSceneStyle.trail_outline_extra));
  cairo_set_line_width(
      cr, solid_outline ? kSceneStyle.disc_outline_width : kSceneStyle.trail_outline_width);
  cairo_stroke(cr);
  if (a == 0) {
    const double th = robot_heading(rec, w);
    cairo_move_to(cr, x, y);
    const double tick = kSceneStyle.heading_tick * r;
    cairo_line_to(cr, x + tick * std::cos(th), y - tick * std::sin(th));
    cairo_set_source_rgba(cr, 1, 1, 1, std::min(1.0, 0.35 + alpha));
    cairo_set_line_width(cr, std::max(1.0, kSceneStyle.heading_width * r));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  }
}

void personal_space(cairo_t* cr, const EpisodeRecord& rec, const View& v, int a, int s,
                    double alpha, double outline_alpha, bool violated) {
  const AgentParams& p = rec.scene.agents[a];
  if (p.r_prox <= 0.0) return;
  const World& w = rec.steps[s].world;
  circle(cr, v.x(w.pos[a].x), v.y(w.pos[a].y), (p.radius + p.r_prox) * v.scale);
  set_color(cr, agent_color(a), alpha);
  if (outline_alpha > 0.0) {
    cairo_fill_preserve(cr);
    set_color(cr, violated ? kViolationColor : agent_color(a), outline_alpha);
    const double dash[] = {kSceneStyle.space_dash_on, kSceneStyle.space_dash_off};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(
        cr, violated ? kSceneStyle.space_outline_width_violated : kSceneStyle.space_outline_width);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  } else {
    cairo_fill(cr);
  }
}

void violation_spark(cairo_t* cr, double x, double y, double r) {
  spark_path(cr, x, y, r);
  set_color(cr, kViolationColor);
  cairo_fill_preserve(cr);
  set_color(cr, kSparkOutlineColor, kSceneStyle.spark_outline_alpha);
  cairo_set_line_width(cr, kSceneStyle.spark_outline_width);
  cairo_stroke(cr);
}

void goal_cross(cairo_t* cr, double x, double y, double h, Rgb c, double width) {
  cairo_move_to(cr, x - h, y - h);
  cairo_line_to(cr, x + h, y + h);
  cairo_move_to(cr, x - h, y + h);
  cairo_line_to(cr, x + h, y - h);
  set_color(cr, c);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void start_square(cairo_t* cr, double x, double y, double h, Rgb c) {
  cairo_rectangle(cr, x - h, y - h, 2 * h, 2 * h);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  set_color(cr, c);
  cairo_set_line_width(cr, kSceneStyle.start_outline_width);
  cairo_stroke(cr);
}

void robot_goal(cairo_t* cr, double x, double y, double r) {
  circle(cr, x, y, r);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  set_color(cr, kRobotColor);
  cairo_set_line_width(cr, kSceneStyle.robot_goal_width);
  cairo_stroke(cr);
  goal_cross(cr, x, y, kSceneStyle.robot_goal_cross * r, kRobotColor, kSceneStyle.robot_goal_width);
}

void scale_bar(cairo_t* cr, const Bounds& b, const View& v) {
  const double plot_w = b.width() * v.scale;
  double len = 1.0;
  for (double cand : kScaleBarLengths) {
    if (cand * v.scale <= kSceneStyle.scale_bar_fit * plot_w) len = cand;
  }
  const double px = len * v.scale;
  const double x0 = v.x(b.xmin) + kSceneStyle.scale_bar_inset;
  const double y0 = v.y(b.ymin) - kSceneStyle.scale_bar_inset;
  char label[32];
  std::snprintf(label, sizeof label, len < 1.0 ? "%.1f m" : "%.0f m", len);
  set_font(cr, 10.0);
  const double tw = text_width(cr, label);
  const double pad = kSceneStyle.scale_bar_pad, bar = kSceneStyle.scale_bar_thickness;
  cairo_rectangle(cr, x0 - pad, y0 - kSceneStyle.scale_bar_box_top, std::max(px, tw) + 2 * pad,
                  kSceneStyle.scale_bar_box_height);
  cairo_set_source_rgba(cr, 1, 1, 1, kSceneStyle.scale_bar_box_alpha);
  cairo_fill(cr);
  cairo_rectangle(cr, x0, y0 - bar, px, bar);
  set_color(cr, kTextColor);
  cairo_fill(cr);
  cairo_move_to(cr, x0, y0 - 7);
  cairo_line_to(cr, x0, y0 + 1);
  cairo_move_to(cr, x0 + px, y0 - 7);
  cairo_line_to(cr, x0 + px, y0 + 1);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  draw_text(cr, label, x0 + px / 2.0, y0 - 10, Align::kCenter);
}

void grid_lines(cairo_t* cr, const Bounds& b, const View& v) {
  cairo_set_line_width(cr, kSceneStyle.grid_width);
  set_color(cr, kGridColor);
  const double step = grid_spacing(b);
  for (double gx = std::ceil(b.xmin / step) * step; gx <= b.xmax; gx += step) {
    cairo_move_to(cr, v.x(gx), v.y(b.ymin));
    cairo_line_to(cr, v.x(gx), v.y(b.ymax));
  }
  for (double gy = std::ceil(b.ymin / step) * step; gy <= b.ymax; gy += step) {
    cairo_move_to(cr, v.x(b.xmin), v.y(gy));
    cairo_line_to(cr, v.x(b.xmax), v.y(gy));
  }
  cairo_stroke(cr);
}

struct DiscItem {
  double time;
  int agent;
  int step;
};

}  // namespace

double grid_spacing(const Bounds& b) {
  constexpr double kMaxLines = 60.0;
  const double extent = std::max(b.width(), b.ymax - b.ymin);
  double step = 1.0;
  for (double decade = 1.0; extent / step > kMaxLines; decade *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      step = m * decade;
      if (extent / step <= kMaxLines) break;
    }
  }
  return step;
}

void Bounds::grow(const Bounds& o) {
  xmin = std::min(xmin, o.xmin);
  xmax = std::max(xmax, o.xmax);
  ymin = std::min(ymin, o.ymin);
  ymax = std::max(ymax, o.ymax);
}

Bounds record_bounds(const EpisodeRecord& rec, bool after_robot_end) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Bounds b{inf, -inf, inf, -inf};
  auto add = [&b](Vec2 p, double r) {
    b.xmin = std::min(b.xmin, p.x - r);
    b.xmax = std::max(b.xmax, p.x + r);
    b.ymin = std::min(b.ymin, p.y - r);
    b.ymax = std::max(b.ymax, p.y + r);
  };
  const int n = rec.scene.num_agents();
  for (int a = 0; a < n; ++a) {
    add(rec.scene.agents[a].start, 0.3);
    add(rec.scene.agents[a].goal, 0.3);
  }
  SceneStyle style;
  style.after_robot_end = after_robot_end;
  const int last = rec.steps.empty() ? -1 : last_drawn_step(rec, style);
  for (int s = 0; s <= last; ++s) {
    const World& w = rec.steps[s].world;
    for (int a = 0; a < std::min(n, w.num_agents()); ++a) {
      if (!is_finite(w.pos[a])) continue;
      add(w.pos[a], rec.scene.agents[a].radius + (a == 0 ? 0.0 : rec.scene.agents[a].r_prox));
    }
  }
  if (!(b.xmin <= b.xmax)) b = {-1, 1, -1, 1};
  return b;
}

int count_violations(const EpisodeRecord& rec) {
  int n = 0;
  for (const RecordedStep& s : rec.steps) {
    if (s.robot_active) n += static_cast<int>(s.robot_violations.size());
  }
  return n;
}

std::string episode_caption(const EpisodeRecord& rec) {
  const int last = robot_last_step(rec, static_cast<int>(rec.steps.size()) - 1);
  const double t = rec.steps[last].world.time;
  const int v = count_violations(rec);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s \xC2\xB7 %.1f s \xC2\xB7 %d violation%s",
                episode_end_name(rec.end), t, v, v == 1 ? "" : "s");
  return buf;
}

namespace {

// What every layer of a scene needs: the episode, the view, which steps are drawn and how faded.
struct SceneLayers {
  cairo_t* cr;
  const EpisodeRecord& rec;
  const View& v;
  int n;           // agents drawn
  int last;        // last step drawn
  int robot_last;  // the robot's last active step up to `last`
  bool frame;      // a replay frame (else the whole-episode figure)
  std::vector<int> instants;  // the disc instants
  double t0, t_end;

  double fade(int s) const { return (rec.steps[s].world.time - t0) / t_end; }
  int agent_last(int a) const { return a == 0 ? robot_last : last; }
  // A recorded person is drawn only while it is in the scene.
  bool shown(int a, int s) const { return agent_present(rec.scene, rec.steps[s].world.step, a); }
  // Recorded people get no start and goal markers (their tracks show where they walked).
  bool marked(int a) const { return !is_recorded(rec.scene, a); }
};

// 1. Personal spaces at the disc instants (lowest layer, light fills), in a frame the current
// ones with their outline.
void draw_spaces(const SceneLayers& l) {
  for (int s : l.instants) {
    for (int a = 1; a < l.n; ++a) {
      if (l.frame && s == l.last) continue;
      if (!l.shown(a, s)) continue;
      const double f = l.fade(s);
      personal_space(l.cr, l.rec, l.v, a, s,
                     l.frame ? kSceneStyle.trail_space_alpha_base +
                                   kSceneStyle.trail_space_alpha_gain * f
                             : 0.04 + 0.10 * f,
                     !l.frame && s == l.last ? 0.55 : 0.0, false);
    }
  }
  if (!l.frame) return;
  const RecordedStep& now = l.rec.steps[l.last];
  for (int a = 1; a < l.n; ++a) {
    if (!l.shown(a, l.last)) continue;
    const bool violated = now.robot_active && std::find(now.robot_violations.begin(),
                                                        now.robot_violations.end(),
                                                        a) != now.robot_violations.end();
    personal_space(l.cr, l.rec, l.v, a, l.last,
                   violated ? kSceneStyle.space_alpha_violated : kSceneStyle.space_alpha,
                   kSceneStyle.space_outline_alpha, violated);
  }
}

// 2. Trajectory polylines.
void draw_paths(const SceneLayers& l) {
  cairo_set_line_join(l.cr, CAIRO_LINE_JOIN_ROUND);
  for (int a = 0; a < l.n; ++a) {
    for (int s = 0; s <= l.agent_last(a); ++s) {
      const Vec2 p = l.rec.steps[s].world.pos[a];
      if (s == 0) {
        cairo_move_to(l.cr, l.v.x(p.x), l.v.y(p.y));
      } else {
        cairo_line_to(l.cr, l.v.x(p.x), l.v.y(p.y));
      }
    }
    set_color(l.cr, agent_color(a),
              a == 0 ? kSceneStyle.path_alpha_robot : kSceneStyle.path_alpha_human);
    cairo_set_line_width(l.cr,
                         a == 0 ? kSceneStyle.path_width_robot : kSceneStyle.path_width_human);
    cairo_stroke(l.cr);
  }
}

double marker_size(const View& v) {
  return std::clamp(kSceneStyle.marker_per_metre * v.scale, kSceneStyle.marker_min,
                    kSceneStyle.marker_max);
}

// 3. Goal markers.
void draw_goals(const SceneLayers& l) {
  for (int a = l.n - 1; a >= 0; --a) {
    const AgentParams& p = l.rec.scene.agents[a];
    if (!l.marked(a)) continue;
    if (a == 0) {
      robot_goal(l.cr, l.v.x(p.goal.x), l.v.y(p.goal.y),
                 std::clamp(kSceneStyle.robot_goal_per_metre * l.v.scale,
                            kSceneStyle.robot_goal_min, kSceneStyle.robot_goal_max));
    } else {
      goal_cross(l.cr, l.v.x(p.goal.x), l.v.y(p.goal.y), marker_size(l.v), agent_color(a),
                 kSceneStyle.goal_cross_width);
    }
  }
}

// 4. Time-faded discs, earlier below later across all agents, the robot on top.
void draw_discs(const SceneLayers& l) {
  std::vector<DiscItem> discs;
  for (int s : l.instants) {
    for (int a = 0; a < l.n; ++a) {
      if (s > l.agent_last(a)) continue;
      if (l.frame && s == l.agent_last(a)) continue;
      if (!l.shown(a, s)) continue;
      discs.push_back({l.rec.steps[s].world.time, a, s});
    }
  }
  // The robot's final position is a disc even when it falls between two instants.
  if (!l.frame && std::find(l.instants.begin(), l.instants.end(), l.robot_last) == l.instants.end()) {
    discs.push_back({l.rec.steps[l.robot_last].world.time, 0, l.robot_last});
  }
  // Humans in time order, the robot (the figure's subject) on top of them.
  std::stable_sort(discs.begin(), discs.end(), [](const DiscItem& x, const DiscItem& y) {
    if ((x.agent == 0) != (y.agent == 0)) return y.agent == 0;
    return x.time < y.time;
  });
  for (const DiscItem& d : discs) {
    const double f = l.fade(d.step);
    const double alpha = l.frame ? kSceneStyle.trail_alpha_base + kSceneStyle.trail_alpha_gain * f
                                 : 0.12 + 0.78 * f;  // a figure: earlier discs lighter, all shown
    agent_disc(l.cr, l.rec, l.v, d.agent, d.step, alpha,
               !l.frame && d.step == l.agent_last(d.agent));
  }
  if (!l.frame) return;
  for (int a = 0; a < l.n; ++a) {
    if (!l.shown(a, l.agent_last(a))) continue;
    agent_disc(l.cr, l.rec, l.v, a, l.agent_last(a), kSceneStyle.agent_alpha, true);
  }
}

// 5. Start squares on top of the first disc.
void draw_starts(const SceneLayers& l) {
  for (int a = 0; a < l.n; ++a) {
    if (!l.marked(a)) continue;
    const Vec2 p = l.rec.scene.agents[a].start;
    start_square(l.cr, l.v.x(p.x), l.v.y(p.y), kSceneStyle.start_half * marker_size(l.v),
                 agent_color(a));
  }
}

// 6. A red spark at every (step, human) violation while the robot was active.
void draw_sparks(const SceneLayers& l) {
  const double spark = std::clamp(kSceneStyle.spark_per_metre * l.v.scale, kSceneStyle.spark_min,
                                  kSceneStyle.spark_max);
  for (int s = 0; s <= l.robot_last; ++s) {
    const RecordedStep& st = l.rec.steps[s];
    if (!st.robot_active) continue;
    for (int i : st.robot_violations) {
      if (i <= 0 || i >= l.n) continue;
      const Vec2 c = contact_point(l.rec, st.world, i);
      violation_spark(l.cr, l.v.x(c.x), l.v.y(c.y), spark);
    }
  }
}

}  // namespace

void draw_scene(cairo_t* cr, const EpisodeRecord& rec, const Bounds& b, const View& v,
                const SceneStyle& style) {
  if (rec.steps.empty()) return;
  const int last = last_drawn_step(rec, style);
  SceneLayers l{cr,
                rec,
                v,
                std::min(rec.scene.num_agents(), rec.steps[0].world.num_agents()),
                last,
                robot_last_step(rec, last),
                style.mode == SceneMode::kFrame,
                disc_steps(rec, style.disc_interval, last),
                rec.steps[0].world.time,
                std::max(1e-9, rec.steps[last].world.time - rec.steps[0].world.time)};

  cairo_save(cr);
  cairo_rectangle(cr, v.x(b.xmin), v.y(b.ymax), b.width() * v.scale, b.height() * v.scale);
  cairo_clip(cr);
  if (style.grid) grid_lines(cr, b, v);
  draw_spaces(l);
  draw_paths(l);
  draw_goals(l);
  draw_discs(l);
  draw_starts(l);
  draw_sparks(l);
  cairo_restore(cr);

  // Frame and scale bar.
  cairo_rectangle(cr, v.x(b.xmin), v.y(b.ymax), b.width() * v.scale, b.height() * v.scale);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.58);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
  if (style.scale_bar) scale_bar(cr, b, v);
}

namespace {

using Icon = std::function<void(cairo_t*, double, double)>;  // centre of the icon
struct LegendEntry {
  std::string label;
  Icon icon;
};

// The legend's entries, each a label and its icon.
const std::vector<LegendEntry>& legend_entries() {
  static const std::vector<LegendEntry> entries = {
      {"robot",
       [](cairo_t* c, double cx, double cy) {
         circle(c, cx, cy, 7);
         set_color(c, kRobotColor, 0.9);
         cairo_fill(c);
         cairo_move_to(c, cx, cy);
         cairo_line_to(c, cx + 6.4, cy);
         cairo_set_source_rgb(c, 1, 1, 1);
         cairo_set_line_width(c, 1.5);
         cairo_stroke(c);
       }},
      {"humans",
       [](cairo_t* c, double cx, double cy) {
         for (int k = 0; k < 3; ++k) {
           circle(c, cx - 6 + 6 * k, cy, 4.2);
           set_color(c, human_color(k), 0.9);
           cairo_fill(c);
         }
       }},
      {"personal space",
       [](cairo_t* c, double cx, double cy) {
         circle(c, cx, cy, 8.5);
         set_color(c, human_color(0), 0.14);
         cairo_fill_preserve(c);
         set_color(c, human_color(0), 0.55);
         const double dash[] = {3.0, 2.5};
         cairo_set_dash(c, dash, 2, 0);
         cairo_set_line_width(c, 0.9);
         cairo_stroke(c);
         cairo_set_dash(c, nullptr, 0, 0);
         circle(c, cx, cy, 3.5);
         set_color(c, human_color(0), 0.9);
         cairo_fill(c);
       }},
      {"violation", [](cairo_t* c, double cx, double cy) { violation_spark(c, cx, cy, 6.5); }},
      {"start", [](cairo_t* c, double cx, double cy) { start_square(c, cx, cy, 3.5, kTextColor); }},
      {"goal (robot / human)",
       [](cairo_t* c, double cx, double cy) {
         robot_goal(c, cx - 5, cy, 5.5);
         goal_cross(c, cx + 7, cy, 3.5, human_color(0), 1.6);
       }},
      {"earlier \xE2\x86\x92 later",
       [](cairo_t* c, double cx, double cy) {
         for (int k = 0; k < 4; ++k) {
           circle(c, cx - 7.5 + 5 * k, cy, 3.4);
           set_color(c, kRobotColor, 0.15 + 0.25 * k);
           cairo_fill(c);
         }
       }},
  };
  return entries;
}

}  // namespace

double draw_legend(cairo_t* cr, double x, double y, double width, bool draw) {
  constexpr double kFont = 11.0, kIcon = 22.0, kGap = 5.0, kSpacing = 18.0, kRow = 22.0;
  const std::vector<LegendEntry>& entries = legend_entries();
  // Lay out left to right, wrapping; centre each row.
  std::vector<std::vector<std::pair<int, double>>> rows(1);
  double row_w = 0;
  std::vector<double> row_widths;
  for (int k = 0; k < static_cast<int>(entries.size()); ++k) {
    const double w = kIcon + kGap + measure_text(entries[k].label, kFont);
    if (!rows.back().empty() && row_w + kSpacing + w > width) {
      row_widths.push_back(row_w);
      rows.emplace_back();
      row_w = 0;
    }
    if (!rows.back().empty()) row_w += kSpacing;
    rows.back().push_back({k, w});
    row_w += w;
  }
  row_widths.push_back(row_w);
  const double height = rows.size() * kRow;
  if (!draw) return height;
  set_font(cr, kFont);
  for (size_t r = 0; r < rows.size(); ++r) {
    double cx = x + std::max(0.0, (width - row_widths[r]) / 2.0);
    const double cy = y + kRow * (r + 0.5);
    for (const auto& [k, w] : rows[r]) {
      entries[k].icon(cr, cx + kIcon / 2.0, cy);
      set_color(cr, kTextColor);
      set_font(cr, kFont);
      draw_text(cr, entries[k].label, cx + kIcon + kGap, cy + 4.0);
      cx += w + kSpacing;
    }
  }
  return height;
}

}  // namespace sinav::viz
