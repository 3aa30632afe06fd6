#pragma once
// Stalls of the machine itself, measured beside the benchmark as cyclictest measures wake-up
// latency: one thread per CPU, pinned to it, SCHED_FIFO above every benchmark process where
// allowed, sleeping 1 ms at a time. A wake-up later than the threshold means that CPU ran
// nothing of ours for that long (the development VM stops a CPU for tens of ms every few
// minutes, with no steal time reported: BENCHMARKS.md, "machine stalls"). A deadline miss that
// overlaps such a stall is the machine's, not vtt's: no QoS or code change in the control loop
// can answer while its CPU does not run.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace vtt::bench {

class StallProbe {
 public:
  struct Stall {
    std::int64_t from_ns;  ///< the wake-up that was due [steady clock ns]
    std::int64_t to_ns;    ///< the wake-up that came
    int cpu;
  };

  /// Starts the threads; `threshold_ns` > 0 is the lateness that counts as a stall, `priority`
  /// the SCHED_FIFO priority to ask for (0 or not permitted: the inherited policy is kept).
  StallProbe(std::int64_t threshold_ns, int priority);
  ~StallProbe();  ///< stops and joins the threads
  StallProbe(const StallProbe&) = delete;
  StallProbe& operator=(const StallProbe&) = delete;

  std::vector<Stall> stalls() const;
  std::int64_t longest_ns() const;  ///< the latest wake-up of any thread, stall or not
  bool realtime() const { return realtime_.load(); }  ///< every thread got SCHED_FIFO

  /// Whether [from_ns, to_ns] (steady clock ns) overlaps one of `stalls`.
  static bool overlaps(const std::vector<Stall>& stalls, std::int64_t from_ns, std::int64_t to_ns);

 private:
  void run(int cpu, int priority);

  std::int64_t threshold_ns_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> realtime_{true};
  mutable std::mutex mutex_;  // guards stalls_ and longest_ns_
  std::vector<Stall> stalls_;
  std::int64_t longest_ns_ = 0;
  std::vector<std::thread> threads_;
};

}  // namespace vtt::bench
