#include "bench_compare/compare_figure.hpp"

#include <array>

#include "figure/canvas.hpp"
#include "figure/scene.hpp"

namespace vtt::bench_compare {

namespace {

constexpr figure::Color kNoFill{0, 0, 0, 0};
constexpr figure::Color kExitMark{1.0, 0.0, 0.85, 1.0};  // magenta
// One colour per tracker, in the order given: validated, without the check, pure pursuit.
constexpr std::array<figure::Color, 3> kPathColours = {figure::Color{0.45, 0.0, 0.6, 1.0},
                                                       figure::Color{1.0, 0.55, 0.0, 0.9},
                                                       figure::Color{0.0, 0.6, 0.6, 0.9}};

}  // namespace

void write_compare_figure(const std::string& path, const Scenario& scenario, const Tube& tube,
                          const std::vector<DrawnRuns>& trackers, const std::string& caption) {
  const std::vector<std::string> lines =
      figure::wrap_words(caption, figure::caption_chars_per_line(800));
  figure::Canvas canvas(path, figure::window_for(scenario.workspace), 800,
                        figure::figure_margins(lines.size()));
  figure::draw_world(canvas, scenario.workspace, scenario.obstacles, scenario.initial,
                     scenario.goal);
  for (const TubeBox& b : tube.boxes) {
    canvas.rectangle(b.state(0).lower(), b.state(0).upper(), b.state(1).lower(), b.state(1).upper(),
                     kNoFill, figure::kTubeBlack, 0.5);
  }
  using Mark = figure::LegendItem::Mark;
  std::vector<figure::LegendItem> legend = figure::world_legend();
  legend.push_back({"tube", Mark::kOutline, figure::kTubeBlack});
  // Drawn in reverse so the validated tracker's paths lie on top.
  for (std::size_t k = trackers.size(); k-- > 0;) {
    const figure::Color colour = kPathColours[k % kPathColours.size()];
    for (const LoopResult& r : trackers[k].runs) {
      std::vector<double> xs, ys;
      for (const Eigen::Vector2d& p : r.measured.path) {
        xs.push_back(p.x());
        ys.push_back(p.y());
      }
      if (xs.size() > 1) canvas.polyline(xs, ys, colour, 1.4);
    }
  }
  for (std::size_t k = 0; k < trackers.size(); ++k) {
    for (const LoopResult& r : trackers[k].runs) {
      for (const Eigen::Vector2d& p : r.measured.exit_marks)
        canvas.dot(p.x(), p.y(), 3.0, kExitMark);
    }
    legend.push_back({trackers[k].label, Mark::kLine, kPathColours[k % kPathColours.size()]});
  }
  legend.push_back({"tube exit", Mark::kDot, kExitMark});
  figure::draw_axes(canvas);
  figure::draw_legend(canvas, legend);
  figure::draw_caption_lines(canvas, lines);
  canvas.finish();
}

}  // namespace vtt::bench_compare
