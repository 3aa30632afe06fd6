// vtt_bench_tracker: wall-clock time of the tracker's control cycle (prefix integration, tube
// lookup, spline, feedback, validated check of the command and every fallback tried) over whole
// closed-loop runs on the reference scenario's tube, with a baseline in the same run.
// See BENCHMARKS.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "config/parameter_file.hpp"
#include "core/planning/box_rrt.hpp"
#include "core/plant/closed_loop.hpp"
#include "core/tracking/scenario_settings.hpp"
#include "scenario/scenario_loader.hpp"
#include "tracker/node_settings.hpp"

namespace {

constexpr const char* kUsage = R"(usage: vtt_bench_tracker [options]

Plans the scenario's tube (box-RRT, the scenario's own seed and iteration budget), then runs the
tracker in closed loop against the simulated Dubins car (in process, no DDS) from start states
drawn in the scenario's start box, with the tracker PROCESS's settings: config/tracker.yaml read
as vtt_tracker reads it (control period 20 ms, horizon 0.1 s, fixed 20 ms integration steps of
Taylor order 5 / Taylor-model order 2, the uncertain prefix and its model monitor, the unknown
command after the start), the plant's worst case: disturbances at the declared bounds switched at
random times (5 ms mean) to the corner pushing away from the tube box centre, the truth on a
corner of every pose box.
The in-process setting (exact prefix, the closed-loop tests') is timed beside it. Every cycle is
timed with steady_clock: prefix integration, tube lookup, spline, feedback, the validated check
of the command and of every fallback tried; wall clock and thread CPU time (the machine is shared:
CPU time is immune to preemption). Prints the median, p99 and max over all cycles of all runs, and
the same for two baselines in the same run: the naive integration setting (a plain interval
Taylor series: the same steps and orders without Taylor models) and the integrator's default
settings (adaptive steps, Taylor order 12, Taylor-model order 3), with the ratios.

options:
  --json           one JSON object: {"cycles", "median_us", "p99_us", "max_us",
                   "fallbacks": [validation failures at levels 0..3], "by_level": [cycles ending
                   at levels 0..3, and with nothing sent], "arrived", "runs",
                   "exits", "cpu": {"median_us", "p99_us", "max_us"},
                   "baseline": {interval Taylor: same fields}, "p99_ratio", "median_ratio",
                   "cpu_p99_ratio", "cpu_median_ratio", "integrator_defaults": {...}}
  --runs N         closed-loop runs (default 5)
  --params FILE    tracker parameter file (default config/tracker.yaml in the source tree)
  --scenario FILE  scenario YAML (default config/scenarios/reference.yaml in the source tree)
  --no-baseline    skip the baseline runs
  -h, --help       this text
)";

struct Options {
  bool json = false;
  bool baseline = true;
  int runs = 5;
  std::string scenario = std::string(VTT_SOURCE_DIR) + "/config/scenarios/reference.yaml";
  std::string params = std::string(VTT_SOURCE_DIR) + "/config/tracker.yaml";
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "vtt_bench_tracker: " << what << " (try --help)\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error("missing value after " + a);
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--no-baseline") {
      o.baseline = false;
    } else if (a == "--runs") {
      const std::string v = value();
      o.runs = std::atoi(v.c_str());
      if (o.runs < 1) usage_error("--runs needs a positive integer, got '" + v + "'");
    } else if (a == "--scenario") {
      o.scenario = value();
    } else {
      usage_error("unknown option '" + a + "'");
    }
  }
  return o;
}

struct Stats {
  double median_us = 0, p99_us = 0, max_us = 0;
};

struct Timing {
  std::size_t cycles = 0;
  double median_us = 0, p99_us = 0, max_us = 0;  // wall clock
  Stats cpu;                                     // thread CPU time
  vtt::tracking::TrackerCounters counters;
  int arrived = 0;
  std::uint64_t exits = 0;
};

