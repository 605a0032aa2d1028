#include "sinav/viz/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "draw.h"

namespace sinav {

namespace {

using viz::Align;

constexpr double kWidth = 640.0, kHeight = 400.0;  // pt
constexpr double kLeft = 64.0, kRight = 26.0, kTop = 40.0, kBottom = 52.0;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// Widens a range to whole ticks; a flat range gets some room.
Range nice_range(Range r, double* step) {
  if (r.empty()) r = {0.0, 1.0};
  if (r.hi - r.lo < 1e-12) {
    const double pad = std::max(1e-3, std::abs(r.lo) * 0.1);
    r.lo -= pad;
    r.hi += pad;
  }
  *step = viz::nice_step(r.hi - r.lo, 6);
  r.lo = std::floor(r.lo / *step + 1e-9) * *step;
  r.hi = std::ceil(r.hi / *step - 1e-9) * *step;
  return r;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const double a = std::abs(v);
  if (a < step * 1e-6) v = 0.0;  // -0 and rounding noise
  if (step >= 1000.0 && step < 1e9 && v != 0.0) {
    // Training steps: 250k, 1.5M.
    if (step >= 1e5 && a >= 1e6 - 0.5) {
      std::snprintf(buf, sizeof buf, "%gM", v / 1e6);
    } else {
      std::snprintf(buf, sizeof buf, "%gk", v / 1e3);
    }
  } else if (a >= 1e9 || step < 1e-4) {
    std::snprintf(buf, sizeof buf, "%.2g", v);
  } else {
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

}  // namespace

namespace {

// The plot area and its data ranges: where a data point lands on the page.
struct Axes {
  Range xr, yr;
  double xstep = 1.0, ystep = 1.0;
  double x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
  double px(double x) const { return x0 + (x - xr.lo) / (xr.hi - xr.lo) * (x1 - x0); }
  double py(double y) const { return y0 - (y - yr.lo) / (yr.hi - yr.lo) * (y0 - y1); }
};

// Rounded ranges over the finite points of every curve.
Axes fit_axes(const std::vector<Curve>& curves) {
  Axes a;
  for (const Curve& c : curves) {
    if (c.xs.size() != c.ys.size()) {
      throw std::invalid_argument("plot_curves: curve '" + c.label + "' has " +
                                  std::to_string(c.xs.size()) + " xs and " +
                                  std::to_string(c.ys.size()) + " ys");
    }
    for (size_t k = 0; k < c.xs.size(); ++k) {
      if (std::isfinite(c.xs[k]) && std::isfinite(c.ys[k])) {
        a.xr.add(c.xs[k]);
        a.yr.add(c.ys[k]);
      }
    }
  }
  a.xr = nice_range(a.xr, &a.xstep);
  a.yr = nice_range(a.yr, &a.ystep);
  return a;
}

void draw_grid(cairo_t* cr, const Axes& a) {
  viz::set_font(cr, 10.0);
  cairo_set_line_width(cr, 0.6);
  for (double x = a.xr.lo; x <= a.xr.hi + a.xstep * 1e-6; x += a.xstep) {
    cairo_set_source_rgb(cr, 0.90, 0.90, 0.91);
    cairo_move_to(cr, a.px(x), a.y0);
    cairo_line_to(cr, a.px(x), a.y1);
    cairo_stroke(cr);
    viz::set_color(cr, viz::kTextColor);
    cairo_move_to(cr, a.px(x), a.y0);
    cairo_line_to(cr, a.px(x), a.y0 + 4);
    cairo_stroke(cr);
    viz::draw_text(cr, tick_label(x, a.xstep), a.px(x), a.y0 + 16, Align::kCenter);
  }
  for (double y = a.yr.lo; y <= a.yr.hi + a.ystep * 1e-6; y += a.ystep) {
    cairo_set_source_rgb(cr, 0.90, 0.90, 0.91);
    cairo_move_to(cr, a.x0, a.py(y));
    cairo_line_to(cr, a.x1, a.py(y));
    cairo_stroke(cr);
    viz::set_color(cr, viz::kTextColor);
    cairo_move_to(cr, a.x0 - 4, a.py(y));
    cairo_line_to(cr, a.x0, a.py(y));
    cairo_stroke(cr);
    viz::draw_text(cr, tick_label(y, a.ystep), a.x0 - 7, a.py(y) + 3.5, Align::kRight);
  }
  cairo_rectangle(cr, a.x0, a.y1, a.x1 - a.x0, a.y0 - a.y1);
  viz::set_color(cr, viz::kTextColor);
  cairo_set_line_width(cr, 0.9);
  cairo_stroke(cr);
}

void draw_labels(cairo_t* cr, const Axes& a, const std::string& title, const std::string& x_label,
                 const std::string& y_label) {
  viz::set_font(cr, 14.0, true);
  viz::draw_text(cr, title, (a.x0 + a.x1) / 2.0, 24, Align::kCenter);
  viz::set_font(cr, 11.5);
  viz::draw_text(cr, x_label, (a.x0 + a.x1) / 2.0, kHeight - 14, Align::kCenter);
  cairo_save(cr);
  cairo_translate(cr, 18, (a.y0 + a.y1) / 2.0);
  cairo_rotate(cr, -M_PI / 2.0);
  viz::draw_text(cr, y_label, 0, 0, Align::kCenter);
  cairo_restore(cr);
}

// The curves, clipped to the axes; a non-finite point breaks the line, a lone point is a dot.
void draw_lines(cairo_t* cr, const Axes& a, const std::vector<Curve>& curves) {
  cairo_save(cr);
  cairo_rectangle(cr, a.x0, a.y1, a.x1 - a.x0, a.y0 - a.y1);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (size_t c = 0; c < curves.size(); ++c) {
    bool pen = false;
    int points = 0;
    for (size_t k = 0; k < curves[c].xs.size(); ++k) {
      const double x = curves[c].xs[k], y = curves[c].ys[k];
      if (!std::isfinite(x) || !std::isfinite(y)) {
        pen = false;
        continue;
      }
      if (pen) {
        cairo_line_to(cr, a.px(x), a.py(y));
      } else {
        cairo_move_to(cr, a.px(x), a.py(y));
      }
      pen = true;
      ++points;
    }
    viz::set_color(cr, viz::curve_color(static_cast<int>(c)));
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    if (points == 1) {  // a lone point would be invisible as a line
      for (size_t k = 0; k < curves[c].xs.size(); ++k) {
        if (std::isfinite(curves[c].xs[k]) && std::isfinite(curves[c].ys[k])) {
          cairo_arc(cr, a.px(curves[c].xs[k]), a.py(curves[c].ys[k]), 3.0, 0, 2 * M_PI);
          cairo_fill(cr);
        }
      }
    }
  }
  cairo_restore(cr);
}

// The legend box in the lower-right corner (success curves rise toward the upper right).
void draw_curve_legend(cairo_t* cr, const Axes& a, const std::vector<Curve>& curves) {
  if (curves.empty()) return;
  viz::set_font(cr, 10.5);
  double w = 0;
  for (const Curve& c : curves) w = std::max(w, viz::text_width(cr, c.label));
  const double row = 16.0, bw = w + 40.0, bh = row * curves.size() + 8.0;
  const double bx = a.x1 - bw - 8.0, by = a.y0 - bh - 8.0;
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.78);
  cairo_set_line_width(cr, 0.6);
  cairo_stroke(cr);
  for (size_t c = 0; c < curves.size(); ++c) {
    const double cy = by + 4.0 + row * (c + 0.5);
    viz::set_color(cr, viz::curve_color(static_cast<int>(c)));
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, bx + 7, cy);
    cairo_line_to(cr, bx + 27, cy);
    cairo_stroke(cr);
    viz::set_color(cr, viz::kTextColor);
    viz::draw_text(cr, curves[c].label, bx + 33, cy + 3.5);
  }
}

}  // namespace

void plot_curves(const std::vector<Curve>& curves, const std::string& title,
                 const std::string& x_label, const std::string& y_label, const std::string& path) {
  viz::format_from_path(path);
  const Axes axes = fit_axes(curves);
  viz::write_figure(path, kWidth, kHeight, 2.0, [&](cairo_t* cr) {
    draw_grid(cr, axes);
    draw_labels(cr, axes, title, x_label, y_label);
    draw_lines(cr, axes, curves);
    draw_curve_legend(cr, axes, curves);
  });
}

}  // namespace sinav
