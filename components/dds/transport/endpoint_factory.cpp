// Dispatches the public templates (endpoints, CDR) to the backend chosen at run time, for every
// type of message_types.hpp (a type outside that list fails to link, by design).
#include "dds/cyclonedds/types/cdr.hpp"  // the vendors' CDR headers declare no vendor type
#include "dds/fastdds/types/cdr.hpp"
#include "dds/transport/backend.hpp"
#include "dds/transport/cdr.hpp"
#include "dds/transport/message_types.hpp"
#include "dds/transport/ports.hpp"

namespace vtt::dds::detail {

template <class T>
std::unique_ptr<WriterPort<T>> make_writer_port(const std::shared_ptr<ParticipantPort>& participant,
                                                const EndpointSpec& spec, WriterEvents events) {
  if (participant->vendor() == Vendor::kFastDds) {
    return BackendEndpoints<Vendor::kFastDds, T>::make_writer(participant, spec, std::move(events));
  }
  return BackendEndpoints<Vendor::kCycloneDds, T>::make_writer(participant, spec,
                                                               std::move(events));
}

template <class T>
std::unique_ptr<ReaderPort> make_reader_port(const std::shared_ptr<ParticipantPort>& participant,
                                             const EndpointSpec& spec, SampleCallback<T> on_sample,
                                             ReaderEvents events) {
  if (participant->vendor() == Vendor::kFastDds) {
    return BackendEndpoints<Vendor::kFastDds, T>::make_reader(
        participant, spec, std::move(on_sample), std::move(events));
  }
  return BackendEndpoints<Vendor::kCycloneDds, T>::make_reader(
      participant, spec, std::move(on_sample), std::move(events));
}

}  // namespace vtt::dds::detail

namespace vtt::dds {

template <class T>
std::vector<std::uint8_t> serialize(const T& message, Vendor vendor) {
  return vendor == Vendor::kFastDds ? fastdds::serialize(message) : cyclonedds::serialize(message);
}

template <class T>
T deserialize(std::span<const std::uint8_t> payload, Vendor vendor) {
  return vendor == Vendor::kFastDds ? fastdds::deserialize<T>(payload)
                                    : cyclonedds::deserialize<T>(payload);
}

// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T)                                                                         \
  template std::unique_ptr<detail::WriterPort<T>> detail::make_writer_port<T>(                     \
      const std::shared_ptr<detail::ParticipantPort>&, const detail::EndpointSpec&, WriterEvents); \
  template std::unique_ptr<detail::ReaderPort> detail::make_reader_port<T>(                        \
      const std::shared_ptr<detail::ParticipantPort>&, const detail::EndpointSpec&,                \
      detail::SampleCallback<T>, ReaderEvents);                                                    \
  template std::vector<std::uint8_t> serialize<T>(const T&, Vendor);                               \
  template T deserialize<T>(std::span<const std::uint8_t>, Vendor);
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE
// NOLINTEND(bugprone-macro-parentheses)

}  // namespace vtt::dds
