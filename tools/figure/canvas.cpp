#include "figure/canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtt::figure {

Format format_from_path(const std::string& path) {
  auto ends_with = [&](const std::string& suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".svg")) return Format::kSvg;
  if (ends_with(".png")) return Format::kPng;
  throw std::invalid_argument("figure: output '" + path + "' must end in .svg or .png");
}

namespace {
int height_for(WorldWindow w, int width_px, Margins m) {
  const double inner = width_px - static_cast<double>(m.left + m.right);
  return static_cast<int>(std::lround(inner * (w.y_max - w.y_min) / (w.x_max - w.x_min))) + m.top +
         m.bottom;
}
}  // namespace

Canvas::Canvas(const std::string& path, WorldWindow window, int width_px, Margins margins)
    : path_(path),
      format_(format_from_path(path)),
      window_(window),
      width_px_(width_px),
      height_px_(0),
      margins_(margins),
      scale_(0),
      surface_(nullptr, cairo_surface_destroy),
      cr_(nullptr, cairo_destroy) {
  if (!(window.x_max > window.x_min) || !(window.y_max > window.y_min)) {
    throw std::invalid_argument("figure: empty world window");
  }
  if (width_px <= margins.left + margins.right) {
    throw std::invalid_argument("figure: width too small");
  }
  height_px_ = height_for(window, width_px, margins);
  scale_ = (width_px - static_cast<double>(margins.left + margins.right)) /
           (window.x_max - window.x_min);
  if (format_ == Format::kSvg) {
    surface_.reset(cairo_svg_surface_create(path.c_str(), width_px_, height_px_));
  } else {
    surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px_, height_px_));
  }
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("figure: cannot create surface for '" + path +
                             "': " + cairo_status_to_string(cairo_surface_status(surface_.get())));
  }
  cr_.reset(cairo_create(surface_.get()));
  // White background, so the PNG is not transparent and both formats look the same.
  cairo_set_source_rgb(cr_.get(), 1, 1, 1);
  cairo_paint(cr_.get());
}

Canvas::~Canvas() {
  try {
    finish();
  } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch): destructor must not throw
  }
}

double Canvas::to_px_x(double x) const { return margins_.left + (x - window_.x_min) * scale_; }
double Canvas::to_px_y(double y) const {
  return height_px_ - margins_.bottom - (y - window_.y_min) * scale_;
}

void Canvas::set_color(Color c) { cairo_set_source_rgba(cr_.get(), c.r, c.g, c.b, c.a); }

void Canvas::rectangle(double x0, double x1, double y0, double y1, Color fill, Color stroke,
                       double line_px) {
  const double px0 = to_px_x(std::min(x0, x1)), px1 = to_px_x(std::max(x0, x1));
  const double py0 = to_px_y(std::max(y0, y1)), py1 = to_px_y(std::min(y0, y1));
  pixel_rectangle(px0, py0, px1 - px0, py1 - py0, fill, stroke, line_px);
}

void Canvas::pixel_rectangle(double px, double py, double w, double h, Color fill, Color stroke,
                             double line_px) {
  cairo_t* cr = cr_.get();
  cairo_rectangle(cr, px, py, w, h);
  if (fill.a > 0) {
    set_color(fill);
    if (line_px > 0) {
      cairo_fill_preserve(cr);
    } else {
      cairo_fill(cr);
    }
  }
  if (line_px > 0) {
    set_color(stroke);
    cairo_set_line_width(cr, line_px);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void Canvas::dot(double x, double y, double radius_px, Color color) {
  pixel_dot(to_px_x(x), to_px_y(y), radius_px, color);
}

void Canvas::pixel_dot(double px, double py, double radius_px, Color color) {
  cairo_t* cr = cr_.get();
  cairo_new_sub_path(cr);
  cairo_arc(cr, px, py, radius_px, 0, 2 * M_PI);
  set_color(color);
  cairo_fill(cr);
}

void Canvas::line(double x0, double y0, double x1, double y1, Color color, double line_px) {
  pixel_line(to_px_x(x0), to_px_y(y0), to_px_x(x1), to_px_y(y1), color, line_px);
}

void Canvas::polyline(const std::vector<double>& xs, const std::vector<double>& ys, Color color,
                      double line_px) {
  const std::size_t n = std::min(xs.size(), ys.size());
  if (n < 2) return;
  cairo_t* cr = cr_.get();
  cairo_move_to(cr, to_px_x(xs[0]), to_px_y(ys[0]));
  for (std::size_t i = 1; i < n; ++i) cairo_line_to(cr, to_px_x(xs[i]), to_px_y(ys[i]));
  set_color(color);
  cairo_set_line_width(cr, line_px);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void Canvas::pixel_line(double px0, double py0, double px1, double py1, Color color,
                        double line_px) {
  cairo_t* cr = cr_.get();
  cairo_move_to(cr, px0, py0);
  cairo_line_to(cr, px1, py1);
  set_color(color);
  cairo_set_line_width(cr, line_px);
  cairo_stroke(cr);
}

double Canvas::text_width(const std::string& text, double size_px) {
  cairo_t* cr = cr_.get();
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  cairo_text_extents_t e{};
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

void Canvas::text(double px, double py, const std::string& text, double size_px, Color color) {
  cairo_t* cr = cr_.get();
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  set_color(color);
  cairo_move_to(cr, px, py);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

void Canvas::finish() {
  if (finished_) return;
  finished_ = true;
  cairo_surface_flush(surface_.get());
  if (format_ == Format::kPng) {
    const cairo_status_t st = cairo_surface_write_to_png(surface_.get(), path_.c_str());
    if (st != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("figure: cannot write '" + path_ +
                               "': " + cairo_status_to_string(st));
    }
  }
  cairo_surface_finish(surface_.get());
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("figure: cannot finish '" + path_ +
                             "': " + cairo_status_to_string(cairo_surface_status(surface_.get())));
  }
}

}  // namespace vtt::figure
