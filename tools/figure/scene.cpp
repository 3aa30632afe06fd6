#include "figure/scene.hpp"

namespace vtt::figure {

namespace {
constexpr Color kNone{0, 0, 0, 0};
constexpr Color kGrey{0.5, 0.5, 0.5, 1};
}  // namespace

WorldWindow window_for(const PlanarBox& workspace) {
  const double border = 0.02 * (workspace(0).width() + workspace(1).width()) / 2;
  return {workspace(0).lower() - border, workspace(0).upper() + border,
          workspace(1).lower() - border, workspace(1).upper() + border};
}

void draw_world(Canvas& canvas, const PlanarBox& workspace, const std::vector<PlanarBox>& obstacles,
                const StateBox& initial, const StateBox& goal) {
  canvas.rectangle(workspace(0).lower(), workspace(0).upper(), workspace(1).lower(),
                   workspace(1).upper(), kNone, kGrey, 1.0);
  for (const PlanarBox& o : obstacles) {
    canvas.rectangle(o(0).lower(), o(0).upper(), o(1).lower(), o(1).upper(), kObstacleRed,
                     kObstacleRed, 1.0);
  }
  const Color goal_fill{kGoalBlue.r, kGoalBlue.g, kGoalBlue.b, 0.25};
  canvas.rectangle(goal(0).lower(), goal(0).upper(), goal(1).lower(), goal(1).upper(), goal_fill,
                   kGoalBlue, 2.0);
  canvas.rectangle(initial(0).lower(), initial(0).upper(), initial(1).lower(), initial(1).upper(),
                   kNone, kGrey, 1.5);
}

void draw_tube(Canvas& canvas, const Tube& tube) {
  for (const TubeBox& b : tube.boxes) {
    canvas.rectangle(b.state(0).lower(), b.state(0).upper(), b.state(1).lower(), b.state(1).upper(),
                     kNone, kTubeBlack, 0.8);
  }
  for (const TubeBox& b : tube.boxes) {
    canvas.dot(b.state(0).mid(), b.state(1).mid(), 2.5, kCentreGreen);
  }
}

void draw_caption(Canvas& canvas, const std::string& text) {
  canvas.text(8, canvas.height_px() - 6, text, 12, kGrey);
}

}  // namespace vtt::figure
