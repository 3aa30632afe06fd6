#include "dds/transport/type_name_check.hpp"

#include <stdexcept>
#include <string>

namespace vtt::dds::detail {

void require_type_name(std::string_view vendor, std::string_view generated,
                       std::string_view expected) {
  if (generated != expected) {
    throw std::logic_error(std::string(vendor) + ": generated type is named '" +
                           std::string(generated) + "' but ROS 2 expects '" +
                           std::string(expected) + "'");
  }
}

}  // namespace vtt::dds::detail
