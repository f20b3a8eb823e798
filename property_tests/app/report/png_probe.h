#pragma once
// Test helper: reads a PNG back with cairo and reports its size and pixel colours.

#include <cairo.h>

#include <unistd.h>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace omnitopo::report::test {

/// An 8-bit colour read from a PNG.
struct Pixel {
  int r = 0;
  int g = 0;
  int b = 0;
  int luma() const { return (r * 299 + g * 587 + b * 114) / 1000; }
};

/// True when the file starts with the 8-byte PNG signature.
inline bool hasPngSignature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  const unsigned char expected[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return in.gcount() == 8 && std::equal(sig, sig + 8, expected);
}

/// A PNG loaded with cairo_image_surface_create_from_png; ok() is false when it could not be read.
class PngProbe {
 public:
  explicit PngProbe(const std::string& path) : s_(cairo_image_surface_create_from_png(path.c_str())) {}
  ~PngProbe() { cairo_surface_destroy(s_); }
  PngProbe(const PngProbe&) = delete;
  PngProbe& operator=(const PngProbe&) = delete;
  bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  /// Colour of pixel (x, y), image coordinates (y down); opaque images only.
  Pixel at(int x, int y) const {
    cairo_surface_flush(s_);
    const unsigned char* row =
        cairo_image_surface_get_data(s_) + static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(s_);
    std::uint32_t v = 0;
    std::memcpy(&v, row + 4 * x, 4);
    return {static_cast<int>((v >> 16U) & 0xffU), static_cast<int>((v >> 8U) & 0xffU), static_cast<int>(v & 0xffU)};
  }

 private:
  cairo_surface_t* s_;
};

/// A fresh folder under the system temp dir for one test's outputs.
inline std::filesystem::path freshTempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("omnitopo_report_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace omnitopo::report::test
