#pragma once
// Command line of vtt_bench_latency (see kLatencyUsage).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vtt::bench {

/// One vendor mix: the plant peer (the bench) on `plant`, the tracker (or echo) on `tracker`.
struct VendorMix {
  std::string name;     ///< "<plant>-<tracker>", e.g. "fastdds-cyclone"
  std::string plant;    ///< "fastdds" / "cyclonedds"
  std::string tracker;  ///< "fastdds" / "cyclonedds"
};

enum class Mode { kBench, kSingleMix, kEcho, kBusy };

struct LatencyOptions {
  Mode mode = Mode::kBench;
  bool json = false;
  bool load = false;       ///< a busy-loop process keeps the other core loaded
  bool rt = false;         ///< every benchmark process under SCHED_FIFO (not the load)
  bool pin = false;        ///< benchmark processes on CPU 0, the load on CPU 1
  double duration_s = 12;  ///< measured window per mix (tracker)
  double warmup_s = 2;     ///< not counted: discovery tail, the robot starting
  double pingpong_s = 5;   ///< measured window of the plain ping-pong per mix
  double ddsperf_s = 8;    ///< ddsperf ping duration (0: skip)
  int domain = 189;        ///< DDS domain of every process (the latency area's ids)
  std::vector<VendorMix> mixes;
  std::string tracker;        ///< vtt_tracker executable
  std::string source_dir;     ///< config/ is read from here
  std::string scenario_file;  ///< written by the bench: read by the tracker and the plant peer
  // set by the orchestrator for its per-mix child (--single-mix)
  std::optional<double> ddsperf_us;
  std::size_t ddsperf_bytes = 0;
  // --echo mode
  std::string vendor;
  std::size_t steps = 1;
  int poll_ms = 0;
  std::string topic_prefix = "/vtt";  ///< the paired ping-pong's echo: another prefix
};

extern const char* const kLatencyUsage;

/// Parses argv[1..]; `help` set for -h/--help. Throws std::invalid_argument naming the option
/// and the offending value.
LatencyOptions parse_latency_options(const std::vector<std::string>& args, bool& help);

}  // namespace vtt::bench
