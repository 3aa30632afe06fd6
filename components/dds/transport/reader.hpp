#pragma once
/// A typed DDS reader over a plain message struct; created by Participant::create_reader.
#include <memory>
#include <string>
#include <utility>

#include "dds/transport/ports.hpp"

namespace vtt::dds {

/// Move-only. Samples arrive through the callback given at creation, after validation
/// (vtt::msg::validate); invalid ones are counted and reported as `rejected` events instead.
/// Destroying the reader waits for a running callback to finish and stops further ones.
/// AnyReader is a Reader<T> without its type (e.g. to keep readers of several types).
class AnyReader {
 public:
  AnyReader(std::unique_ptr<detail::ReaderPort> port, std::string dds_topic)
      : port_(std::move(port)), dds_topic_(std::move(dds_topic)) {}

  /// Remote writers currently matched.
  std::int32_t matched_count() const { return port_->matched_count(); }
  /// Samples delivered to the callback so far.
  std::uint64_t accepted_count() const { return port_->accepted_count(); }
  /// Samples that failed validation and were dropped.
  std::uint64_t rejected_count() const { return port_->rejected_count(); }
  /// This reader's RTPS GUID (what ros_discovery_info lists as a reader gid).
  Guid guid() const { return port_->guid(); }
  const std::string& dds_topic() const { return dds_topic_; }

 private:
  std::unique_ptr<detail::ReaderPort> port_;
  std::string dds_topic_;
};

template <class T>
class Reader : public AnyReader {
 public:
  using AnyReader::AnyReader;
};

}  // namespace vtt::dds
