// vtt_bench_compare: the value of the proof (issue 21), in core without DDS. On the same tubes,
// plant, worst-case disturbance and pose sensor: vtt's validated tracker, the same flatness
// feedback and spline without the check, and a regulated pure pursuit on the box centres, at 1x,
// 1.5x and 3x the declared disturbance bound. See BENCHMARKS.md.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_compare/compare_figure.hpp"
#include "bench_compare/compare_loop.hpp"
#include "bench_compare/compared_tracker.hpp"
#include "core/planning/box_rrt.hpp"
#include "core/tracking/scenario_settings.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

namespace bc = vtt::bench_compare;

constexpr const char* kUsage = R"(usage: vtt_bench_compare [options]

Plans each scenario's tube once (box-RRT, the scenario's seed and budget), then runs three
trackers in closed loop against the simulated Dubins car (in process, no DDS) from the same start
states (the 8 corners of the scenario's start box, then uniform in it), with the plant's worst
case: disturbances at the bounds switched at random times (5 ms mean) to the corner pushing away
from the tube box centre, the truth on a corner of every pose box:
  validated     vtt's tracker (core/tracking/tracker.hpp, in-process settings, unchanged)
  no_check      the same locator, spline and flatness feedback, nominal command always sent
  pure_pursuit  regulated pure pursuit (Nav2's shape) on the tube's box centres, its lookahead
                and speed tuned per scenario on separate starts at 1x (fewest runs with exits,
                then most goals, then fastest)
at each disturbance level (a multiple of the declared bound: the plant applies it, the trackers
are told the declared one; beyond 1x vtt's proof does not hold and its monitor must notice).
Exit: a true state on the 1 ms grid in no tube box (x, y, theta: the proof's claim; x, y also
counted). Success: goal reached with no exit and no collision.

options:
  --starts N         starts per scenario, tracker and level (default 100; the benchmark: 1000)
  --tune-starts N    starts of the pure pursuit's tuning runs (default 50; other seeds)
  --scenario FILE    a scenario YAML; repeatable (default: config/scenarios/reference.yaml and
                     config/scenarios/narrow_passage.yaml in the source tree)
  --levels LIST      disturbance multiples, comma-separated (default 1,1.5,3)
  --jobs J           worker threads (default 1)
  --figure DIR       write DIR/compare_<scenario>_<level>x.png for the first and last level
                     (default: no figure)
  --drawn K          runs of each tracker drawn in the figure (default 6)
  --max-time S       simulated time limit of a run [s] (default 90)
  --sensor MODE      where the truth lies in the pose box: corner (default, the worst case for
                     the proof) or uniform
  --json             print one JSON object instead of the table
  -h, --help         this text
)";

struct Options {
  int starts = 100;
  int tune_starts = 50;
  std::vector<std::string> scenarios;
  std::vector<double> levels = {1.0, 1.5, 3.0};
  int jobs = 1;
  std::string figure_dir;
  int drawn = 6;
  double max_time_s = 90.0;
  bool json = false;
  vtt::plant::SensorMode sensor_mode = vtt::plant::SensorMode::kCorner;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "vtt_bench_compare: " << what << " (try --help)\n";
  std::exit(2);
}

double positive_number(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !(x > 0.0) || !std::isfinite(x)) {
    usage_error(flag + " needs a positive number, got '" + v + "'");
  }
  return x;
}

int positive_int(const std::string& flag, const std::string& v) {
  const double x = positive_number(flag, v);
  if (x != std::floor(x) || x > 1e7)
    usage_error(flag + " needs a positive integer, got '" + v + "'");
  return static_cast<int>(x);
}

Options parse(int argc, char** argv) {
  Options o;
  using Setter = std::function<void(const std::string&)>;
  const std::map<std::string, Setter> with_value = {
      {"--starts", [&](const std::string& v) { o.starts = positive_int("--starts", v); }},
      {"--tune-starts",
       [&](const std::string& v) { o.tune_starts = positive_int("--tune-starts", v); }},
      {"--scenario", [&](const std::string& v) { o.scenarios.push_back(v); }},
      {"--levels",
       [&](const std::string& v) {
         o.levels.clear();
         std::stringstream ss(v);
         for (std::string item; std::getline(ss, item, ',');) {
           o.levels.push_back(positive_number("--levels", item));
         }
       }},
      {"--jobs", [&](const std::string& v) { o.jobs = positive_int("--jobs", v); }},
      {"--figure", [&](const std::string& v) { o.figure_dir = v; }},
      {"--drawn", [&](const std::string& v) { o.drawn = positive_int("--drawn", v); }},
      {"--max-time",
       [&](const std::string& v) { o.max_time_s = positive_number("--max-time", v); }},
      {"--sensor",
       [&](const std::string& v) {
         const auto mode = vtt::plant::sensor_mode_named(v);
         if (!mode) usage_error("--sensor needs corner or uniform, got '" + v + "'");
         o.sensor_mode = *mode;
       }},
  };
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto setter = with_value.find(flag);
    if (flag == "-h" || flag == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (flag == "--json") {
      o.json = true;
      continue;
    }
    if (setter == with_value.end()) usage_error("unknown option '" + flag + "'");
    if (i + 1 >= argc) usage_error("missing value after " + flag);
    setter->second(argv[++i]);
  }
  if (o.scenarios.empty()) {
    const std::string dir = std::string(VTT_SOURCE_DIR) + "/config/scenarios/";
    o.scenarios = {dir + "reference.yaml", dir + "narrow_passage.yaml"};
  }
  return o;
}

/// The 8 corners of the start box, then uniform in it.
std::vector<Eigen::Vector3d> start_states(const vtt::StateBox& b, int n, std::uint64_t seed,
                                          bool corners) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; corners && i < 8 && static_cast<int>(out.size()) < n; ++i) {
    out.emplace_back((i & 1) ? b(0).upper() : b(0).lower(), (i & 2) ? b(1).upper() : b(1).lower(),
                     (i & 4) ? b(2).upper() : b(2).lower());
  }
  std::mt19937_64 rng(seed);
  while (static_cast<int>(out.size()) < n) {
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k) {
      x[k] = std::uniform_real_distribution<double>(b(k).lower(), b(k).upper())(rng);
    }
    out.push_back(x);
  }
  return out;
}

