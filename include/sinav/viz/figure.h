// Trajectory figures in the style of the paper's Fig. 6, drawn with cairo: every agent's path as
// time-faded discs, the humans' personal spaces as faded discs at the same instants, a red spark
// at every personal-space violation, the robot in black with a heading tick, start and goal
// markers, a legend and a metre scale bar. Axis-equal, bounds from the data. See docs/figures.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/eval/record.h"

namespace sinav {

struct RenderOptions {
  double disc_interval = 1.0;        // s, time between two faded discs of an agent, > 0
  double scale = 50.0;               // points per metre of the scene, > 0
  double png_scale = 2.0;            // PNG pixels per point (SVG/PDF are in points), > 0
  double margin = 0.4;               // m, empty border around the data bounds, >= 0
  std::string title;                 // drawn above the scene; empty: no title
  bool legend = true;                // legend row under the scene
  bool scale_bar = true;             // 1 m (or larger) bar in the lower-left corner
  bool draw_after_robot_end = true;  // also draw the steps where the humans walk on alone

  void validate() const;  // throws std::invalid_argument naming the field and its allowed range
};

// Draws one episode to `path`; the format follows the extension: .png, .svg or .pdf.
// Throws std::invalid_argument for another extension (naming the allowed ones) or an empty
// record, and std::runtime_error naming the file when it cannot be written.
void render_episode(const EpisodeRecord& rec, const std::string& path,
                    const RenderOptions& opt = {});

// Several episodes in one row of panels on one scale and one bounding box (the union of all), a
// title over each, one shared legend. titles.size() must equal recs.size() (or be empty: the
// records' policy labels are used). Same formats and errors as render_episode.
void render_side_by_side(const std::vector<EpisodeRecord>& recs,
                         const std::vector<std::string>& titles, const std::string& path,
                         const RenderOptions& opt = {});

// The scene at one step as an RGB image, row-major (height x width x 3), for env.render(): the
// agents at that step as full discs with their personal spaces, the trajectories so far as faded
// discs, the violations so far. The view is fixed over the whole episode, so frames line up.
// step is clamped to the record; width and height must be >= 16.
std::vector<uint8_t> render_rgb(const EpisodeRecord& rec, int step, int width, int height);

}  // namespace sinav
