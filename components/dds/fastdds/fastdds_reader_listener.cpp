#include "dds/fastdds/fastdds_reader_listener.hpp"

#include "dds/fastdds/fastdds_qos.hpp"

namespace vtt::dds::fastdds {

namespace fdds = eprosima::fastdds::dds;

void FastDdsReaderListener::on_data_available(fdds::DataReader* reader) {
  gate_.pass([&] {
    try {
      drain_(*reader);
    } catch (const std::exception& e) {
      edge_.error(std::string("fastdds take: ") + e.what());
    }
  });
}

void FastDdsReaderListener::on_subscription_matched(fdds::DataReader* /*reader*/,
                                                    const fdds::SubscriptionMatchedStatus& s) {
  gate_.pass([&] {
    edge_.event(&ReaderEvents::matched, MatchedStatus{s.current_count, s.total_count});
  });
}

void FastDdsReaderListener::on_requested_deadline_missed(
    fdds::DataReader* /*reader*/, const eprosima::fastrtps::RequestedDeadlineMissedStatus& s) {
  gate_.pass([&] {
    edge_.event(&ReaderEvents::deadline_missed,
                CountStatus{static_cast<std::int32_t>(s.total_count)});
  });
}

void FastDdsReaderListener::on_liveliness_changed(
    fdds::DataReader* /*reader*/, const eprosima::fastrtps::LivelinessChangedStatus& s) {
  gate_.pass([&] {
    edge_.event(&ReaderEvents::liveliness_changed,
                LivelinessChangedStatus{s.alive_count, s.not_alive_count});
  });
}

void FastDdsReaderListener::on_requested_incompatible_qos(
    fdds::DataReader* /*reader*/, const fdds::RequestedIncompatibleQosStatus& s) {
  gate_.pass([&] {
    edge_.event(&ReaderEvents::incompatible_qos,
                IncompatibleQosStatus{policy_name(s.last_policy_id),
                                      static_cast<std::int32_t>(s.total_count)});
  });
}

void FastDdsReaderListener::on_sample_lost(fdds::DataReader* /*reader*/,
                                           const fdds::SampleLostStatus& s) {
  gate_.pass([&] {
    edge_.event(&ReaderEvents::sample_lost, CountStatus{static_cast<std::int32_t>(s.total_count)});
  });
}

}  // namespace vtt::dds::fastdds
