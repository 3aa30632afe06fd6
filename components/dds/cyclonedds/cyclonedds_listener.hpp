#pragma once
/// RAII owner of a Cyclone listener object (Cyclone copies it into the entity at creation, so
/// it can be freed right after).
#include <dds/dds.h>

#include <memory>

namespace vtt::dds::cyclonedds {

struct ListenerDeleter {
  void operator()(dds_listener_t* listener) const { dds_delete_listener(listener); }
};
using ListenerHandle = std::unique_ptr<dds_listener_t, ListenerDeleter>;

}  // namespace vtt::dds::cyclonedds
