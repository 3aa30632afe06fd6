#pragma once
/// Forwards Cyclone reader statuses to the vendor-neutral ReaderEdge; data is drained by the
/// typed reader's function (it knows the wire type).
#include <functional>

#include "dds/cyclonedds/cyclonedds_listener.hpp"
#include "dds/transport/listener_gate.hpp"
#include "dds/transport/reader_edge.hpp"

namespace vtt::dds::cyclonedds {

class CycloneDdsReaderListener {
 public:
  using Drain = std::function<void(dds_entity_t reader)>;
  CycloneDdsReaderListener(detail::ReaderEdge& edge, Drain drain)
      : edge_(edge), drain_(std::move(drain)) {}
  /// A Cyclone listener whose callbacks reach this object; it must outlive the entity.
  ListenerHandle make();
  /// After close(), no callback is running and later ones do nothing.
  void close() noexcept { gate_.close(); }

 private:
  static void on_data(dds_entity_t reader, void* arg);
  static void on_matched(dds_entity_t reader, dds_subscription_matched_status_t s, void* arg);
  static void on_deadline(dds_entity_t reader, dds_requested_deadline_missed_status_t s, void* arg);
  static void on_incompatible(dds_entity_t reader, dds_requested_incompatible_qos_status_t s,
                              void* arg);
  static void on_liveliness(dds_entity_t reader, dds_liveliness_changed_status_t s, void* arg);
  static void on_lost(dds_entity_t reader, dds_sample_lost_status_t s, void* arg);

  detail::ReaderEdge& edge_;
  Drain drain_;
  detail::ListenerGate gate_;
};

}  // namespace vtt::dds::cyclonedds
