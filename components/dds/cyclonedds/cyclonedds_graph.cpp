// Cyclone's builtin-topic readers keep one sample per discovered entity; a read (not take) of
// all samples with instance state ALIVE is the current graph.
#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "dds/cyclonedds/cyclonedds_domain.hpp"
#include "dds/cyclonedds/cyclonedds_qos.hpp"
#include "dds/transport/dds_graph.hpp"

namespace vtt::dds {
namespace {

constexpr int kMaxSamples = 8192;

OptionalDuration duration(dds_duration_t d) {
  if (d == DDS_INFINITY || d < 0) {
    return std::nullopt;
  }
  return std::chrono::nanoseconds(d);
}

QosProfile profile(const dds_qos_t* qos) {
  QosProfile q;
  dds_reliability_kind_t reliability = DDS_RELIABILITY_BEST_EFFORT;
  dds_duration_t blocking = 0;
  if (dds_qget_reliability(qos, &reliability, &blocking)) {
    q.reliability =
        reliability == DDS_RELIABILITY_RELIABLE ? Reliability::kReliable : Reliability::kBestEffort;
  }
  dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
  if (dds_qget_durability(qos, &durability)) {
    q.durability =
        durability == DDS_DURABILITY_VOLATILE ? Durability::kVolatile : Durability::kTransientLocal;
  }
  dds_history_kind_t history = DDS_HISTORY_KEEP_LAST;
  int32_t depth = 1;
  if (dds_qget_history(qos, &history, &depth)) {
    q.history = history == DDS_HISTORY_KEEP_ALL ? HistoryKind::kKeepAll : HistoryKind::kKeepLast;
    q.history_depth = std::max(depth, 1);
  }
  dds_duration_t d = DDS_INFINITY;
  q.deadline = dds_qget_deadline(qos, &d) ? duration(d) : std::nullopt;
  d = DDS_INFINITY;
  q.lifespan = dds_qget_lifespan(qos, &d) ? duration(d) : std::nullopt;
  dds_liveliness_kind_t liveliness = DDS_LIVELINESS_AUTOMATIC;
  d = DDS_INFINITY;
  if (dds_qget_liveliness(qos, &liveliness, &d)) {
    q.liveliness = liveliness == DDS_LIVELINESS_MANUAL_BY_TOPIC ? Liveliness::kManualByTopic
                                                                : Liveliness::kAutomatic;
    q.liveliness_lease = duration(d);
  }
  return q;
}

std::string user_data(const dds_qos_t* qos) {
  void* value = nullptr;
  size_t size = 0;
  if (qos == nullptr || !dds_qget_userdata(qos, &value, &size) || value == nullptr) {
    return {};
  }
  std::string out(static_cast<const char*>(value), size);
  dds_free(value);
  return out;
}

// Calls `each` with every valid, alive sample of a builtin reader.
template <class Sample, class Each>
void read_alive(dds_entity_t reader, Each each) {
  std::vector<void*> samples(kMaxSamples, nullptr);  // null: Cyclone lends its own buffers
  std::vector<dds_sample_info_t> infos(kMaxSamples);
  const int32_t n = dds_read(reader, samples.data(), infos.data(), kMaxSamples, kMaxSamples);
  cyclonedds::check(n, "reading the builtin topics failed");
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
    if (infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE) {
      each(*static_cast<const Sample*>(samples[i]));
    }
  }
  dds_return_loan(reader, samples.data(), n);
}

}  // namespace

struct DdsGraph::Impl {
  explicit Impl(const ParticipantOptions& options)
      : domain(options.domain_id, cyclone_config(options)) {
    participant = dds_create_participant(domain.id(), nullptr, nullptr);
    cyclonedds::check(participant, "cannot create a graph participant on domain " +
                                       std::to_string(options.domain_id));
    participants =
        dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
    publications =
        dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
    subscriptions =
        dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
    if (participants < 0 || publications < 0 || subscriptions < 0) {
      dds_delete(participant);
      throw std::runtime_error("cyclonedds: cannot read the builtin discovery topics");
    }
    self = cyclonedds::entity_guid(participant);
    ignored.push_back(self);
  }
  ~Impl() { dds_delete(participant); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  static std::string cyclone_config(ParticipantOptions options) {
    options.vendor = Vendor::kCycloneDds;
    return resolved_config_file(options);
  }
  bool is_ignored(const Guid& g) const {
    return std::find(ignored.begin(), ignored.end(), g) != ignored.end();
  }

  cyclonedds::CycloneDdsDomain domain;
  dds_entity_t participant = 0;
  dds_entity_t participants = 0;
  dds_entity_t publications = 0;
  dds_entity_t subscriptions = 0;
  Guid self{};
  mutable std::mutex mutex;
  std::vector<Guid> ignored;
};

DdsGraph::DdsGraph(const ParticipantOptions& options) : impl_(std::make_unique<Impl>(options)) {}

DdsGraph::~DdsGraph() = default;

void DdsGraph::ignore(const Guid& participant) {
  const std::lock_guard lock(impl_->mutex);
  impl_->ignored.push_back(participant);
}

Guid DdsGraph::guid() const { return impl_->self; }

GraphSnapshot DdsGraph::snapshot() const {
  const std::lock_guard lock(impl_->mutex);
  GraphSnapshot out;
  read_alive<dds_builtintopic_participant_t>(
      impl_->participants, [&](const dds_builtintopic_participant_t& p) {
        const Guid guid = cyclonedds::to_guid(p.key);
        if (impl_->is_ignored(guid)) {
          return;
        }
        DiscoveredParticipant d{guid, {}, user_data(p.qos)};
        char* name = nullptr;
        if (p.qos != nullptr && dds_qget_entity_name(p.qos, &name) && name != nullptr) {
          d.name = name;
          dds_free(name);
        }
        out.participants.push_back(std::move(d));
      });
  for (const bool writers : {true, false}) {
    read_alive<dds_builtintopic_endpoint_t>(
        writers ? impl_->publications : impl_->subscriptions,
        [&](const dds_builtintopic_endpoint_t& e) {
          const Guid participant = cyclonedds::to_guid(e.participant_key);
          if (impl_->is_ignored(participant)) {
            return;
          }
          out.endpoints.push_back({cyclonedds::to_guid(e.key), participant, writers,
                                   e.topic_name != nullptr ? e.topic_name : "",
                                   e.type_name != nullptr ? e.type_name : "", profile(e.qos),
                                   user_data(e.qos)});
        });
  }
  return out;
}

}  // namespace vtt::dds
