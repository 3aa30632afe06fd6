#include "launch/ros_namespace.hpp"

#include <cctype>
#include <sstream>

namespace vtt::launch {

bool valid_ros_name(const std::string& s) {
  if (s.empty() || (std::isdigit(static_cast<unsigned char>(s[0])) != 0)) {
    return false;
  }
  for (const char c : s) {
    if ((std::isalnum(static_cast<unsigned char>(c)) == 0) && c != '_') {
      return false;
    }
  }
  return true;
}

std::string normalize_namespace(std::string ns) {
  while (!ns.empty() && ns.back() == '/') {
    ns.pop_back();
  }
  if (!ns.empty() && ns.front() != '/') {
    ns.insert(ns.begin(), '/');
  }
  return ns;
}

bool valid_namespace(const std::string& ns) {
  std::istringstream segments(ns.empty() ? "" : ns.substr(1));
  std::string segment;
  while (std::getline(segments, segment, '/')) {
    if (!valid_ros_name(segment)) {
      return false;
    }
  }
  return true;
}

std::string push_namespace(const std::string& base, const std::string& ns) {
  if (ns.starts_with("/")) {
    return normalize_namespace(ns);
  }
  const std::string inner = normalize_namespace(ns);
  return inner.empty() ? base : base + inner;
}

}  // namespace vtt::launch
