#pragma once
/// Cyclone DDS implementation of ReaderPort: takes loaned samples in the listener, converts
/// them with TypeSupport<T> and hands them to the ReaderEdge (validation, counting, delivery).
#include <dds/dds.h>

#include <array>
#include <memory>

#include "dds/cyclonedds/cyclonedds_participant.hpp"
#include "dds/cyclonedds/cyclonedds_qos.hpp"
#include "dds/cyclonedds/cyclonedds_reader_listener.hpp"
#include "dds/cyclonedds/cyclonedds_topic_endpoint.hpp"
#include "dds/cyclonedds/types/wire_sample.hpp"
#include "dds/messages/traits.hpp"

namespace vtt::dds::cyclonedds {

template <class T>
class CycloneDdsReader final : public detail::ReaderPort {
  using Support = TypeSupport<T>;

 public:
  CycloneDdsReader(std::shared_ptr<CycloneDdsParticipant> participant,
                   const detail::EndpointSpec& spec, detail::SampleCallback<T> on_sample,
                   ReaderEvents events)
      : participant_(std::move(participant)),
        on_sample_(std::move(on_sample)),
        edge_(std::move(events)),
        listener_(edge_, [this](dds_entity_t reader) { drain(reader); }),
        endpoint_(CycloneDdsTopicEndpoint::Kind::kReader, participant_->handle(),
                  Support::descriptor(), msg::MessageTraits<T>::kDdsName, spec,
                  listener_.make().get()) {}
  ~CycloneDdsReader() override {
    listener_.close();
    edge_.close();
  }  // then endpoint_ deletes the reader and the topic
  CycloneDdsReader(const CycloneDdsReader&) = delete;
  CycloneDdsReader& operator=(const CycloneDdsReader&) = delete;

  std::int32_t matched_count() const override {
    dds_subscription_matched_status_t status{};
    check(dds_get_subscription_matched_status(endpoint_.entity(), &status), "matched status");
    return static_cast<std::int32_t>(status.current_count);
  }
  Guid guid() const override { return entity_guid(endpoint_.entity()); }
  std::uint64_t accepted_count() const override { return edge_.accepted_count(); }
  std::uint64_t rejected_count() const override { return edge_.rejected_count(); }

 private:
  static constexpr std::size_t kBatch = 16;

  // Takes everything available as loans; called on Cyclone's listener thread.
  void drain(dds_entity_t reader) {
    for (;;) {
      std::array<void*, kBatch> samples{};  // samples[0] == nullptr: Cyclone lends the buffers
      std::array<dds_sample_info_t, kBatch> infos{};
      const dds_return_t n = dds_take(reader, samples.data(), infos.data(), kBatch, kBatch);
      check(n, "take on '" + endpoint_.topic_name() + "'");
      if (n == 0) return;
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        if (!infos[i].valid_data) continue;  // dispose/unregister notifications carry no sample
        const auto& wire = *static_cast<const typename Support::Wire*>(samples[i]);
        edge_.receive<T>([&](T& out) { Support::from_wire(wire, out); }, on_sample_,
                         SampleInfo{infos[i].source_timestamp});
      }
      dds_return_loan(reader, samples.data(), n);  // receive() is noexcept: always reached
    }
  }

  std::shared_ptr<CycloneDdsParticipant> participant_;
  detail::SampleCallback<T> on_sample_;
  detail::ReaderEdge edge_;
  CycloneDdsReaderListener listener_;
  CycloneDdsTopicEndpoint endpoint_;  // last: deleted first, before the listener it calls
};

}  // namespace vtt::dds::cyclonedds
