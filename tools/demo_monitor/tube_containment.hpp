#pragma once
/// Whether the robot's true state lies in the tube: in the union of the tube's state boxes
/// (x, y and theta), the definition the planner proved obstacle-free and the tracker keeps the
/// robot in. Plain doubles on purpose: this is the independent referee of a run, not part of the
/// method, and it reads only the tube as published (vtt_msgs/Tube).
#include <cstddef>
#include <optional>

#include "dds/messages/vtt_msgs.hpp"

namespace vtt::demo {

struct Containment {
  /// A box containing the point: the one with the largest index near the last one found
  /// (progress along the tube), or any if the local search fails; nullopt when none does.
  std::optional<std::size_t> box;
  /// Over the boxes containing the point, the largest smallest distance to an x or y face [m]
  /// (how far the robot is from leaving the tube); -1 when outside.
  double margin_m = -1.0;
};

class TubeContainment {
 public:
  /// Precondition: the tube passed vtt::msg::validate (finite, ordered intervals).
  explicit TubeContainment(const msg::Tube& tube);

  /// Locates (x, y, theta). theta is compared modulo 2 pi (the nearest turn to each box), so
  /// a heading reported wrapped is not mistaken for an exit.
  Containment locate(double x, double y, double theta);

  std::size_t size() const { return tube_.boxes.size(); }
  const msg::Tube& tube() const { return tube_; }

 private:
  /// Smallest distance to an x/y face of box i, or -1 if (x, y, theta) is outside it.
  double box_margin(std::size_t i, double x, double y, double theta) const;
  Containment search(std::size_t lo, std::size_t hi, double x, double y, double theta) const;

  msg::Tube tube_;
  std::size_t hint_ = 0;
};

/// Euclidean distance from (x, y) to the goal's planar box (0 inside) [m].
double distance_to_goal(const msg::StateBox& goal, double x, double y);

}  // namespace vtt::demo
