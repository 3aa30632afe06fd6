#pragma once
/// The Cyclone entities of one reader or writer: its topic and the endpoint on it, created with
/// the endpoint's QoS and USER_DATA, shared by CycloneDdsReader<T> and CycloneDdsWriter<T>.
#include <dds/dds.h>

#include <string>
#include <string_view>

#include "dds/transport/ports.hpp"

namespace vtt::dds::cyclonedds {

class CycloneDdsTopicEndpoint {
 public:
  enum class Kind { kReader, kWriter };

  /// Checks that `descriptor` carries the type name `dds_type_name` (std::logic_error if not),
  /// then creates the topic spec.dds_topic on `participant` and a reader or writer on it with
  /// spec's QoS and user data and `listener` (whose target must outlive this object). Throws
  /// std::runtime_error naming the topic when Cyclone refuses; nothing is left behind then.
  CycloneDdsTopicEndpoint(Kind kind, dds_entity_t participant,
                          const dds_topic_descriptor_t* descriptor, std::string_view dds_type_name,
                          const detail::EndpointSpec& spec, const dds_listener_t* listener);
  /// Deletes the reader or writer, then the topic.
  ~CycloneDdsTopicEndpoint();
  CycloneDdsTopicEndpoint(const CycloneDdsTopicEndpoint&) = delete;
  CycloneDdsTopicEndpoint& operator=(const CycloneDdsTopicEndpoint&) = delete;
  CycloneDdsTopicEndpoint(CycloneDdsTopicEndpoint&&) = delete;
  CycloneDdsTopicEndpoint& operator=(CycloneDdsTopicEndpoint&&) = delete;

  /// The reader or writer entity.
  dds_entity_t entity() const { return entity_; }
  const std::string& topic_name() const { return topic_name_; }

 private:
  std::string topic_name_;
  dds_entity_t topic_ = 0;
  dds_entity_t entity_ = 0;
};

}  // namespace vtt::dds::cyclonedds
