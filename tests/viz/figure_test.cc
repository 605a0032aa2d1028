#include "sinav/viz/figure.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sinav/viz/image.h"
#include "viz/viz_fixtures.h"

namespace sinav {
namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path dir = fs::temp_directory_path() / "sinav_viz_test";
  fs::create_directories(dir);
  return dir;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct PngStats {
  int width = 0, height = 0;
  long non_white = 0;  // pixels that differ from the white page
  long red = 0;        // strongly red pixels (the violation sparks)
};

// Reads a PNG back (cairo_image_surface_create_from_png inside read_png) and counts its pixels.
PngStats png_stats(const fs::path& p) {
  PngStats st;
  const RgbImage img = read_png(p.string());
  st.width = img.width;
  st.height = img.height;
  for (size_t k = 0; k + 2 < img.rgb.size(); k += 3) {
    const int r = img.rgb[k], g = img.rgb[k + 1], b = img.rgb[k + 2];
    if (r < 250 || g < 250 || b < 250) ++st.non_white;
    if (r > 180 && g < 60 && b < 60) ++st.red;
  }
  return st;
}

int violations(const EpisodeRecord& rec) {
  int n = 0;
  for (const RecordedStep& s : rec.steps) n += static_cast<int>(s.robot_violations.size());
  return n;
}

class FigureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Humans that do not avoid: the orca robot (no personal space) violates theirs.
    passing_ =
        new EpisodeRecord(test::record_episode("passing_prox", BaselinePolicy::kOrca, 1, 0.0));
    circle_ =
        new EpisodeRecord(test::record_episode("circle_crossing_ho", BaselinePolicy::kOrca, 5, 0.0));
  }
  static void TearDownTestSuite() {
    delete passing_;
    delete circle_;
  }
  static EpisodeRecord* passing_;
  static EpisodeRecord* circle_;
};
EpisodeRecord* FigureTest::passing_ = nullptr;
EpisodeRecord* FigureTest::circle_ = nullptr;

TEST_F(FigureTest, PassingRecordHasViolations) {
  // The robot walks through the humans' 0.8 m personal spaces: the figures have sparks.
  ASSERT_GT(passing_->steps.size(), 10u);
  EXPECT_GT(violations(*passing_), 5);
  EXPECT_GT(violations(*circle_), 5);
  EXPECT_FALSE(passing_->steps.back().robot_active) << "the humans walk on after the robot";
}

TEST_F(FigureTest, PngDecodesAndIsNotBlank) {
  const fs::path p = out_dir() / "passing.png";
  RenderOptions opt;
  opt.title = "orca robot among non-cooperative humans, passing_prox";
  opt.legend = false;  // the legend's own spark would count as red
  render_episode(*passing_, p.string(), opt);
  opt.legend = true;
  render_episode(*passing_, (out_dir() / "passing_legend.png").string(), opt);
  const PngStats st = png_stats(p);
  EXPECT_GT(st.width, 400);
  EXPECT_GT(st.height, 150);
  const long total = static_cast<long>(st.width) * st.height;
  EXPECT_GT(st.non_white, total / 20) << "too few drawn pixels";
  EXPECT_LT(st.non_white, total * 9 / 10) << "the background is missing";
  EXPECT_GT(st.red, 50) << "no red violation sparks";
}

TEST_F(FigureTest, PngSizeFollowsScale) {
  const fs::path a = out_dir() / "scale_a.png", b = out_dir() / "scale_b.png";
  RenderOptions opt;
  opt.png_scale = 1.0;
  opt.legend = false;
  render_episode(*circle_, a.string(), opt);
  opt.png_scale = 2.0;
  render_episode(*circle_, b.string(), opt);
  const PngStats sa = png_stats(a), sb = png_stats(b);
  EXPECT_NEAR(sb.width, 2 * sa.width, 2);
  EXPECT_NEAR(sb.height, 2 * sa.height, 2);
}

TEST_F(FigureTest, NoViolationNoRed) {
  // A record without violations has no red pixels: the red comes from the sparks only.
  EpisodeRecord rec = *passing_;
  for (RecordedStep& s : rec.steps) s.robot_violations.clear();
  const fs::path p = out_dir() / "no_violations.png";
  RenderOptions opt;
  opt.legend = false;
  render_episode(rec, p.string(), opt);
  EXPECT_EQ(png_stats(p).red, 0);
}