enum class Kind { kValidated, kNoCheck, kPurePursuit };
constexpr const char* kKindNames[] = {"validated", "no_check", "pure_pursuit"};

struct Setup {
  vtt::Scenario scenario;
  bc::World world;
  vtt::tracking::TrackerSettings tracker;
  bc::PurePursuitSettings pursuit;
};

std::unique_ptr<bc::ComparedTracker> make_tracker(Kind k, const Setup& s,
                                                  const bc::PurePursuitSettings& pp) {
  switch (k) {
    case Kind::kValidated:
      return std::make_unique<bc::ValidatedTracker>(s.tracker, s.world.tube, s.scenario.goal);
    case Kind::kNoCheck:
      return std::make_unique<bc::NominalFlatTracker>(s.tracker, s.world.tube, s.scenario.goal);
    case Kind::kPurePursuit:
      break;
  }
  return std::make_unique<bc::PurePursuitTracker>(pp, s.world.tube, s.scenario.goal,
                                                  s.tracker.horizon_s);
}

/// All runs of one tracker at one level; runs [0, keep_paths) record their paths.
std::vector<bc::LoopResult> run_all(Kind kind, const Setup& s, const bc::PurePursuitSettings& pp,
                                    double level, const std::vector<Eigen::Vector3d>& starts,
                                    std::uint64_t seed0, const Options& o, int keep_paths) {
  std::vector<bc::LoopResult> results(starts.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next++) < starts.size();) {
      bc::LoopSettings ls;
      ls.control_period_s = s.tracker.control_period_s;
      ls.max_time_s = o.max_time_s;
      ls.sensor = {s.scenario.sensor.x, s.scenario.sensor.y, s.scenario.sensor.theta};
      ls.sensor_mode = o.sensor_mode;
      ls.disturbance = {s.scenario.disturbance.dv * level, s.scenario.disturbance.du * level};
      ls.seed = seed0 + i;  // the same stream for every tracker and level
      ls.path_every_s = static_cast<int>(i) < keep_paths ? 0.02 : 0.0;
      auto tracker = make_tracker(kind, s, pp);
      results[i] = bc::run_compare_loop(*tracker, s.world, s.scenario.goal, starts[i], ls);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < o.jobs; ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return results;
}

