#pragma once
/// The `planner:` section of a scenario file (see scenario_loader.hpp for the keys).
#include "config/config_node.hpp"
#include "core/planning/box_rrt_params.hpp"
#include "core/scenario/scenario.hpp"

namespace vtt::scenario {

/// Missing keys keep the BoxRrtParams defaults. Candidate controls must lie in `bounds`, and
/// |u| edge_duration_s / steps_per_edge <= 2 (the edge enclosure's validity range). Throws
/// vtt::config::ConfigError.
planning::BoxRrtParams planner_params(const config::ConfigNode& node, const ControlBounds& bounds);

}  // namespace vtt::scenario
