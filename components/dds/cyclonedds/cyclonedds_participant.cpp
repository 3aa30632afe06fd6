#include "dds/cyclonedds/cyclonedds_participant.hpp"

#include <stdexcept>
#include <string>

#include "dds/cyclonedds/cyclonedds_qos.hpp"

namespace vtt::dds::cyclonedds {

CycloneDdsParticipant::CycloneDdsParticipant(const ParticipantOptions& options)
    : domain_(options.domain_id, resolved_config_file(options)) {
  const QosHandle qos(dds_create_qos());
  static constexpr std::string_view kEnclave = "enclave=/;";  // what ROS 2 participants carry
  dds_qset_userdata(qos.get(), kEnclave.data(), kEnclave.size());
  dds_qset_entity_name(qos.get(), options.node_name.c_str());
  participant_ = dds_create_participant(domain_.id(), qos.get(), nullptr);
  if (participant_ < 0) {
    throw std::runtime_error("cyclonedds: cannot create a participant on domain " +
                             std::to_string(options.domain_id) + " (config '" +
                             resolved_config_file(options) + "'): " + dds_strretcode(participant_));
  }
}

CycloneDdsParticipant::~CycloneDdsParticipant() {
  // Endpoints hold a shared_ptr to this object, so none is left to delete recursively.
  dds_delete(participant_);
}

Guid CycloneDdsParticipant::guid() const { return entity_guid(participant_); }

}  // namespace vtt::dds::cyclonedds
