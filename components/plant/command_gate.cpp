#include "plant/command_gate.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "node/wire_time.hpp"

namespace vtt::plant_node {

namespace {

std::string seconds(std::int64_t ns) {
  std::ostringstream os;
  os.precision(9);
  os << static_cast<double>(ns) * 1e-9 << " s";
  return os.str();
}

Verdict refuse(Refusal r, const std::string& detail) { return {r, detail}; }

}  // namespace

CommandGate::CommandGate(GateLimits limits) : limits_(std::move(limits)), tube_(limits_.tube) {
  const ControlBounds& b = limits_.controls;
  if (!(b.v_min >= 0.0 && b.v_min <= b.v_max && std::isfinite(b.v_max) && b.u_min <= b.u_max &&
        std::isfinite(b.u_min) && std::isfinite(b.u_max))) {
    std::ostringstream os;
    os << "CommandGate: control bounds v [" << b.v_min << ", " << b.v_max << "], u [" << b.u_min
       << ", " << b.u_max << "] are not finite, ordered ranges with v_min >= 0";
    throw std::invalid_argument(os.str());
  }
  if (limits_.max_horizon_ns <= 0 || limits_.max_lead_ns < 0) {
    throw std::invalid_argument("CommandGate: max_horizon must be > 0 and max_lead >= 0, got " +
                                seconds(limits_.max_horizon_ns) + " and " +
                                seconds(limits_.max_lead_ns));
  }
}

Verdict CommandGate::judge(const msg::Command& c, std::int64_t now_ns, const OwnMotion& own) {
  Verdict verdict = judge_timing_and_bounds(c, now_ns);
  return verdict.accepted() ? judge_against_tube(c, own) : verdict;
}

Verdict CommandGate::judge_against_tube(const msg::Command& c, const OwnMotion& own) {
  if (!tube_.has_tube()) {
    return refuse(Refusal::kNoTube, "no tube received yet: nothing to check the command against");
  }
  if (!own.pose) {
    return refuse(Refusal::kNotRevalidated, "no pose enclosure of the plant's own yet");
  }
  if (TubeProblem p = tube_.locate(*own.pose)) return refuse(Refusal::kNotRevalidated, *p);
  if (TubeProblem p = tube_.check_claim(c)) return refuse(Refusal::kClaimOutsideTube, *p);
  if (TubeProblem p = tube_.revalidate(c, own)) return refuse(Refusal::kNotRevalidated, *p);
  return {};
}

Verdict CommandGate::judge_timing_and_bounds(const msg::Command& c, std::int64_t now_ns) const {
  std::ostringstream os;
  os.precision(17);
  if (!std::isfinite(c.v) || !std::isfinite(c.u)) {
    os << "v " << c.v << ", u " << c.u << " is not finite";
    return refuse(Refusal::kNonFinite, os.str());
  }
  const ControlBounds& b = limits_.controls;
  const bool v_ok = c.v == 0.0 || (c.v >= b.v_min && c.v <= b.v_max);
  if (!v_ok || c.u < b.u_min || c.u > b.u_max) {
    os << "v " << c.v << " m/s, u " << c.u << " rad/s outside v in {0} u [" << b.v_min << ", "
       << b.v_max << "], u in [" << b.u_min << ", " << b.u_max << "]";
    return refuse(Refusal::kOutOfBounds, os.str());
  }
  const std::int64_t horizon = node::to_ns(c.horizon);
  if (horizon <= 0 || horizon > limits_.max_horizon_ns) {
    return refuse(Refusal::kBadHorizon, "horizon " + seconds(horizon) + " not in (0, " +
                                            seconds(limits_.max_horizon_ns) + "]");
  }
  const std::int64_t stamp = node::to_ns(c.header.stamp);
  if (have_last_ && c.seq <= last_seq_ && stamp <= last_stamp_ns_) {
    os << "seq " << c.seq << " stamped " << seconds(stamp) << " is not newer than the last accepted"
       << " seq " << last_seq_ << " stamped " << seconds(last_stamp_ns_);
    return refuse(Refusal::kOldSequence, os.str());
  }
  const std::int64_t start = node::to_ns(c.start);
  if (start + horizon <= now_ns) {
    return refuse(Refusal::kExpired, "window ended " + seconds(now_ns - start - horizon) + " ago");
  }
  if (start < now_ns) {
    return refuse(Refusal::kLate, "start was " + seconds(now_ns - start) + " ago");
  }
  if (start - now_ns > limits_.max_lead_ns) {
    return refuse(Refusal::kTooEarly, "starts in " + seconds(start - now_ns) + ", more than " +
                                          seconds(limits_.max_lead_ns) + " ahead");
  }
  if (start < cancelled_until_ns_) {
    return refuse(Refusal::kCancelled, "starts " + seconds(cancelled_until_ns_ - start) +
                                           " before the end of a window cancelled by a safe stop");
  }
  return {};
}

void CommandGate::accept(const msg::Command& c) {
  have_last_ = true;
  last_seq_ = c.seq;
  last_stamp_ns_ = node::to_ns(c.header.stamp);
}

void CommandGate::cancel_until(std::int64_t until_ns) {
  cancelled_until_ns_ = std::max(cancelled_until_ns_, until_ns);
}

}  // namespace vtt::plant_node
