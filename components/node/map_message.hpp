#pragma once
/// nav_msgs/OccupancyGrid <-> the core's occupancy grid (core/map), for the map server and every
/// node that takes its obstacles from /map.
#include "core/map/occupancy_grid.hpp"
#include "dds/messages/standard.hpp"

namespace vtt::node {

/// The grid of a received map (validated: msg::validate(OccupancyGrid)). Its geometry encloses
/// every decimal the publisher may have rounded to the message's numbers: the resolution between
/// the float32 neighbours of the one received, the origin between the double neighbours (so the
/// boxes built from it hold the map file's cells, a few ulps wider); the yaw from the origin's
/// quaternion (rotation about z).
map::OccupancyGrid grid_from_message(const msg::OccupancyGrid& m);

/// The yaw of a rotation about z given as a quaternion [rad].
double yaw_of(const msg::Quaternion& q);

/// The quaternion of a rotation by `yaw` about z.
msg::Quaternion quaternion_of_yaw(double yaw);

}  // namespace vtt::node
