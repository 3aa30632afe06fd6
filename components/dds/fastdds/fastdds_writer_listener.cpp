#include "dds/fastdds/fastdds_writer_listener.hpp"

#include "dds/fastdds/fastdds_qos.hpp"

namespace vtt::dds::fastdds {

namespace fdds = eprosima::fastdds::dds;

void FastDdsWriterListener::on_publication_matched(fdds::DataWriter* /*writer*/,
                                                   const fdds::PublicationMatchedStatus& s) {
  gate_.pass([&] {
    edge_.event(&WriterEvents::matched, MatchedStatus{s.current_count, s.total_count});
  });
}

void FastDdsWriterListener::on_offered_deadline_missed(fdds::DataWriter* /*writer*/,
                                                       const fdds::OfferedDeadlineMissedStatus& s) {
  gate_.pass([&] {
    edge_.event(&WriterEvents::deadline_missed,
                CountStatus{static_cast<std::int32_t>(s.total_count)});
  });
}

void FastDdsWriterListener::on_offered_incompatible_qos(
    fdds::DataWriter* /*writer*/, const fdds::OfferedIncompatibleQosStatus& s) {
  gate_.pass([&] {
    edge_.event(&WriterEvents::incompatible_qos,
                IncompatibleQosStatus{policy_name(s.last_policy_id),
                                      static_cast<std::int32_t>(s.total_count)});
  });
}

void FastDdsWriterListener::on_liveliness_lost(fdds::DataWriter* /*writer*/,
                                               const fdds::LivelinessLostStatus& s) {
  gate_.pass([&] {
    edge_.event(&WriterEvents::liveliness_lost,
                CountStatus{static_cast<std::int32_t>(s.total_count)});
  });
}

}  // namespace vtt::dds::fastdds
