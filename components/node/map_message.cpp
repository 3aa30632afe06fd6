#include "node/map_message.hpp"

#include <cmath>
#include <limits>

namespace vtt::node {

double yaw_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

msg::Quaternion quaternion_of_yaw(double yaw) {
  return {0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)};
}

map::OccupancyGrid grid_from_message(const msg::OccupancyGrid& m) {
  map::OccupancyGrid g;
  g.width = static_cast<int>(m.info.width);
  g.height = static_cast<int>(m.info.height);
  // The publisher rounded the map file's decimals to the nearest float (resolution) and double
  // (origin): the decimals lie within the neighbours of what arrived.
  const float r = m.info.resolution;
  g.geometry.resolution =
      Interval(static_cast<double>(std::nextafter(r, 0.0F)),
               static_cast<double>(std::nextafter(r, std::numeric_limits<float>::infinity())));
  const auto around = [](double x) {
    return Interval(std::nextafter(x, -std::numeric_limits<double>::infinity()),
                    std::nextafter(x, std::numeric_limits<double>::infinity()));
  };
  g.geometry.origin_x = around(m.info.origin.position.x);
  g.geometry.origin_y = around(m.info.origin.position.y);
  g.geometry.origin_yaw = yaw_of(m.info.origin.orientation);
  g.cells = m.data;
  return g;
}

}  // namespace vtt::node