struct Row {
  std::string scenario, tracker;
  double level = 1.0;
  int runs = 0;
  int time_exit_runs = 0;  // runs outside the box of their time at some point (JSON only)
  int exit_runs = 0, position_exit_runs = 0, collision_runs = 0, goal_runs = 0, success_runs = 0;
  int stopped_outside_goal = 0;   // stopped for the goal, the braked truth outside it
  double outside_goal_max_m = 0;  // by how much, at most
  int safe_stop_runs = 0, halted_runs = 0, violation_runs = 0, timeout_runs = 0;
  std::uint64_t exit_points = 0, points = 0, rejected = 0;
  double time_median_s = -1, time_p95_s = -1, halt_median_s = -1, cpu_median_us = 0, cpu_p99_us = 0;
  double min_margin_m = 1e300;
};

double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return -1.0;
  const auto k = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

Row summarise(const std::vector<bc::LoopResult>& rs, const vtt::StateBox& goal_box) {
  Row row;
  std::vector<double> times, halts, cpu;
  for (const bc::LoopResult& r : rs) {
    ++row.runs;
    const bool exited = r.measured.pose_exits > 0;
    const bool goal = r.arrived && r.final_in_goal;
    row.exit_runs += exited ? 1 : 0;
    row.time_exit_runs += r.measured.time_indexed_exits > 0 ? 1 : 0;
    row.position_exit_runs += r.measured.position_exits > 0 ? 1 : 0;
    row.collision_runs += r.measured.collisions > 0 ? 1 : 0;
    row.goal_runs += goal ? 1 : 0;
    // A run that left the tube or hit an obstacle is never a success, goal or not.
    const bool success = goal && !exited && r.measured.collisions == 0;
    row.success_runs += success ? 1 : 0;
    row.safe_stop_runs += r.safe_stop_cycles > 0 ? 1 : 0;
    row.halted_runs += r.halted ? 1 : 0;
    row.violation_runs += r.model_violations > 0 ? 1 : 0;
    row.timeout_runs += r.timed_out ? 1 : 0;
    row.exit_points += r.measured.pose_exits;
    row.points += r.measured.points;
    row.rejected += r.rejected_commands;
    row.min_margin_m = std::min(row.min_margin_m, r.measured.min_position_margin);
    if (goal) times.push_back(r.arrival_time_s);
    if (r.arrived && !r.final_in_goal) {
      ++row.stopped_outside_goal;
      const vtt::StateBox& g = goal_box;
      for (int k = 0; k < 2; ++k) {
        const double x = r.final_state[k];
        row.outside_goal_max_m =
            std::max({row.outside_goal_max_m, g(k).lower() - x, x - g(k).upper()});
      }
    }
    if (r.halted) halts.push_back(r.halt_time_s);
    cpu.insert(cpu.end(), r.cycle_cpu_us.begin(), r.cycle_cpu_us.end());
  }
  row.time_median_s = quantile(times, 0.5);
  row.time_p95_s = quantile(times, 0.95);
  row.halt_median_s = quantile(halts, 0.5);
  row.cpu_median_us = quantile(cpu, 0.5);
  row.cpu_p99_us = quantile(cpu, 0.99);
  return row;
}

struct TuneResult {
  bc::PurePursuitSettings best;
  std::vector<std::string> grid;  // one line per candidate
};

