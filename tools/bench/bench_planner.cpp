// vtt_bench_planner: the box-RRT on a scenario over many seeds, with OMPL's (non-validated) RRT
// on its Dubins state space on the same map in the same run, as the price of validation.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "config/run_main.hpp"
#include "core/planning/box_rrt.hpp"
#include "ompl_baseline.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vtt_bench_planner [--scenario FILE] [--seeds N] [--first-seed S] [--json]\n"
    "                         [--no-ompl] [--ompl-timeout S] [--enclosure "
    "closed_form|taylor_model]\n"
    "  Plans the scenario (default: config/scenarios/reference.yaml of the source tree) once per\n"
    "  seed S..S+N-1 (default 1..20) with the box-RRT and with OMPL's geometric RRT on\n"
    "  DubinsStateSpace (turning radius v_max/u_max, obstacles grown by 0.1 m, run in a child\n"
    "  process because libompl's assertions abort now and then). Times are wall-clock\n"
    "  (steady_clock) of the search alone. --json prints one object per seed:\n"
    "  {\"seed\", \"status\", \"plan_ms\", \"iterations\", \"boxes\", \"ompl_ms\", ...}.\n"
    "  --enclosure overrides the scenario's planner.enclosure (edge enclosure method).\n"
    "  --repeat R runs each seed R times (both planners) and reports the median time (the\n"
    "  plans are identical: same seed, same tube), which damps the noise of a loaded machine.\n";

struct Options {
  std::string scenario = std::string(VTT_SOURCE_DIR) + "/config/scenarios/reference.yaml";
  int seeds = 20;
  std::uint64_t first_seed = 1;
  bool json = false, ompl = true;
  double ompl_timeout_s = 10;
  std::string enclosure;  // empty: the scenario's
  int repeat = 1;
};

struct Row {
  std::uint64_t seed = 0;
  vtt::planning::PlanResult plan;
  double plan_ms = 0;
  double max_w_xy = 0, mean_w_xy = 0, max_w_theta = 0, tube_s = 0;
  vtt::bench::OmplRun ompl;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value\n" + kUsage);
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--scenario") {
      o.scenario = value();
    } else if (a == "--seeds") {
      o.seeds = std::stoi(value());
    } else if (a == "--first-seed") {
      o.first_seed = std::stoull(value());
    } else if (a == "--repeat") {
      o.repeat = std::max(1, std::stoi(value()));
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--no-ompl") {
      o.ompl = false;
    } else if (a == "--enclosure") {
      o.enclosure = value();
      if (o.enclosure != "closed_form" && o.enclosure != "taylor_model") {
        throw std::invalid_argument("--enclosure: expected closed_form or taylor_model");
      }
    } else if (a == "--ompl-timeout") {
      o.ompl_timeout_s = std::stod(value());
    } else {
      throw std::invalid_argument("unknown option '" + a + "'\n" + kUsage);
    }
  }
  return o;
}

void box_stats(Row& r) {
  double sum = 0;
  for (const vtt::TubeBox& b : r.plan.tube.boxes) {
    const double w = std::fmax(b.state(0).width(), b.state(1).width());
    r.max_w_xy = std::fmax(r.max_w_xy, w);
    r.max_w_theta = std::fmax(r.max_w_theta, b.state(2).width());
    sum += w;
  }
  if (!r.plan.tube.boxes.empty()) {
    r.mean_w_xy = sum / static_cast<double>(r.plan.tube.boxes.size());
    r.tube_s = r.plan.tube.boxes.back().time.upper();
  }
}

double median(std::vector<double> v);

Row run_seed(const vtt::Scenario& base, std::uint64_t seed, const Options& o) {
  vtt::Scenario s = base;
  s.planner.seed = seed;
  Row r;
  r.seed = seed;
  std::vector<double> ms, ompl_ms;
  for (int k = 0; k < o.repeat; ++k) {
    vtt::planning::BoxRrt planner = vtt::planning::make_box_rrt(s);
    const auto t0 = std::chrono::steady_clock::now();
    r.plan = planner.solve(vtt::planning::make_termination(s.planner));
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!o.ompl) continue;
    r.ompl = vtt::bench::run_ompl_rrt(s, seed, o.ompl_timeout_s);
    if (r.ompl.status == "solved") ompl_ms.push_back(r.ompl.plan_ms);
  }
  r.plan_ms = median(ms);
  if (!ompl_ms.empty()) r.ompl.plan_ms = median(ompl_ms);
  box_stats(r);
  return r;
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

