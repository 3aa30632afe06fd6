#pragma once
/// Forwards Fast DDS DataWriter statuses to the vendor-neutral WriterEdge.
#include <fastdds/dds/publisher/DataWriterListener.hpp>

#include "dds/transport/listener_gate.hpp"
#include "dds/transport/writer_edge.hpp"

namespace vtt::dds::fastdds {

class FastDdsWriterListener final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  explicit FastDdsWriterListener(detail::WriterEdge& edge) : edge_(edge) {}
  /// After close(), no callback is running and later ones do nothing.
  void close() noexcept { gate_.close(); }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter* writer,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override;
  void on_offered_incompatible_qos(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter* writer,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override;

 private:
  detail::WriterEdge& edge_;
  detail::ListenerGate gate_;
};

}  // namespace vtt::dds::fastdds