/// The pure pursuit's lookahead and speed, swept at 1x on starts the benchmark does not use.
TuneResult tune_pursuit(const Setup& s, const Options& o) {
  const std::vector<Eigen::Vector3d> starts =
      start_states(s.scenario.initial, o.tune_starts, 9001, false);
  TuneResult out;
  bool have = false;
  Row best_row;
  for (double speed : {0.3, 0.6}) {
    for (double lookahead : {0.3, 0.45, 0.6, 0.8, 1.0}) {
      bc::PurePursuitSettings pp = s.pursuit;
      pp.desired_speed = speed;
      pp.lookahead_m = lookahead;
      const Row r =
          summarise(run_all(Kind::kPurePursuit, s, pp, 1.0, starts, 90000, o, 0), s.scenario.goal);
      std::ostringstream line;
      line << "lookahead " << lookahead << " m, speed " << speed << " m/s: exit runs "
           << r.exit_runs << "/" << r.runs << ", goal " << r.goal_runs << ", median time "
           << r.time_median_s << " s";
      out.grid.push_back(line.str());
      const bool better =
          !have || r.exit_runs < best_row.exit_runs ||
          (r.exit_runs == best_row.exit_runs &&
           (r.goal_runs > best_row.goal_runs ||
            (r.goal_runs == best_row.goal_runs && r.time_median_s < best_row.time_median_s)));
      if (better) {
        have = true;
        best_row = r;
        out.best = pp;
      }
    }
  }
  return out;
}

std::string level_name(double level) {
  std::ostringstream os;
  os << level;
  return os.str();
}

/// A time or "-" when there is none (negative).
std::string seconds(double s, int width) {
  char buf[32];
  if (s < 0.0) {
    std::snprintf(buf, sizeof buf, "%*s", width, "-");
  } else {
    std::snprintf(buf, sizeof buf, "%*.*f", width, s < 1.0 ? 2 : 1, s);
  }
  return buf;
}

void print_row(const Row& r) {
  auto pct = [&](int k) { return 100.0 * k / std::max(r.runs, 1); };
  std::printf(
      "%-15s %-13s %4sx | %5d | %6.1f%% %6.1f%% %6.1f%% | %6.1f%% %6.1f%% | %s %s | %6.1f%% "
      "%6.1f%% %6.1f%% %s %5d | %8.1f %8.1f\n",
      r.scenario.c_str(), r.tracker.c_str(), level_name(r.level).c_str(), r.runs, pct(r.exit_runs),
      pct(r.position_exit_runs), pct(r.collision_runs), pct(r.goal_runs), pct(r.success_runs),
      seconds(r.time_median_s, 6).c_str(), seconds(r.time_p95_s, 6).c_str(), pct(r.safe_stop_runs),
      pct(r.violation_runs), pct(r.halted_runs), seconds(r.halt_median_s, 5).c_str(),
      r.timeout_runs, r.cpu_median_us, r.cpu_p99_us);
}

std::string json_row(const Row& r) {
  std::ostringstream os;
  os << "{\"scenario\": \"" << r.scenario << "\", \"tracker\": \"" << r.tracker
     << "\", \"level\": " << r.level << ", \"runs\": " << r.runs
     << ", \"exit_runs\": " << r.exit_runs << ", \"time_indexed_exit_runs\": " << r.time_exit_runs
     << ", \"position_exit_runs\": " << r.position_exit_runs
     << ", \"exit_points\": " << r.exit_points << ", \"grid_points\": " << r.points
     << ", \"collision_runs\": " << r.collision_runs << ", \"goal_runs\": " << r.goal_runs
     << ", \"stopped_outside_goal_runs\": " << r.stopped_outside_goal
     << ", \"outside_goal_max_m\": " << r.outside_goal_max_m
     << ", \"success_runs\": " << r.success_runs
     << ", \"time_to_goal_s\": {\"median\": " << r.time_median_s << ", \"p95\": " << r.time_p95_s
     << "}, \"safe_stop_runs\": " << r.safe_stop_runs
     << ", \"model_violation_runs\": " << r.violation_runs << ", \"halted_runs\": " << r.halted_runs
     << ", \"halt_time_median_s\": " << r.halt_median_s << ", \"timeout_runs\": " << r.timeout_runs
     << ", \"rejected_commands\": " << r.rejected
     << ", \"min_position_margin_m\": " << r.min_margin_m
     << ", \"cpu_us\": {\"median\": " << r.cpu_median_us << ", \"p99\": " << r.cpu_p99_us << "}}";
  return os.str();
}

