#pragma once
/// Reading a scenario's numbers on the safe side of their decimals. A scenario is the
/// specification: `0.1` in a file means the real number 0.1, which no double equals. Every bound
/// whose direction matters is read as the closest double on the side that keeps the proof sound
/// (an obstacle grows, the workspace shrinks, ...); a decimal that is exactly a double (0.5, 2,
/// 2.5) stays exact. Which side each scenario key takes: scenario_loader.hpp.
#include "config/config_node.hpp"
#include "config/scalar_text.hpp"
#include "core/interval/interval.hpp"

namespace vtt::scenario {

/// A finite number (the errors of ConfigNode::as_double) rounded to the given side of its
/// decimal (config::Rounding::kDown: the largest double <= it; kUp: the smallest double >= it).
double read_real(const config::ConfigNode& node, config::Rounding rounding);

/// Which way an interval may move off its decimals: kOutward holds every point of the decimal
/// interval (lower rounded down, upper up), kInward holds only points of it (lower up, upper
/// down).
enum class Direction { kOutward, kInward };

/// `[lower, upper]` (the errors of ConfigNode::as_bounds) with both ends moved `direction`.
/// An inward interval that holds no double (`[8.1, 8.1]`) is an error at the node.
Interval read_interval(const config::ConfigNode& node, Direction direction);

/// A point value that must lie in [lo, hi] (a candidate control within the inward-read control
/// bounds): its nearest double, or the bound itself when the nearest double falls outside only
/// by the rounding of the decimal (`speeds: [0.3]` with `v: [0.3, 1]`). Any double in [lo, hi] is
/// as sound as another; further outside is an out-of-range error at the node.
double read_within(const config::ConfigNode& node, double lo, double hi);

}  // namespace vtt::scenario