double quantile(std::vector<double>& v, double q) {
  const auto k = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

Timing run(const vtt::Scenario& sc, const vtt::Tube& tube, const vtt::tracking::TrackerSettings& ts,
           int runs) {
  std::mt19937_64 rng(42);
  const vtt::StateBox& init = sc.initial;
  std::vector<double> us, cpu;
  Timing t;
  for (int i = 0; i < runs; ++i) {
    vtt::plant::ClosedLoopSettings cs;
    cs.mode = vtt::plant::DisturbanceMode::kWorstCase;  // the plant's default, corner sensor
    cs.disturbance = sc.disturbance;
    cs.sensor = {sc.sensor.x, sc.sensor.y, sc.sensor.theta};
    cs.seed = 7 + static_cast<std::uint64_t>(i);
    cs.time_cycles = true;
    Eigen::Vector3d x0;
    for (int k = 0; k < 3; ++k) {
      std::uniform_real_distribution<double> d(init(k).lower(), init(k).upper());
      x0[k] = d(rng);
    }
    const vtt::plant::ClosedLoopResult r = vtt::plant::run_closed_loop(ts, tube, sc.goal, x0, cs);
    us.insert(us.end(), r.cycle_us.begin(), r.cycle_us.end());
    cpu.insert(cpu.end(), r.cycle_cpu_us.begin(), r.cycle_cpu_us.end());
    t.arrived += r.arrived ? 1 : 0;
    t.exits += r.exits;
    for (int k = 0; k < vtt::tracking::kFallbackLevels; ++k) {
      t.counters.validation_failures[k] += r.counters.validation_failures[k];
    }
    for (int k = 0; k <= vtt::tracking::kFallbackLevels; ++k) {
      t.counters.commands_by_level[k] += r.counters.commands_by_level[k];
    }
  }
  t.cycles = us.size();
  t.median_us = quantile(us, 0.5);
  t.p99_us = quantile(us, 0.99);
  t.max_us = *std::max_element(us.begin(), us.end());
  t.cpu.median_us = quantile(cpu, 0.5);
  t.cpu.p99_us = quantile(cpu, 0.99);
  t.cpu.max_us = *std::max_element(cpu.begin(), cpu.end());
  return t;
}

template <class A>
std::string list(const A& a) {
  std::string s = "[";
  for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + std::to_string(a[i]);
  return s + "]";
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  vtt::Scenario sc;
  try {
    sc = vtt::scenario::load_scenario(o.scenario);
  } catch (const std::exception& e) {
    std::cerr << "vtt_bench_tracker: " << e.what() << "\n";
    return 2;
  }
  vtt::planning::BoxRrt planner = vtt::planning::make_box_rrt(sc);
  const vtt::planning::PlanResult plan = planner.solve(vtt::planning::make_termination(sc.planner));
  if (plan.status != vtt::planning::PlannerStatus::kSolved) {
    std::cerr << "vtt_bench_tracker: the planner did not solve '" << o.scenario
              << "': " << plan.message << "\n";
    return 1;
  }
  // The process's settings, read as vtt_tracker reads them (its parameter file, then the
  // scenario's bounds); the in-process setting of the closed-loop tests beside it.
  vtt::tracking::TrackerSettings ts;
  try {
    ts = vtt::tracker_node::node_settings_from(
             vtt::config::load_node_parameters({o.params}, "/tracker"))
             .tracker;
  } catch (const std::exception& e) {
    std::cerr << "vtt_bench_tracker: " << e.what() << "\n";
    return 2;
  }
  vtt::tracking::apply_scenario(sc, ts);
  vtt::tracking::TrackerSettings in_process;
  vtt::tracking::apply_scenario(sc, in_process);
  if (!o.json)
    std::fprintf(stderr, "tube: %zu boxes; %d runs...\n", plan.tube.boxes.size(), o.runs);
  const Timing ours = run(sc, plan.tube, ts, o.runs);
  const Timing exact = run(sc, plan.tube, in_process, o.runs);
  // Baselines, same runs: the naive integration setting (plain interval Taylor series, no Taylor
  // models: max_tm_variables = 0) and the integrator's defaults (adaptive, order 12, TM order 3).
  Timing base, defaults;
  if (o.baseline) {
    vtt::tracking::TrackerSettings tb = ts;
    tb.validator.integrator.max_tm_variables = 0;
    base = run(sc, plan.tube, tb, o.runs);
    tb.validator.integrator = vtt::IntegratorSettings{};
    defaults = run(sc, plan.tube, tb, o.runs);
  }
  const auto& c = ours.counters;
  if (o.json) {
    std::printf(
        "{\"cycles\": %zu, \"median_us\": %.2f, \"p99_us\": %.2f, \"max_us\": %.2f, "
        "\"fallbacks\": %s, \"by_level\": %s, \"arrived\": %d, \"runs\": %d, \"exits\": %llu, "
        "\"cpu\": {\"median_us\": %.2f, \"p99_us\": %.2f, \"max_us\": %.2f}, \"settings\": "
        "\"the tracker process's (%s)\", \"in_process\": {\"median_us\": %.2f, \"p99_us\": %.2f, "
        "\"max_us\": %.2f, \"cpu\": {\"median_us\": %.2f, \"p99_us\": %.2f}}",
        ours.cycles, ours.median_us, ours.p99_us, ours.max_us, list(c.validation_failures).c_str(),
        list(c.commands_by_level).c_str(), ours.arrived, o.runs,
        static_cast<unsigned long long>(ours.exits), ours.cpu.median_us, ours.cpu.p99_us,
        ours.cpu.max_us, o.params.c_str(), exact.median_us, exact.p99_us, exact.max_us,
        exact.cpu.median_us, exact.cpu.p99_us);
    if (o.baseline) {
      std::printf(
          ", \"baseline\": {\"name\": \"interval Taylor, no Taylor models\", \"cycles\": %zu, "
          "\"median_us\": "
          "%.2f, \"p99_us\": %.2f, \"max_us\": %.2f, \"arrived\": %d, \"cpu\": {\"median_us\": "
          "%.2f, \"p99_us\": %.2f, \"max_us\": %.2f}}, \"p99_ratio\": %.2f, "
          "\"median_ratio\": %.2f, \"cpu_p99_ratio\": %.2f, \"cpu_median_ratio\": %.2f",
          base.cycles, base.median_us, base.p99_us, base.max_us, base.arrived, base.cpu.median_us,
          base.cpu.p99_us, base.cpu.max_us, base.p99_us / ours.p99_us,
          base.median_us / ours.median_us, base.cpu.p99_us / ours.cpu.p99_us,
          base.cpu.median_us / ours.cpu.median_us);
      std::printf(
          ", \"integrator_defaults\": {\"median_us\": %.2f, \"p99_us\": %.2f, \"max_us\": %.2f, "
          "\"arrived\": %d, \"fallbacks\": %s, \"cpu\": {\"median_us\": %.2f, \"p99_us\": %.2f}}",
          defaults.median_us, defaults.p99_us, defaults.max_us, defaults.arrived,
          list(defaults.counters.validation_failures).c_str(), defaults.cpu.median_us,
          defaults.cpu.p99_us);
    }
    std::printf("}\n");
    return 0;
  }
  std::printf("%-30s %7s | %26s | %26s |\n", "", "", "wall clock [us]", "thread CPU [us]");
  std::printf("%-30s %7s | %8s %8s %8s | %8s %8s %8s | %s\n", "", "cycles", "median", "p99", "max",
              "median", "p99", "max", "arrived");
  auto row = [&](const char* name, const Timing& t) {
    std::printf("%-30s %7zu | %8.1f %8.1f %8.1f | %8.1f %8.1f %8.1f | %d/%d\n", name, t.cycles,
                t.median_us, t.p99_us, t.max_us, t.cpu.median_us, t.cpu.p99_us, t.cpu.max_us,
                t.arrived, o.runs);
  };
  std::printf("settings: the tracker process's (%s); headline: wall-clock p99\n", o.params.c_str());
  row("tracker (process settings)", ours);
  row("in process (exact prefix)", exact);
  if (o.baseline) {
    row("baseline: interval Taylor", base);
    row("integrator defaults", defaults);
    std::printf("ratio baseline/ours: wall median %.2f p99 %.2f; cpu median %.2f p99 %.2f\n",
                base.median_us / ours.median_us, base.p99_us / ours.p99_us,
                base.cpu.median_us / ours.cpu.median_us, base.cpu.p99_us / ours.cpu.p99_us);
  }
  std::printf(
      "validation failures per level 0..3: %s; cycles by level 0..3, none: %s; exits %llu\n",
      list(c.validation_failures).c_str(), list(c.commands_by_level).c_str(),
      static_cast<unsigned long long>(ours.exits));
  if (o.baseline) {
    std::printf("baseline validation failures per level: %s; integrator defaults: %s\n",
                list(base.counters.validation_failures).c_str(),
                list(defaults.counters.validation_failures).c_str());
  }
  return 0;
}
