#pragma once
/// Cyclone DDS implementation of WriterPort<T>: converts with TypeSupport<T> and writes.
#include <dds/dds.h>

#include <memory>

#include "dds/cyclonedds/cyclonedds_participant.hpp"
#include "dds/cyclonedds/cyclonedds_qos.hpp"
#include "dds/cyclonedds/cyclonedds_topic_endpoint.hpp"
#include "dds/cyclonedds/cyclonedds_writer_listener.hpp"
#include "dds/cyclonedds/types/wire_sample.hpp"
#include "dds/messages/traits.hpp"

namespace vtt::dds::cyclonedds {

// The destructor is virtual through WriterPort<T>, a dependent base clang-tidy cannot see into.
template <class T>
// NOLINTNEXTLINE(cppcoreguidelines-virtual-class-destructor)
class CycloneDdsWriter final : public detail::WriterPort<T> {
  using Support = TypeSupport<T>;

 public:
  CycloneDdsWriter(std::shared_ptr<CycloneDdsParticipant> participant,
                   const detail::EndpointSpec& spec, WriterEvents events)
      : participant_(std::move(participant)),
        edge_(std::move(events)),
        listener_(edge_),
        endpoint_(CycloneDdsTopicEndpoint::Kind::kWriter, participant_->handle(),
                  Support::descriptor(), msg::MessageTraits<T>::kDdsName, spec,
                  listener_.make().get()) {}
  ~CycloneDdsWriter() override {
    listener_.close();
    edge_.close();
  }  // then endpoint_ deletes the writer and the topic
  CycloneDdsWriter(const CycloneDdsWriter&) = delete;
  CycloneDdsWriter& operator=(const CycloneDdsWriter&) = delete;

  void write(const T& sample) override {
    const WireSample<T> wire(sample);
    check(dds_write(endpoint_.entity(), &wire.get()), "write on '" + endpoint_.topic_name() + "'");
  }
  void assert_liveliness() override {
    check(dds_assert_liveliness(endpoint_.entity()),
          "assert_liveliness on '" + endpoint_.topic_name() + "'");
  }
  std::int32_t matched_count() const override {
    dds_publication_matched_status_t status{};
    check(dds_get_publication_matched_status(endpoint_.entity(), &status), "matched status");
    return static_cast<std::int32_t>(status.current_count);
  }
  Guid guid() const override { return entity_guid(endpoint_.entity()); }

 private:
  std::shared_ptr<CycloneDdsParticipant> participant_;
  detail::WriterEdge edge_;
  CycloneDdsWriterListener listener_;
  CycloneDdsTopicEndpoint endpoint_;  // last: deleted first, before the listener it calls
};

}  // namespace vtt::dds::cyclonedds
