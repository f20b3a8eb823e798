#pragma once
// Internal to omnitopo_plot: a cairo image surface with the text and line helpers both figure kinds share.
// Headless: an image surface and cairo's toy text API need no X server, only fontconfig.

#include <cairo.h>

#include <memory>
#include <string>

#include "omnitopo/app/report/colour.h"
#include "omnitopo/core/result.h"

namespace omnitopo::report::detail {

/// Horizontal anchor of a text: its left end, centre or right end at the given x.
enum class HAlign { Left, Centre, Right };
/// Vertical anchor of a text: its top, middle (of the digits' height) or baseline at the given y.
enum class VAlign { Top, Middle, Baseline };

/// A white ARGB32 canvas of width x height pixels with a drawing context; check status() after construction.
class Canvas {
 public:
  Canvas(int width_px, int height_px);
  /// Ok, or an Error naming what cairo refused (for example a surface too large).
  Status status() const;
  cairo_t* cr() const { return cr_.get(); }
  cairo_surface_t* surface() const { return surface_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Sets the source colour, alpha in 0..1.
  void colour(Rgb c, double alpha = 1.0) const;
  /// Selects the sans font (bold or not) at size_px.
  void font(double size_px, bool bold = false) const;
  /// Width of text in the current font, pixels.
  double textWidth(const std::string& text) const;
  /// Draws text anchored at (x, y) in the current font and colour, rotated by angle_rad (counter-clockwise).
  void text(const std::string& text, double x, double y, HAlign h, VAlign v, double angle_rad = 0.0) const;
  /// Writes the canvas to png_path; an Error names the path and cairo's reason.
  Status writePng(const std::string& png_path) const;

 private:
  struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  };
  struct ContextDeleter {
    void operator()(cairo_t* c) const { cairo_destroy(c); }
  };
  int width_;
  int height_;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
  std::unique_ptr<cairo_t, ContextDeleter> cr_;
};

/// Pixel coordinate centred on a pixel, so that 1 px lines at integer positions stay crisp.
inline double crisp(double px) { return static_cast<double>(static_cast<long>(px)) + 0.5; }

}  // namespace omnitopo::report::detail
