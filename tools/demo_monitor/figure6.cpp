#include "demo_monitor/figure6.hpp"

#include <stdexcept>
#include <string_view>
#include <utility>

#include "figure/canvas.hpp"
#include "figure/scene.hpp"

namespace vtt::demo {

namespace {

constexpr figure::Color kNoFill{0, 0, 0, 0};
constexpr figure::Color kReferenceRed{0.9, 0.0, 0.0, 1.0};
constexpr figure::Color kTruePath{0.35, 0.0, 0.45, 1.0};  // dark violet: distinct from all others

Interval interval(const msg::Interval& i) { return Interval(i.lower, i.upper); }

PlanarBox planar(const msg::PlanarBox& b) { return PlanarBox(interval(b.x), interval(b.y)); }

StateBox state(const msg::StateBox& b) {
  return StateBox(interval(b.x), interval(b.y), interval(b.theta));
}

void draw_tube_outlines(figure::Canvas& canvas, const msg::Tube& tube) {
  for (const msg::TubeBox& b : tube.boxes) {
    canvas.rectangle(b.state.x.lower, b.state.x.upper, b.state.y.lower, b.state.y.upper, kNoFill,
                     figure::kTubeBlack, 0.6);
  }
}

void draw_true_path(figure::Canvas& canvas, const std::vector<TruthSample>& truth) {
  for (std::size_t i = 1; i < truth.size(); ++i) {
    canvas.line(truth[i - 1].x, truth[i - 1].y, truth[i].x, truth[i].y, kTruePath, 1.2);
  }
}

/// One line of coloured words at the top: what each colour is.
void draw_legend(figure::Canvas& canvas) {
  const std::pair<const char*, figure::Color> items[] = {
      {"obstacles", figure::kObstacleRed}, {"goal", figure::kGoalBlue},
      {"tube", figure::kTubeBlack},        {"pose enclosure centres", figure::kCentreGreen},
      {"spline reference", kReferenceRed}, {"true path", kTruePath}};
  double x = 22;
  for (const auto& [label, color] : items) {
    canvas.text(x, 15, label, 12, color);
    x += 6.3 * static_cast<double>(std::string_view(label).size()) + 18;
  }
}

}  // namespace

void write_figure6(const RunRecord& record, const std::string& path, const std::string& caption) {
  if (!record.tube) throw std::invalid_argument("Figure 6: the run has no tube to draw");
  const msg::Tube& tube = *record.tube;
  std::vector<PlanarBox> obstacles;
  for (const msg::PlanarBox& o : tube.obstacles) obstacles.push_back(planar(o));
  figure::Canvas canvas(path, figure::window_for(planar(tube.workspace)));
  figure::draw_world(canvas, planar(tube.workspace), obstacles, state(tube.initial),
                     state(tube.goal));
  draw_tube_outlines(canvas, tube);
  for (const Point2& p : record.pose_centres) canvas.dot(p.x, p.y, 1.6, figure::kCentreGreen);
  for (const Point2& p : record.reference_points) canvas.dot(p.x, p.y, 1.2, kReferenceRed);
  draw_true_path(canvas, record.truth);
  draw_legend(canvas);
  figure::draw_caption(canvas, caption);
  canvas.finish();
}

}  // namespace vtt::demo
