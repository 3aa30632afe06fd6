// The Fast DDS backend's factories, instantiated for every transported message type.
#include "dds/fastdds/backend.hpp"
#include "dds/fastdds/fastdds_participant.hpp"
#include "dds/fastdds/fastdds_reader.hpp"
#include "dds/fastdds/fastdds_writer.hpp"
#include "dds/transport/message_types.hpp"

namespace vtt::dds::fastdds {

std::shared_ptr<detail::ParticipantPort> make_participant(const ParticipantOptions& options) {
  return std::make_shared<FastDdsParticipant>(options);
}

template <class T>
std::unique_ptr<detail::WriterPort<T>> make_writer(
    const std::shared_ptr<detail::ParticipantPort>& participant, const detail::EndpointSpec& spec,
    WriterEvents events) {
  return std::make_unique<FastDdsWriter<T>>(
      std::static_pointer_cast<FastDdsParticipant>(participant), spec, std::move(events));
}

template <class T>
std::unique_ptr<detail::ReaderPort> make_reader(
    const std::shared_ptr<detail::ParticipantPort>& participant, const detail::EndpointSpec& spec,
    detail::SampleCallback<T> on_sample, ReaderEvents events) {
  return std::make_unique<FastDdsReader<T>>(
      std::static_pointer_cast<FastDdsParticipant>(participant), spec, std::move(on_sample),
      std::move(events));
}

// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T)                                                                         \
  template std::unique_ptr<detail::WriterPort<T>> make_writer<T>(                                  \
      const std::shared_ptr<detail::ParticipantPort>&, const detail::EndpointSpec&, WriterEvents); \
  template std::unique_ptr<detail::ReaderPort> make_reader<T>(                                     \
      const std::shared_ptr<detail::ParticipantPort>&, const detail::EndpointSpec&,                \
      detail::SampleCallback<T>, ReaderEvents);
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE
// NOLINTEND(bugprone-macro-parentheses)

}  // namespace vtt::dds::fastdds
