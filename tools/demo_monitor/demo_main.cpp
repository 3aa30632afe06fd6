// vtt_demo: runs the main demo (planner, tracker and plant through vtt_launch), shows progress,
// and writes summary.json and Figure 6 (see --help).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "config/argument_error.hpp"
#include "config/run_main.hpp"
#include "config/share_dir.hpp"
#include "dds/transport/command_line.hpp"
#include "demo_monitor/child_launch.hpp"
#include "demo_monitor/demo_monitor.hpp"
#include "demo_monitor/figure6.hpp"
#include "demo_monitor/launch_output.hpp"
#include "demo_monitor/run_summary.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_interrupted{false};  // lock-free: async-signal-safe
extern "C" void on_signal(int /*signo*/) { g_interrupted.store(true); }

constexpr const char* kUsage =
    R"(vtt_demo: the main demo. Launches planner, tracker and plant as three processes through
vtt_launch, shows progress once a second (tube box i of N, distance to goal, commands, deadline
misses, fallbacks per level), and at the end prints a summary and writes summary.json,
fig6.svg and fig6.png (the paper's Figure 6) into the output folder, which it prints.
The true state is checked against the tube on every ground-truth sample.

Usage: vtt_demo [options] [-- launch arguments, e.g. plant_dds:=fastdds]

Options:
  --launch FILE       launch description (default: bringup/demo.launch.yaml of the installed
                      share/vtt, or of the source tree when run from the build tree)
  --out DIR           output folder (default: build/demo/<date>-<time>)
  --timeout S         the launch is stopped after S seconds (default 300)
  --no-launch         only watch a system started elsewhere, until the plant reports the goal
  --dds VENDOR        the monitor's DDS implementation (default cyclonedds)
  --domain ID         DDS domain for the monitor and the launched nodes (ROS_DOMAIN_ID)
  --dds-config FILE   vendor XML for the monitor and the nodes (default: $VTT_DDS_CONFIG, else
                      config/dds/default.{vendor}.xml; "{vendor}" becomes each process's vendor)
  -h, --help          this text

Launch arguments of bringup/demo.launch.yaml (NAME:=VALUE after --):
  scenario:=FILE      scenario file of all three nodes (default config/scenarios/reference.yaml;
                      others in config/scenarios/, e.g. narrow_passage.yaml, unsolvable.yaml)
  seed:=N             the plant's disturbance, sensor offsets and true start (default 1)
  planner_dds:=V tracker_dds:=V plant_dds:=V   one node's vendor (default fastdds, cyclonedds,
                      fastdds); `vtt_launch --help` and the launch file say more

Exit status: 0 when the goal was reached, the true state stayed inside the tube on every sample
and the launch ended cleanly; 1 otherwise; 2 for bad arguments.
)";

/// Where bringup/ and config/ are, and which vtt_launch to run.
/// An install runs its own vtt_launch (beside vtt_demo), a build tree the one it built.
const std::string& launch_exe() {
  static const std::string exe = [] {
    const std::optional<std::string> prefix = vtt::config::install_prefix();
    return prefix ? *prefix + "/bin/vtt_launch" : std::string(VTT_LAUNCH_EXE);
  }();
  return exe;
}

struct DemoOptions {
  std::string launch_file = vtt::config::share_dir() + "/bringup/demo.launch.yaml";
  std::string out_dir;
  double timeout_s = 300;
  bool no_launch = false;
  vtt::dds::ParticipantOptions participant;
  std::vector<std::string> launch_args;
};

std::string default_out_dir() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::localtime_r(&now, &tm);
  char name[32];
  std::strftime(name, sizeof name, "%Y%m%d-%H%M%S", &tm);
  return std::string("build/demo/") + name;
}

DemoOptions parse(int argc, char** argv) {
  using vtt::config::ArgumentError;
  DemoOptions o;
  std::vector<std::string> args(argv, argv + argc);
  const auto dash = std::find(args.begin(), args.end(), "--");
  if (dash != args.end()) {
    o.launch_args.assign(dash + 1, args.end());
    args.erase(dash, args.end());
  }
  // --dds names every process's vendor (or "mixed"), not only the monitor's.
  const auto dds = std::find_if(args.begin(), args.end(), [](const std::string& a) {
    return a == "--dds" || a.starts_with("--dds=");
  });
  if (dds != args.end()) {
    const bool joined = dds->starts_with("--dds=");
    if (!joined && dds + 1 == args.end()) throw ArgumentError(0, "--dds", "expects a value");
    const std::string vendor = joined ? dds->substr(6) : *(dds + 1);
    args.erase(dds, dds + (joined ? 1 : 2));
    if (vendor != "mixed") {
      for (const char* node : {"planner", "tracker", "plant"}) {
        o.launch_args.push_back(std::string(node) + "_dds:=" + vendor);
      }
      args.insert(args.begin() + 1, {"--dds", vendor});  // the monitor's, checked below
    }
  }
  try {
    o.participant = vtt::dds::participant_options_from_environment("demo_monitor");
    vtt::dds::consume_participant_args(args, o.participant);
    if (auto v = vtt::dds::consume_option(args, "--launch")) o.launch_file = *v;
    if (auto v = vtt::dds::consume_option(args, "--out")) o.out_dir = *v;
    if (auto v = vtt::dds::consume_option(args, "--timeout")) o.timeout_s = std::stod(*v);
  } catch (const std::exception& e) {
    throw ArgumentError(0, "", e.what());
  }
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--no-launch") {
      o.no_launch = true;
    } else {
      throw ArgumentError(i, args[i], "unknown option");
    }
  }
  // The project's vendor defaults (1 MB socket buffers, quick discovery) unless told otherwise.
  if (o.participant.config_file.empty()) {
    o.participant.config_file = vtt::config::share_dir() + "/config/dds/default.{vendor}.xml";
  }
  if (!(o.timeout_s > 0)) throw ArgumentError(0, "--timeout", "expected a positive number");
  if (o.out_dir.empty()) o.out_dir = default_out_dir();
  return o;
}

