#pragma once
/// ROS time on the wire: builtin_interfaces/Time is the system clock (CLOCK_REALTIME), which
/// every process on one machine shares, so a command's start time written by the tracker means
/// the same instant to the plant. Inside a node, times are int64 nanoseconds since the Unix
/// epoch, which are exact (a double of seconds since 1970 resolves only ~0.2 us).
#include <cstdint>

#include "dds/messages/standard.hpp"

namespace vtt::node {

/// Nanoseconds since the Unix epoch of a Time; precondition: nanosec < 10^9 (validate() checks).
std::int64_t to_ns(const msg::Time& t);
/// Length in nanoseconds of a Duration; precondition as to_ns.
std::int64_t to_ns(const msg::Duration& d);
/// The Time of ns nanoseconds since the epoch (ns >= 0, before 2038: the wire's sec is int32).
msg::Time time_from_ns(std::int64_t ns);
/// The Duration of ns >= 0 nanoseconds.
msg::Duration duration_from_ns(std::int64_t ns);
/// Seconds (a double) to nanoseconds, rounded to nearest; precondition: finite, |s| < 9e9.
std::int64_t seconds_to_ns(double s);
/// The system clock now, in nanoseconds since the epoch.
std::int64_t wall_clock_ns();

}  // namespace vtt::node
