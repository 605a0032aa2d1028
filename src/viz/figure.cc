#include "sinav/viz/figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "draw.h"
#include "scene_draw.h"

namespace sinav {

namespace {

using viz::Align;
using viz::Bounds;
using viz::View;

constexpr double kPad = 14.0;        // pt, outer border
constexpr double kTitleH = 22.0;     // pt, title line
constexpr double kCaptionH = 17.0;   // pt, caption line
constexpr double kPanelGap = 20.0;   // pt, between side-by-side panels
constexpr double kMinWidth = 420.0;  // pt, room for a two-row legend
// pt: a panel's larger side at most (at the default 50 pt/m, an 80 m scene). Larger scenes are
// drawn at a smaller scale: cairo cannot hold a page of millions of points (a 200 km scene at
// 50 pt/m aborted inside cairo).
constexpr double kMaxPanel = 4000.0;

Bounds padded_bounds(Bounds b, double margin) {
  b.xmin -= margin;
  b.xmax += margin;
  b.ymin -= margin;
  b.ymax += margin;
  return b;
}

void check_record(const EpisodeRecord& rec, const char* what) {
  if (rec.steps.empty()) {
    throw std::invalid_argument(std::string(what) + ": the episode record has no steps");
  }
  const int n = rec.scene.num_agents();
  if (n < 1) throw std::invalid_argument(std::string(what) + ": the scene has no agents");
  for (const RecordedStep& s : rec.steps) {
    if (s.world.num_agents() != n) {
      throw std::invalid_argument(std::string(what) + ": a recorded world has " +
                                  std::to_string(s.world.num_agents()) + " agents, the scene " +
                                  std::to_string(n));
    }
  }
}

viz::SceneStyle figure_style(const RenderOptions& opt) {
  viz::SceneStyle style;
  style.mode = viz::SceneMode::kFigure;
  style.disc_interval = opt.disc_interval;
  style.after_robot_end = opt.draw_after_robot_end;
  style.scale_bar = opt.scale_bar;
  return style;
}

std::string panel_caption(const EpisodeRecord& rec) {
  std::string c = viz::episode_caption(rec);
  if (!rec.scene.name.empty()) c = rec.scene.name + " \xC2\xB7 " + c;
  return c;
}

// Draws panels of records side by side at one scale; `titles` may hold empty strings.
void render_panels(const std::vector<EpisodeRecord>& recs, const std::vector<std::string>& titles,
                   const std::string& big_title, const std::string& path,
                   const RenderOptions& opt) {
  opt.validate();
  Bounds b = viz::record_bounds(recs[0], opt.draw_after_robot_end);
  for (const EpisodeRecord& r : recs) b.grow(viz::record_bounds(r, opt.draw_after_robot_end));
  b = padded_bounds(b, opt.margin);
  const double scale = std::min(opt.scale, kMaxPanel / std::max(b.width(), b.height()));
  const double panel_w = b.width() * scale, panel_h = b.height() * scale;
  const int k = static_cast<int>(recs.size());
  const bool any_title =
      std::any_of(titles.begin(), titles.end(), [](const std::string& t) { return !t.empty(); });
  const double head =
      (big_title.empty() ? 0.0 : kTitleH + 4.0) + (any_title ? kTitleH : 0.0) + kCaptionH;
  const double content_w = k * panel_w + (k - 1) * kPanelGap;
  const double width = std::max(content_w, kMinWidth) + 2 * kPad;
  const double legend_h =
      opt.legend ? viz::draw_legend(nullptr, 0, 0, width - 2 * kPad, false) + 8.0 : 0.0;
  const double height = kPad + head + panel_h + legend_h + kPad;
  const double x0 = kPad + std::max(0.0, (width - 2 * kPad - content_w) / 2.0);

  viz::write_figure(path, width, height, opt.png_scale, [&](cairo_t* cr) {
    double y = kPad;
    if (!big_title.empty()) {
      viz::set_color(cr, viz::kTextColor);
      viz::set_font(cr, 15.0, true);
      viz::draw_text(cr, big_title, width / 2.0, y + 16.0, Align::kCenter);
      y += kTitleH + 4.0;
    }
    for (int i = 0; i < k; ++i) {
      const double px = x0 + i * (panel_w + kPanelGap);
      const double cx = px + panel_w / 2.0;
      double py = y;
      if (any_title) {
        viz::set_color(cr, viz::kTextColor);
        viz::set_font(cr, 13.0, true);
        viz::draw_text(cr, titles[i], cx, py + 15.0, Align::kCenter);
        py += kTitleH;
      }
      viz::set_color(cr, {0.35, 0.35, 0.38});
      viz::set_font(cr, 10.5);
      viz::draw_text(cr, panel_caption(recs[i]), cx, py + 11.0, Align::kCenter);
      py += kCaptionH;
      View v{b.xmin, b.ymax, scale, px, py};
      viz::draw_scene(cr, recs[i], b, v, figure_style(opt));
    }
    if (opt.legend) viz::draw_legend(cr, kPad, kPad + head + panel_h + 8.0, width - 2 * kPad, true);
  });
}

}  // namespace

void RenderOptions::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("RenderOptions.") + name + " = " + std::to_string(v) +
                                  ": must be finite and > 0");
    }
  };
  positive(disc_interval, "disc_interval");
  positive(scale, "scale");
  positive(png_scale, "png_scale");
  if (!(margin >= 0.0) || !std::isfinite(margin)) {
    throw std::invalid_argument("RenderOptions.margin = " + std::to_string(margin) +
                                ": must be finite and >= 0");
  }
  if (scale * png_scale > 2000.0) {
    throw std::invalid_argument("RenderOptions.scale * png_scale = " +
                                std::to_string(scale * png_scale) + ": must be <= 2000 px/m");
  }
}

