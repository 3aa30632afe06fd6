#pragma once
// Commands for the plant's unit tests (times in ns since the epoch).
#include <cstdint>

#include "dds/messages/vtt_msgs.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node::testing {

inline msg::Command make_command(std::uint64_t seq, double v, double u, std::int64_t start_ns,
                                 std::int64_t horizon_ns, std::int64_t stamp_ns) {
  msg::Command c;
  c.header.stamp = node::time_from_ns(stamp_ns);
  c.header.frame_id = "map";
  c.seq = seq;
  c.v = v;
  c.u = u;
  c.start = node::time_from_ns(start_ns);
  c.horizon = node::duration_from_ns(horizon_ns);
  const double h = static_cast<double>(horizon_ns) * 1e-9;
  c.enclosure.push_back({{0.0, h}, {{0, 10}, {0, 10}, {-4, 4}}});
  return c;
}

/// A tube of one box far larger than any motion of the timing and bounds tests (and than the
/// enclosure make_command claims), so that only the rule under test can refuse a command.
inline msg::Tube wide_tube(std::uint64_t plan_id = 1) {
  msg::Tube t;
  t.plan_id = plan_id;
  msg::TubeBox b;
  b.time = {0.0, 1e6};
  b.state = {{-100, 100}, {-100, 100}, {-10, 10}};
  t.boxes.push_back(b);
  return t;
}

/// A round epoch so that test times read easily (2023-11-14 22:13:20 UTC).
inline constexpr std::int64_t kEpoch = 1'700'000'000'000'000'000;
inline constexpr std::int64_t kMs = 1'000'000;

}  // namespace vtt::plant_node::testing