void print_json(const Row& r) {
  std::printf(
      "{\"seed\": %llu, \"status\": \"%s\", \"plan_ms\": %s, \"iterations\": %llu, \"boxes\": %zu, "
      "\"ompl_ms\": %s, \"ompl_status\": \"%s\", \"tree_size\": %zu, \"edges_integrated\": %llu, "
      "\"tube_s\": %s, \"max_box_width_m\": %s, \"mean_box_width_m\": %s, "
      "\"max_box_width_rad\": %s}\n",
      static_cast<unsigned long long>(r.seed), std::string(to_string(r.plan.status)).c_str(),
      json_number(r.plan_ms).c_str(), static_cast<unsigned long long>(r.plan.progress.iterations),
      r.plan.tube.boxes.size(), json_number(r.ompl.plan_ms).c_str(), r.ompl.status.c_str(),
      r.plan.progress.tree_size, static_cast<unsigned long long>(r.plan.edges_integrated),
      json_number(r.tube_s).c_str(), json_number(r.max_w_xy).c_str(),
      json_number(r.mean_w_xy).c_str(), json_number(r.max_w_theta).c_str());
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void print_summary(const std::vector<Row>& rows, const Options& o) {
  std::vector<double> ms, it, boxes, ompl, w, tube;
  int solved = 0, ompl_solved = 0, ompl_aborted = 0;
  for (const Row& r : rows) {
    if (r.plan.status == vtt::planning::PlannerStatus::kSolved) {
      ++solved;
      boxes.push_back(static_cast<double>(r.plan.tube.boxes.size()));
      w.push_back(r.mean_w_xy);
      tube.push_back(r.tube_s);
    }
    ms.push_back(r.plan_ms);
    it.push_back(static_cast<double>(r.plan.progress.iterations));
    if (r.ompl.status == "solved") ompl.push_back(r.ompl.plan_ms);
    ompl_solved += r.ompl.status == "solved";
    ompl_aborted += r.ompl.status == "aborted";
  }
  const auto [mn, mx] = std::minmax_element(ms.begin(), ms.end());
  std::printf(
      "\nscenario %s, %zu seeds: box-RRT solved %d, median %.2f ms (min %.2f, max %.2f), "
      "median %.0f iterations, median %.0f boxes, median mean box width %.3f m, median "
      "tube duration %.1f s\n",
      o.scenario.c_str(), rows.size(), solved, median(ms), *mn, *mx, median(it), median(boxes),
      median(w), median(tube));
  if (o.ompl) {
    std::printf(
        "OMPL RRT (Dubins, not validated): solved %d, aborted %d, median %.2f ms; "
        "ratio of medians box-RRT / OMPL = %.2f\n",
        ompl_solved, ompl_aborted, median(ompl), median(ms) / median(ompl));
  }
}

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  vtt::Scenario s = vtt::scenario::load_scenario(o.scenario);
  if (o.enclosure == "taylor_model")
    s.planner.enclosure = vtt::planning::EdgeEnclosure::kTaylorModel;
  if (o.enclosure == "closed_form") s.planner.enclosure = vtt::planning::EdgeEnclosure::kClosedForm;
  Options warm_up = o;
  warm_up.ompl = false;
  run_seed(s, o.first_seed + 1000, warm_up);  // warm-up: page faults, caches
  std::vector<Row> rows;
  if (!o.json) {
    std::printf("%6s %-9s %9s %6s %5s %5s %8s %8s %9s %-8s\n", "seed", "status", "plan_ms", "iters",
                "tree", "boxes", "tube_s", "max_w_m", "ompl_ms", "ompl");
  }
  for (int k = 0; k < o.seeds; ++k) {
    rows.push_back(run_seed(s, o.first_seed + k, o));
    const Row& r = rows.back();
    if (o.json) {
      print_json(r);
    } else {
      std::printf("%6llu %-9s %9.2f %6llu %5zu %5zu %8.2f %8.3f %9.2f %-8s\n",
                  static_cast<unsigned long long>(r.seed),
                  std::string(to_string(r.plan.status)).c_str(), r.plan_ms,
                  static_cast<unsigned long long>(r.plan.progress.iterations),
                  r.plan.progress.tree_size, r.plan.tube.boxes.size(), r.tube_s, r.max_w_xy,
                  r.ompl.plan_ms, r.ompl.status.c_str());
    }
    std::fflush(stdout);
  }
  if (!o.json) print_summary(rows, o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return vtt::config::run_main("vtt_bench_planner", [&] { return run(argc, argv); });
}
