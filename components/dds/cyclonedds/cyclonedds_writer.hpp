#pragma once
/// Cyclone DDS implementation of WriterPort<T>: converts with TypeSupport<T> and writes.
#include <dds/dds.h>

#include <memory>
#include <string>

#include "dds/cyclonedds/cyclonedds_participant.hpp"
#include "dds/cyclonedds/cyclonedds_qos.hpp"
#include "dds/cyclonedds/cyclonedds_writer_listener.hpp"
#include "dds/cyclonedds/types/wire_sample.hpp"
#include "dds/messages/traits.hpp"
#include "dds/transport/type_name_check.hpp"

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
    writer_ = dds_create_writer(participant_->handle(), topic_, qos.get(), listener.get());
    if (writer_ < 0) {
      dds_delete(topic_);
      check(writer_, "cannot create a writer on '" + topic_name_ + "'");
    }
  }
  ~CycloneDdsWriter() override {
    listener_.close();
    edge_.close();
    dds_delete(writer_);
    dds_delete(topic_);
  }
  CycloneDdsWriter(const CycloneDdsWriter&) = delete;
  CycloneDdsWriter& operator=(const CycloneDdsWriter&) = delete;

  void write(const T& sample) override {
    const WireSample<T> wire(sample);
    check(dds_write(writer_, &wire.get()), "write on '" + topic_name_ + "'");
  }
  void assert_liveliness() override {
    check(dds_assert_liveliness(writer_), "assert_liveliness on '" + topic_name_ + "'");
  }
  std::int32_t matched_count() const override {
    dds_publication_matched_status_t status{};
    check(dds_get_publication_matched_status(writer_, &status), "matched status");
    return static_cast<std::int32_t>(status.current_count);
  }
  Guid guid() const override { return entity_guid(writer_); }

 private:
  std::shared_ptr<CycloneDdsParticipant> participant_;
  detail::WriterEdge edge_;
  CycloneDdsWriterListener listener_;
  std::string topic_name_;
  dds_entity_t topic_ = 0;
  dds_entity_t writer_ = 0;
};

}  // namespace vtt::dds::cyclonedds
