#pragma once
/// Forwards Cyclone writer statuses to the vendor-neutral WriterEdge.
#include "dds/cyclonedds/cyclonedds_listener.hpp"
#include "dds/transport/listener_gate.hpp"
#include "dds/transport/writer_edge.hpp"

namespace vtt::dds::cyclonedds {

class CycloneDdsWriterListener {
 public:
  explicit CycloneDdsWriterListener(detail::WriterEdge& edge) : edge_(edge) {}
  /// A Cyclone listener whose callbacks reach this object; it must outlive the entity.
  ListenerHandle make();
  /// After close(), no callback is running and later ones do nothing.
  void close() noexcept { gate_.close(); }

 private:
  static void on_matched(dds_entity_t writer, dds_publication_matched_status_t s, void* arg);
  static void on_deadline(dds_entity_t writer, dds_offered_deadline_missed_status_t s, void* arg);
  static void on_incompatible(dds_entity_t writer, dds_offered_incompatible_qos_status_t s,
                              void* arg);
  static void on_liveliness_lost(dds_entity_t writer, dds_liveliness_lost_status_t s, void* arg);

  detail::WriterEdge& edge_;
  detail::ListenerGate gate_;
};

}  // namespace vtt::dds::cyclonedds
