#include "demo_monitor/figure6.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "figure/canvas.hpp"
#include "figure/scene.hpp"

namespace vtt::demo {

namespace {

constexpr figure::Color kNoFill{0, 0, 0, 0};
constexpr figure::Color kReferenceOrange{1.0, 0.6, 0.0, 1.0};
constexpr figure::Color kTruePath{0.45, 0.0, 0.6, 1.0};  // violet, drawn last: on top of all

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
  std::vector<double> xs;
  std::vector<double> ys;
  for (const TruthSample& t : truth) {
    xs.push_back(t.x);
    ys.push_back(t.y);
  }
  canvas.polyline(xs, ys, kTruePath, 2.0);
}

/// What each colour is, with the mark each is drawn with.
std::vector<figure::LegendItem> legend() {
  using Mark = figure::LegendItem::Mark;
  std::vector<figure::LegendItem> items = figure::world_legend();
  items.push_back({"tube", Mark::kOutline, figure::kTubeBlack});
  items.push_back({"pose enclosure centres", Mark::kDot, figure::kCentreGreen});
  items.push_back({"spline reference", Mark::kDot, kReferenceOrange});
  items.push_back({"true path", Mark::kLine, kTruePath});
  return items;
}

}  // namespace

void write_figure6(const RunRecord& record, const std::string& path, const std::string& caption) {
  if (!record.tube) throw std::invalid_argument("Figure 6: the run has no tube to draw");
  const msg::Tube& tube = *record.tube;
  std::vector<PlanarBox> obstacles;
  for (const msg::PlanarBox& o : tube.obstacles) obstacles.push_back(planar(o));
  const std::vector<std::string> caption_lines =
      figure::wrap_words(caption, figure::caption_chars_per_line(800));
  figure::Canvas canvas(path, figure::window_for(planar(tube.workspace)), 800,
                        figure::figure_margins(caption_lines.size()));
  figure::draw_world(canvas, planar(tube.workspace), obstacles, state(tube.initial),
                     state(tube.goal));
  draw_tube_outlines(canvas, tube);
  for (const Point2& p : record.reference_points) canvas.dot(p.x, p.y, 1.2, kReferenceOrange);
  for (const Point2& p : record.pose_centres) canvas.dot(p.x, p.y, 1.0, figure::kCentreGreen);
  draw_true_path(canvas, record.truth);
  figure::draw_axes(canvas);
  figure::draw_legend(canvas, legend());
  figure::draw_caption_lines(canvas, caption_lines);
  canvas.finish();
}

}  // namespace vtt::demo
