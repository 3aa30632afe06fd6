// The Figure 5 drawing: read the PNG back and check the colours where the scene puts things;
// the SVG comes from the same calls.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "figure/scene.hpp"

namespace vtt::figure {
namespace {

PlanarBox planar(double x0, double x1, double y0, double y1) {
  PlanarBox b;
  b << Interval(x0, x1), Interval(y0, y1);
  return b;
}

StateBox state(double x0, double x1, double y0, double y1) {
  StateBox b;
  b << Interval(x0, x1), Interval(y0, y1), Interval(0, 1);
  return b;
}

struct Rgb {
  int r, g, b;
};

// Pixel at world (x, y) of an 800 px image of window_for([0,10]^2) with the default margin.
Rgb pixel(cairo_surface_t* s, double x, double y) {
  const WorldWindow w = window_for(planar(0, 10, 0, 10));
  const double scale = (800 - 40) / (w.x_max - w.x_min);
  const int height = cairo_image_surface_get_height(s);
  const int px = static_cast<int>(20 + (x - w.x_min) * scale);
  const int py = static_cast<int>(height - 20 - (y - w.y_min) * scale);
  const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(py) * cairo_image_surface_get_stride(s);
  const unsigned char* row = cairo_image_surface_get_data(s) + offset;
  const auto* argb = reinterpret_cast<const std::uint32_t*>(row);  // premultiplied, opaque here
  const std::uint32_t v = argb[px];
  return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff),
          static_cast<int>(v & 0xff)};
}

TEST(Figure5, ColoursWhereTheSceneIs) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string png = (dir / "vtt_figure_test.png").string();
  const std::string svg = (dir / "vtt_figure_test.svg").string();
  Tube tube;
  TubeBox b;
  b.state = state(4, 5, 7, 8);
  tube.boxes.push_back(b);
  for (const std::string& path : {png, svg}) {
    Canvas canvas(path, window_for(planar(0, 10, 0, 10)));
    draw_world(canvas, planar(0, 10, 0, 10), {planar(2, 3, 1, 6)}, state(0.5, 1, 0.5, 1),
               state(7, 9, 1, 3));
    draw_tube(canvas, tube);
    canvas.finish();
  }
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), 800);
  const Rgb obstacle = pixel(s, 2.5, 3), goal = pixel(s, 8, 2), centre = pixel(s, 4.5, 7.5);
  const Rgb free_space = pixel(s, 6, 5), box_inside = pixel(s, 4.2, 7.8);
  EXPECT_GT(obstacle.r, 180);
  EXPECT_LT(obstacle.g, 60);
  EXPECT_GT(goal.b, 180);
  EXPECT_LT(goal.r, 220);
  EXPECT_GT(centre.g, 120);
  EXPECT_LT(centre.r, 60);
  EXPECT_EQ(free_space.r + free_space.g + free_space.b, 3 * 255);
  EXPECT_EQ(box_inside.r + box_inside.g + box_inside.b, 3 * 255);  // boxes are outlines
  cairo_surface_destroy(s);
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  std::filesystem::remove(png);
  std::filesystem::remove(svg);
}

TEST(FigureCaption, WrapsAtSpacesWithinTheWidthAndKeepsEveryWord) {
  const std::string text =
      "Figure 6 (vtt_demo): goal reached, 3208/3208 ground-truth samples inside";
  const std::vector<std::string> lines = wrap_words(text, 20);
  std::string joined;
  for (const std::string& l : lines) {
    EXPECT_LE(l.size(), 20u) << l;
    joined += (joined.empty() ? "" : " ") + l;
  }
  EXPECT_EQ(joined, text);
  EXPECT_EQ(wrap_words("a-word-longer-than-the-width x", 5),
            (std::vector<std::string>{"a-word-longer-than-the-width", "x"}));
  EXPECT_GT(figure_margins(3).bottom, figure_margins(1).bottom);  // room for every line
}

TEST(Figure5, AxesAndLegendAreDrawnOutsideTheWindow) {
  // The same scene with axes, legend and a caption: the window moves in by the margins, and
  // pixels left of it and below it are no longer all white (tick labels, "x [m]").
  const std::string png = (std::filesystem::temp_directory_path() / "vtt_axes_test.png").string();
  {
    Canvas canvas(png, window_for(planar(0, 10, 0, 10)), 800, figure_margins(2));
    draw_world(canvas, planar(0, 10, 0, 10), {}, state(0.5, 1, 0.5, 1), state(7, 9, 1, 3));
    draw_axes(canvas);
    draw_legend(canvas, world_legend());
    draw_caption_lines(canvas, {"line one", "line two"});
    canvas.finish();
  }
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(s);
  const int h = cairo_image_surface_get_height(s);
  const auto dark_pixels = [&](int x0, int x1, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(
          cairo_image_surface_get_data(s) +
          static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(s));
      for (int x = x0; x < x1; ++x) n += (row[x] & 0xff) < 128 ? 1 : 0;
    }
    return n;
  };
  const Margins m = figure_margins(2);
  EXPECT_GT(dark_pixels(0, m.left - 2, m.top, h - m.bottom), 20);        // y tick labels
  EXPECT_GT(dark_pixels(m.left, w - m.right, h - m.bottom + 2, h), 40);  // x labels, caption
  EXPECT_GT(dark_pixels(0, w, 0, m.top - 2), 20);                        // the legend
  cairo_surface_destroy(s);
  std::filesystem::remove(png);
}

TEST(Figure5, BadOutputNamesAreErrors) {
  EXPECT_THROW(format_from_path("figure.jpg"), std::invalid_argument);
  EXPECT_THROW(Canvas("/no/such/dir/x.svg", WorldWindow{}), std::runtime_error);
}

}  // namespace
}  // namespace vtt::figure
