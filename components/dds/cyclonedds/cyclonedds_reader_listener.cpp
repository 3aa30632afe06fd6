#include "dds/cyclonedds/cyclonedds_reader_listener.hpp"

#include "dds/cyclonedds/cyclonedds_qos.hpp"

namespace vtt::dds::cyclonedds {

namespace {
std::int32_t count(std::uint32_t value) { return static_cast<std::int32_t>(value); }
}  // namespace

ListenerHandle CycloneDdsReaderListener::make() {
  ListenerHandle listener(dds_create_listener(this));
  dds_lset_data_available(listener.get(), &on_data);
  dds_lset_subscription_matched(listener.get(), &on_matched);
  dds_lset_requested_deadline_missed(listener.get(), &on_deadline);
  dds_lset_requested_incompatible_qos(listener.get(), &on_incompatible);
  dds_lset_liveliness_changed(listener.get(), &on_liveliness);
  dds_lset_sample_lost(listener.get(), &on_lost);
  return listener;
}

void CycloneDdsReaderListener::on_data(dds_entity_t reader, void* arg) {
  auto& self = *static_cast<CycloneDdsReaderListener*>(arg);
  self.gate_.pass([&] {
    try {
      self.drain_(reader);
    } catch (const std::exception& e) {
      self.edge_.error(std::string("cyclonedds take: ") + e.what());
    }
  });
}

void CycloneDdsReaderListener::on_matched(dds_entity_t /*reader*/,
                                          dds_subscription_matched_status_t s, void* arg) {
  auto& self = *static_cast<CycloneDdsReaderListener*>(arg);
  self.gate_.pass([&] {
    self.edge_.event(&ReaderEvents::matched,
                     MatchedStatus{count(s.current_count), count(s.total_count)});
  });
}

void CycloneDdsReaderListener::on_deadline(dds_entity_t /*reader*/,
                                           dds_requested_deadline_missed_status_t s, void* arg) {
  auto& self = *static_cast<CycloneDdsReaderListener*>(arg);
  self.gate_.pass(
      [&] { self.edge_.event(&ReaderEvents::deadline_missed, CountStatus{count(s.total_count)}); });
}

void CycloneDdsReaderListener::on_incompatible(dds_entity_t /*reader*/,
                                               dds_requested_incompatible_qos_status_t s,
                                               void* arg) {
  auto& self = *static_cast<CycloneDdsReaderListener*>(arg);
  self.gate_.pass([&] {
    self.edge_.event(
        &ReaderEvents::incompatible_qos,
        IncompatibleQosStatus{policy_name(static_cast<dds_qos_policy_id_t>(s.last_policy_id)),
                              count(s.total_count)});
  });
}

void CycloneDdsReaderListener::on_liveliness(dds_entity_t /*reader*/,
                                             dds_liveliness_changed_status_t s, void* arg) {
  auto& self = *static_cast<CycloneDdsReaderListener*>(arg);
  self.gate_.pass([&] {
    self.edge_.event(&ReaderEvents::liveliness_changed,
                     LivelinessChangedStatus{count(s.alive_count), count(s.not_alive_count)});
  });
}

void CycloneDdsReaderListener::on_lost(dds_entity_t /*reader*/, dds_sample_lost_status_t s,
                                       void* arg) {
  auto& self = *static_cast<CycloneDdsReaderListener*>(arg);
  self.gate_.pass(
      [&] { self.edge_.event(&ReaderEvents::sample_lost, CountStatus{count(s.total_count)}); });
}

}  // namespace vtt::dds::cyclonedds