/// Loads and plans the scenario; the trackers' settings from its bounds. Exits on failure.
Setup prepare(const std::string& file) {
  Setup s;
  try {
    s.scenario = vtt::scenario::load_scenario(file);
  } catch (const std::exception& e) {
    std::cerr << "vtt_bench_compare: " << e.what() << "\n";
    std::exit(2);
  }
  vtt::planning::BoxRrt planner = vtt::planning::make_box_rrt(s.scenario);
  const vtt::planning::PlanResult plan =
      planner.solve(vtt::planning::make_termination(s.scenario.planner));
  if (plan.status != vtt::planning::PlannerStatus::kSolved) {
    std::cerr << "vtt_bench_compare: the planner did not solve '" << file << "': " << plan.message
              << "\n";
    std::exit(1);
  }
  s.world = {plan.tube, s.scenario.workspace, s.scenario.obstacles};
  vtt::tracking::apply_scenario(s.scenario, s.tracker);
  s.pursuit.min_speed = s.tracker.feedback.min_speed;
  s.pursuit.max_speed = s.tracker.feedback.max_speed;
  s.pursuit.max_turn_rate = s.tracker.feedback.max_turn_rate;
  return s;
}

std::string tuning_to_json(const std::string& name, const TuneResult& tune) {
  std::ostringstream tj;
  tj << "{\"scenario\": \"" << name << "\", \"lookahead_m\": " << tune.best.lookahead_m
     << ", \"desired_speed\": " << tune.best.desired_speed << ", \"grid\": [";
  for (std::size_t i = 0; i < tune.grid.size(); ++i) {
    tj << (i ? ", " : "") << "\"" << tune.grid[i] << "\"";
  }
  tj << "]}";
  return tj.str();
}

void write_figure(const Options& o, const Setup& s, double level,
                  const std::vector<bc::DrawnRuns>& drawn) {
  const std::string path =
      o.figure_dir + "/compare_" + s.scenario.name + "_" + level_name(level) + "x.png";
  std::ostringstream cap;
  cap << s.scenario.name << ", plant disturbance " << level
      << "x the declared bound (worst case: at the bounds, pushing away from the tube; "
         "truth on a pose-box corner): true paths of "
      << drawn.front().runs.size()
      << " starts (start-box corners first) per tracker, first point of each tube exit "
         "marked. Of these runs:";
  for (const bc::DrawnRuns& d : drawn) {
    int exits = 0, goals = 0, halts = 0;
    for (const bc::LoopResult& r : d.runs) {
      exits += r.measured.pose_exits > 0 ? 1 : 0;
      goals += r.arrived && r.final_in_goal ? 1 : 0;
      halts += r.halted ? 1 : 0;
    }
    cap << " " << d.label << ": " << exits << " left the tube, " << goals << " reached the goal, "
        << halts << " halted (model violation);";
  }
  cap << " vtt_bench_compare.";
  bc::write_compare_figure(path, s.scenario, s.world.tube, drawn, cap.str());
  std::fprintf(stderr, "  wrote %s\n", path.c_str());
}

