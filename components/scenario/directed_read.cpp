#include "scenario/directed_read.hpp"

#include <optional>
#include <string>

namespace vtt::scenario {

using config::ConfigNode;
using config::Rounding;

double read_real(const ConfigNode& node, Rounding rounding) {
  const double nearest = node.as_double();  // shape, syntax, finiteness: errors with file:line
  if (rounding == Rounding::kNearest) return nearest;
  const std::optional<double> sided = config::parse_real(node.as_string(), rounding);
  if (!sided) {
    node.fail("number " + node.as_string() + " rounded " +
              (rounding == Rounding::kUp ? "up" : "down") + " is out of the range of a double");
  }
  return *sided;
}

Interval read_interval(const ConfigNode& node, Direction direction) {
  (void)node.as_bounds();  // shape, numbers and order, with the usual messages
  const bool out = direction == Direction::kOutward;
  const ConfigNode lower = node.at(std::size_t{0});
  const ConfigNode upper = node.at(std::size_t{1});
  const double lo = read_real(lower, out ? Rounding::kDown : Rounding::kUp);
  const double hi = read_real(upper, out ? Rounding::kUp : Rounding::kDown);
  if (lo > hi) {
    node.fail("no double lies in [" + lower.as_string() + ", " + upper.as_string() +
              "] (read inward, each bound rounded towards the other)");
  }
  return {lo, hi};
}

double read_within(const ConfigNode& node, double lo, double hi) {
  const double nearest = node.as_double();
  if (lo <= nearest && nearest <= hi) return nearest;
  // Up(text) >= lo: the decimal lies above the double below lo, so lo is as good as its value.
  if (nearest < lo && read_real(node, Rounding::kUp) >= lo) return lo;
  if (nearest > hi && read_real(node, Rounding::kDown) <= hi) return hi;
  node.fail_out_of_range(lo, hi);
}

}  // namespace vtt::scenario
