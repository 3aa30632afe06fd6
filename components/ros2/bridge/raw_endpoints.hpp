#pragma once
/// Readers and writers chosen by ROS type name at run time, carrying serialized CDR (with its
/// 4-byte header) instead of structs: what a recorder, a player and an echo tool need. They sit on
/// the typed transport (Reader<T>/Writer<T> for every type in dds/transport/message_types.hpp):
/// a received sample is serialized again (dds/transport/cdr.hpp, Fast DDS's encoding on either
/// vendor), which gives the wire bytes exactly (XCDR1 of @final types is canonical).
/// Samples failing vtt's edge validation are dropped by the typed reader, as for any node.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dds/transport/participant.hpp"

namespace vtt::ros2 {

/// ROS type names ("pkg/msg/Type") the raw endpoints support, sorted.
std::vector<std::string> raw_types();
bool is_raw_type(std::string_view ros_type);

using RawSampleCallback =
    std::function<void(std::span<const std::uint8_t> cdr, const dds::SampleInfo& info)>;

class RawReader {
 public:
  /// A reader of `ros_type` on `topic` (interpreted with `naming`). Throws std::invalid_argument
  /// for a type not in raw_types(), and like Participant::create_reader otherwise.
  RawReader(dds::Participant& participant, std::string_view topic, std::string_view ros_type,
            const dds::QosProfile& qos, RawSampleCallback on_sample,
            dds::TopicNaming naming = dds::TopicNaming::kRos);

  dds::Guid guid() const { return reader_.guid(); }
  std::int32_t matched_count() const { return reader_.matched_count(); }
  std::uint64_t rejected_count() const { return reader_.rejected_count(); }

 private:
  dds::AnyReader reader_;
};

class RawWriter {
 public:
  /// A writer of `ros_type` on `topic`. Throws like RawReader.
  RawWriter(dds::Participant& participant, std::string_view topic, std::string_view ros_type,
            const dds::QosProfile& qos, dds::TopicNaming naming = dds::TopicNaming::kRos);
  ~RawWriter();
  RawWriter(RawWriter&&) noexcept;
  RawWriter& operator=(RawWriter&&) noexcept;

  /// Decodes `cdr` as the writer's type and publishes it. Throws std::runtime_error for a
  /// payload that is not a valid sample of the type.
  void write(std::span<const std::uint8_t> cdr);
  dds::Guid guid() const;
  std::int32_t matched_count() const;

  struct Port;

 private:
  std::unique_ptr<Port> port_;
};

}  // namespace vtt::ros2
