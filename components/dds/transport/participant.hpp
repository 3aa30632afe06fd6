#pragma once
/// The vendor-neutral DDS participant: one per process (or per node), on Fast DDS or Cyclone DDS
/// chosen at run time, speaking ROS 2 conventions on the wire (topics "rt/...", types
/// "pkg::msg::dds_::T_", XCDR1).
///
/// Example:
///   auto options = vtt::dds::participant_options_from_environment("planner");
///   vtt::dds::consume_participant_args(args, options);           // --dds, --domain, --dds-config
///   vtt::dds::Participant participant(options);
///   const auto qos = vtt::dds::load_qos_profiles("config/qos/vtt.yaml");
///   auto writer = participant.create_writer<vtt::msg::Tube>("/vtt/tube", qos.at("tube"));
///   writer.write(tube);
///   auto reader = participant.create_reader<vtt::msg::Tube>(
///       "/vtt/tube", qos.at("tube"),
///       [](const vtt::msg::Tube& t, const vtt::dds::SampleInfo&) { /* vendor thread */ },
///       {.deadline_missed = [](const vtt::dds::CountStatus& s) { /* ... */ }});
#include <memory>
#include <string>
#include <string_view>

#include "dds/messages/traits.hpp"
#include "dds/transport/participant_options.hpp"
#include "dds/transport/ports.hpp"
#include "dds/transport/reader.hpp"
#include "dds/transport/topic_name.hpp"
#include "dds/transport/writer.hpp"

namespace vtt::dds {

/// How a topic name given to create_writer/create_reader maps to the DDS topic.
enum class TopicNaming {
  kRos,  ///< ROS name expanded for the node, prefixed "rt": "/vtt/tube" -> "rt/vtt/tube"
  kRaw,  ///< used as is (e.g. "ros_discovery_info")
};

class Participant {
 public:
  /// Creates the vendor participant. Throws std::runtime_error naming the vendor, domain and
  /// configuration file when the vendor refuses (bad XML, domain id out of range, ...), and
  /// std::invalid_argument for a bad node name or namespace.
  explicit Participant(const ParticipantOptions& options);

  Vendor vendor() const { return options_.vendor; }
  int domain_id() const { return options_.domain_id; }
  const std::string& node_name() const { return options_.node_name; }
  /// Normalised: always starts with "/".
  const std::string& node_namespace() const { return options_.node_namespace; }
  /// The participant's RTPS GUID (entity id 00 00 01 c1), the gid of ros_discovery_info.
  Guid guid() const { return port_->guid(); }

  /// The DDS topic name for `topic` under this participant's namespace.
  std::string dds_topic(std::string_view topic, TopicNaming naming = TopicNaming::kRos) const {
    return naming == TopicNaming::kRaw
               ? std::string(topic)
               : ros_topic_to_dds(topic, options_.node_name, options_.node_namespace);
  }

  /// A writer of T on `topic` with `qos`. Throws std::runtime_error when the vendor refuses
  /// (e.g. inconsistent QoS), std::invalid_argument for a bad topic name.
  template <class T>
  Writer<T> create_writer(std::string_view topic, const QosProfile& qos, WriterEvents events = {},
                          TopicNaming naming = TopicNaming::kRos) {
    detail::EndpointSpec spec{dds_topic(topic, naming), qos,
                              detail::type_user_data(msg::MessageTraits<T>::kRosName)};
    auto port = detail::make_writer_port<T>(port_, spec, std::move(events));
    return Writer<T>(std::move(port), std::move(spec.dds_topic));
  }

  /// A reader of T on `topic` with `qos`; `on_sample` gets every valid sample (on a vendor
  /// thread, see events.hpp). Throws like create_writer.
  template <class T>
  Reader<T> create_reader(std::string_view topic, const QosProfile& qos,
                          detail::SampleCallback<T> on_sample, ReaderEvents events = {},
                          TopicNaming naming = TopicNaming::kRos) {
    detail::EndpointSpec spec{dds_topic(topic, naming), qos,
                              detail::type_user_data(msg::MessageTraits<T>::kRosName)};
    auto port = detail::make_reader_port<T>(port_, spec, std::move(on_sample), std::move(events));
    return Reader<T>(std::move(port), std::move(spec.dds_topic));
  }

 private:
  ParticipantOptions options_;
  std::shared_ptr<detail::ParticipantPort> port_;
};

}  // namespace vtt::dds
