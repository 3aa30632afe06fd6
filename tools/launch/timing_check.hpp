#pragma once
// Before anything starts, the timing that each robot's tracker and plant share
// (config/shared_timing.hpp), on the parameters each node will read: its parameter files, its -p
// values and its defaults, exactly as the node loads them.

#include <vector>

#include "launch/supervisor.hpp"

namespace vtt::launch {

/// For every namespace with a node named "tracker" and one named "plant", checks the shared
/// timing relations; throws LaunchError naming each broken one with the file:line of both values.
/// A node whose parameters cannot be loaded is skipped: it reports that itself when it starts.
void check_shared_timing(const std::vector<NodeSpec>& specs);

}  // namespace vtt::launch
