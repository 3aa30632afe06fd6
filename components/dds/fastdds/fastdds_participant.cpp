#include "dds/fastdds/fastdds_participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fstream>
#include <stdexcept>

#include "dds/fastdds/fastdds_qos.hpp"

namespace vtt::dds::fastdds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Large samples (a long tube, Cyclone -> Fast DDS) are lost with the OS default socket buffer;
// 1 MB is enough (dds-facts.md; BENCHMARKS.md, "Large samples"). Applied only where the XML
// sets nothing.
constexpr std::uint32_t kSocketBufferBytes = 1U << 20U;

fdds::DomainParticipantQos participant_qos(const ParticipantOptions& options) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string config = resolved_config_file(options);
  if (!config.empty()) {
    if (!std::ifstream(config)) {
      throw std::runtime_error("fastdds: cannot read configuration file '" + config + "'");
    }
    if (factory->load_XML_profiles_file(config) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("fastdds: invalid XML profiles in '" + config + "'");
    }
  }
  // Loading a file does not change the factory's default participant QoS (Fast DDS 2.9.1);
  // load_profiles() resets it from the default profile (and reads FASTRTPS_DEFAULT_PROFILES_FILE
  // the first time).
  factory->load_profiles();
  // A copy of PARTICIPANT_QOS_DEFAULT would ignore the XML: take the factory's default.
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(options.node_name);
  static constexpr std::string_view kEnclave = "enclave=/;";  // what ROS 2 participants carry
  qos.user_data().setValue(
      std::vector<eprosima::fastrtps::rtps::octet>(kEnclave.begin(), kEnclave.end()));
  if (qos.transport().listen_socket_buffer_size == 0) {
    qos.transport().listen_socket_buffer_size = kSocketBufferBytes;
  }
  if (qos.transport().send_socket_buffer_size == 0) {
    qos.transport().send_socket_buffer_size = kSocketBufferBytes;
  }
  return qos;
}

}  // namespace

FastDdsParticipant::FastDdsParticipant(const ParticipantOptions& options) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  participant_ =
      factory->create_participant(static_cast<fdds::DomainId_t>(options.domain_id),
                                  participant_qos(options), nullptr, fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw std::runtime_error("fastdds: cannot create a participant on domain " +
                             std::to_string(options.domain_id) + " (config '" +
                             resolved_config_file(options) + "')");
  }
  publisher_ = participant_->create_publisher(participant_->get_default_publisher_qos());
  subscriber_ = participant_->create_subscriber(participant_->get_default_subscriber_qos());
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("fastdds: cannot create the publisher/subscriber");
  }
}

FastDdsParticipant::~FastDdsParticipant() {
  // Endpoints hold a shared_ptr to this object, so none is left; this also removes the
  // publisher, subscriber and topics, and with the last participant the SHM segments.
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Guid FastDdsParticipant::guid() const { return to_guid(participant_->guid()); }

fdds::Topic* FastDdsParticipant::acquire_topic(const std::string& name,
                                               const fdds::TypeSupport& type) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(name);
  if (it != topics_.end()) {
    if (it->second.topic->get_type_name() != type.get_type_name()) {
      throw std::runtime_error("fastdds: topic '" + name + "' already has type " +
                               it->second.topic->get_type_name() + ", not " + type.get_type_name());
    }
    ++it->second.users;
    return it->second.topic;
  }
  const auto rc = type.register_type(participant_);
  if (rc != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
      participant_->find_type(type.get_type_name()).empty()) {
    throw std::runtime_error("fastdds: cannot register type " + type.get_type_name());
  }
  fdds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), participant_->get_default_topic_qos());
  if (topic == nullptr) throw std::runtime_error("fastdds: cannot create topic '" + name + "'");
  topics_.emplace(name, SharedTopic{topic, 1});
  return topic;
}

void FastDdsParticipant::release_topic(fdds::Topic* topic) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = topics_.begin(); it != topics_.end(); ++it) {
    if (it->second.topic != topic) continue;
    if (--it->second.users == 0) {
      participant_->delete_topic(topic);
      topics_.erase(it);
    }
    return;
  }
}

}  // namespace vtt::dds::fastdds
