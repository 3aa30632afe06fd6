#include "core/plant/dubins_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/interval/duration.hpp"
#include "core/model/dubins_car.hpp"
#include "core/model/stop_model.hpp"

namespace vtt::plant {

namespace {

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

/// Seconds to the plant's integer ns; false if not finite or beyond +-9e9 s.
bool to_ns(double s, std::int64_t& ns) {
  if (!std::isfinite(s) || std::fabs(s) > 9e9) return false;
  ns = std::llround(s * 1e9);
  return true;
}

}  // namespace

DubinsPlant::DubinsPlant(const Eigen::Vector3d& x0, DisturbanceSource disturbance, double t0_s)
    : state_(x0.cast<long double>()),
      time_ns_(0),
      disturbance_(std::move(disturbance)),
      next_switch_ns_(0) {
  if (!x0.allFinite() || !to_ns(t0_s, time_ns_)) {
    std::ostringstream os;
    os << "DubinsPlant: initial state and time must be finite, got (" << x0.transpose()
       << ") at t = " << t0_s;
    throw std::invalid_argument(os.str());
  }
  next_switch_ns_ = time_ns_;
}

double DubinsPlant::time() const noexcept { return approx_seconds(time_ns_); }

bool DubinsPlant::submit(const PlantCommand& c) {
  std::int64_t start = 0, horizon = 0;
  if (!std::isfinite(c.v) || !std::isfinite(c.u) || !to_ns(c.start_s, start) ||
      !to_ns(c.horizon_s, horizon) || horizon <= 0 || start < time_ns_) {
    return false;
  }
  std::erase_if(schedule_, [&](const Scheduled& s) { return s.start_ns >= start; });
  schedule_.push_back({c.v, c.u, start, start + horizon});  // still sorted
  return true;
}

int DubinsPlant::in_force_at(std::int64_t t) const {
  for (int i = static_cast<int>(schedule_.size()) - 1; i >= 0; --i) {
    const Scheduled& c = schedule_[static_cast<std::size_t>(i)];
    if (c.start_ns <= t) return t < c.end_ns ? i : -1;
  }
  return -1;
}

std::int64_t DubinsPlant::next_control_event(std::int64_t t) const {
  std::int64_t next = kNever;
  for (const Scheduled& c : schedule_) {
    if (c.start_ns > t) next = std::min(next, c.start_ns);
    if (c.start_ns <= t && c.end_ns > t) next = std::min(next, c.end_ns);
  }
  return next;
}

std::optional<PlantCommand> DubinsPlant::command_in_force() const {
  const int i = in_force_at(time_ns_);
  if (i < 0) return std::nullopt;
  const Scheduled& c = schedule_[static_cast<std::size_t>(i)];
  return PlantCommand{c.v, c.u, approx_seconds(c.start_ns), approx_seconds(c.end_ns - c.start_ns)};
}

void DubinsPlant::drop_finished() {
  // A command whose successor has started can never be in force again; an expired command
  // without a started successor neither (the car is braked until the next start).
  while (schedule_.size() >= 2 && schedule_[1].start_ns <= time_ns_) {
    schedule_.erase(schedule_.begin());
  }
  if (!schedule_.empty() && schedule_.front().end_ns <= time_ns_) {
    schedule_.erase(schedule_.begin());
  }
}

void DubinsPlant::advance_to(double t_s, const Observer& observer, double grid_s) {
  std::int64_t target = 0, grid = 0;
  if (!to_ns(t_s, target) || target < time_ns_ || !to_ns(grid_s, grid) || grid <= 0) {
    std::ostringstream os;
    os << "DubinsPlant::advance_to: target time " << t_s << " before plant time " << time()
       << " or grid " << grid_s << " not a positive number of ns";
    throw std::invalid_argument(os.str());
  }
  while (time_ns_ < target) {
    const int i = in_force_at(time_ns_);
    const Scheduled* c = i >= 0 ? &schedule_[static_cast<std::size_t>(i)] : nullptr;
    if (time_ns_ >= next_switch_ns_) {
      current_ = disturbance_.draw(state(), c != nullptr ? c->v : 0.0, c != nullptr ? c->u : 0.0);
      std::int64_t hold = 0;
      to_ns(disturbance_.switch_period(), hold);
      next_switch_ns_ = time_ns_ + std::max<std::int64_t>(hold, 1);
    }
    const std::int64_t seg_end = std::min({target, next_switch_ns_, next_control_event(time_ns_)});
    const TrueState x0 = state_;
    const std::int64_t t0 = time_ns_;
    long double v = 0.0L;
    long double u = 0.0L;
    if (c != nullptr && !is_stop_command(c->v, c->u)) {  // braked otherwise: the pose is held
      v = static_cast<long double>(c->v) * (1.0L + static_cast<long double>(current_.d));
      u = static_cast<long double>(c->u) + static_cast<long double>(current_.e);
    }
    const auto flow = [&](std::int64_t t) {
      return DubinsCar::flow<long double>(x0, v, u, static_cast<long double>(t - t0) * 1e-9L);
    };
    if (observer) {
      for (std::int64_t g = (t0 / grid + 1) * grid; g < seg_end; g += grid) {
        observer(approx_seconds(g), flow(g).cast<double>());
      }
    }
    state_ = flow(seg_end);
    time_ns_ = seg_end;
    if (observer) observer(time(), state());
    drop_finished();
  }
}

}  // namespace vtt::plant
