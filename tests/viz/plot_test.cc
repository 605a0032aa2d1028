#include "sinav/viz/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sinav/viz/image.h"

namespace sinav {
namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path dir = fs::temp_directory_path() / "sinav_viz_test";
  fs::create_directories(dir);
  return dir;
}

std::vector<Curve> success_curves() {
  std::vector<Curve> curves;
  const char* names[] = {"socially integrated", "socially aware k=0", "socially aware k=15"};
  for (int c = 0; c < 3; ++c) {
    Curve cv;
    cv.label = names[c];
    for (int k = 0; k <= 40; ++k) {
      const double x = k * 50000.0;
      cv.xs.push_back(x);
      cv.ys.push_back(1.0 / (1.0 + std::exp(-(x - 6e5 - 2e5 * c) / 1.5e5)));
    }
    curves.push_back(cv);
  }
  return curves;
}

TEST(PlotCurves, PngHasAxesAndColouredCurves) {
  const fs::path p = out_dir() / "success.png";
  plot_curves(success_curves(), "Success rate during training", "environment steps", "success rate",
              p.string());
  const RgbImage img = read_png(p.string());
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 800);
  long non_white = 0, blue = 0, orange = 0;
  for (size_t k = 0; k < img.rgb.size(); k += 3) {
    const int r = img.rgb[k], g = img.rgb[k + 1], b = img.rgb[k + 2];
    if (r < 250 || g < 250 || b < 250) ++non_white;
    if (b > 140 && r < 80 && g > 90 && g < 150) ++blue;     // curve 0 (31, 119, 180)
    if (r > 230 && g > 100 && g < 150 && b < 60) ++orange;  // curve 1 (255, 127, 14)
  }
  EXPECT_GT(non_white, 20000);
  EXPECT_GT(blue, 1000);
  EXPECT_GT(orange, 1000);
}

TEST(PlotCurves, SvgAndEmptyAndBadInput) {
  const fs::path p = out_dir() / "success.svg";
  plot_curves(success_curves(), "t", "x", "y", p.string());
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  EXPECT_NE(ss.str().find("<path"), std::string::npos);
  // No curves (or only NaNs) still draws axes.
  plot_curves({}, "empty", "x", "y", (out_dir() / "empty.png").string());
  plot_curves({{"nan", {1.0, 2.0}, {NAN, NAN}}}, "nan", "x", "y", (out_dir() / "nan.png").string());
  EXPECT_THROW(
      plot_curves({{"bad", {1.0, 2.0}, {1.0}}}, "t", "x", "y", (out_dir() / "bad.png").string()),
      std::invalid_argument);
  EXPECT_THROW(plot_curves(success_curves(), "t", "x", "y", (out_dir() / "bad.gif").string()),
               std::invalid_argument);
  EXPECT_THROW(plot_curves(success_curves(), "t", "x", "y", "/nonexistent_sinav/x.png"),
               std::runtime_error);
}

}  // namespace
}  // namespace sinav
