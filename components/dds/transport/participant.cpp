#include "dds/transport/participant.hpp"

#include <stdexcept>

#include "dds/transport/backend.hpp"

namespace vtt::dds {

namespace {

const ParticipantOptions& checked(const ParticipantOptions& options) {
  check_node_name(options.node_name);
  if (options.domain_id < 0 || options.domain_id > 232) {
    throw std::invalid_argument("DDS domain id " + std::to_string(options.domain_id) +
                                " is outside 0..232");
  }
  return options;
}

ParticipantOptions normalized(const ParticipantOptions& options) {
  ParticipantOptions out = checked(options);
  out.node_namespace = normalize_namespace(options.node_namespace);
  return out;
}

}  // namespace

Participant::Participant(const ParticipantOptions& options) : options_(normalized(options)) {
  port_ = options_.vendor == Vendor::kFastDds
              ? detail::make_backend_participant<Vendor::kFastDds>(options_)
              : detail::make_backend_participant<Vendor::kCycloneDds>(options_);
}

}  // namespace vtt::dds
