#pragma once
/// Cyclone applies a configuration per domain and per process: a domain created with
/// dds_create_domain(id, config) is shared by every participant of the process on that id.
/// This registry creates it on first use, checks later users ask for the same configuration,
/// and deletes it with its last user.
///
/// Memory of a domain (measured for issue 7 with vtt_bench_latency, vtt_tracker on Cyclone): each
/// Cyclone receive thread (recv, recvUC) stores datagrams in a receive buffer of
/// Sizing/ReceiveBufferSize, a malloc'ed block whose pages become resident only when first
/// written. A datagram still referenced when the receive thread is done with it stays in the
/// buffer and the next one goes after it: here the builtin liveliness messages
/// (ParticipantMessageData, ~2.3/s with the 500 ms leases of the pose and command topics), which
/// the dq.builtins thread delivers. So RSS grows ~1 kB/s while the live heap stays flat, until
/// the buffer is full and Cyclone replaces it; glibc then reuses the freed one. With Cyclone's
/// 1 MiB that took ~15 min per buffer (RSS fell back to its 1-minute value at the first swap);
/// config/dds sets 192 KiB: +~170 kB, flat after ~3 min. Bounded, not a leak. The backend's own
/// per-sample allocations: tests/unit/dds/transport/cyclonedds_heap_test.cpp.
#include <dds/dds.h>

#include <string>

namespace vtt::dds::cyclonedds {

class CycloneDdsDomain {
 public:
  /// Uses (or creates) domain `id` with `config_file` (empty: Cyclone's own CYCLONEDDS_URI or
  /// defaults). Throws std::runtime_error when Cyclone refuses the configuration, or when the
  /// domain is already in use in this process with a different configuration.
  CycloneDdsDomain(int id, const std::string& config_file);
  ~CycloneDdsDomain();
  CycloneDdsDomain(const CycloneDdsDomain&) = delete;
  CycloneDdsDomain& operator=(const CycloneDdsDomain&) = delete;

  dds_domainid_t id() const { return static_cast<dds_domainid_t>(id_); }

 private:
  int id_;
};

}  // namespace vtt::dds::cyclonedds
