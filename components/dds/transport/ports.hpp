#pragma once
/// The type-erased seam between the public templates (Writer<T>, Reader<T>, Participant) and
/// the vendor backends. Backends implement these interfaces in their own libraries; only the
/// backends include vendor headers. make_writer_port / make_reader_port are defined (and
/// explicitly instantiated for every type in message_types.hpp) in endpoint_factory.cpp.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "dds/transport/events.hpp"
#include "dds/transport/guid.hpp"
#include "dds/transport/qos_profile.hpp"
#include "dds/transport/vendor.hpp"

namespace vtt::dds::detail {

class ParticipantPort {
 public:
  virtual ~ParticipantPort() = default;
  virtual Vendor vendor() const = 0;
  virtual Guid guid() const = 0;
};

/// Everything a backend needs to create one endpoint.
struct EndpointSpec {
  std::string dds_topic;  ///< already mapped ("rt/vtt/tube" or a raw name)
  QosProfile qos;
  std::string user_data;  ///< endpoint USER_DATA; ROS 2 (Iron+) puts "typehash=RIHS01_...;" here
};

/// "typehash=RIHS01_<hex>;" for `ros_type` ("pkg/msg/Type"): the endpoint USER_DATA of ROS 2
/// Iron and later (REP 2011 type hash, computed by vtt::ros2 from the .msg definitions).
/// Empty for a type without a definition. Computed once per type.
std::string type_user_data(std::string_view ros_type);

class EndpointPort {
 public:
  virtual ~EndpointPort() = default;
  virtual std::int32_t matched_count() const = 0;
  virtual Guid guid() const = 0;
};

template <class T>
class WriterPort : public EndpointPort {
 public:
  /// Throws std::runtime_error when the vendor refuses the sample.
  virtual void write(const T& sample) = 0;
  /// Asserts this writer's liveliness without writing (manual_by_topic liveliness).
  virtual void assert_liveliness() = 0;
};

class ReaderPort : public EndpointPort {
 public:
  virtual std::uint64_t accepted_count() const = 0;
  virtual std::uint64_t rejected_count() const = 0;
};

template <class T>
using SampleCallback = std::function<void(const T&, const SampleInfo&)>;

template <class T>
std::unique_ptr<WriterPort<T>> make_writer_port(const std::shared_ptr<ParticipantPort>& participant,
                                                const EndpointSpec& spec, WriterEvents events);

template <class T>
std::unique_ptr<ReaderPort> make_reader_port(const std::shared_ptr<ParticipantPort>& participant,
                                             const EndpointSpec& spec, SampleCallback<T> on_sample,
                                             ReaderEvents events);

}  // namespace vtt::dds::detail
