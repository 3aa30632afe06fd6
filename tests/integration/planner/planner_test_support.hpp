#pragma once
// What the planner's process tests share: polling for a condition and rviz-like goals.
#include <chrono>
#include <thread>

#include "dds/messages/standard.hpp"

namespace vtt::testing {

/// Polls `done` every 20 ms for up to `seconds`; true once it holds.
template <class F>
bool eventually(F done, int seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

/// A goal as rviz's 2D Goal Pose sends it: in frame map, identity orientation (w = 1).
inline msg::PoseStamped goal_pose(double x, double y) {
  msg::PoseStamped g;
  g.header.frame_id = "map";
  g.pose.position = {x, y, 0.0};
  return g;
}

}  // namespace vtt::testing
