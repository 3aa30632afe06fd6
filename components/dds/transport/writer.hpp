#pragma once
/// A typed DDS writer over a plain message struct; created by Participant::create_writer.
#include <memory>
#include <string>
#include <utility>

#include "dds/transport/ports.hpp"

namespace vtt::dds {

/// Move-only. Keeps its participant's vendor objects alive, so it may outlive the Participant
/// object that created it. Destroying it removes the endpoint from the DDS graph.
template <class T>
class Writer {
 public:
  Writer(std::unique_ptr<detail::WriterPort<T>> port, std::string dds_topic)
      : port_(std::move(port)), dds_topic_(std::move(dds_topic)) {}

  /// Publishes one sample. It is not validated here: validation is the readers' edge.
  /// Throws std::runtime_error if the vendor refuses it (e.g. a bounded field overflows).
  /// Thread-safe: may be called from any thread, including another endpoint's callback.
  void write(const T& sample) { port_->write(sample); }

  /// With `liveliness: manual_by_topic`, tells readers this writer is alive when there is
  /// nothing to write (every write() asserts it too). Throws std::runtime_error on failure.
  void assert_liveliness() { port_->assert_liveliness(); }

  /// Remote readers currently matched.
  std::int32_t matched_count() const { return port_->matched_count(); }
  /// This writer's RTPS GUID (what ros_discovery_info lists as a writer gid).
  Guid guid() const { return port_->guid(); }
  /// The DDS topic name, e.g. "rt/vtt/tube".
  const std::string& dds_topic() const { return dds_topic_; }

 private:
  std::unique_ptr<detail::WriterPort<T>> port_;
  std::string dds_topic_;
};

}  // namespace vtt::dds
