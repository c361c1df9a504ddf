#pragma once
// A PNG file's pixels (libpng's simplified API), for tests that look at
// screenshots.

#include <png.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace palpate::testing {

struct RgbImage {
  int width = 0;
  int height = 0;
  /// Row-major, 3 bytes a pixel.
  std::vector<std::uint8_t> rgb;

  [[nodiscard]] const std::uint8_t* at(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  }
};

/// The image in `file`; empty (width 0) when it cannot be read as a PNG.
inline RgbImage read_png(const std::filesystem::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  RgbImage result;
  if (png_image_begin_read_from_file(&image, file.c_str()) == 0) return result;
  image.format = PNG_FORMAT_RGB;
  result.rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, result.rgb.data(), 0, nullptr) == 0) {
    png_image_free(&image);
    return {};
  }
  result.width = static_cast<int>(image.width);
  result.height = static_cast<int>(image.height);
  return result;
}

/// How many pixels of the rectangle [x0, x1) × [y0, y1) differ from `rgb` by
/// more than `tolerance` in some channel.
inline long long pixels_unlike(const RgbImage& image, int x0, int y0, int x1, int y1, const std::uint8_t (&rgb)[3],
                               int tolerance = 8) {
  long long count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(int{p[c]} - int{rgb[c]}) > tolerance) {
          ++count;
          break;
        }
    }
  return count;
}

/// How many pixels of two images of one size differ by more than `tolerance`
/// in some channel (−1 when their sizes differ).
inline long long pixels_differing(const RgbImage& a, const RgbImage& b, int tolerance = 8) {
  if (a.width != b.width || a.height != b.height) return -1;
  long long count = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size(); i += 3)
    for (std::size_t c = 0; c < 3; ++c)
      if (std::abs(int{a.rgb[i + c]} - int{b.rgb[i + c]}) > tolerance) {
        ++count;
        break;
      }
  return count;
}

}  // namespace palpate::testing
