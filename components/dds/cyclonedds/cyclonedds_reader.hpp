#pragma once
/// Cyclone DDS implementation of ReaderPort: takes loaned samples in the listener, converts
/// them with TypeSupport<T> and hands them to the ReaderEdge (validation, counting, delivery).
#include <dds/dds.h>

#include <array>
#include <memory>
#include <string>

#include "dds/cyclonedds/cyclonedds_participant.hpp"
#include "dds/cyclonedds/cyclonedds_qos.hpp"
#include "dds/cyclonedds/cyclonedds_reader_listener.hpp"
#include "dds/cyclonedds/types/wire_sample.hpp"
#include "dds/messages/traits.hpp"
#include "dds/transport/type_name_check.hpp"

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
        topic_name_(spec.dds_topic) {
    detail::require_type_name("cyclonedds", Support::descriptor()->m_typename,
                              msg::MessageTraits<T>::kDdsName);
    topic_ = dds_create_topic(participant_->handle(), Support::descriptor(), topic_name_.c_str(),
                              nullptr, nullptr);
    check(topic_, "cannot create topic '" + topic_name_ + "'");
    const QosHandle qos = make_qos(spec.qos);
    if (!spec.user_data.empty()) {  // ROS 2's "typehash=...;"
      dds_qset_userdata(qos.get(), spec.user_data.data(), spec.user_data.size());
    }
    const ListenerHandle listener = listener_.make();
    reader_ = dds_create_reader(participant_->handle(), topic_, qos.get(), listener.get());
    if (reader_ < 0) {
      dds_delete(topic_);
      check(reader_, "cannot create a reader on '" + topic_name_ + "'");
    }
  }
  ~CycloneDdsReader() override {
    listener_.close();
    edge_.close();
    dds_delete(reader_);
    dds_delete(topic_);
  }
  CycloneDdsReader(const CycloneDdsReader&) = delete;
  CycloneDdsReader& operator=(const CycloneDdsReader&) = delete;

  std::int32_t matched_count() const override {
    dds_subscription_matched_status_t status{};
    check(dds_get_subscription_matched_status(reader_, &status), "matched status");
    return static_cast<std::int32_t>(status.current_count);
  }
  Guid guid() const override { return entity_guid(reader_); }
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
      check(n, "take on '" + topic_name_ + "'");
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
  std::string topic_name_;
  dds_entity_t topic_ = 0;
  dds_entity_t reader_ = 0;
};

}  // namespace vtt::dds::cyclonedds
