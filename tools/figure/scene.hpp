#pragma once
/// The paper's figure vocabulary on a Canvas: obstacles red, goal blue, tube boxes black, their
/// centres green (Figure 5); Figure 6 adds the robot's boxes with the same calls.
#include <string>
#include <vector>

#include "core/tube/tube.hpp"
#include "figure/canvas.hpp"

namespace vtt::figure {

/// The window showing `workspace` (with a small border).
WorldWindow window_for(const PlanarBox& workspace);

/// Workspace outline (grey), obstacles (filled red), goal (blue outline and light fill),
/// initial box (grey outline).
void draw_world(Canvas& canvas, const PlanarBox& workspace, const std::vector<PlanarBox>& obstacles,
                const StateBox& initial, const StateBox& goal);

/// Every tube box's (x, y) projection as a black outline and its centre as a green dot.
void draw_tube(Canvas& canvas, const Tube& tube);

/// `text` broken at spaces into lines of at most `max_chars` characters (a longer word stays
/// whole on its own line).
std::vector<std::string> wrap_words(const std::string& text, std::size_t max_chars);

/// Characters of 12 px caption text that fit a line of a `width_px` wide figure.
std::size_t caption_chars_per_line(int width_px);

/// Margins for a figure with axes, a one-line legend on top and `caption_lines` lines below.
Margins figure_margins(std::size_t caption_lines);

/// Axes in metres along the bottom and left of the window: a frame, ticks at a round step
/// (1, 2 or 5 times a power of ten, 4 to 10 of them) with their values, and "x [m]", "y [m]".
void draw_axes(Canvas& canvas);

/// The caption, one line per entry, below the axes (room from figure_margins).
void draw_caption_lines(Canvas& canvas, const std::vector<std::string>& lines);

/// One legend entry: how it is drawn in the picture, and its colour.
struct LegendItem {
  enum class Mark { kFilled, kOutline, kDot, kLine };
  std::string label;
  Mark mark;
  Color color;
};

/// A one-line legend above the window: each entry's mark as drawn in the picture, then its label.
void draw_legend(Canvas& canvas, const std::vector<LegendItem>& items);

/// The legend entries of draw_world and draw_tube (Figure 5).
std::vector<LegendItem> world_legend();
std::vector<LegendItem> tube_legend();

}  // namespace vtt::figure
