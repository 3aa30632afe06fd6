#pragma once
/// The Cyclone DDS 0.10 participant behind vtt::dds::Participant (C API).
#include <dds/dds.h>

#include "dds/cyclonedds/cyclonedds_domain.hpp"
#include "dds/transport/participant_options.hpp"
#include "dds/transport/ports.hpp"

namespace vtt::dds::cyclonedds {

class CycloneDdsParticipant final : public detail::ParticipantPort {
 public:
  /// Throws std::runtime_error naming the domain and configuration on failure.
  explicit CycloneDdsParticipant(const ParticipantOptions& options);
  ~CycloneDdsParticipant() override;
  CycloneDdsParticipant(const CycloneDdsParticipant&) = delete;
  CycloneDdsParticipant& operator=(const CycloneDdsParticipant&) = delete;

  Vendor vendor() const override { return Vendor::kCycloneDds; }
  Guid guid() const override;
  dds_entity_t handle() const { return participant_; }

 private:
  CycloneDdsDomain domain_;
  dds_entity_t participant_ = 0;
};

}  // namespace vtt::dds::cyclonedds