/// The nodes inherit the monitor's domain and vendor XML, so that all of them meet.
void export_environment(const DemoOptions& o) {
  ::setenv("ROS_DOMAIN_ID", std::to_string(o.participant.domain_id).c_str(), 1);
  if (!o.participant.config_file.empty()) {
    ::setenv("VTT_DDS_CONFIG", o.participant.config_file.c_str(), 1);
  }
}

/// Runs (or watches) the launch to its end, printing progress and passing the launcher's output
/// on (read into `output`); returns vtt_launch's status (none when watching only).
std::optional<int> watch(const DemoOptions& o, vtt::demo::DemoMonitor& monitor,
                         vtt::demo::LaunchOutput& output) {
  std::optional<vtt::demo::ChildLaunch> launch;
  if (!o.no_launch) {
    std::vector<std::string> args = {"--timeout", std::to_string(o.timeout_s), o.launch_file};
    args.insert(args.end(), o.launch_args.begin(), o.launch_args.end());
    launch.emplace(launch_exe(), args);
  }
  bool forwarded = false;
  auto next_line = Clock::now();
  const auto pass_on = [&](std::string_view line, bool from_stderr) {
    (from_stderr ? std::cerr : std::cout) << line << '\n';
    output.on_line(line, from_stderr);
  };
  for (;;) {
    if (launch) {
      const std::optional<int> status = launch->poll();
      launch->read_lines(pass_on);  // to the end once it has exited
      if (status) return *status;
    } else if (monitor.goal_reached() || g_interrupted.load()) {
      std::this_thread::sleep_for(std::chrono::seconds(1));  // the last samples
      return std::nullopt;
    }
    if (g_interrupted.load() && launch && !forwarded) {
      launch->signal(SIGINT);
      forwarded = true;
    }
    if (Clock::now() >= next_line) {
      std::cout << "[demo] " << vtt::demo::progress_line(monitor.progress()) << std::endl;
      next_line += std::chrono::seconds(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

int run(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--") break;
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << kUsage;
      return 0;
    }
  }
  const DemoOptions o = parse(argc, argv);
  export_environment(o);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto started = Clock::now();
  vtt::demo::DemoMonitor monitor(
      {o.participant, vtt::config::share_dir() + "/config/qos/vtt.yaml"});
  std::cout << "[demo] monitor on " << vtt::dds::to_string(o.participant.vendor) << ", domain "
            << o.participant.domain_id << "; launching " << o.launch_file;
  for (const std::string& a : o.launch_args) std::cout << " " << a;
  std::cout << std::endl;
  vtt::demo::LaunchOutput output;
  const std::optional<int> launcher_exit = watch(o, monitor, output);
  const vtt::demo::RunRecord record = monitor.snapshot();
  vtt::demo::RunSummary summary = vtt::demo::summarize(record);
  summary.launcher_exit = launcher_exit;
  summary.node_failures = output.failures();
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  summary.launch = fs::path(o.launch_file).filename().string();
  for (const std::string& a : o.launch_args) summary.launch += " " + a;
  const fs::path out = fs::absolute(o.out_dir);
  fs::create_directories(out);
  std::ofstream(out / "summary.json") << vtt::demo::to_json(summary);
  std::cout << "\n[demo] " << vtt::demo::to_text(summary);
  const bool figure = record.tube.has_value();
  if (figure) {
    const std::string caption = "Figure 6 (vtt_demo): goal " +
                                std::string(summary.goal_reached ? "reached" : "NOT reached") +
                                ", " +
                                std::to_string(summary.truth_samples - summary.truth_outside) +
                                "/" + std::to_string(summary.truth_samples) +
                                " ground-truth samples inside the tube; " + summary.launch;
    vtt::demo::write_figure6(record, (out / "fig6.svg").string(), caption);
    vtt::demo::write_figure6(record, (out / "fig6.png").string(), caption);
  } else {
    std::cerr << "[demo] no tube was received: no figure" << std::endl;
  }
  std::cout << "[demo] results in " << out.string()
            << (figure ? " (summary.json, fig6.svg, fig6.png)" : " (summary.json)") << std::endl;
  return summary.success() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return vtt::config::run_main("vtt_demo", [&] { return run(argc, argv); });
}
