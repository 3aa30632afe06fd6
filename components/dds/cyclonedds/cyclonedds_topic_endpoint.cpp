#include "dds/cyclonedds/cyclonedds_topic_endpoint.hpp"

#include "dds/cyclonedds/cyclonedds_qos.hpp"
#include "dds/transport/type_name_check.hpp"

namespace vtt::dds::cyclonedds {

CycloneDdsTopicEndpoint::CycloneDdsTopicEndpoint(Kind kind, dds_entity_t participant,
                                                 const dds_topic_descriptor_t* descriptor,
                                                 std::string_view dds_type_name,
                                                 const detail::EndpointSpec& spec,
                                                 const dds_listener_t* listener)
    : topic_name_(spec.dds_topic) {
  detail::require_type_name("cyclonedds", descriptor->m_typename, dds_type_name);
  topic_ = dds_create_topic(participant, descriptor, topic_name_.c_str(), nullptr, nullptr);
  check(topic_, "cannot create topic '" + topic_name_ + "'");
  const char* what = kind == Kind::kReader ? "a reader" : "a writer";
  try {
    const QosHandle qos = make_qos(spec.qos);
    if (!spec.user_data.empty()) {  // ROS 2's "typehash=...;"
      dds_qset_userdata(qos.get(), spec.user_data.data(), spec.user_data.size());
    }
    entity_ = kind == Kind::kReader ? dds_create_reader(participant, topic_, qos.get(), listener)
                                    : dds_create_writer(participant, topic_, qos.get(), listener);
    check(entity_, std::string("cannot create ") + what + " on '" + topic_name_ + "'");
  } catch (...) {
    dds_delete(topic_);  // the destructor does not run for a constructor that throws
    throw;
  }
}

CycloneDdsTopicEndpoint::~CycloneDdsTopicEndpoint() {
  dds_delete(entity_);
  dds_delete(topic_);
}

}  // namespace vtt::dds::cyclonedds
