#include "figure/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace vtt::figure {

namespace {
constexpr Color kNone{0, 0, 0, 0};
constexpr Color kGrey{0.5, 0.5, 0.5, 1};
constexpr Color kText{0.15, 0.15, 0.15, 1};
constexpr double kFontPx = 12;
constexpr double kTickPx = 5;
constexpr double kCaptionLinePx = 15;

/// A round step (1, 2 or 5 x 10^k) giving 4 to 10 ticks over `range`.
double tick_step(double range) {
  const double base = std::pow(10.0, std::floor(std::log10(range / 4)));
  for (const double f : {1.0, 2.0, 5.0, 10.0}) {
    if (range / (f * base) <= 10) return f * base;
  }
  return 10 * base;
}

std::string tick_label(double v, double step) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f",
                step < 1 ? static_cast<int>(std::ceil(-std::log10(step))) : 0,
                v + 0.0);  // + 0.0 turns -0 into 0
  return text;
}

/// Every multiple of `step` in [lo, hi].
std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  for (double k = std::ceil(lo / step); k * step <= hi + 1e-9 * step; k += 1)
    out.push_back(k * step);
  return out;
}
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

std::size_t caption_chars_per_line(int width_px) {
  return static_cast<std::size_t>(std::max(20, (width_px - 16) * 10 / 67));  // ~6.7 px a char
}

std::vector<std::string> wrap_words(const std::string& text, std::size_t max_chars) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word;
  std::string line;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > max_chars) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

Margins figure_margins(std::size_t caption_lines) {
  return {52, 16, 30, 40 + static_cast<int>(kCaptionLinePx * static_cast<double>(caption_lines))};
}

void draw_axes(Canvas& canvas) {
  const WorldWindow& w = canvas.window();
  const double left = canvas.to_px_x(w.x_min), right = canvas.to_px_x(w.x_max);
  const double bottom = canvas.to_px_y(w.y_min), top = canvas.to_px_y(w.y_max);
  canvas.rectangle(w.x_min, w.x_max, w.y_min, w.y_max, kNone, kGrey, 0.8);
  const double x_step = tick_step(w.x_max - w.x_min);
  for (const double x : ticks(w.x_min, w.x_max, x_step)) {
    const double px = canvas.to_px_x(x);
    const std::string label = tick_label(x, x_step);
    canvas.pixel_line(px, bottom, px, bottom + kTickPx, kText, 1.0);
    canvas.text(px - canvas.text_width(label, kFontPx) / 2, bottom + kTickPx + kFontPx, label,
                kFontPx, kText);
  }
  const double y_step = tick_step(w.y_max - w.y_min);
  for (const double y : ticks(w.y_min, w.y_max, y_step)) {
    const double py = canvas.to_px_y(y);
    const std::string label = tick_label(y, y_step);
    canvas.pixel_line(left - kTickPx, py, left, py, kText, 1.0);
    canvas.text(left - kTickPx - 3 - canvas.text_width(label, kFontPx), py + kFontPx / 3, label,
                kFontPx, kText);
  }
  canvas.text((left + right) / 2 - canvas.text_width("x [m]", kFontPx) / 2,
              bottom + kTickPx + 2 * kFontPx + 3, "x [m]", kFontPx, kText);
  canvas.text(left - canvas.text_width("y [m]", kFontPx) - kTickPx - 3, top - 6, "y [m]", kFontPx,
              kText);
}

void draw_caption_lines(Canvas& canvas, const std::vector<std::string>& lines) {
  double py = canvas.height_px() - canvas.margins().bottom + 40 + kFontPx;
  for (const std::string& line : lines) {
    canvas.text(8, py, line, kFontPx, kText);
    py += kCaptionLinePx;
  }
}

void draw_legend(Canvas& canvas, const std::vector<LegendItem>& items) {
  double px = canvas.margins().left;
  const double py = 18;  // the text's baseline; marks centred on its x-height
  for (const LegendItem& item : items) {
    switch (item.mark) {
      case LegendItem::Mark::kFilled:
        canvas.pixel_rectangle(px, py - 10, 12, 10, item.color, item.color, 1.0);
        px += 16;
        break;
      case LegendItem::Mark::kOutline:
        canvas.pixel_rectangle(px, py - 10, 12, 10, kNone, item.color, 1.2);
        px += 16;
        break;
      case LegendItem::Mark::kDot:
        canvas.pixel_dot(px + 5, py - 5, 3, item.color);
        px += 14;
        break;
      case LegendItem::Mark::kLine:
        canvas.pixel_line(px, py - 5, px + 18, py - 5, item.color, 2.0);
        px += 22;
        break;
    }
    canvas.text(px, py, item.label, kFontPx, kText);
    px += canvas.text_width(item.label, kFontPx) + 14;
  }
}

std::vector<LegendItem> world_legend() {
  using Mark = LegendItem::Mark;
  return {{"obstacles", Mark::kFilled, kObstacleRed},
          {"goal", Mark::kOutline, kGoalBlue},
          {"start region", Mark::kOutline, kGrey}};
}

std::vector<LegendItem> tube_legend() {
  using Mark = LegendItem::Mark;
  return {{"tube boxes", Mark::kOutline, kTubeBlack}, {"box centres", Mark::kDot, kCentreGreen}};
}

}  // namespace vtt::figure
