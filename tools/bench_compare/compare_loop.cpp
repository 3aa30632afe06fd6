#include "bench_compare/compare_loop.hpp"

#include <cmath>
#include <ctime>

#include "core/interval/duration.hpp"
#include "core/plant/closed_loop.hpp"
#include "core/plant/dubins_plant.hpp"

namespace vtt::bench_compare {

namespace {

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

}  // namespace

LoopResult run_compare_loop(ComparedTracker& tracker, const World& world, const StateBox& goal,
                            const Eigen::Vector3d& x0, const LoopSettings& ls) {
  // The disturbance and its adversary exactly as plant::run_closed_loop sets them up.
  plant::DisturbanceSource dist(ls.disturbance, ls.mode, ls.seed * 2 + 1, ls.switch_period_s);
  std::size_t adversary_hint = 0;
  dist.set_adversary([&world, &adversary_hint](const Eigen::Vector3d& x) {
    return -plant::tube_margin(world.tube, x, tracking::CoverDims::kPose, adversary_hint);
  });
  plant::DubinsPlant plant(x0, std::move(dist));
  plant::PoseSensor sensor(ls.sensor, ls.seed * 2 + 2, ls.sensor_mode);
  RunMetrics metrics(world, ls.path_every_s);
  const auto observe = [&metrics](double t, const Eigen::Vector3d& x) { metrics.observe(t, x); };
  observe(0.0, x0);
  LoopResult r;
  const std::int64_t period_ns = std::llround(ls.control_period_s * 1e9);
  std::int64_t end_ns = -1;  // once arrived or halted: run until the last command has expired
  std::int64_t last_end_ns = 0;
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t t_ns = k * period_ns;
    if (end_ns >= 0 && t_ns >= end_ns) break;
    if (approx_seconds(t_ns) > ls.max_time_s) {
      r.timed_out = true;
      break;
    }
    const StateBox pose = sensor.measure(plant.true_state());
    const double cpu_begin = thread_cpu_us();
    const Decision d = tracker.cycle(pose, t_ns, t_ns + period_ns);
    r.cycle_cpu_us.push_back(thread_cpu_us() - cpu_begin);
    ++r.cycles;
    if (d.command) {
      const Decision::Command& c = *d.command;
      if (!plant.submit({c.v, c.u, approx_seconds(c.start_ns), approx_seconds(c.horizon_ns)})) {
        ++r.rejected_commands;
      }
      last_end_ns = std::max(last_end_ns, c.start_ns + c.horizon_ns);
    }
    if (d.safe_stop) ++r.safe_stop_cycles;
    if (d.arrived && d.command) {
      r.arrived = true;
      r.arrival_time_s = approx_seconds(d.command->start_ns);
    }
    if ((d.arrived || d.halted) && end_ns < 0) {
      r.halted = d.halted;
      if (d.halted) r.halt_time_s = approx_seconds(t_ns);
      end_ns = std::max(last_end_ns, t_ns) + period_ns;
    }
    plant.advance_to(approx_seconds(t_ns + period_ns), observe, ls.grid_s);
  }
  r.final_state = plant.state();
  r.final_in_goal = contains(goal, r.final_state);
  r.model_violations = tracker.model_violations();
  r.measured = metrics.measured();
  return r;
}

}  // namespace vtt::bench_compare
