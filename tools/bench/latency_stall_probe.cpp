#include "latency_stall_probe.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>

#include "latency_clock.hpp"

namespace vtt::bench {

namespace {

constexpr std::int64_t kSleepNs = 1'000'000;

}  // namespace

StallProbe::StallProbe(std::int64_t threshold_ns, int priority) : threshold_ns_(threshold_ns) {
  const unsigned cpus = std::max(1U, std::thread::hardware_concurrency());
  for (unsigned c = 0; c < cpus; ++c) {
    threads_.emplace_back([this, c, priority] { run(static_cast<int>(c), priority); });
  }
}

StallProbe::~StallProbe() {
  stop_.store(true);
  for (std::thread& t : threads_) t.join();
}

void StallProbe::run(int cpu, int priority) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  bool rt = ::pthread_setaffinity_np(::pthread_self(), sizeof set, &set) == 0;
  if (priority > 0) {
    const sched_param p{priority};
    rt = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p) == 0 && rt;
  } else {
    rt = false;
  }
  if (!rt) realtime_.store(false);
  while (!stop_.load()) {
    const std::int64_t due = steady_ns() + kSleepNs;
    std::this_thread::sleep_for(std::chrono::nanoseconds(kSleepNs));
    const std::int64_t woke = steady_ns();
    const std::lock_guard lock(mutex_);
    longest_ns_ = std::max(longest_ns_, woke - due);
    if (woke - due > threshold_ns_) stalls_.push_back({due, woke, cpu});
  }
}

std::vector<StallProbe::Stall> StallProbe::stalls() const {
  const std::lock_guard lock(mutex_);
  return stalls_;
}

std::int64_t StallProbe::longest_ns() const {
  const std::lock_guard lock(mutex_);
  return longest_ns_;
}

bool StallProbe::overlaps(const std::vector<Stall>& stalls, std::int64_t from_ns,
                          std::int64_t to_ns) {
  return std::any_of(stalls.begin(), stalls.end(),
                     [&](const Stall& s) { return s.from_ns <= to_ns && from_ns <= s.to_ns; });
}

}  // namespace vtt::bench
