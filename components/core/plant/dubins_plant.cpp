#include "core/plant/dubins_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/model/dubins_car.hpp"
#include "core/model/stop_model.hpp"

namespace vtt::plant {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

DubinsPlant::DubinsPlant(const Eigen::Vector3d& x0, DisturbanceSource disturbance, double t0_s)
    : state_(x0), time_(t0_s), disturbance_(std::move(disturbance)), next_switch_(t0_s) {
  if (!x0.allFinite() || !std::isfinite(t0_s)) {
    std::ostringstream os;
    os << "DubinsPlant: initial state and time must be finite, got (" << x0.transpose()
       << ") at t = " << t0_s;
    throw std::invalid_argument(os.str());
  }
}

bool DubinsPlant::submit(const PlantCommand& c) {
  if (!std::isfinite(c.v) || !std::isfinite(c.u) || !std::isfinite(c.start_s) ||
      !std::isfinite(c.horizon_s) || !(c.horizon_s > 0.0) || c.start_s < time_) {
    return false;
  }
  std::erase_if(schedule_, [&](const PlantCommand& s) { return s.start_s >= c.start_s; });
  schedule_.push_back(c);  // every remaining entry starts earlier: still sorted
  return true;
}

int DubinsPlant::in_force_at(double t) const {
  for (int i = static_cast<int>(schedule_.size()) - 1; i >= 0; --i) {
    const PlantCommand& c = schedule_[static_cast<std::size_t>(i)];
    if (c.start_s <= t) return t < c.start_s + c.horizon_s ? i : -1;
  }
  return -1;
}

double DubinsPlant::next_control_event(double t) const {
  double next = kInf;
  for (const PlantCommand& c : schedule_) {
    if (c.start_s > t) next = std::min(next, c.start_s);
    if (c.start_s <= t && c.start_s + c.horizon_s > t)
      next = std::min(next, c.start_s + c.horizon_s);
  }
  return next;
}

std::optional<PlantCommand> DubinsPlant::command_in_force() const {
  const int i = in_force_at(time_);
  if (i < 0) return std::nullopt;
  return schedule_[static_cast<std::size_t>(i)];
}

void DubinsPlant::drop_finished() {
  // A command whose successor has started can never be in force again; an expired command
  // without a started successor neither (the car is braked until the next start).
  while (schedule_.size() >= 2 && schedule_[1].start_s <= time_) schedule_.erase(schedule_.begin());
  if (!schedule_.empty() && schedule_.front().start_s + schedule_.front().horizon_s <= time_) {
    schedule_.erase(schedule_.begin());
  }
}

void DubinsPlant::advance_to(double t_s, const Observer& observer, double grid_s) {
  if (!(t_s >= time_) || !(grid_s > 0.0)) {
    std::ostringstream os;
    os << "DubinsPlant::advance_to: target time " << t_s << " before plant time " << time_
       << " or grid " << grid_s << " <= 0";
    throw std::invalid_argument(os.str());
  }
  while (time_ < t_s) {
    const int i = in_force_at(time_);
    if (time_ >= next_switch_) {
      const double v = i >= 0 ? schedule_[static_cast<std::size_t>(i)].v : 0.0;
      const double u = i >= 0 ? schedule_[static_cast<std::size_t>(i)].u : 0.0;
      current_ = disturbance_.draw(state_, v, u);
      next_switch_ = time_ + disturbance_.switch_period();
    }
    const double seg_end = std::min({t_s, next_switch_, next_control_event(time_)});
    const Eigen::Vector3d x0 = state_;
    const double t0 = time_;
    double v = 0.0;
    double u = 0.0;
    const PlantCommand* c = i >= 0 ? &schedule_[static_cast<std::size_t>(i)] : nullptr;
    if (c != nullptr && !is_stop_command(c->v, c->u)) {  // braked otherwise: the pose is held
      v = c->v * (1.0 + current_.d);
      u = c->u + current_.e;
    }
    if (observer) {
      for (double g = std::floor(t0 / grid_s + 1.0) * grid_s; g < seg_end; g += grid_s) {
        observer(g, DubinsCar::flow<double>(x0, v, u, g - t0));
      }
    }
    state_ = DubinsCar::flow<double>(x0, v, u, seg_end - t0);
    time_ = seg_end;
    if (observer) observer(time_, state_);
    drop_finished();
  }
}

}  // namespace vtt::plant
