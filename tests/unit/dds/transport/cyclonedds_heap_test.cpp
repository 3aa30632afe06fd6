// The Cyclone DDS backend gives back everything it allocates per sample: over thousands of
// samples written (to_wire strings and sequences), taken as loans, converted (from_wire) and
// delivered in one process, the bytes malloc has handed out (mallinfo2().uordblks, all arenas)
// do not grow. A missing dds_return_loan or dds_sample_free (or any per-sample copy left behind)
// leaks at least one malloc chunk (>= 32 bytes) per sample, i.e. >= 128 kB over kSamples; the slack
// allows a few kB of Cyclone's own bookkeeping. The vtt_tracker's RSS growth on Cyclone in
// vtt_bench_latency is not a heap leak (its heap is flat, the growth is Cyclone's receive buffer
// paged in as builtin liveliness messages are kept in it, see cyclonedds_domain.hpp); this test
// pins the part that is ours, with the QoS profiles of config/qos/vtt.yaml the nodes use.
#include <gtest/gtest.h>
#include <malloc.h>

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profile.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "tools/dds_probe/probe_samples.hpp"

namespace vtt::dds {
namespace {

constexpr int kWarmupSamples = 500;  // lets Cyclone's caches (whc node freelist, loans) fill
constexpr int kSamples = 4000;
constexpr std::int64_t kSlackBytes = std::int64_t{32} * 1024;

std::int64_t live_heap_bytes() { return static_cast<std::int64_t>(mallinfo2().uordblks); }

ParticipantOptions isolated_options() {
  ParticipantOptions o;
  o.vendor = Vendor::kCycloneDds;
  o.domain_id = 211;  // dds_participant_test's Cyclone domain: same executable, tests run in turn
  o.node_name = "heap_test";
  o.config_file = VTT_SOURCE_DIR "/tests/unit/dds/transport/isolated.cyclonedds.xml";
  return o;
}

// A profile of the nodes' QoS file (pose and command best effort KEEP_LAST 1, status reliable).
QosProfile node_qos(const std::string& profile) {
  return load_qos_profiles(VTT_SOURCE_DIR "/config/qos/vtt.yaml").at(profile);
}

// Writes samples one at a time and waits for each to be delivered.
template <class T>
class RoundTrip {
 public:
  RoundTrip(Participant& p, const std::string& topic, const QosProfile& qos)
      : reader_(p.create_reader<T>(topic, qos,
                                   [this](const T&, const SampleInfo&) {
                                     const std::lock_guard<std::mutex> lock(mutex_);
                                     ++received_;
                                     changed_.notify_all();
                                   })),
        writer_(p.create_writer<T>(topic, qos)) {}

  /// Sends `n` samples; false if one was not delivered within 10 s.
  bool run(int n) {
    for (int i = 0; i < n; ++i) {
      const std::uint64_t expected = sent_ + 1;
      writer_.write(probe::make_sample<T>(static_cast<int>(sent_ % 7)));
      sent_ = expected;
      std::unique_lock<std::mutex> lock(mutex_);
      if (!changed_.wait_for(lock, std::chrono::seconds(10),
                             [&] { return received_ >= expected; })) {
        return false;
      }
    }
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t received_ = 0;
  std::uint64_t sent_ = 0;
  Reader<T> reader_;
  Writer<T> writer_;
};

template <class T>
void expect_flat_heap(const std::string& topic, const std::string& profile) {
  Participant p(isolated_options());
  RoundTrip<T> trip(p, topic, node_qos(profile));
  ASSERT_TRUE(trip.run(kWarmupSamples)) << "warm-up sample not delivered";
  const std::int64_t before = live_heap_bytes();
  ASSERT_TRUE(trip.run(kSamples)) << "sample not delivered";
  const std::int64_t growth = live_heap_bytes() - before;
  std::printf("%s: live heap %+lld bytes over %d samples\n", topic.c_str(),
              static_cast<long long>(growth), kSamples);
  EXPECT_LT(growth, kSlackBytes) << "live heap grew by " << growth << " bytes over " << kSamples
                                 << " samples on '" << topic << "'";
}

TEST(CycloneDdsHeap, CommandsLeaveNoAllocationBehind) {
  expect_flat_heap<msg::Command>("/vtt/heap_test/cmd", "command");
}

TEST(CycloneDdsHeap, PoseEnclosuresLeaveNoAllocationBehind) {
  expect_flat_heap<msg::StateEnclosure>("/vtt/heap_test/pose", "pose");
}

// Nested sequences of strings (status, key/value pairs): the most allocations per sample.
TEST(CycloneDdsHeap, DiagnosticsLeaveNoAllocationBehind) {
  expect_flat_heap<msg::DiagnosticArray>("/vtt/heap_test/diagnostics", "status");
}

}  // namespace
}  // namespace vtt::dds
