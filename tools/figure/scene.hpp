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

/// A caption line at the bottom left of the picture.
void draw_caption(Canvas& canvas, const std::string& text);

}  // namespace vtt::figure
