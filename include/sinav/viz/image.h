// PNG files in and out (through cairo): render_rgb frames to disk, figures read back by tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sinav {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // (height x width x 3), row-major, composited over white
};

// Throws std::runtime_error naming the file when it cannot be read or decoded.
RgbImage read_png(const std::string& path);

// Throws std::invalid_argument when rgb.size() != width * height * 3, std::runtime_error naming
// the file when it cannot be written.
void write_png(const RgbImage& image, const std::string& path);

}  // namespace sinav