/// Every tracker at every level on one scenario: rows appended, the tuning returned as JSON.
std::string run_scenario(const std::string& file, const Options& o, std::vector<Row>& rows) {
  const Setup s = prepare(file);
  const std::string name = s.scenario.name;
  std::fprintf(stderr, "%s: tube of %zu boxes; tuning the pure pursuit on %d starts...\n",
               name.c_str(), s.world.tube.boxes.size(), o.tune_starts);
  const TuneResult tune = tune_pursuit(s, o);
  for (const std::string& line : tune.grid) std::fprintf(stderr, "  %s\n", line.c_str());
  std::fprintf(stderr, "  chosen: lookahead %g m, speed %g m/s\n", tune.best.lookahead_m,
               tune.best.desired_speed);
  const std::vector<Eigen::Vector3d> starts = start_states(s.scenario.initial, o.starts, 42, true);
  for (std::size_t li = 0; li < o.levels.size(); ++li) {
    const double level = o.levels[li];
    const bool draw = !o.figure_dir.empty() && (li == 0 || li + 1 == o.levels.size());
    std::vector<bc::DrawnRuns> drawn;
    for (Kind k : {Kind::kValidated, Kind::kNoCheck, Kind::kPurePursuit}) {
      const int ki = static_cast<int>(k);
      std::fprintf(stderr, "  %s at %gx: %d runs...\n", kKindNames[ki], level, o.starts);
      std::vector<bc::LoopResult> rs =
          run_all(k, s, tune.best, level, starts, 1000, o, draw ? o.drawn : 0);
      Row row = summarise(rs, s.scenario.goal);
      row.scenario = name;
      row.tracker = kKindNames[ki];
      row.level = level;
      rows.push_back(row);
      if (draw) {
        rs.resize(std::min<std::size_t>(rs.size(), static_cast<std::size_t>(o.drawn)));
        const char* labels[] = {"vtt (validated)", "no check", "pure pursuit"};
        drawn.push_back({labels[ki], std::move(rs)});
      }
    }
    if (draw) write_figure(o, s, level, drawn);
  }
  return tuning_to_json(name, tune);
}

void print_json(const Options& o, double wall_s, const std::vector<std::string>& tuning,
                const std::vector<Row>& rows) {
  std::printf("{\"starts\": %d, \"jobs\": %d, \"wall_s\": %.1f, \"tuning\": [", o.starts, o.jobs,
              wall_s);
  for (std::size_t i = 0; i < tuning.size(); ++i) {
    std::printf("%s%s", i ? ", " : "", tuning[i].c_str());
  }
  std::printf("], \"rows\": [");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::printf("%s%s", i ? ",\n  " : "\n  ", json_row(rows[i]).c_str());
  }
  std::printf("]}\n");
}

void print_table(double wall_s, const std::vector<Row>& rows) {
  std::printf("%-15s %-13s %5s | %5s | %7s %7s %7s | %7s %7s | %13s | %7s %7s %7s %5s %5s | %17s\n",
              "", "", "", "", "exit", "exit", "", "", "", "time to goal", "safe", "model", "",
              "halt", "", "CPU/cycle [us]");
  std::printf(
      "%-15s %-13s %5s | %5s | %7s %7s %7s | %7s %7s | %6s %6s | %7s %7s %7s %5s %5s | %8s %8s\n",
      "scenario", "tracker", "dist", "runs", "pose", "xy", "collide", "goal", "success", "median",
      "p95", "stop", "violat.", "halted", "at s", "t/o", "median", "p99");
  for (const Row& r : rows) print_row(r);
  for (const Row& r : rows) {
    if (r.stopped_outside_goal == 0) continue;
    std::printf(
        "%s %s %sx: %d runs stopped for the goal with the braked truth outside it (by at "
        "most %.2g m)\n",
        r.scenario.c_str(), r.tracker.c_str(), level_name(r.level).c_str(), r.stopped_outside_goal,
        r.outside_goal_max_m);
  }
  std::printf(
      "(percentages of runs; time to goal [s] over the runs that reached it; %.0f s wall)\n",
      wall_s);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const auto t_begin = std::chrono::steady_clock::now();
  std::vector<Row> rows;
  std::vector<std::string> tuning;
  for (const std::string& file : o.scenarios) tuning.push_back(run_scenario(file, o, rows));
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
  if (o.json) {
    print_json(o, wall_s, tuning, rows);
  } else {
    print_table(wall_s, rows);
  }
  return 0;
}
