// vtt_figure5: the paper's Figure 5 (scenario + box-RRT tube) as SVG and PNG from one Cairo
// code path, from a tube file written by `vtt_planner --save-tube` or live from /vtt/tube.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "config/argument_error.hpp"
#include "config/run_main.hpp"
#include "dds/transport/command_line.hpp"
#include "dds/transport/participant_options.hpp"
#include "figure/live_tube.hpp"
#include "figure/scene.hpp"
#include "scenario/tube_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vtt_figure5 (--tube FILE | --live [--dds VENDOR] [--domain ID] [--dds-config FILE]\n"
    "                    [--qos FILE] [--timeout S]) [--out PREFIX] [--width PX] [--caption TEXT]\n"
    "  Draws the scenario carried by the tube (obstacles red, goal blue, initial box grey) and\n"
    "  the tube (boxes black, centres green), like Figure 5 of the paper, to PREFIX.svg and\n"
    "  PREFIX.png with the same drawing code.\n"
    "  --tube FILE     tube file from `vtt_planner --save-tube FILE` (YAML)\n"
    "  --live          take the tube from /vtt/tube instead (transient local: a tube published\n"
    "                  before this tool started arrives too); waits at most --timeout S (30)\n"
    "  --qos FILE      QoS profiles for --live (default config/qos/vtt.yaml)\n"
    "  --dds, --domain, --dds-config   as for every vtt process\n"
    "  --out PREFIX    output prefix (default: fig5)\n"
    "  --width PX      image width in pixels (default 800)\n"
    "  --caption TEXT  caption line (default: scenario name and box count)\n"
    "Exit status: 0 written, 1 no tube received or a file could not be written, 2 bad arguments\n"
    "or a malformed tube file (file:line: problem).\n";

struct Options {
  std::optional<std::string> tube, out, caption, width, qos, timeout;
  bool live = false;
  vtt::dds::ParticipantOptions dds;
};

Options parse(std::vector<std::string> args) {
  Options o;
  for (auto it = args.begin() + 1; it != args.end();) {
    if (*it == "--help" || *it == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (*it == "--live") {
      o.live = true;
      it = args.erase(it);
    } else {
      ++it;
    }
  }
  try {
    o.dds = vtt::dds::participant_options_from_environment("figure5");
    vtt::dds::consume_participant_args(args, o.dds);
    o.tube = vtt::dds::consume_option(args, "--tube");
    o.out = vtt::dds::consume_option(args, "--out");
    o.caption = vtt::dds::consume_option(args, "--caption");
    o.width = vtt::dds::consume_option(args, "--width");
    o.qos = vtt::dds::consume_option(args, "--qos");
    o.timeout = vtt::dds::consume_option(args, "--timeout");
  } catch (const std::invalid_argument& e) {
    throw vtt::config::ArgumentError(0, "", e.what());
  }
  if (args.size() > 1) throw vtt::config::ArgumentError(1, args[1], "unknown option");
  if (o.live == o.tube.has_value()) {
    throw vtt::config::ArgumentError(0, "", "give exactly one of --tube FILE and --live");
  }
  return o;
}

void render(const vtt::scenario::TubeFile& f, const std::string& path, int width,
            const std::string& caption) {
  using namespace vtt::figure;
  const std::vector<std::string> lines = wrap_words(
      caption.empty()
          ? f.scenario_name + ": " + std::to_string(f.tube.boxes.size()) + " validated tube boxes"
          : caption,
      caption_chars_per_line(width));
  Canvas canvas(path, window_for(f.workspace), width, figure_margins(lines.size()));
  draw_world(canvas, f.workspace, f.obstacles, f.initial, f.goal);
  draw_tube(canvas, f.tube);
  draw_axes(canvas);
  std::vector<LegendItem> legend = world_legend();
  for (const LegendItem& item : tube_legend()) legend.push_back(item);
  draw_legend(canvas, legend);
  draw_caption_lines(canvas, lines);
  canvas.finish();
}

int run(int argc, char** argv) {
  const Options o = parse(std::vector<std::string>(argv, argv + argc));
  vtt::scenario::TubeFile f;
  if (o.live) {
    const double timeout = o.timeout ? std::stod(*o.timeout) : 30.0;
    const std::optional<vtt::msg::Tube> tube =
        vtt::figure::receive_tube(o.dds, o.qos.value_or("config/qos/vtt.yaml"), timeout);
    if (!tube) {
      std::fprintf(stderr, "vtt_figure5: no tube on /vtt/tube within %g s\n", timeout);
      return 1;
    }
    f = vtt::figure::tube_file_from(*tube);
  } else {
    f = vtt::scenario::read_tube_file(*o.tube);
  }
  const std::string prefix = o.out.value_or("fig5");
  for (const char* ext : {".svg", ".png"}) {
    render(f, prefix + ext, o.width ? std::stoi(*o.width) : 800, o.caption.value_or(""));
    std::printf("wrote %s%s\n", prefix.c_str(), ext);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return vtt::config::run_main("vtt_figure5", [&] { return run(argc, argv); });
}