TEST_F(FigureTest, SvgIsWellFormedWithDrawing) {
  const fs::path p = out_dir() / "circle.svg";
  render_episode(*circle_, p.string());
  const std::string svg = read_all(p);
  ASSERT_FALSE(svg.empty());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  const auto close = svg.rfind("</svg>");
  ASSERT_NE(close, std::string::npos);
  EXPECT_EQ(svg.find_first_not_of(" \n\r\t", close + 6), std::string::npos);
  size_t paths = 0;
  for (size_t pos = svg.find("<path"); pos != std::string::npos; pos = svg.find("<path", pos + 1))
    ++paths;
  EXPECT_GT(paths, 50u);
}

TEST_F(FigureTest, PdfHasHeader) {
  const fs::path p = out_dir() / "circle.pdf";
  render_episode(*circle_, p.string());
  const std::string pdf = read_all(p);
  ASSERT_GT(pdf.size(), 1000u);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
}

TEST_F(FigureTest, SideBySide) {
  const fs::path p = out_dir() / "side_by_side.png";
  EpisodeRecord polite = test::record_episode("passing_prox", BaselinePolicy::kOrca, 1);
  RenderOptions no_legend;
  no_legend.legend = false;
  render_side_by_side({*passing_, polite}, {"humans c = 0", "humans c = 0.5"}, p.string(),
                      no_legend);
  const PngStats two = png_stats(p);
  render_side_by_side({*passing_, polite}, {"humans c = 0", "humans c = 0.5"},
                      (out_dir() / "side_by_side_legend.png").string());
  const fs::path q = out_dir() / "single_for_width.png";
  RenderOptions opt;
  render_episode(*passing_, q.string(), opt);
  const PngStats one = png_stats(q);
  EXPECT_GT(two.width, one.width * 3 / 2) << "two panels at one scale are wider than one";
  EXPECT_GT(two.red, 50);
  EXPECT_THROW(render_side_by_side({*passing_, polite}, {"one"}, p.string()),
               std::invalid_argument);
  EXPECT_THROW(render_side_by_side({}, {}, p.string()), std::invalid_argument);
}

TEST_F(FigureTest, BadExtensionNamesAllowed) {
  try {
    render_episode(*passing_, (out_dir() / "fig.jpg").string());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(".png"), std::string::npos) << msg;
    EXPECT_NE(msg.find(".svg"), std::string::npos) << msg;
    EXPECT_NE(msg.find(".pdf"), std::string::npos) << msg;
  }
  EXPECT_THROW(render_episode(*passing_, (out_dir() / "noext").string()), std::invalid_argument);
}

TEST_F(FigureTest, UnwritablePathNamesFile) {
  for (const char* ext : {".png", ".svg", ".pdf"}) {
    const std::string path = "/nonexistent_dir_sinav/sub/fig" + std::string(ext);
    try {
      render_episode(*passing_, path);
      FAIL() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST_F(FigureTest, BadOptionsAndEmptyRecord) {
  RenderOptions opt;
  opt.disc_interval = 0.0;
  EXPECT_THROW(render_episode(*passing_, (out_dir() / "x.png").string(), opt),
               std::invalid_argument);
  EXPECT_THROW(render_episode(EpisodeRecord{}, (out_dir() / "x.png").string()),
               std::invalid_argument);
}

TEST_F(FigureTest, RgbFrame) {
  const int w = 320, h = 240;
  const std::vector<uint8_t> img = render_rgb(*circle_, 10, w, h);
  ASSERT_EQ(img.size(), static_cast<size_t>(w * h * 3));
  long non_white = 0;
  for (size_t k = 0; k < img.size(); k += 3) {
    if (img[k] < 250 || img[k + 1] < 250 || img[k + 2] < 250) ++non_white;
  }
  EXPECT_GT(non_white, w * h / 50);
  EXPECT_LT(non_white, w * h * 9 / 10);
  // Round trip through a PNG file.
  const fs::path p = out_dir() / "frame.png";
  write_png({w, h, img}, p.string());
  const RgbImage back = read_png(p.string());
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  EXPECT_EQ(back.rgb, img);
  write_png({640, 480, render_rgb(*passing_, 30, 640, 480)},
            (out_dir() / "frame_passing.png").string());
  // The frames move with the agents.
  EXPECT_NE(img, render_rgb(*circle_, 20, w, h));
  // Out-of-range steps clamp; tiny images are rejected.
  EXPECT_EQ(render_rgb(*circle_, 1 << 20, w, h),
            render_rgb(*circle_, static_cast<int>(circle_->steps.size()) - 1, w, h));
  EXPECT_THROW(render_rgb(*circle_, 0, 4, 4), std::invalid_argument);
}

}  // namespace
}  // namespace sinav
