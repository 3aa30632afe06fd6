// vtt_bench_planner: the box-RRT on a scenario over many seeds, with three non-validated OMPL
// baselines on the same map in the same run (geometric RRT on Dubins curves with fine and with
// default motion checks, kinodynamic control::RRT on the Dubins ODE), as the price of validation.
// The problems differ: see kProblemsDiffer.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "config/run_main.hpp"
#include "core/planning/box_rrt.hpp"
#include "ompl_baseline.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vtt_bench_planner [--scenario FILE] [--seeds N] [--first-seed S] [--repeat R]\n"
    "                         [--json]"
    " [--no-ompl] [--ompl-cold] [--ompl-timeout S]\n"
    "                         [--enclosure closed_form|taylor_model]\n"
    "  Plans the scenario (default: config/scenarios/reference.yaml of the source tree) once per\n"
    "  seed S..S+N-1 (default 1..20) with the box-RRT and with three OMPL baselines, each run in\n"
    "  a child process because libompl's assertions abort now and then; obstacles grown by 0.1 m:\n"
    "    ompl          geometric RRT on DubinsStateSpace (turning radius v_max/u_max), motion\n"
    "                  checks every 0.02 m\n"
    "    ompl_default  the same with OMPL's default check resolution (1% of the space extent)\n"
    "    ompl_control  kinodynamic control::RRT on the Dubins ODE, controls drawn from the\n"
    "                  bounds, held 1-20 steps of 0.05 s, every step's end state checked\n"
    "  The problems differ (continuous curves and random controls vs the box-RRT's 10 discrete\n"
    "  controls on 1 s edges, validated or not): compare the ratios, not one figure. Times are\n"
    "  wall-clock (steady_clock) of the search alone, each planner warm: the box-RRT after a\n"
    "  warm-up query in this process, each OMPL child after solving its query once untimed\n"
    "  (--ompl-cold: time the child's first solve, as this bench did before issue 13).\n"
    "  --json prints one object per seed:\n"
    "  {\"seed\", \"status\", \"plan_ms\", \"iterations\", \"boxes\", \"ompl_ms\",\n"
    "  \"ompl_default_ms\", \"ompl_control_ms\", ...}.\n"
    "  --enclosure overrides the scenario's planner.enclosure (edge enclosure method).\n"
    "  --repeat R runs each seed R times (every planner) and reports the median time of each\n"
    "  (the box-RRT's plans are identical: same seed, same tube; an OMPL median is over its\n"
    "  solved repeats), which damps the noise of a loaded machine.\n";

constexpr const char* kProblemsDiffer =
    "The problems differ: the box-RRT chains 10 discrete controls on 1 s edges and proves every\n"
    "box of the tube obstacle-free for every start in its margin box and every time-varying\n"
    "disturbance; OMPL's geometric RRT connects continuous Dubins curves (any length, turning\n"
    "radius v_max/u_max) and control::RRT random controls held for random durations, each one\n"
    "path of points checked at a finite spacing, with no guarantee between the checks.\n";

struct Options {
  std::string scenario = std::string(VTT_SOURCE_DIR) + "/config/scenarios/reference.yaml";
  int seeds = 20;
  std::uint64_t first_seed = 1;
  bool json = false, ompl = true, ompl_cold = false;
  double ompl_timeout_s = 10;
  std::string enclosure;  // empty: the scenario's
  int repeat = 1;
};

struct Row {
  std::uint64_t seed = 0;
  vtt::planning::PlanResult plan;
  double plan_ms = 0;
  double max_w_xy = 0, mean_w_xy = 0, max_w_theta = 0, tube_s = 0;
  std::vector<vtt::bench::OmplRun> ompl;  // one per baseline
};

struct Baseline {
  const char* key;     // JSON key prefix
  const char* column;  // table heading
  const char* label;   // summary
  vtt::bench::OmplQuery query;
};

