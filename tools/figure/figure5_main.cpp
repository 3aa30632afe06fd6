// vtt_figure5: the paper's Figure 5 (scenario + box-RRT tube) as SVG and PNG from one Cairo
// code path, from a tube file written by `vtt_planner --save-tube`.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "figure/scene.hpp"
#include "scenario/tube_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vtt_figure5 --tube FILE [--out PREFIX] [--width PX] [--caption TEXT]\n"
    "  Draws the scenario stored in the tube file (obstacles red, goal blue) and the tube\n"
    "  (boxes black, centres green), like Figure 5 of the paper.\n"
    "  --tube FILE     tube file from `vtt_planner --save-tube FILE` (YAML)\n"
    "  --out PREFIX    writes PREFIX.svg and PREFIX.png (default: fig5)\n"
    "  --width PX      image width in pixels (default 800)\n"
    "  --caption TEXT  caption line (default: scenario name and box count)\n";

struct Options {
  std::string tube, out = "fig5", caption;
  int width = 800;
};

bool parse(int argc, char** argv, Options& o) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (i + 1 >= args.size()) {
      std::fprintf(stderr, "vtt_figure5: unknown or incomplete option '%s'\n%s", a.c_str(), kUsage);
      return false;
    }
    const std::string& value = args[++i];
    if (a == "--tube") {
      o.tube = value;
    } else if (a == "--out") {
      o.out = value;
    } else if (a == "--caption") {
      o.caption = value;
    } else if (a == "--width") {
      o.width = std::stoi(value);
    } else {
      std::fprintf(stderr, "vtt_figure5: unknown option '%s'\n%s", a.c_str(), kUsage);
      return false;
    }
  }
  if (o.tube.empty()) std::fprintf(stderr, "vtt_figure5: --tube FILE is required\n%s", kUsage);
  return !o.tube.empty();
}

void render(const vtt::scenario::TubeFile& f, const std::string& path, const Options& o) {
  using namespace vtt::figure;
  Canvas canvas(path, window_for(f.workspace), o.width);
  draw_world(canvas, f.workspace, f.obstacles, f.initial, f.goal);
  draw_tube(canvas, f.tube);
  const std::string caption =
      o.caption.empty()
          ? f.scenario_name + ": " + std::to_string(f.tube.boxes.size()) + " validated tube boxes"
          : o.caption;
  draw_caption(canvas, caption);
  canvas.finish();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return 2;
  try {
    const vtt::scenario::TubeFile f = vtt::scenario::read_tube_file(o.tube);
    for (const char* ext : {".svg", ".png"}) {
      render(f, o.out + ext, o);
      std::printf("wrote %s%s\n", o.out.c_str(), ext);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtt_figure5: %s\n", e.what());
    return 1;
  }
  return 0;
}
