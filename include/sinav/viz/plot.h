// Line plots for the report, e.g. success rate over training steps: axes with ticks and labels, a
// legend, one colour per curve. PNG, SVG or PDF by extension, like the trajectory figures.
#pragma once

#include <string>
#include <vector>

namespace sinav {

struct Curve {
  std::string label;       // legend entry
  std::vector<double> xs;  // (n), any order is drawn as given
  std::vector<double> ys;  // (n), same length as xs; non-finite points break the line
};

// Throws std::invalid_argument for an unknown extension or a curve whose xs and ys differ in
// length, std::runtime_error naming the file when it cannot be written. No curves (or no finite
// points) still draws empty axes.
void plot_curves(const std::vector<Curve>& curves, const std::string& title,
                 const std::string& x_label, const std::string& y_label, const std::string& path);

}  // namespace sinav
