#pragma once
/// Fast DDS implementation of WriterPort<T>: converts with TypeSupport<T> and writes.
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <memory>
#include <stdexcept>

#include "dds/fastdds/fastdds_participant.hpp"
#include "dds/fastdds/fastdds_qos.hpp"
#include "dds/fastdds/fastdds_writer_listener.hpp"
#include "dds/fastdds/types/wire.hpp"
#include "dds/messages/traits.hpp"
#include "dds/transport/type_name_check.hpp"

namespace vtt::dds::fastdds {

// The destructor is virtual through WriterPort<T>, a dependent base clang-tidy cannot see into.
template <class T>
// NOLINTNEXTLINE(cppcoreguidelines-virtual-class-destructor)
class FastDdsWriter final : public detail::WriterPort<T> {
  using Support = TypeSupport<T>;

 public:
  FastDdsWriter(std::shared_ptr<FastDdsParticipant> participant, const detail::EndpointSpec& spec,
                WriterEvents events)
      : participant_(std::move(participant)), edge_(std::move(events)), listener_(edge_) {
    const eprosima::fastdds::dds::TypeSupport type(new typename Support::PubSubType());
    detail::require_type_name("fastdds", type.get_type_name(), msg::MessageTraits<T>::kDdsName);
    topic_ = participant_->acquire_topic(spec.dds_topic, type);
    auto qos = participant_->publisher()->get_default_datawriter_qos();
    apply(spec.qos, qos);
    if (!spec.user_data.empty()) {  // ROS 2's "typehash=...;"
      qos.user_data().setValue(std::vector<eprosima::fastrtps::rtps::octet>(spec.user_data.begin(),
                                                                            spec.user_data.end()));
    }
    writer_ = participant_->publisher()->create_datawriter(
        topic_, qos, &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (writer_ == nullptr) {
      participant_->release_topic(topic_);
      throw std::runtime_error("fastdds: cannot create a writer on '" + spec.dds_topic +
                               "' (inconsistent QoS?)");
    }
  }
  ~FastDdsWriter() override {
    listener_.close();
    edge_.close();
    participant_->publisher()->delete_datawriter(writer_);
    participant_->release_topic(topic_);
  }
  FastDdsWriter(const FastDdsWriter&) = delete;
  FastDdsWriter& operator=(const FastDdsWriter&) = delete;

  void write(const T& sample) override {
    typename Support::Wire wire;
    Support::to_wire(sample, wire);
    if (!writer_->write(&wire)) {
      throw std::runtime_error("fastdds: write refused on '" + topic_->get_name() + "'");
    }
  }
  void assert_liveliness() override {
    if (writer_->assert_liveliness() != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("fastdds: assert_liveliness failed on '" + topic_->get_name() + "'");
    }
  }
  std::int32_t matched_count() const override {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  Guid guid() const override { return to_guid(writer_->guid()); }

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
  detail::WriterEdge edge_;
  FastDdsWriterListener listener_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;        // shared, released in the destructor
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;  // owned by the publisher
};

}  // namespace vtt::dds::fastdds
