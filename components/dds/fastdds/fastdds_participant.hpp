#pragma once
/// The Fast DDS 2.9 participant behind vtt::dds::Participant: one DomainParticipant with one
/// Publisher and one Subscriber, and the topics its endpoints share.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <string>

#include "dds/transport/participant_options.hpp"
#include "dds/transport/ports.hpp"

namespace vtt::dds::fastdds {

class FastDdsParticipant final : public detail::ParticipantPort {
 public:
  /// Loads the XML profiles (options.config_file, else Fast DDS's own environment) and creates
  /// the participant. Throws std::runtime_error on failure.
  explicit FastDdsParticipant(const ParticipantOptions& options);
  ~FastDdsParticipant() override;
  FastDdsParticipant(const FastDdsParticipant&) = delete;
  FastDdsParticipant& operator=(const FastDdsParticipant&) = delete;

  Vendor vendor() const override { return Vendor::kFastDds; }
  Guid guid() const override;

  /// The topic `name` of `type` (registered on first use), shared by all endpoints of this
  /// participant; throws if the name is already used with another type. Pair with release_topic.
  eprosima::fastdds::dds::Topic* acquire_topic(const std::string& name,
                                               const eprosima::fastdds::dds::TypeSupport& type);
  void release_topic(eprosima::fastdds::dds::Topic* topic);

  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

 private:
  struct SharedTopic {
    eprosima::fastdds::dds::Topic* topic = nullptr;
    int users = 0;
  };
  // Vendor handles: owned by the DomainParticipantFactory, deleted through it.
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, SharedTopic> topics_;
};

}  // namespace vtt::dds::fastdds
