#pragma once
/// Cyclone applies a configuration per domain and per process: a domain created with
/// dds_create_domain(id, config) is shared by every participant of the process on that id.
/// This registry creates it on first use, checks later users ask for the same configuration,
/// and deletes it with its last user.
///
/// Memory of a domain: each Cyclone receive thread stores datagrams in a buffer of
/// Sizing/ReceiveBufferSize whose pages become resident only when first written, and retained
/// builtin liveliness datagrams fill it slowly until Cyclone replaces it. So the RSS grows while
/// the buffer is paged in, then stays flat: bounded, not a leak (README.md beside this file says
/// how, BENCHMARKS.md gives the figures). The backend's own per-sample allocations:
/// tests/unit/dds/transport/cyclonedds_heap_test.cpp.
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
