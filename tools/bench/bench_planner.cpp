// vtt_bench_planner: the box-RRT on a scenario over many seeds, with three non-validated OMPL
// baselines on the same map in the same run (geometric RRT on Dubins curves with fine and with
// default motion checks, kinodynamic control::RRT on the Dubins ODE), as the price of validation.
// The problems differ: see kProblemsDiffer.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "config/run_main.hpp"
#include "core/planning/box_rrt.hpp"
#include "core/planning/validity_checker.hpp"
#include "ompl_baseline.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vtt_bench_planner [--scenario FILE] [--seeds N] [--first-seed S] [--repeat R]\n"
    "                         [--json]"
    " [--no-ompl] [--ompl-cold] [--ompl-timeout S]\n"
    "                         [--enclosure closed_form|taylor_model] [--compare-linear]\n"
    "                         [--ompl-index]\n"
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
    "  solved repeats), which damps the noise of a loaded machine.\n"
    "  --compare-linear also plans each seed with the obstacles scanned linearly instead of\n"
    "  through the planner's ObstacleIndex (column linear_ms, JSON \"linear_ms\"), checks that\n"
    "  both plans are identical (status, iterations, every tube box) and reports the ratio.\n"
    "  Maps: a scenario with `map: FILE` (config/scenarios/depot.yaml) plans on the map's boxes,\n"
    "  and the OMPL baselines check the same boxes, each of them in turn (--ompl-index: through\n"
    "  the planner's ObstacleIndex, the same answers).\n";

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
  bool compare_linear = false;
  bool ompl_index = false;
};

