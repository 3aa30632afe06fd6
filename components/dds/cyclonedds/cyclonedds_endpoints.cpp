// The Cyclone DDS backend's entry points (dds/transport/backend.hpp), instantiated for every
// transported message type.
#include "dds/cyclonedds/cyclonedds_participant.hpp"
#include "dds/cyclonedds/cyclonedds_reader.hpp"
#include "dds/cyclonedds/cyclonedds_writer.hpp"
#include "dds/transport/backend_definitions.hpp"
#include "dds/transport/message_types.hpp"

namespace vtt::dds::detail {

template <>
struct BackendTypes<Vendor::kCycloneDds>
    : BackendTypeSet<cyclonedds::CycloneDdsParticipant, cyclonedds::CycloneDdsWriter,
                     cyclonedds::CycloneDdsReader> {};

template std::shared_ptr<ParticipantPort> make_backend_participant<Vendor::kCycloneDds>(
    const ParticipantOptions&);
// NOLINTNEXTLINE(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T) template struct BackendEndpoints<Vendor::kCycloneDds, T>;
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE

}  // namespace vtt::dds::detail
