#pragma once
// The machine's stalls during a test, measured: one thread pinned to each CPU sleeps 1 ms at a
// time at normal priority (as the nodes run) and keeps its worst oversleep. A CPU that the
// hypervisor stops, or that the test's own load keeps busy, shows up as a long oversleep on that
// CPU, whichever process it happened to run. The timing rule (timing_rule.hpp) uses it to tell
// a deadline miss the machine caused from one the nodes caused.
#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace vtt::testing {

class StallProbe {
 public:
  StallProbe() : worst_ns_(std::max(1u, std::thread::hardware_concurrency())) {
    for (unsigned cpu = 0; cpu < worst_ns_.size(); ++cpu) {
      threads_.emplace_back([this, cpu] { watch(cpu); });
    }
  }
  ~StallProbe() {
    stop_.store(true);
    for (std::thread& t : threads_) t.join();
  }
  StallProbe(const StallProbe&) = delete;
  StallProbe& operator=(const StallProbe&) = delete;

  /// The longest time [ms] any CPU's probe was kept from running beyond its 1 ms sleep so far.
  [[nodiscard]] double worst_stall_ms() const {
    std::int64_t worst = 0;
    for (const auto& w : worst_ns_) worst = std::max(worst, w.load());
    return static_cast<double>(worst) * 1e-6;
  }

 private:
  static std::int64_t now_ns() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  }

  void watch(unsigned cpu) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    // Not pinned (e.g. a CPU outside the test's affinity mask): it still measures some CPU.
    (void)::pthread_setaffinity_np(::pthread_self(), sizeof set, &set);
    constexpr std::int64_t kSleepNs = 1'000'000;
    const timespec sleep{0, kSleepNs};
    while (!stop_.load()) {
      const std::int64_t before = now_ns();
      ::nanosleep(&sleep, nullptr);
      const std::int64_t over = now_ns() - before - kSleepNs;
      std::atomic<std::int64_t>& worst = worst_ns_[cpu];
      if (over > worst.load()) worst.store(over);
    }
  }

  std::atomic<bool> stop_{false};
  std::vector<std::atomic<std::int64_t>> worst_ns_;
  std::vector<std::thread> threads_;
};

}  // namespace vtt::testing
