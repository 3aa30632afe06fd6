// vtt_bench_integrator: speed and tightness of the validated integrator on the Dubins car
// (issue 3 benchmark cases), with a baseline in the same run. See BENCHMARKS.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "core/model/dubins_car.hpp"
#include "core/ode/validated_integrator.hpp"
#include "dubins_reachable_hull.hpp"

namespace {

constexpr const char* kUsage = R"(usage: vtt_bench_integrator [options]

Integrates the Dubins car (v = 1, u = 0.1) from the issue-3 cases over horizons 1, 5, 10 s and
prints the median time per integration, the number of steps, the final widths and their excess
over the exact hull of the reachable set (closed form, dense sampling). Each row also runs the
baseline: the same integrator with no Taylor-model variables (max_tm_variables = 0), i.e. a
plain interval Taylor-series method without wrapping remedy.

cases: box    x, y in [-0.1, 0.1], theta in [-0.05, 0.05]
       small  all three half-widths 1e-3
       point  (0, 0, 0)
       uitv   box with u in [0.09, 0.11]

options:
  --json               one JSON object per line and case:
                       {"case", "horizon", "median_ms", "steps", "width": [x, y, theta],
                        "excess_pct": [x, y], "baseline": {...same fields...}}
  --runs N             timed runs per configuration (default 200; the median is reported)
  --case NAME          only this case (repeatable)
  --taylor-order K     IntegratorSettings::taylor_order (default 12)
  --tm-order K         IntegratorSettings::tm_order (default 3)
  --tolerance X        IntegratorSettings::tolerance (default 1e-12)
  --max-step X         IntegratorSettings::max_step (default 2)
  --extra              also the tracker-like rows (no exact hull: excess printed as nan/null):
                       0.5 s in fixed 0.02 s steps, Taylor order 5, TM order 2, start box
                       x, y +-0.02, theta +-0.01, v = 0.5, u = 0.3, dv = du = 0.05, with the
                       disturbances constant ("tracker_const") and time-varying ("tracker_tv")
  -h, --help           this text
)";

struct Options {
  bool json = false;
  bool extra = false;
  int runs = 200;
  std::vector<std::string> cases;
  vtt::IntegratorSettings settings;
};

struct CaseDef {
  std::string name;
  double half_xy, half_theta;
  double u_lo, u_hi;
};

struct Measure {
  double median_ms = 0.0;
  int steps = 0;
  double width[3] = {0, 0, 0};
  double excess_pct[2] = {0, 0};
  std::string status;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "vtt_bench_integrator: " << what << " (try --help)\n";
  std::exit(2);
}

double parse_double(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') usage_error("bad value '" + std::string(text) + "' for " + flag);
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--extra") {
      o.extra = true;
    } else if (a == "--runs") {
      o.runs = static_cast<int>(parse_double(a, value()));
      if (o.runs < 1) usage_error("--runs must be >= 1");
    } else if (a == "--case") {
      o.cases.emplace_back(value());
    } else if (a == "--taylor-order") {
      o.settings.taylor_order = static_cast<int>(parse_double(a, value()));
    } else if (a == "--tm-order") {
      o.settings.tm_order = static_cast<int>(parse_double(a, value()));
    } else if (a == "--tolerance") {
      o.settings.tolerance = parse_double(a, value());
    } else if (a == "--max-step") {
      o.settings.max_step = parse_double(a, value());
    } else {
      usage_error("unknown option '" + a + "'");
    }
  }
  return o;
}

/// Median time, steps and final widths of integrating from x0 with parameters p over horizon
/// (excess left NaN: the caller knows the exact hull, if any).
Measure time_integration(vtt::ValidatedIntegrator& integrator, const vtt::IVector& x0,
                         const vtt::IVector& p, double horizon, int runs) {
  vtt::IntegrationResult r;
  for (int w = 0; w < 3; ++w) integrator.integrate(x0, p, 0.0, horizon, r);  // warm up
  std::vector<double> ms;
  ms.reserve(runs);
  for (int k = 0; k < runs; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    integrator.integrate(x0, p, 0.0, horizon, r);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + runs / 2, ms.end());
  Measure m;
  m.median_ms = ms[runs / 2];
  m.status = vtt::to_string(r.status);
  m.steps = static_cast<int>(r.steps.size());
  for (int i = 0; i < 3; ++i) m.width[i] = r.final_box()(i).width();
  m.excess_pct[0] = m.excess_pct[1] = std::nan("");
  return m;
}

Measure run_case(vtt::ValidatedIntegrator& integrator, const CaseDef& c, double horizon, int runs) {
  using vtt::Interval;
  vtt::IVector x0(3);
  x0 << Interval(-c.half_xy, c.half_xy), Interval(-c.half_xy, c.half_xy),
      Interval(-c.half_theta, c.half_theta);
  const vtt::IVector p =
      vtt::DubinsCar::parameter_box(Interval(1.0), Interval(c.u_lo, c.u_hi), 0.0, 0.0);
  Measure m = time_integration(integrator, x0, p, horizon, runs);
  const auto exact =
      vtt::bench::reachable_hull_widths(-c.half_xy, c.half_xy, -c.half_xy, c.half_xy, -c.half_theta,
                                        c.half_theta, 1.0, c.u_lo, c.u_hi, horizon);
  for (int i = 0; i < 2; ++i) {
    m.excess_pct[i] = exact[i] > 0 ? 100.0 * (m.width[i] - exact[i]) / exact[i] : 0.0;
  }
  return m;
}

std::string json_number(double v) {
  if (std::isnan(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string json_fields(const Measure& m) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "\"status\": \"%s\", \"median_ms\": %.6g, \"steps\": %d, \"width\": [%.9g, "
                "%.9g, %.9g], \"excess_pct\": [%s, %s]",
                m.status.c_str(), m.median_ms, m.steps, m.width[0], m.width[1], m.width[2],
                json_number(m.excess_pct[0]).c_str(), json_number(m.excess_pct[1]).c_str());
  return buf;
}

void print_row(const CaseDef& c, double horizon, const Measure& m, const Measure& b, bool json) {
  if (json) {
    std::printf("{\"case\": \"%s\", \"horizon\": %g, %s, \"baseline\": {%s}}\n", c.name.c_str(),
                horizon, json_fields(m).c_str(), json_fields(b).c_str());
    return;
  }
  std::printf(
      "%-13s %4g  %9.4f %5d  %.6e %.6e %.3e  %+8.4f %+8.4f  | %9.4f %.6e %.6e  %8.2f %6.2f%s\n",
      c.name.c_str(), horizon, m.median_ms, m.steps, m.width[0], m.width[1], m.width[2],
      m.excess_pct[0], m.excess_pct[1], b.median_ms, b.width[0], b.width[1],
      m.width[0] > 0 ? b.width[0] / m.width[0] : 1.0,
      m.median_ms > 0 ? b.median_ms / m.median_ms : 1.0,
      m.status == "success" && b.status == "success" ? "" : "  (failure)");
}

}  // namespace

void run_tracker_rows(const Options& o) {
  using vtt::Interval;
  vtt::DubinsCar car;
  vtt::IVector x0(3);
  x0 << Interval(0.98, 1.02), Interval(1.98, 2.02), Interval(0.49, 0.51);
  const vtt::IVector p = vtt::DubinsCar::parameter_box(Interval(0.5), Interval(0.3), 0.05, 0.05);
  for (const bool varying : {false, true}) {
    vtt::IntegratorSettings s;
    s.taylor_order = 5;
    s.tm_order = 2;
    s.fixed_step = 0.02;
    s.min_step = 1e-4;
    if (varying) {
      s.time_varying_parameters = {vtt::DubinsCar::kSpeedDisturbance,
                                   vtt::DubinsCar::kTurnDisturbance};
    }
    vtt::ValidatedIntegrator ours(car, s);
    s.max_tm_variables = 0;
    vtt::ValidatedIntegrator baseline(car, s);
    const CaseDef c{varying ? "tracker_tv" : "tracker_const", 0.0, 0.0, 0.3, 0.3};
    const Measure m = time_integration(ours, x0, p, 0.5, o.runs);
    const Measure b = time_integration(baseline, x0, p, 0.5, o.runs);
    print_row(c, 0.5, m, b, o.json);
  }
}

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const std::vector<CaseDef> all = {{"box", 0.1, 0.05, 0.1, 0.1},
                                    {"small", 1e-3, 1e-3, 0.1, 0.1},
                                    {"point", 0.0, 0.0, 0.1, 0.1},
                                    {"uitv", 0.1, 0.05, 0.09, 0.11}};
  for (const std::string& n : o.cases) {
    if (std::none_of(all.begin(), all.end(), [&](const CaseDef& c) { return c.name == n; })) {
      usage_error("unknown case '" + n + "'");
    }
  }
  vtt::DubinsCar car;
  vtt::ValidatedIntegrator ours(car, o.settings);
  vtt::IntegratorSettings base_settings = o.settings;
  base_settings.max_tm_variables = 0;
  vtt::ValidatedIntegrator baseline(car, base_settings);
  if (!o.json) {
    std::printf(
        "# ours: taylor_order %d, tm_order %d, tolerance %g, max_step %g; baseline: same, "
        "max_tm_variables 0\n",
        o.settings.taylor_order, o.settings.tm_order, o.settings.tolerance, o.settings.max_step);
    std::printf("%-13s %4s  %9s %5s  %-12s %-12s %-9s  %8s %8s  | %9s %-12s %-12s  %8s %6s\n",
                "case", "t", "ms", "steps", "width_x", "width_y", "width_th", "exc_x%", "exc_y%",
                "base_ms", "base_w_x", "base_w_y", "w_x_ratio", "t_ratio");
  }
  for (const CaseDef& c : all) {
    if (!o.cases.empty() && std::find(o.cases.begin(), o.cases.end(), c.name) == o.cases.end()) {
      continue;
    }
    for (double horizon : {1.0, 5.0, 10.0}) {
      const Measure m = run_case(ours, c, horizon, o.runs);
      const Measure b = run_case(baseline, c, horizon, o.runs);
      print_row(c, horizon, m, b, o.json);
      std::fflush(stdout);
    }
  }
  if (o.extra) run_tracker_rows(o);
  return 0;
}
