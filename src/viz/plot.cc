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

void plot_curves(const std::vector<Curve>& curves, const std::string& title,
                 const std::string& x_label, const std::string& y_label, const std::string& path) {
  viz::format_from_path(path);
  Range xr, yr;
  for (const Curve& c : curves) {
    if (c.xs.size() != c.ys.size()) {
      throw std::invalid_argument("plot_curves: curve '" + c.label + "' has " +
                                  std::to_string(c.xs.size()) + " xs and " +
                                  std::to_string(c.ys.size()) + " ys");
    }
    for (size_t k = 0; k < c.xs.size(); ++k) {
      if (std::isfinite(c.xs[k]) && std::isfinite(c.ys[k])) {
        xr.add(c.xs[k]);
        yr.add(c.ys[k]);
      }
    }
  }
  double xstep = 1.0, ystep = 1.0;
  xr = nice_range(xr, &xstep);
  yr = nice_range(yr, &ystep);

  viz::write_figure(path, kWidth, kHeight, 2.0, [&](cairo_t* cr) {
    const double x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
    auto px = [&](double x) { return x0 + (x - xr.lo) / (xr.hi - xr.lo) * (x1 - x0); };
    auto py = [&](double y) { return y0 - (y - yr.lo) / (yr.hi - yr.lo) * (y0 - y1); };

    // Grid, ticks and tick labels.
    viz::set_font(cr, 10.0);
    cairo_set_line_width(cr, 0.6);
    for (double x = xr.lo; x <= xr.hi + xstep * 1e-6; x += xstep) {
      cairo_set_source_rgb(cr, 0.90, 0.90, 0.91);
      cairo_move_to(cr, px(x), y0);
      cairo_line_to(cr, px(x), y1);
      cairo_stroke(cr);
      viz::set_color(cr, viz::kTextColor);
      cairo_move_to(cr, px(x), y0);
      cairo_line_to(cr, px(x), y0 + 4);
      cairo_stroke(cr);
      viz::draw_text(cr, tick_label(x, xstep), px(x), y0 + 16, Align::kCenter);
    }
    for (double y = yr.lo; y <= yr.hi + ystep * 1e-6; y += ystep) {
      cairo_set_source_rgb(cr, 0.90, 0.90, 0.91);
      cairo_move_to(cr, x0, py(y));
      cairo_line_to(cr, x1, py(y));
      cairo_stroke(cr);
      viz::set_color(cr, viz::kTextColor);
      cairo_move_to(cr, x0 - 4, py(y));
      cairo_line_to(cr, x0, py(y));
      cairo_stroke(cr);
      viz::draw_text(cr, tick_label(y, ystep), x0 - 7, py(y) + 3.5, Align::kRight);
    }
    cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
    viz::set_color(cr, viz::kTextColor);
    cairo_set_line_width(cr, 0.9);
    cairo_stroke(cr);

    // Labels.
    viz::set_font(cr, 14.0, true);
    viz::draw_text(cr, title, (x0 + x1) / 2.0, 24, Align::kCenter);
    viz::set_font(cr, 11.5);
    viz::draw_text(cr, x_label, (x0 + x1) / 2.0, kHeight - 14, Align::kCenter);
    cairo_save(cr);
    cairo_translate(cr, 18, (y0 + y1) / 2.0);
    cairo_rotate(cr, -M_PI / 2.0);
    viz::draw_text(cr, y_label, 0, 0, Align::kCenter);
    cairo_restore(cr);

    // Curves, clipped to the axes; a non-finite point breaks the line.
    cairo_save(cr);
    cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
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
          cairo_line_to(cr, px(x), py(y));
        } else {
          cairo_move_to(cr, px(x), py(y));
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
            cairo_arc(cr, px(curves[c].xs[k]), py(curves[c].ys[k]), 3.0, 0, 2 * M_PI);
            cairo_fill(cr);
          }
        }
      }
    }
    cairo_restore(cr);

    // Legend box in the lower-right corner (success curves rise toward the upper right).
    if (!curves.empty()) {
      viz::set_font(cr, 10.5);
      double w = 0;
      for (const Curve& c : curves) w = std::max(w, viz::text_width(cr, c.label));
      const double row = 16.0, bw = w + 40.0, bh = row * curves.size() + 8.0;
      const double bx = x1 - bw - 8.0, by = y0 - bh - 8.0;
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
  });
}

}  // namespace sinav
