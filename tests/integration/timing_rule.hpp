#pragma once
// The one rule for timing in the tests that run real processes (tests/integration/README.md).
// This VM stops a CPU for 30-130 ms every few minutes (vtt_bench_latency's stall probe); what
// such a stall does to a command's timing is the machine's, as long as the run stays safe.
//  - Safety, always failed on (by each test): a ground-truth sample outside the tube, no safe
//    stop when commands stop, and a plant refusal for any reason that is not timing (below):
//    such a refusal means the tracker sent a command it must not send.
//  - Timing, printed and never failed on: refusals for a command's timing, and command deadline
//    misses in a run where a measured stall (the plant's own pose delay, or the machine's on any
//    CPU: stall_probe.hpp) plus one command period reaches the deadline.
//  - Only a nominal run (the demo tests, the plant's own timing test) fails on a command
//    deadline miss that no measured stall explains; where a test kills, stops or restarts a
//    node, or runs two robots on the two cores, misses are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "node/plant_interface.hpp"

namespace vtt::testing {

/// Refusals of the plant by reason (its status keys refused.<reason>), counts > 0.
using RefusalCounts = std::vector<std::pair<std::string, std::uint64_t>>;
/// Refusals a test provokes on purpose: reason -> at most this many are the test's own.
using ProvokedRefusals = std::map<std::string, std::uint64_t>;

/// The refusal reasons (plant/command_gate.hpp) that only a command's timing causes: "late"
/// (it arrived after its start), "expired" (after its whole window), "cancelled" (it starts in
/// a window the plant cancelled when it braked on silence: a command deadline miss, or a
/// tracker killed by a fault test). Every other reason, and any reason added later, is a bug.
inline constexpr std::array<std::string_view, 3> kTimingRefusals = {"late", "expired", "cancelled"};

inline bool is_timing_refusal(std::string_view reason) {
  return std::find(kTimingRefusals.begin(), kTimingRefusals.end(), reason) != kTimingRefusals.end();
}

/// The refused.<reason> counts > 0 among a plant status's values: msg::KeyValue elements
/// (.key, .value) or the entries of a key -> value map.
template <class Values>
RefusalCounts refusal_counts(const Values& values) {
  const std::string_view prefix = plant_node::status_key::kRefusedPrefix;
  RefusalCounts out;
  for (const auto& kv : values) {
    const std::string* key = nullptr;
    const std::string* value = nullptr;
    if constexpr (requires { kv.key; }) {
      key = &kv.key;
      value = &kv.value;
    } else {
      key = &kv.first;
      value = &kv.second;
    }
    if (!key->starts_with(prefix)) continue;
    const std::uint64_t n = std::strtoull(value->c_str(), nullptr, 10);
    if (n > 0) out.emplace_back(key->substr(prefix.size()), n);
  }
  return out;
}

/// What kept a run's control loop off the CPU: the plant's own worst pose delay (its status's
/// max_pose_lateness_ms) and the machine's worst stall on any CPU (StallProbe, stall_probe.hpp).
struct Stalls {
  double plant_ms = 0;
  double machine_ms = 0;
  [[nodiscard]] double worst_ms() const { return std::max(plant_ms, machine_ms); }
};

/// A stall of S ms anywhere in the round pose -> tracker -> command delays one command by S, so
/// the plant sees a gap of one command period plus S: the deadline is missed by the machine when
/// period + S reaches it.
inline bool deadline_misses_explained(const Stalls& stalls, double deadline_ms,
                                      double command_period_ms) {
  return stalls.worst_ms() + command_period_ms >= deadline_ms;
}

/// Judges a run's refusals by the rule: a refusal for a bug reason beyond those the test
/// `provoked` fails the test; timing refusals beyond them are printed. Returns what it printed
/// ("" when nothing).
inline std::string expect_only_timing_refusals(const RefusalCounts& counts,
                                               const std::string& context,
                                               const ProvokedRefusals& provoked = {}) {
  std::string timing;
  for (const auto& [reason, n] : counts) {
    const auto own = provoked.find(reason);
    const std::uint64_t beyond = n - std::min(n, own == provoked.end() ? 0 : own->second);
    if (beyond == 0) continue;
    if (is_timing_refusal(reason)) {
      timing += " " + reason + "=" + std::to_string(beyond);
    } else {
      ADD_FAILURE() << beyond << " command(s) refused for \"" << reason
                    << "\" (not timing: a bug)\n"
                    << context;
    }
  }
  if (timing.empty()) return timing;
  const std::string line =
      "[ TIMING   ] refused for timing:" + timing + ": reported, not failed on";
  std::cout << line << std::endl;
  return line;
}

/// Judges a nominal run's command deadline misses: none, or all explained by a measured stall
/// (then printed); anything else fails.
inline void expect_deadline_misses_explained(std::uint64_t misses, const Stalls& stalls,
                                             double deadline_ms, double command_period_ms,
                                             const std::string& context) {
  if (misses == 0) return;
  std::ostringstream measured;
  measured << "the plant's worst pose delay " << stalls.plant_ms
           << " ms, the machine's worst stall " << stalls.machine_ms << " ms (deadline "
           << deadline_ms << " ms, command period " << command_period_ms << " ms)";
  if (deadline_misses_explained(stalls, deadline_ms, command_period_ms)) {
    std::cout << "[ TIMING   ] " << misses << " command deadline miss(es); " << measured.str()
              << ": the machine's, not failed on" << std::endl;
    return;
  }
  ADD_FAILURE() << misses
                << " command deadline miss(es) that no measured stall explains: " << measured.str()
                << "\n"
                << context;
}

/// Prints a run's command deadline misses where the test itself causes misses or more load
/// than a nominal run (see the file comment): reported with the plant's worst stall.
inline void report_deadline_misses(std::uint64_t misses, double plant_max_pose_lateness_ms,
                                   const std::string& who) {
  if (misses == 0) return;
  std::cout << "[ TIMING   ] " << who << ": " << misses
            << " command deadline miss(es), the plant's worst stall " << plant_max_pose_lateness_ms
            << " ms: reported, not failed on" << std::endl;
}

}  // namespace vtt::testing
