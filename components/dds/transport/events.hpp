#pragma once
/// Endpoint events as plain callbacks (DDS communication statuses, plus vtt's edge validation).
///
/// Threading: callbacks run on a DDS vendor thread, never on the thread that created the
/// endpoint. Callbacks of one endpoint (samples and events) never run concurrently with each
/// other; callbacks of different endpoints may. A callback must not destroy its own endpoint.
/// An exception thrown by a callback is caught at the vendor boundary and reported through
/// `error` (or, if that throws too, printed to stderr); it never reaches the vendor's thread.
#include <cstdint>
#include <functional>
#include <string>

namespace vtt::dds {

/// publication/subscription matched: how many remote endpoints are matched now.
struct MatchedStatus {
  std::int32_t current_count = 0;
  std::int32_t total_count = 0;  ///< matches ever made (never decreases)
};

/// offered/requested deadline missed, liveliness lost, sample lost: a running total.
struct CountStatus {
  std::int32_t total_count = 0;
};

/// offered/requested incompatible QoS: the last policy that prevented a match.
struct IncompatibleQosStatus {
  std::string policy;  ///< "RELIABILITY", "DURABILITY", "DEADLINE", "LIVELINESS", ...
  std::int32_t total_count = 0;
};

/// liveliness changed (reader): how many matched writers are alive / not alive now.
struct LivelinessChangedStatus {
  std::int32_t alive_count = 0;
  std::int32_t not_alive_count = 0;
};

/// A received sample that failed vtt::msg::validate(): it was dropped, never delivered.
struct RejectedSample {
  std::string reason;  ///< names the field and the offending value
  std::uint64_t total_count = 0;
};

/// What a reader's sample callback gets besides the sample.
struct SampleInfo {
  std::int64_t source_timestamp_ns = 0;  ///< writer's clock (ns since the Unix epoch)
};

struct WriterEvents {
  std::function<void(const MatchedStatus&)> matched;
  std::function<void(const CountStatus&)> deadline_missed;  ///< offered deadline missed
  std::function<void(const IncompatibleQosStatus&)> incompatible_qos;
  std::function<void(const CountStatus&)> liveliness_lost;
  std::function<void(const std::string&)> error;  ///< a callback threw; the text of what()
};

struct ReaderEvents {
  std::function<void(const MatchedStatus&)> matched;
  std::function<void(const CountStatus&)> deadline_missed;  ///< requested deadline missed
  std::function<void(const IncompatibleQosStatus&)> incompatible_qos;
  std::function<void(const LivelinessChangedStatus&)> liveliness_changed;
  std::function<void(const CountStatus&)> sample_lost;
  std::function<void(const RejectedSample&)> rejected;
  std::function<void(const std::string&)> error;  ///< a callback threw or a take failed
};

}  // namespace vtt::dds