std::vector<Baseline> baselines(const Options& o) {
  using vtt::bench::OmplPlanner;
  vtt::bench::OmplQuery fine;
  fine.timeout_s = o.ompl_timeout_s;
  fine.warm_up = !o.ompl_cold;
  vtt::bench::OmplQuery coarse = fine;
  coarse.resolution_m = std::nan("");  // OMPL's default
  vtt::bench::OmplQuery control = fine;
  control.planner = OmplPlanner::kControlRrt;
  return {
      {"ompl", "ompl_ms", "OMPL geometric RRT (Dubins curves, checks every 0.02 m)", fine},
      {"ompl_default", "ompl_d_ms", "OMPL geometric RRT (Dubins curves, default checks)", coarse},
      {"ompl_control", "ompl_c_ms", "OMPL control::RRT (Dubins ODE, random controls)", control}};
}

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
    } else if (a == "--ompl-cold") {
      o.ompl_cold = true;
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
  std::vector<double> ms;
  const std::vector<Baseline> ompl = o.ompl ? baselines(o) : std::vector<Baseline>{};
  std::vector<std::vector<double>> ompl_ms(ompl.size());
  r.ompl.resize(ompl.size());
  for (int k = 0; k < o.repeat; ++k) {
    vtt::planning::BoxRrt planner = vtt::planning::make_box_rrt(s);
    const auto t0 = std::chrono::steady_clock::now();
    r.plan = planner.solve(vtt::planning::make_termination(s.planner));
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    for (std::size_t b = 0; b < ompl.size(); ++b) {
      vtt::bench::OmplQuery q = ompl[b].query;
      q.seed = seed;
      r.ompl[b] = vtt::bench::run_ompl(s, q);
      if (r.ompl[b].status == "solved") ompl_ms[b].push_back(r.ompl[b].plan_ms);
    }
  }
  r.plan_ms = median(ms);
  for (std::size_t b = 0; b < ompl.size(); ++b) {
    if (!ompl_ms[b].empty()) r.ompl[b].plan_ms = median(ompl_ms[b]);
  }
  box_stats(r);
  return r;
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

void print_json(const Row& r, const std::vector<Baseline>& ompl) {
  std::printf(
      "{\"seed\": %llu, \"status\": \"%s\", \"plan_ms\": %s, \"iterations\": %llu, \"boxes\": %zu, "
      "\"tree_size\": %zu, \"edges_integrated\": %llu, \"tube_s\": %s, \"max_box_width_m\": %s, "
      "\"mean_box_width_m\": %s, \"max_box_width_rad\": %s",
      static_cast<unsigned long long>(r.seed), std::string(to_string(r.plan.status)).c_str(),
      json_number(r.plan_ms).c_str(), static_cast<unsigned long long>(r.plan.progress.iterations),
      r.plan.tube.boxes.size(), r.plan.progress.tree_size,
      static_cast<unsigned long long>(r.plan.edges_integrated), json_number(r.tube_s).c_str(),
      json_number(r.max_w_xy).c_str(), json_number(r.mean_w_xy).c_str(),
      json_number(r.max_w_theta).c_str());
  for (std::size_t b = 0; b < ompl.size(); ++b) {
    const char* k = ompl[b].key;
    std::printf(", \"%s_ms\": %s, \"%s_status\": \"%s\", \"%s_check_m\": %s", k,
                json_number(r.ompl[b].plan_ms).c_str(), k, r.ompl[b].status.c_str(), k,
                json_number(r.ompl[b].check_spacing_m).c_str());
  }
  std::printf("}\n");
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// `v` printed with `format`, or "-" when it is not a number (the median of nothing, a run that
// did not solve): the figures never show "nan".
std::string figure(double v, const char* format = "%.2f") {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "median M ms (min A, max B)" of `ms` (not empty).
std::string time_figures(const std::vector<double>& ms) {
  const auto [mn, mx] = std::minmax_element(ms.begin(), ms.end());
  return "median " + figure(median(ms)) + " ms (min " + figure(*mn) + ", max " + figure(*mx) + ")";
}

void print_ompl_summary(const std::vector<Row>& rows, const Baseline& baseline, std::size_t b,
                        double box_rrt_median_ms) {
  std::vector<double> ms;
  int solved = 0, aborted = 0;
  double check_m = std::nan("");
  for (const Row& r : rows) {
    const vtt::bench::OmplRun& run = r.ompl[b];
    if (run.status == "solved") {
      ++solved;
      ms.push_back(run.plan_ms);
    }
    aborted += run.status == "aborted";
    if (std::isfinite(run.check_spacing_m)) check_m = run.check_spacing_m;
  }
  const std::string checks =
      std::isfinite(check_m) ? ", motion checks every " + figure(check_m, "%.3f") + " m" : "";
  std::string times = "none solved";
  if (!ms.empty()) {
    times = time_figures(ms);
    const double ratio = box_rrt_median_ms / median(ms);
    if (std::isfinite(ratio)) times += "; ratio of medians box-RRT / this = " + figure(ratio);
  }
  std::printf("%s [%s], not validated%s: solved %d, aborted %d, %s\n", baseline.label, baseline.key,
              checks.c_str(), solved, aborted, times.c_str());
}

// "3 timeout, 17 unsolvable": how many seeds ended with each status other than solved.
std::string unsolved_statuses(const std::vector<Row>& rows) {
  std::vector<std::pair<std::string, int>> counts;
  for (const Row& r : rows) {
    if (r.plan.status == vtt::planning::PlannerStatus::kSolved) continue;
    const std::string name(to_string(r.plan.status));
    auto it =
        std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == name; });
    if (it == counts.end()) {
      counts.emplace_back(name, 1);
    } else {
      ++it->second;
    }
  }
  std::string out;
  for (const auto& [name, n] : counts)
    out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + name;
  return out;
}

void print_summary(const std::vector<Row>& rows, const Options& o) {
  std::vector<double> ms, it, boxes, w, tube;
  int solved = 0;
  for (const Row& r : rows) {
    if (r.plan.status == vtt::planning::PlannerStatus::kSolved) {
      ++solved;
      boxes.push_back(static_cast<double>(r.plan.tube.boxes.size()));
      w.push_back(r.mean_w_xy);
      tube.push_back(r.tube_s);
    }
    ms.push_back(r.plan_ms);
    it.push_back(static_cast<double>(r.plan.progress.iterations));
  }
  if (rows.empty()) {
    std::printf("\nscenario %s: no seeds\n", o.scenario.c_str());
    return;
  }
  const std::string others = unsolved_statuses(rows);
  const std::string also = others.empty() ? "" : " (" + others + ")";
  const std::string solved_text = solved == 0 ? "none solved" : "solved " + std::to_string(solved);
  std::string tubes;
  if (solved > 0) {
    tubes = ", median " + figure(median(boxes), "%.0f") + " boxes, median mean box width " +
            figure(median(w), "%.3f") + " m, median tube duration " + figure(median(tube), "%.1f") +
            " s";
  }
  std::printf("\nscenario %s, %zu seeds: box-RRT %s%s, %s, median %s iterations%s\n",
              o.scenario.c_str(), rows.size(), solved_text.c_str(), also.c_str(),
              time_figures(ms).c_str(), figure(median(it), "%.0f").c_str(), tubes.c_str());
  if (!o.ompl) return;
  const std::vector<Baseline> ompl = baselines(o);
  for (std::size_t b = 0; b < ompl.size(); ++b) print_ompl_summary(rows, ompl[b], b, median(ms));
  std::fputs(kProblemsDiffer, stdout);
}

// "solved" when every baseline solved, else the statuses in baseline order.
std::string ompl_statuses(const Row& r) {
  bool all = true;
  std::string out;
  for (const vtt::bench::OmplRun& run : r.ompl) {
    all = all && run.status == "solved";
    out += (out.empty() ? "" : "/") + run.status;
  }
  return all ? "solved" : out;
}

void print_row(const Row& r) {
  const bool solved = r.plan.status == vtt::planning::PlannerStatus::kSolved;
  const double none = std::nan("");
  std::printf("%6llu %-10s %9s %6llu %5zu %5zu %8s %8s", static_cast<unsigned long long>(r.seed),
              std::string(to_string(r.plan.status)).c_str(), figure(r.plan_ms).c_str(),
              static_cast<unsigned long long>(r.plan.progress.iterations),
              r.plan.progress.tree_size, r.plan.tube.boxes.size(),
              figure(solved ? r.tube_s : none).c_str(),
              figure(solved ? r.max_w_xy : none, "%.3f").c_str());
  for (const vtt::bench::OmplRun& run : r.ompl) std::printf(" %9s", figure(run.plan_ms).c_str());
  if (!r.ompl.empty()) std::printf(" %s", ompl_statuses(r).c_str());
  std::printf("\n");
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
  const std::vector<Baseline> ompl = o.ompl ? baselines(o) : std::vector<Baseline>{};
  std::vector<Row> rows;
  if (!o.json) {
    std::printf("%6s %-10s %9s %6s %5s %5s %8s %8s", "seed", "status", "plan_ms", "iters", "tree",
                "boxes", "tube_s", "max_w_m");
    for (const Baseline& b : ompl) std::printf(" %9s", b.column);
    std::printf(o.ompl ? " ompl\n" : "\n");
  }
  for (int k = 0; k < o.seeds; ++k) {
    rows.push_back(run_seed(s, o.first_seed + k, o));
    if (o.json) {
      print_json(rows.back(), ompl);
    } else {
      print_row(rows.back());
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
