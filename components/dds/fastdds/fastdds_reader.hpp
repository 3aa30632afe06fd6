#pragma once
/// Fast DDS implementation of ReaderPort: takes samples in the listener, converts them with
/// TypeSupport<T> and hands them to the ReaderEdge (validation, counting, delivery).
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <memory>
#include <stdexcept>

#include "dds/fastdds/fastdds_participant.hpp"
#include "dds/fastdds/fastdds_qos.hpp"
#include "dds/fastdds/fastdds_reader_listener.hpp"
#include "dds/fastdds/types/wire.hpp"
#include "dds/messages/traits.hpp"
#include "dds/transport/type_name_check.hpp"

namespace vtt::dds::fastdds {

template <class T>
class FastDdsReader final : public detail::ReaderPort {
  using Support = TypeSupport<T>;

 public:
  FastDdsReader(std::shared_ptr<FastDdsParticipant> participant, const detail::EndpointSpec& spec,
                detail::SampleCallback<T> on_sample, ReaderEvents events)
      : participant_(std::move(participant)),
        on_sample_(std::move(on_sample)),
        edge_(std::move(events)),
        listener_(edge_, [this](eprosima::fastdds::dds::DataReader& r) { drain(r); }) {
    const eprosima::fastdds::dds::TypeSupport type(new typename Support::PubSubType());
    detail::require_type_name("fastdds", type.get_type_name(), msg::MessageTraits<T>::kDdsName);
    topic_ = participant_->acquire_topic(spec.dds_topic, type);
    auto qos = participant_->subscriber()->get_default_datareader_qos();
    apply(spec.qos, qos);
    if (!spec.user_data.empty()) {  // ROS 2's "typehash=...;"
      qos.user_data().setValue(std::vector<eprosima::fastrtps::rtps::octet>(spec.user_data.begin(),
                                                                            spec.user_data.end()));
    }
    reader_ = participant_->subscriber()->create_datareader(
        topic_, qos, &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (reader_ == nullptr) {
      participant_->release_topic(topic_);
      throw std::runtime_error("fastdds: cannot create a reader on '" + spec.dds_topic +
                               "' (inconsistent QoS?)");
    }
  }
  ~FastDdsReader() override {
    listener_.close();
    edge_.close();
    participant_->subscriber()->delete_datareader(reader_);
    participant_->release_topic(topic_);
  }
  FastDdsReader(const FastDdsReader&) = delete;
  FastDdsReader& operator=(const FastDdsReader&) = delete;

  std::int32_t matched_count() const override {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }
  Guid guid() const override { return to_guid(reader_->guid()); }
  std::uint64_t accepted_count() const override { return edge_.accepted_count(); }
  std::uint64_t rejected_count() const override { return edge_.rejected_count(); }

 private:
  // Takes everything available; called on Fast DDS's listener thread.
  void drain(eprosima::fastdds::dds::DataReader& reader) {
    typename Support::Wire wire;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader.take_next_sample(&wire, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;  // dispose/unregister notifications carry no sample
      const SampleInfo sample_info{info.source_timestamp.to_ns()};
      edge_.receive<T>([&](T& out) { Support::from_wire(wire, out); }, on_sample_, sample_info);
    }
  }

  std::shared_ptr<FastDdsParticipant> participant_;
  detail::SampleCallback<T> on_sample_;
  detail::ReaderEdge edge_;
  FastDdsReaderListener listener_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;        // shared, released in the destructor
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;  // owned by the subscriber
};

}  // namespace vtt::dds::fastdds
