// Internal to sinav_viz: cairo output by file extension, the colour palette and text helpers
// shared by the trajectory figures and the line plots.
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

namespace sinav::viz {

enum class Format { kPng, kSvg, kPdf };

// The format of `path` from its extension (case-insensitive). Throws std::invalid_argument
// naming the allowed extensions.
Format format_from_path(const std::string& path);

// Creates a width x height (points) surface of the path's format, calls draw(cr) and writes the
// file. PNG pixels are points times png_scale. Throws std::runtime_error naming the file when it
// cannot be written.
void write_figure(const std::string& path, double width, double height, double png_scale,
                  const std::function<void(cairo_t*)>& draw);

struct Rgb {
  double r, g, b;
};

// One colour per human: a colour-blind-friendly qualitative palette without red (violations) and
// without black (the robot); cycles after its end.
Rgb human_color(int human_index);
// Lines/curves in plots: Tableau's ten (blue, orange, green...); cycles after its end.
Rgb curve_color(int index);

constexpr Rgb kRobotColor{0.10, 0.10, 0.12};
constexpr Rgb kViolationColor{0.86, 0.08, 0.08};
constexpr Rgb kTextColor{0.12, 0.12, 0.12};  // and the scale bar
constexpr Rgb kGridColor{0.91, 0.91, 0.92};
constexpr Rgb kSparkOutlineColor{0.45, 0.0, 0.0};
constexpr Rgb kSparkNowColor{0.0, 0.0, 0.0};  // the replay page's sparks of the step shown

void set_color(cairo_t* cr, Rgb c, double alpha = 1.0);

enum class Align { kLeft, kCenter, kRight };

// Sets the sans-serif face at `size` (points).
void set_font(cairo_t* cr, double size, bool bold = false);
// Width of `text` in the current font.
double text_width(cairo_t* cr, const std::string& text);
// Draws text with its baseline at y; x is the left/centre/right edge by `align`.
void draw_text(cairo_t* cr, const std::string& text, double x, double y,
               Align align = Align::kLeft);
// Width of `text` at `size` without a drawing context.
double measure_text(const std::string& text, double size, bool bold = false);

// A spark of kSceneStyle.spark_rays rays centred at (x, y) with outer radius r.
void spark_path(cairo_t* cr, double x, double y, double r);

// A "nice" step (1, 2 or 5 times a power of ten) near range / target_ticks.
double nice_step(double range, int target_ticks);

}  // namespace sinav::viz