void render_episode(const EpisodeRecord& rec, const std::string& path, const RenderOptions& opt) {
  viz::format_from_path(path);  // the extension error before any other
  check_record(rec, "render_episode");
  render_panels({rec}, {""}, opt.title, path, opt);
}

void render_side_by_side(const std::vector<EpisodeRecord>& recs,
                         const std::vector<std::string>& titles, const std::string& path,
                         const RenderOptions& opt) {
  viz::format_from_path(path);
  if (recs.empty()) throw std::invalid_argument("render_side_by_side: no episode records");
  if (!titles.empty() && titles.size() != recs.size()) {
    throw std::invalid_argument("render_side_by_side: " + std::to_string(titles.size()) +
                                " titles for " + std::to_string(recs.size()) + " records");
  }
  for (const EpisodeRecord& r : recs) check_record(r, "render_side_by_side");
  std::vector<std::string> t = titles;
  if (t.empty()) {
    for (const EpisodeRecord& r : recs) t.push_back(r.policy);
  }
  render_panels(recs, t, opt.title, path, opt);
}

std::vector<uint8_t> render_rgb(const EpisodeRecord& rec, int step, int width, int height) {
  check_record(rec, "render_rgb");
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw std::invalid_argument("render_rgb: width and height must be in [16, 8192], got " +
                                std::to_string(width) + " x " + std::to_string(height));
  }
  const int last = static_cast<int>(rec.steps.size()) - 1;
  step = std::clamp(step, 0, last);

  const Bounds b = padded_bounds(viz::record_bounds(rec, true), 0.3);
  const double pad = 4.0;
  const double scale = std::min((width - 2 * pad) / b.width(), (height - 2 * pad) / b.height());
  View v{b.xmin, b.ymax, scale, (width - b.width() * scale) / 2.0,
         (height - b.height() * scale) / 2.0};

  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  viz::SceneStyle style;
  style.mode = viz::SceneMode::kFrame;
  style.last_step = step;
  style.scale_bar = width >= 160 && height >= 120;
  viz::draw_scene(cr.get(), rec, b, v, style);
  if (width >= 120) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.1f s", rec.steps[step].world.time);
    viz::set_color(cr.get(), viz::kTextColor);
    viz::set_font(cr.get(), std::clamp(height / 30.0, 9.0, 16.0));
    viz::draw_text(cr.get(), buf, v.x(b.xmin) + 6, v.y(b.ymax) + 16);
  }
  cairo_surface_flush(surface.get());

  std::vector<uint8_t> rgb(static_cast<size_t>(width) * height * 3);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const uint32_t px = row[x];  // xRGB in native endianness
      uint8_t* out = &rgb[(static_cast<size_t>(y) * width + x) * 3];
      out[0] = static_cast<uint8_t>((px >> 16) & 0xff);
      out[1] = static_cast<uint8_t>((px >> 8) & 0xff);
      out[2] = static_cast<uint8_t>(px & 0xff);
    }
  }
  return rgb;
}

}  // namespace sinav
