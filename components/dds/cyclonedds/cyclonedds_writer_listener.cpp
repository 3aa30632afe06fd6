#include "dds/cyclonedds/cyclonedds_writer_listener.hpp"

#include "dds/cyclonedds/cyclonedds_qos.hpp"

namespace vtt::dds::cyclonedds {

ListenerHandle CycloneDdsWriterListener::make() {
  ListenerHandle listener(dds_create_listener(this));
  dds_lset_publication_matched(listener.get(), &on_matched);
  dds_lset_offered_deadline_missed(listener.get(), &on_deadline);
  dds_lset_offered_incompatible_qos(listener.get(), &on_incompatible);
  dds_lset_liveliness_lost(listener.get(), &on_liveliness_lost);
  return listener;
}

void CycloneDdsWriterListener::on_matched(dds_entity_t /*writer*/,
                                          dds_publication_matched_status_t s, void* arg) {
  auto& self = *static_cast<CycloneDdsWriterListener*>(arg);
  self.gate_.pass([&] {
    self.edge_.event(&WriterEvents::matched,
                     MatchedStatus{static_cast<std::int32_t>(s.current_count),
                                   static_cast<std::int32_t>(s.total_count)});
  });
}

void CycloneDdsWriterListener::on_deadline(dds_entity_t /*writer*/,
                                           dds_offered_deadline_missed_status_t s, void* arg) {
  auto& self = *static_cast<CycloneDdsWriterListener*>(arg);
  self.gate_.pass([&] {
    self.edge_.event(&WriterEvents::deadline_missed,
                     CountStatus{static_cast<std::int32_t>(s.total_count)});
  });
}

void CycloneDdsWriterListener::on_incompatible(dds_entity_t /*writer*/,
                                               dds_offered_incompatible_qos_status_t s, void* arg) {
  auto& self = *static_cast<CycloneDdsWriterListener*>(arg);
  self.gate_.pass([&] {
    self.edge_.event(
        &WriterEvents::incompatible_qos,
        IncompatibleQosStatus{policy_name(static_cast<dds_qos_policy_id_t>(s.last_policy_id)),
                              static_cast<std::int32_t>(s.total_count)});
  });
}

void CycloneDdsWriterListener::on_liveliness_lost(dds_entity_t /*writer*/,
                                                  dds_liveliness_lost_status_t s, void* arg) {
  auto& self = *static_cast<CycloneDdsWriterListener*>(arg);
  self.gate_.pass([&] {
    self.edge_.event(&WriterEvents::liveliness_lost,
                     CountStatus{static_cast<std::int32_t>(s.total_count)});
  });
}

}  // namespace vtt::dds::cyclonedds
