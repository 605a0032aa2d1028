// Internal to sinav_viz: drawing an EpisodeRecord's scene onto a cairo context in device units
// (points), shared by the figure files and the RGB frames.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "draw.h"
#include "sinav/eval/record.h"

namespace sinav::viz {

struct Bounds {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;  // m
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
  void grow(const Bounds& o);
};

// Everything the figure can show: positions (with radius and personal space), starts and goals.
Bounds record_bounds(const EpisodeRecord& rec, bool after_robot_end);

// Maps metres to device points: x right, y up, (xmin, ymax) at (ox, oy).
struct View {
  double xmin = 0, ymax = 0;  // m
  double scale = 1;           // points per metre
  double ox = 0, oy = 0;      // points
  double x(double wx) const { return ox + (wx - xmin) * scale; }
  double y(double wy) const { return oy + (ymax - wy) * scale; }
};

enum class SceneMode {
  kFigure,  // the whole episode up to last_step as time-faded discs (Fig. 6)
  kFrame,   // the trajectory so far faded, the agents at last_step solid (a replay frame)
};

struct SceneStyle {
  SceneMode mode = SceneMode::kFigure;
  double disc_interval = 1.0;  // s
  int last_step = -1;          // -1: the whole record
  bool after_robot_end = true;
  bool grid = true;  // 1 m grid lines
  bool scale_bar = true;
};

// What the figures and the HTML replay (replay_html.cc) both draw, computed once here.
// The last step up to `last` in which the robot was active (its position is frozen after it).
int robot_last_step(const EpisodeRecord& rec, int last);
// Steps at which an agent gets a disc: the first, every `interval` seconds, and `last`.
std::vector<int> disc_steps(const EpisodeRecord& rec, double interval, int last);
// The robot's drawn heading: its state for a unicycle; for a holonomic robot (no heading state)
// the direction of its velocity, else of its goal.
double robot_heading(const EpisodeRecord& rec, const World& w);
// Agent 0 (the robot) black, humans from the palette (draw.h).
Rgb agent_color(int agent);
// Where the robot touches human i's personal space: midway between the two surfaces.
Vec2 contact_point(const EpisodeRecord& rec, const World& w, int i);
// The scale bar shows the longest of these that fits.
// The style numbers of a scene, each once: (name, value, what). The figures and replay frames
// drawn with cairo read them from here; the HTML replay's canvas receives them as JSON (its
// "style.scene"), so both painters draw one picture. Alphas in [0, 1], widths in points (the
// canvas: CSS pixels), the rest as said.
#define SINAV_SCENE_STYLE(X)                                                                     \
  X(trail_alpha_base, 0.08, "a replay frame's faded past disc: alpha at the first instant")      \
  X(trail_alpha_gain, 0.30, "... plus this times the disc's share of the time so far")           \
  X(trail_outline_extra, 0.2, "a past disc's outline: its fill's alpha plus this")               \
  X(trail_outline_width, 0.9, "")                                                                \
  X(trail_space_alpha_base, 0.03, "a past personal space, as the past discs")                    \
  X(trail_space_alpha_gain, 0.05, "")                                                            \
  X(agent_alpha, 0.92, "a replay frame's current disc")                                          \
  X(heading_tick, 0.92, "the robot's heading tick, in radii")                                    \
  X(heading_width, 0.18, "its width, in radii")                                                  \
  X(space_alpha, 0.16, "a personal space now")                                                   \
  X(space_alpha_violated, 0.22, "a personal space the robot is inside now")                      \
  X(space_outline_alpha, 0.8, "its dashed outline")                                              \
  X(space_dash_on, 3.0, "the outline's dash")                                                    \
  X(space_dash_off, 2.5, "the outline's gap")                                                    \
  X(path_alpha_robot, 0.75, "the robot's trajectory")                                            \
  X(path_alpha_human, 0.6, "a human's trajectory")                                               \
  X(path_width_robot, 1.4, "")                                                                   \
  X(path_width_human, 1.1, "")                                                                   \
  X(disc_outline_width, 1.4, "a disc's solid outline (a figure's last disc, a frame's current)") \
  X(space_outline_width, 0.9, "a personal space's dashed outline ...")                           \
  X(space_outline_width_violated, 1.4, "... while the robot is inside it")                       \
  X(marker_per_metre, 0.09, "a human's goal cross: its half size per metre of scale ...")        \
  X(marker_min, 3.0, "... at least")                                                             \
  X(marker_max, 6.0, "... at most")                                                              \
  X(goal_cross_width, 1.6, "its lines")                                                          \
  X(start_half, 0.6, "a start square: its half side, in goal-cross sizes")                       \
  X(start_outline_width, 1.3, "its outline")                                                     \
  X(robot_goal_per_metre, 0.16, "the robot's goal, a ring: its radius per metre of scale ...")   \
  X(robot_goal_min, 5.0, "... at least")                                                         \
  X(robot_goal_max, 9.0, "... at most")                                                          \
  X(robot_goal_cross, 0.55, "its cross's half size, in ring radii")                              \
  X(robot_goal_width, 1.4, "the ring's and the cross's lines")                                   \
  X(spark_per_metre, 0.13, "a violation spark's radius per metre of scale ...")                  \
  X(spark_min, 4.0, "... at least")                                                              \
  X(spark_max, 9.0, "... at most")                                                               \
  X(spark_rays, 8, "its rays")                                                                   \
  X(spark_inner, 0.38, "its inner radius, in outer radii")                                       \
  X(spark_outline_alpha, 0.9, "its outline (spark_outline's colour)")                            \
  X(spark_outline_width, 0.5, "")                                                                \
  X(spark_now_width, 1.0, "the replay page's sparks of the step shown (spark_now's colour)")     \
  X(grid_width, 0.5, "the grid's lines")                                                         \
  X(scale_bar_fit, 0.3,                                                                          \
    "the scale bar: the longest offered length within this share of the width")                  \
  X(scale_bar_inset, 12.0, "its distance from the view's lower left corner")                     \
  X(scale_bar_thickness, 3.0, "")                                                                \
  X(scale_bar_pad, 5.0, "the white box behind it: its margin left and right ...")                \
  X(scale_bar_box_top, 22.0, "... its top above the bar's bottom ...")                           \
  X(scale_bar_box_height, 28.0, "... its height ...")                                            \
  X(scale_bar_box_alpha, 0.8, "... and its alpha")

struct SceneStyleNumbers {
#define SINAV_STYLE(name, value, what) double name = value;
  SINAV_SCENE_STYLE(SINAV_STYLE)
#undef SINAV_STYLE
};
inline constexpr SceneStyleNumbers kSceneStyle{};

constexpr double kScaleBarLengths[] = {0.5,  1.0,    2.0,    5.0,    10.0,    20.0,   50.0,
                                       100,  200,    500,    1000,   2000,    5000,   10000,
                                       20000, 50000, 100000, 200000, 500000}; // m

// The grid's spacing for a scene: 1 m up to 60 m across, else the smallest of 1, 2, 5 x 10^k m
// that keeps at most 60 lines per axis (a 1 m grid over a 200 km scene was 400,000 lines, more
// than cairo can record).
double grid_spacing(const Bounds& bounds);

// Draws the scene clipped to the rectangle of `bounds` under `view`.
void draw_scene(cairo_t* cr, const EpisodeRecord& rec, const Bounds& bounds, const View& view,
                const SceneStyle& style);

// The number of (step, human) violations while the robot was active.
int count_violations(const EpisodeRecord& rec);

// "success · 12.4 s · 3 violations" style caption.
std::string episode_caption(const EpisodeRecord& rec);

// The legend as rows of entries, wrapped to `width`; returns its height. With draw == false it
// only measures.
double draw_legend(cairo_t* cr, double x, double y, double width, bool draw);

}  // namespace sinav::viz
