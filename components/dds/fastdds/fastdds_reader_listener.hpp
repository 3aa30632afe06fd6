#pragma once
/// Forwards Fast DDS DataReader statuses to the vendor-neutral ReaderEdge; data is drained by
/// the typed reader's function (it knows the wire type).
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>

#include "dds/transport/listener_gate.hpp"
#include "dds/transport/reader_edge.hpp"

namespace vtt::dds::fastdds {

class FastDdsReaderListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Drain = std::function<void(eprosima::fastdds::dds::DataReader&)>;
  FastDdsReaderListener(detail::ReaderEdge& edge, Drain drain)
      : edge_(edge), drain_(std::move(drain)) {}
  /// After close(), no callback is running and later ones do nothing.
  void close() noexcept { gate_.close(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastrtps::RequestedDeadlineMissedStatus& s) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastrtps::LivelinessChangedStatus& s) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader* reader,
                      const eprosima::fastdds::dds::SampleLostStatus& s) override;

 private:
  detail::ReaderEdge& edge_;
  Drain drain_;
  detail::ListenerGate gate_;
};

}  // namespace vtt::dds::fastdds