struct Row {
  std::uint64_t seed = 0;
  vtt::planning::PlanResult plan;
  double plan_ms = 0;
  double max_w_xy = 0, mean_w_xy = 0, max_w_theta = 0, tube_s = 0;
  std::vector<vtt::bench::OmplRun> ompl;  // one per baseline
  double linear_ms = std::nan("");        // --compare-linear: the same plan, obstacles scanned
  bool same_plan = true;                  // the linear scan's plan is the indexed one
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
  if (o.ompl_index) fine.search = vtt::planning::ObstacleSearch::kGrid;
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
    } else if (a == "--ompl-index") {
      o.ompl_index = true;
    } else if (a == "--compare-linear") {
      o.compare_linear = true;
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

bool same_plan(const vtt::planning::PlanResult& a, const vtt::planning::PlanResult& b) {
  if (a.status != b.status || a.progress.iterations != b.progress.iterations ||
      a.tube.boxes.size() != b.tube.boxes.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.tube.boxes.size(); ++k) {
    const vtt::TubeBox& p = a.tube.boxes[k];
    const vtt::TubeBox& q = b.tube.boxes[k];
    if (!(p.time == q.time)) return false;
    for (int i = 0; i < 3; ++i) {
      if (!(p.state(i) == q.state(i))) return false;
    }
  }
  return true;
}

// Plans `s` once with the obstacles scanned linearly (right after the indexed plan, so both see
// the same machine load): the time, and whether the plan equals `indexed`.
double linear_scan_ms(const vtt::Scenario& s, const vtt::planning::PlanResult& indexed,
                      bool& same) {
  vtt::planning::BoxRrt planner =
      vtt::planning::make_box_rrt(s, vtt::planning::ObstacleSearch::kLinear);
  const auto t0 = std::chrono::steady_clock::now();
  const vtt::planning::PlanResult plan = planner.solve(vtt::planning::make_termination(s.planner));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  same = same && same_plan(plan, indexed);
  return ms;
}

Row run_seed(const vtt::Scenario& base, std::uint64_t seed, const Options& o) {
  vtt::Scenario s = base;
  s.planner.seed = seed;
  Row r;
  r.seed = seed;
  std::vector<double> ms, linear_ms;
  const std::vector<Baseline> ompl = o.ompl ? baselines(o) : std::vector<Baseline>{};
  std::vector<std::vector<double>> ompl_ms(ompl.size());
  r.ompl.resize(ompl.size());
  for (int k = 0; k < o.repeat; ++k) {
    vtt::planning::BoxRrt planner = vtt::planning::make_box_rrt(s);
    const auto t0 = std::chrono::steady_clock::now();
    r.plan = planner.solve(vtt::planning::make_termination(s.planner));
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (o.compare_linear) linear_ms.push_back(linear_scan_ms(s, r.plan, r.same_plan));
    for (std::size_t b = 0; b < ompl.size(); ++b) {
      vtt::bench::OmplQuery q = ompl[b].query;
      q.seed = seed;
      r.ompl[b] = vtt::bench::run_ompl(s, q);
      if (r.ompl[b].status == "solved") ompl_ms[b].push_back(r.ompl[b].plan_ms);
    }
  }
  r.plan_ms = median(ms);
  if (o.compare_linear) r.linear_ms = median(linear_ms);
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
  if (std::isfinite(r.linear_ms)) {
    std::printf(", \"linear_ms\": %s, \"same_plan\": %s", json_number(r.linear_ms).c_str(),
                r.same_plan ? "true" : "false");
  }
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

// The obstacle test alone: kQueries boxes of 0.5 to 1 m (the planner's step boxes on the
// shipped scenarios are about that wide) at uniform places in the workspace, checked with the
// index and with the linear scan; ns per check of each (median of 5 passes) and the count of
// disagreements (must be 0).
void print_check_figures(const vtt::Scenario& s) {
  constexpr int kQueries = 200000;
  std::mt19937_64 rng(16);
  const vtt::PlanarBox& w = s.workspace;
  std::uniform_real_distribution<double> px(w(0).lower(), w(0).upper());
  std::uniform_real_distribution<double> py(w(1).lower(), w(1).upper());
  std::uniform_real_distribution<double> width(0.5, 1.0);
  std::vector<std::pair<vtt::Interval, vtt::Interval>> q;
  for (int k = 0; k < kQueries; ++k) {
    const double x = px(rng), y = py(rng);
    q.emplace_back(vtt::Interval(x, x + width(rng)), vtt::Interval(y, y + width(rng)));
  }
  using vtt::planning::ObstacleSearch;
  const vtt::planning::BoxWorldValidityChecker grid(s.workspace, s.obstacles,
                                                    ObstacleSearch::kGrid);
  const vtt::planning::BoxWorldValidityChecker linear(s.workspace, s.obstacles,
                                                      ObstacleSearch::kLinear);
  std::vector<char> answers(q.size());
  auto ns_per_check = [&](const vtt::planning::BoxWorldValidityChecker& c, bool record) {
    std::vector<double> ns;
    for (int pass = 0; pass < 5; ++pass) {
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t k = 0; k < q.size(); ++k) {
        const bool valid = c.is_valid_planar(q[k].first, q[k].second);
        if (record) answers[k] = static_cast<char>(valid);
        if (!record && static_cast<char>(valid) != answers[k]) answers[k] = 2;  // disagreement
      }
      ns.push_back(
          std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
          static_cast<double>(q.size()));
    }
    return median(ns);
  };
  const double linear_ns = ns_per_check(linear, true);
  const double grid_ns = ns_per_check(grid, false);
  const auto differ = std::count(answers.begin(), answers.end(), 2);
  const auto valid = std::count(answers.begin(), answers.end(), 1);
  std::printf(
      "obstacle test alone (%zu obstacles, %d boxes 0.5-1 m wide, %ld valid): index %s ns, linear "
      "scan %s ns per check, ratio %s, %ld disagreements\n",
      s.obstacles.size(), kQueries, static_cast<long>(valid), figure(grid_ns).c_str(),
      figure(linear_ns).c_str(), figure(linear_ns / grid_ns).c_str(), static_cast<long>(differ));
}

void print_linear_summary(const std::vector<Row>& rows, double indexed_median_ms) {
  std::vector<double> ms, ratios;
  double sum_linear = 0, sum_index = 0;
  int same = 0;
  for (const Row& r : rows) {
    ms.push_back(r.linear_ms);
    ratios.push_back(r.linear_ms / r.plan_ms);
    sum_linear += r.linear_ms;
    sum_index += r.plan_ms;
    same += r.same_plan;
  }
  std::printf(
      "box-RRT with the obstacles scanned linearly: %s; linear / index: ratio of medians %s, "
      "median of per-seed ratios %s, ratio of the sums over seeds %s (%s / %s ms); identical "
      "plans on %d of %zu seeds\n",
      time_figures(ms).c_str(), figure(median(ms) / indexed_median_ms).c_str(),
      figure(median(ratios)).c_str(), figure(sum_linear / sum_index).c_str(),
      figure(sum_linear).c_str(), figure(sum_index).c_str(), same, rows.size());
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

void print_summary(const std::vector<Row>& rows, const Options& o, const vtt::Scenario& s) {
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
  if (o.compare_linear) print_linear_summary(rows, median(ms));
  if (o.compare_linear) print_check_figures(s);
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
  if (std::isfinite(r.linear_ms)) {
    std::printf(" %9s%s", figure(r.linear_ms).c_str(), r.same_plan ? "" : " DIFFERENT");
  }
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
    if (o.compare_linear) std::printf(" %9s", "linear_ms");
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
  if (!o.json) print_summary(rows, o, s);
  const auto differ =
      std::count_if(rows.begin(), rows.end(), [](const Row& r) { return !r.same_plan; });
  if (differ > 0) {
    std::fprintf(stderr, "vtt_bench_planner: the linear scan planned differently on %ld seeds\n",
                 static_cast<long>(differ));
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return vtt::config::run_main("vtt_bench_planner", [&] { return run(argc, argv); });
}
