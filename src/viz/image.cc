#include "sinav/viz/image.h"

#include <cairo.h>

#include <stdexcept>

namespace sinav {

RgbImage read_png(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(s));
    cairo_surface_destroy(s);
    throw std::runtime_error("cannot read PNG '" + path + "': " + why);
  }
  cairo_surface_flush(s);
  RgbImage img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const cairo_format_t format = cairo_image_surface_get_format(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  for (int y = 0; y < img.height; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      const uint32_t px = row[x];
      // ARGB32 is premultiplied: over white, c' = c + (255 - a).
      const int a = format == CAIRO_FORMAT_ARGB32 ? static_cast<int>(px >> 24) : 255;
      uint8_t* out = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
      out[0] = static_cast<uint8_t>(((px >> 16) & 0xff) + (255 - a));
      out[1] = static_cast<uint8_t>(((px >> 8) & 0xff) + (255 - a));
      out[2] = static_cast<uint8_t>((px & 0xff) + (255 - a));
    }
  }
  cairo_surface_destroy(s);
  return img;
}

void write_png(const RgbImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("write_png '" + path + "': " + std::to_string(image.rgb.size()) +
                                " bytes for " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " x 3");
  }
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* in = &image.rgb[(static_cast<size_t>(y) * image.width + x) * 3];
      row[x] = 0xff000000u | (uint32_t{in[0]} << 16) | (uint32_t{in[1]} << 8) | in[2];
    }
  }
  cairo_surface_mark_dirty(s);
  const cairo_status_t status = cairo_surface_write_to_png(s, path.c_str());
  cairo_surface_destroy(s);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write PNG '" + path + "': " + cairo_status_to_string(status));
  }
}

}  // namespace sinav
