#include "omnitopo/app/report/canvas.h"

namespace omnitopo::report::detail {

Canvas::Canvas(int width_px, int height_px)
    : width_(width_px),
      height_(height_px),
      surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px)),
      cr_(cairo_create(surface_.get())) {
  if (cairo_status(cr_.get()) != CAIRO_STATUS_SUCCESS) return;
  cairo_set_source_rgb(cr_.get(), 1.0, 1.0, 1.0);
  cairo_paint(cr_.get());
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_SLIGHT);
  cairo_set_font_options(cr_.get(), options);
  cairo_font_options_destroy(options);
}

Status Canvas::status() const {
  const cairo_status_t s = cairo_status(cr_.get());
  if (s != CAIRO_STATUS_SUCCESS) {
    return Error{std::string("cairo cannot make a ") + std::to_string(width_) + " x " + std::to_string(height_) +
                     " px image: " + cairo_status_to_string(s),
                 "image size"};
  }
  return Ok{};
}

void Canvas::colour(Rgb c, double alpha) const { cairo_set_source_rgba(cr_.get(), c.r, c.g, c.b, alpha); }

void Canvas::font(double size_px, bool bold) const {
  cairo_select_font_face(cr_.get(), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_.get(), size_px);
}

double Canvas::textWidth(const std::string& text) const {
  cairo_text_extents_t e;
  cairo_text_extents(cr_.get(), text.c_str(), &e);
  return e.x_advance;
}

void Canvas::text(const std::string& text, double x, double y, HAlign h, VAlign v, double angle_rad) const {
  cairo_t* c = cr_.get();
  cairo_text_extents_t e;
  cairo_text_extents(c, text.c_str(), &e);
  // Vertical anchors use the height of the digits, not of this text, so that labels in a row line up.
  cairo_text_extents_t digits;
  cairo_text_extents(c, "0123456789", &digits);
  const double dx = h == HAlign::Left ? 0.0 : h == HAlign::Centre ? -e.x_advance / 2.0 : -e.x_advance;
  const double dy = v == VAlign::Baseline ? 0.0 : v == VAlign::Middle ? -digits.y_bearing / 2.0 : -digits.y_bearing;
  cairo_save(c);
  cairo_translate(c, x, y);
  cairo_rotate(c, -angle_rad);
  cairo_move_to(c, dx, dy);
  cairo_show_text(c, text.c_str());
  cairo_new_path(c);
  cairo_restore(c);
}

Status Canvas::writePng(const std::string& png_path) const {
  if (png_path.empty()) return Error{"the PNG path is empty", "png_path"};
  cairo_surface_flush(surface_.get());
  const cairo_status_t s = cairo_surface_write_to_png(surface_.get(), png_path.c_str());
  if (s != CAIRO_STATUS_SUCCESS) {
    return Error{std::string("cannot write the PNG (") + cairo_status_to_string(s) +
                     "); does the folder exist and is it writable?",
                 png_path};
  }
  return Ok{};
}

}  // namespace omnitopo::report::detail
