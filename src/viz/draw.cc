#include "draw.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "scene_draw.h"
#include "sinav/base/files.h"

namespace sinav::viz {

namespace {

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void write_error(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write figure '" + path + "': " + why);
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

void check(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS) write_error(path, cairo_status_to_string(status));
}

}  // namespace

Format format_from_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return Format::kPng;
  if (ext == ".svg") return Format::kSvg;
  if (ext == ".pdf") return Format::kPdf;
  throw std::invalid_argument("figure file '" + path + "': unknown extension '" + ext +
                              "', allowed: .png, .svg, .pdf");
}

namespace {

// Draws into `file` (cairo writes it directly; errors name `path`, the file the user asked for).
void write_figure_to(const std::string& file, const std::string& path, Format format,
                     double width, double height, double png_scale,
                     const std::function<void(cairo_t*)>& draw) {
  {
    // Fail early with the OS's reason (missing directory, permissions) before cairo's generic one.
    std::ofstream probe(file, std::ios::binary | std::ios::trunc);
    if (!probe) write_error(path, "the file cannot be opened for writing");
  }
  SurfacePtr surface;
  switch (format) {
    case Format::kPng:
      surface.reset(cairo_image_surface_create(
          CAIRO_FORMAT_ARGB32, std::max(1, static_cast<int>(std::ceil(width * png_scale))),
          std::max(1, static_cast<int>(std::ceil(height * png_scale)))));
      break;
    case Format::kSvg:
      surface.reset(cairo_svg_surface_create(file.c_str(), width, height));
      break;
    case Format::kPdf:
      surface.reset(cairo_pdf_surface_create(file.c_str(), width, height));
      break;
  }
  check(cairo_surface_status(surface.get()), path);
  {
    ContextPtr cr(cairo_create(surface.get()));
    if (format == Format::kPng) cairo_scale(cr.get(), png_scale, png_scale);
    // Opaque white page: PNG readers and the tests see a defined background.
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    draw(cr.get());
    check(cairo_status(cr.get()), path);
  }
  if (format == Format::kPng) {
    check(cairo_surface_write_to_png(surface.get(), file.c_str()), path);
  } else {
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), path);
  }
}

}  // namespace

void write_figure(const std::string& path, double width, double height, double png_scale,
                  const std::function<void(cairo_t*)>& draw) {
  const Format format = format_from_path(path);
  // Written beside the target and renamed onto it: a failure (a full disk, a figure too large
  // for cairo) leaves no truncated file, and an earlier figure of that name stays intact.
  AtomicFile file(path);
  write_figure_to(file.temp_path(), path, format, width, height, png_scale, draw);
  file.commit();
}

Rgb human_color(int human_index) {
  // Okabe-Ito and Tableau hues, red and black left out.
  static const Rgb kPalette[] = {
      {0.00, 0.45, 0.70},  // blue
      {0.90, 0.60, 0.00},  // orange
      {0.00, 0.62, 0.45},  // bluish green
      {0.58, 0.40, 0.74},  // purple
      {0.34, 0.71, 0.91},  // sky blue
      {0.80, 0.47, 0.65},  // reddish purple
      {0.55, 0.34, 0.29},  // brown
      {0.74, 0.74, 0.13},  // olive
      {0.09, 0.75, 0.81},  // cyan
      {0.50, 0.50, 0.50},  // grey
  };
  constexpr int n = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
  return kPalette[((human_index % n) + n) % n];
}

Rgb curve_color(int index) {
  // Tableau's ten: a sweep of 3 variants x 3 seeds draws nine curves, each its own colour.
  static const Rgb kPalette[] = {
      {0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
      {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
      {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81},
  };
  constexpr int n = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
  return kPalette[((index % n) + n) % n];
}

void set_color(cairo_t* cr, Rgb c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void set_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  return ext.x_advance;
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, Align align) {
  const double w = text_width(cr, text);
  if (align == Align::kCenter) x -= w / 2.0;
  if (align == Align::kRight) x -= w;
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

double measure_text(const std::string& text, double size, bool bold) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  ContextPtr cr(cairo_create(surface.get()));
  set_font(cr.get(), size, bold);
  return text_width(cr.get(), text);
}

void spark_path(cairo_t* cr, double x, double y, double r) {
  const int kRays = static_cast<int>(kSceneStyle.spark_rays);
  const double inner = kSceneStyle.spark_inner * r;
  for (int k = 0; k < 2 * kRays; ++k) {
    const double a = M_PI * k / kRays - M_PI / 2.0;
    const double rad = (k % 2 == 0) ? r : inner;
    const double px = x + rad * std::cos(a), py = y + rad * std::sin(a);
    if (k == 0) {
      cairo_move_to(cr, px, py);
    } else {
      cairo_line_to(cr, px, py);
    }
  }
  cairo_close_path(cr);
}

double nice_step(double range, int target_ticks) {
  if (!(range > 0.0) || !std::isfinite(range)) return 1.0;
  const double raw = range / std::max(1, target_ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return nice * mag;
}

}  // namespace sinav::viz
