#pragma once
/// The planner's results as wire messages (plain structs of dds/messages): the tube, the rviz
/// scene and the status. Pure functions, so tests check them without DDS.
#include <cstdint>
#include <string>

#include "core/planning/plan.hpp"
#include "core/scenario/scenario.hpp"
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::planner_node {

/// rviz scene: DELETEALL first, then workspace outline, obstacles (red cubes), goal (blue,
/// translucent), initial box (grey outline) and, if `tube` has boxes, their outlines (black line
/// list) and centres (green spheres). Marker z = 0, boxes drawn as their (x, y) projection.
msg::MarkerArray scene_markers(const Scenario& scenario, const Tube& tube, msg::Time stamp,
                               const std::string& frame_id);

/// One DiagnosticStatus named `node_name` (e.g. "/planner"): OK when solved, WARN while planning,
/// ERROR otherwise, with the node/planner_interface.hpp keys.
msg::DiagnosticArray status_message(const std::string& node_name, const std::string& state,
                                    const planning::PlannerProgress& progress, std::size_t boxes,
                                    std::uint64_t plan_id, double plan_ms,
                                    const std::string& message, msg::Time stamp);

}  // namespace vtt::planner_node
