#pragma once
/// One probed topic: a typed writer or reader plus the counters that decide when the probe is
/// done. TypeProbe is the type-erased interface the main loop drives.
#include <atomic>
#include <memory>
#include <string>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profile.hpp"
#include "tools/dds_probe/probe_log.hpp"
#include "tools/dds_probe/probe_options.hpp"

namespace vtt::probe {

class TypeProbe {
 public:
  virtual ~TypeProbe() = default;
  /// Writer: writes sample `index` (spoiled if the options say so). Throws on vendor refusal.
  virtual void write(int index) = 0;
  virtual std::int32_t matched_count() const = 0;
  /// Whether every expectation of the options is met for this topic.
  bool satisfied() const;
  bool ever_matched() const { return ever_matched_.load(); }
  const std::string& type() const { return type_; }
  bool failed() const { return mismatches_.load() > 0; }
  void print_summary() const;

 protected:
  TypeProbe(std::string type, const ProbeOptions& options, ProbeLog& log)
      : type_(std::move(type)), options_(options), log_(log) {}

  dds::WriterEvents writer_events();
  dds::ReaderEvents reader_events();
  /// Prints "<what> <type> <details>".
  void log(const std::string& what, const std::string& details) {
    log_.line(what + " " + type_ + " " + details);
  }

  std::string type_;
  const ProbeOptions& options_;
  ProbeLog& log_;
  std::atomic<bool> ever_matched_{false};
  std::atomic<int> accepted_{0};
  std::atomic<int> rejected_{0};
  std::atomic<int> mismatches_{0};
  std::atomic<int> misses_after_complete_{0};
  std::atomic<int> incompatible_{0};
  std::atomic<int> not_alive_{0};
};

/// Creates the writer or reader probe for `type` (a name from all_probe_types()).
/// Throws std::invalid_argument for an unknown type.
std::unique_ptr<TypeProbe> make_type_probe(const std::string& type, dds::Participant& participant,
                                           const dds::QosProfile& qos, const ProbeOptions& options,
                                           ProbeLog& log);

}  // namespace vtt::probe
