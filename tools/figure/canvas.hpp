#pragma once
/// A small drawing surface for the paper's figures (Figure 5: scenario + tube; Figure 6 reuses it
/// for the tracked run). One Cairo code path draws into either an SVG or a PNG surface, so both
/// formats show exactly the same picture. World coordinates are metres, y up.
#include <memory>
#include <string>
#include <vector>

struct _cairo;
struct _cairo_surface;

namespace vtt::figure {

/// An RGBA colour, components in [0, 1].
struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};

inline constexpr Color kObstacleRed{0.85, 0.1, 0.1, 1.0};
inline constexpr Color kGoalBlue{0.1, 0.25, 0.9, 1.0};
inline constexpr Color kTubeBlack{0.0, 0.0, 0.0, 1.0};
inline constexpr Color kCentreGreen{0.0, 0.65, 0.0, 1.0};

/// The world window shown: [x_min, x_max] x [y_min, y_max] in metres.
struct WorldWindow {
  double x_min = 0, x_max = 10, y_min = 0, y_max = 10;
};

/// Blank space around the world window, in pixels: room for axes, a legend and a caption.
struct Margins {
  int left = 20, right = 20, top = 20, bottom = 20;
};

enum class Format { kSvg, kPng };

/// Format from the file name's extension (".svg" or ".png"); throws std::invalid_argument.
Format format_from_path(const std::string& path);

class Canvas {
 public:
  /// A canvas of `width_px` pixels (points for SVG) wide; the height follows the window's
  /// aspect ratio. `margins` are left blank around the window. Throws std::runtime_error if
  /// Cairo cannot create the surface (e.g. the SVG file cannot be opened).
  Canvas(const std::string& path, WorldWindow window, int width_px = 800, Margins margins = {});
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  /// Axis-aligned rectangle [x0, x1] x [y0, y1] (metres): filled if fill.a > 0, outlined with
  /// `stroke` and `line_px` (pixels) if line_px > 0.
  void rectangle(double x0, double x1, double y0, double y1, Color fill, Color stroke,
                 double line_px);
  /// Filled disc of radius `radius_px` pixels at (x, y) metres.
  void dot(double x, double y, double radius_px, Color color);
  /// Straight segment between two world points.
  void line(double x0, double y0, double x1, double y1, Color color, double line_px);
  /// One connected path through world points (xs[i], ys[i]), with round joins: a long run of
  /// short steps draws as one smooth line, not as many faint pieces.
  void polyline(const std::vector<double>& xs, const std::vector<double>& ys, Color color,
                double line_px);
  /// Text with its lower left corner at pixel offset (px, py) from the top left of the image.
  void text(double px, double py, const std::string& text, double size_px, Color color);
  /// The width in pixels `text` takes at `size_px`.
  double text_width(const std::string& text, double size_px);
  /// The same shapes at pixel positions (for axes and legends outside the window): a segment,
  /// a rectangle with its top left corner at (px, py), a disc.
  void pixel_line(double px0, double py0, double px1, double py1, Color color, double line_px);
  void pixel_rectangle(double px, double py, double w, double h, Color fill, Color stroke,
                       double line_px);
  void pixel_dot(double px, double py, double radius_px, Color color);

  /// Pixel position of a world coordinate.
  double to_px_x(double x) const;
  double to_px_y(double y) const;

  /// Finishes the file (PNG: writes it; SVG: flushes it). Throws std::runtime_error on failure.
  /// Called by the destructor if not called explicitly (errors are then swallowed).
  void finish();

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  const WorldWindow& window() const { return window_; }
  const Margins& margins() const { return margins_; }

 private:
  void set_color(Color c);

  std::string path_;
  Format format_;
  WorldWindow window_;
  int width_px_;
  int height_px_;
  Margins margins_;
  double scale_;  // pixels per metre
  bool finished_ = false;
  std::unique_ptr<_cairo_surface, void (*)(_cairo_surface*)> surface_;
  std::unique_ptr<_cairo, void (*)(_cairo*)> cr_;
};

}  // namespace vtt::figure
