#pragma once
/// The DDS graph as any participant discovers it (builtin DCPSParticipant, DCPSPublication and
/// DCPSSubscription topics), read through a Cyclone participant of its own (cyclonedds_graph.cpp):
/// it sees every vendor's participants on the domain, as ROS 2's rmw layers do.
#include <memory>
#include <string>
#include <vector>

#include "dds/transport/guid.hpp"
#include "dds/transport/participant_options.hpp"
#include "dds/transport/qos_profile.hpp"

namespace vtt::dds {

struct DiscoveredParticipant {
  Guid guid{};
  std::string name;       ///< participant (entity) name, if it sent one
  std::string user_data;  ///< "enclave=/;" for ROS 2 participants
};

struct DiscoveredEndpoint {
  Guid guid{};
  Guid participant{};
  bool is_writer = false;
  std::string dds_topic;  ///< "rt/vtt/tube"
  std::string dds_type;   ///< "vtt_msgs::msg::dds_::Tube_"
  /// Offered (writer) or requested (reader) QoS. History is not discovered: history_depth is
  /// whatever the remote vendor reports, so do not rely on it.
  QosProfile qos;
  std::string user_data;  ///< "typehash=RIHS01_...;" for ROS 2 (Iron+) endpoints
};

struct GraphSnapshot {
  std::vector<DiscoveredParticipant> participants;
  std::vector<DiscoveredEndpoint> endpoints;
};

class DdsGraph {
 public:
  /// Joins `options.domain_id` with a Cyclone participant; `options.config_file` is used with
  /// "{vendor}" = "cyclonedds" (so one setting serves a process on either vendor). Participants
  /// in `ignore` (and this one) are left out of snapshots. Throws std::runtime_error when Cyclone
  /// refuses the domain or its configuration.
  explicit DdsGraph(const ParticipantOptions& options);
  ~DdsGraph();
  DdsGraph(const DdsGraph&) = delete;
  DdsGraph& operator=(const DdsGraph&) = delete;

  /// Leaves the participant with this GUID (e.g. the tool's own transport participant) out.
  void ignore(const Guid& participant);
  /// The alive participants and endpoints discovered so far.
  GraphSnapshot snapshot() const;
  Guid guid() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtt::dds
