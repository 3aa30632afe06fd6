#include "dds/transport/topic_name.hpp"

#include <stdexcept>

#include "config/ros_names.hpp"

namespace vtt::dds {

std::string normalize_namespace(std::string_view node_namespace) {
  std::string ns(node_namespace);
  if (ns.empty() || ns.front() != '/') ns.insert(ns.begin(), '/');
  if (const auto problem = config::namespace_problem(ns)) {
    throw std::invalid_argument("invalid ROS namespace '" + std::string(node_namespace) +
                                "': " + *problem);
  }
  return ns;
}

void check_node_name(std::string_view name) {
  if (const auto problem = config::node_name_problem(name)) {
    throw std::invalid_argument("invalid ROS node name '" + std::string(name) + "': " + *problem);
  }
}

std::string ros_topic_to_dds(std::string_view name, std::string_view node_name,
                             std::string_view node_namespace) {
  return "rt" + config::expand_topic_name(name, node_name, normalize_namespace(node_namespace));
}

}  // namespace vtt::dds
