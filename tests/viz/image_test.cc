// PNG in and out (src/viz/image.cc): a round trip keeps every pixel; wrong sizes and unreadable
// files are errors naming what is wrong.
#include "sinav/viz/image.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace sinav {
namespace {

TEST(Image, PngRoundTripKeepsEveryPixel) {
  RgbImage img;
  img.width = 5;
  img.height = 3;
  for (int k = 0; k < 5 * 3 * 3; ++k) img.rgb.push_back(static_cast<uint8_t>(17 * k));
  const std::string path = ::testing::TempDir() + "/sinav_image_test.png";
  write_png(img, path);
  const RgbImage back = read_png(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(Image, BadSizesAndFilesAreErrors) {
  RgbImage img;
  img.width = 2;
  img.height = 2;
  img.rgb.assign(11, 0);  // one byte short
  EXPECT_THROW(write_png(img, ::testing::TempDir() + "/sinav_short.png"), std::invalid_argument);
  const std::string junk = ::testing::TempDir() + "/sinav_junk.png";
  std::ofstream(junk) << "not a png";
  try {
    read_png(junk);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(junk), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinav
