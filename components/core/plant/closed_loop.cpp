#include "core/plant/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "core/interval/duration.hpp"
#include "core/plant/dubins_plant.hpp"

namespace vtt::plant {

namespace {

constexpr std::size_t kLocalWindow = 24;

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

double box_margin(const StateBox& b, const Eigen::Vector3d& x, int n) {
  double m = 1e300;
  for (int i = 0; i < n; ++i) {
    if (!b(i).contains(x[i])) return -1.0;
    m = std::min({m, x[i] - b(i).lower(), b(i).upper() - x[i]});
  }
  return m;
}

double best_margin(const Tube& tube, const Eigen::Vector3d& x, int n, std::size_t lo,
                   std::size_t hi, std::size_t& hint) {
  double best = -1.0;
  for (std::size_t k = lo; k <= hi; ++k) {
    const double m = box_margin(tube.boxes[k].state, x, n);
    if (m > best) {
      best = m;
      hint = k;
    }
  }
  return best;
}

}  // namespace

double tube_margin(const Tube& tube, const Eigen::Vector3d& x, tracking::CoverDims dims,
                   std::size_t& hint) {
  const int n = dims == tracking::CoverDims::kPose ? 3 : 2;
  const std::size_t last = tube.boxes.size() - 1;
  const std::size_t lo = hint > kLocalWindow ? hint - kLocalWindow : 0;
  const std::size_t hi = std::min(hint + kLocalWindow, last);
  std::size_t h = hint;
  const double local = best_margin(tube, x, n, lo, hi, h);
  if (local >= 0.0) {
    // The local window decides unless a box outside it could be better; only the sign and a
    // lower bound of the margin matter to the callers, so the local best is enough.
    hint = h;
    return local;
  }
  const double all = best_margin(tube, x, n, 0, last, h);
  hint = h;
  return all;
}

std::string summary(const ClosedLoopResult& r) {
  std::ostringstream os;
  os << "arrived " << r.arrived << " in_goal " << r.final_state_in_goal << " t " << r.arrival_time_s
     << " cycles " << r.cycles << " exits " << r.exits << "/" << r.grid_points << " min_margin "
     << r.min_margin << " at t " << r.min_margin_time_s << " x (" << r.min_margin_state.transpose()
     << ") failures";
  for (auto f : r.counters.validation_failures) os << ' ' << f;
  os << " by_level";
  for (auto c : r.counters.commands_by_level) os << ' ' << c;
  os << " replans " << r.counters.replans << " spline_check_failures "
     << r.counters.spline_check_failures << " prefix_failures " << r.counters.prefix_failures
     << " lost " << r.counters.lost << " model_violations " << r.counters.model_violations
     << " rejected " << r.rejected_commands;
  return os.str();
}

ClosedLoopResult run_closed_loop(const tracking::TrackerSettings& ts, const Tube& tube,
                                 const StateBox& goal, const Eigen::Vector3d& x0,
                                 const ClosedLoopSettings& cs) {
  tracking::Tracker tracker(ts, tube, goal);
  DisturbanceSource dist(cs.disturbance, cs.mode, cs.seed * 2 + 1, cs.switch_period_s);
  std::size_t adversary_hint = 0;
  dist.set_adversary([&tube, &adversary_hint, dims = cs.check_dims](const Eigen::Vector3d& x) {
    return -tube_margin(tube, x, dims, adversary_hint);  // the adversary wants a small margin
  });
  DubinsPlant plant(x0, std::move(dist));
  PoseSensor sensor(cs.sensor, cs.seed * 2 + 2, cs.sensor_mode);
  ClosedLoopResult r;
  r.min_margin = 1e300;
  std::size_t hint = 0;
  const auto observe = [&](double t, const Eigen::Vector3d& x) {
    ++r.grid_points;
    const double m = tube_margin(tube, x, cs.check_dims, hint);
    if (m < r.min_margin) {
      r.min_margin = m;
      r.min_margin_time_s = t;
      r.min_margin_state = x;
    }
    if (m < 0.0) ++r.exits;
  };
  observe(0.0, x0);
  // One clock: integer nanoseconds. The pose at step k is stamped k * period_ns and the plant is
  // advanced to exactly that instant (the same double), so the tracker's durations are the
  // plant's.
  const std::int64_t period_ns = std::llround(ts.control_period_s * 1e9);
  std::int64_t stop_until_ns = -1;  // once arrived: run until the final stop has expired
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t t_ns = k * period_ns;
    const double t = approx_seconds(t_ns);
    if (t > cs.max_time_s || (stop_until_ns >= 0 && t_ns >= stop_until_ns)) break;
    const StateBox pose = sensor.measure(plant.true_state());
    const double cpu_begin = cs.time_cycles ? thread_cpu_us() : 0.0;
    const auto t_begin = std::chrono::steady_clock::now();
    const tracking::CycleReport rep = tracker.cycle(pose, t_ns, t_ns + period_ns);
    if (cs.time_cycles) {
      const std::chrono::duration<double, std::micro> us =
          std::chrono::steady_clock::now() - t_begin;
      r.cycle_us.push_back(us.count());
      r.cycle_cpu_us.push_back(thread_cpu_us() - cpu_begin);
    }
    if (rep.command) {
      const tracking::TrackerCommand& c = *rep.command;
      if (!plant.submit({c.v, c.u, approx_seconds(c.start_ns), approx_seconds(c.horizon_ns)})) {
        ++r.rejected_commands;
      }
      if (rep.status == tracking::CycleStatus::kArrived) {
        r.arrival_time_s = approx_seconds(c.start_ns);
        stop_until_ns = c.start_ns + c.horizon_ns + period_ns;
      }
    }
    plant.advance_to(approx_seconds(t_ns + period_ns), observe, cs.grid_s);
  }
  r.arrived = tracker.arrived();
  r.final_state = plant.state();
  r.final_state_in_goal = contains(goal, r.final_state);
  r.cycles = tracker.counters().cycles;
  r.counters = tracker.counters();
  return r;
}

}  // namespace vtt::plant
