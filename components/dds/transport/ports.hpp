#pragma once
/// The type-erased seam between the public templates (Writer<T>, Reader<T>, Participant) and
/// the vendor backends. Backends implement these interfaces in their own libraries; only the
/// backends include vendor headers. make_writer_port / make_reader_port are defined (and
/// explicitly instantiated for every type in message_types.hpp) in endpoint_factory.cpp.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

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
};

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
