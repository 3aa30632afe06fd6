// The Fast DDS backend's entry points (dds/transport/backend.hpp), instantiated for every
// transported message type.
#include <cstdint>
#include <span>
#include <vector>

#include "dds/fastdds/fastdds_participant.hpp"
#include "dds/fastdds/fastdds_reader.hpp"
#include "dds/fastdds/fastdds_writer.hpp"
#include "dds/fastdds/types/cdr.hpp"
#include "dds/transport/backend_definitions.hpp"
#include "dds/transport/message_types.hpp"

namespace vtt::dds::detail {

template <>
struct BackendTypes<Vendor::kFastDds>
    : BackendTypeSet<fastdds::FastDdsParticipant, fastdds::FastDdsWriter, fastdds::FastDdsReader> {
  template <class T>
  static std::vector<std::uint8_t> serialize(const T& message) {
    return fastdds::serialize(message);
  }
  template <class T>
  static T deserialize(std::span<const std::uint8_t> payload) {
    return fastdds::deserialize<T>(payload);
  }
};

template std::shared_ptr<ParticipantPort> make_backend_participant<Vendor::kFastDds>(
    const ParticipantOptions&);
// NOLINTNEXTLINE(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T) template struct BackendEndpoints<Vendor::kFastDds, T>;
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE

}  // namespace vtt::dds::detail
