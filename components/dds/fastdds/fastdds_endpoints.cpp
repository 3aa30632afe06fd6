// The Fast DDS backend's entry points (dds/transport/backend.hpp), instantiated for every
// transported message type.
#include "dds/fastdds/fastdds_participant.hpp"
#include "dds/fastdds/fastdds_reader.hpp"
#include "dds/fastdds/fastdds_writer.hpp"
#include "dds/transport/backend_definitions.hpp"
#include "dds/transport/message_types.hpp"

namespace vtt::dds::detail {

template <>
struct BackendTypes<Vendor::kFastDds>
    : BackendTypeSet<fastdds::FastDdsParticipant, fastdds::FastDdsWriter, fastdds::FastDdsReader> {
};

template std::shared_ptr<ParticipantPort> make_backend_participant<Vendor::kFastDds>(
    const ParticipantOptions&);
// NOLINTNEXTLINE(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T) template struct BackendEndpoints<Vendor::kFastDds, T>;
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE

}  // namespace vtt::dds::detail
