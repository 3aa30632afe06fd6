#include "latency_options.hpp"

#include <cstddef>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace vtt::bench {

const char* const kLatencyUsage =
    R"(vtt_bench_latency: pose-to-command latency of the running system, per DDS vendor mix.

Starts a real vtt_tracker process and acts as its plant: publishes a long straight tube on
/vtt/tube and, every 10 ms (the control period; the tracker runs with control_period_s =
pose_period_s = 0.01), a pose enclosure (vtt_msgs/StateEnclosure on /vtt/pose) of a simulated
Dubins car that follows the tracker's commands (scenario disturbance and sensor bounds). Times
each pose from write() to the arrival of the tracker's command for it (matched by its start =
pose stamp + 10 ms). Side by side in the same run: a plain ping-pong of the same messages over
vtt::dds with a second process (`vtt_bench_latency --echo`, which answers each pose from the
reader callback with a Command of the tracker's size), paired with the tracker: half a period
after each pose to the tracker the same pose goes to the echo on /vtt_bench/pose, so both are
timed in the same seconds; the same ping-pong alone after the tracker's window (reported as
"sequential"); and Cyclone's `ddsperf` ping/pong at 100 Hz with the command's size. Loopback
only (config/dds/loopback.*.xml).

A deadline miss is a pose whose command did not arrive before its start time (10 ms after the
pose), or never. Tracker compute: the tracker's own last_cycle_us from /diagnostics (sampled at
its status period, 0.2 s). Memory: peak RSS (VmHWM) of every process, RSS growth of the tracker
between the first and last second of the measured window, and over its second half. Target: median latency <= paired
ping-pong median + tracker compute median + 50 us, and no deadline miss.

Usage: vtt_bench_latency [options]

Options:
  --json             one JSON object per vendor mix on stdout: {"mix", "samples", "median_us",
                     "p99_us", "pingpong_median_us", "ddsperf_median_us", "deadline_misses",
                     ...more keys (p99s, tracker compute, RSS, target verdict)}
  --mix LIST         comma-separated, of cyclone-cyclone, fastdds-fastdds, fastdds-cyclone,
                     cyclone-fastdds ("<plant>-<tracker>"; default: all four)
  --duration-s S     measured seconds per mix (default 12)
  --warmup-s S       seconds before measuring, not counted (default 2)
  --pingpong-s S     measured seconds of the plain ping-pong per mix (default 5)
  --ddsperf-s S      seconds of ddsperf ping/pong, once per run (default 8; 0 skips it)
  --load             start a busy-loop process that keeps the other core loaded
  --soak             the 5-minute run: --duration-s 300 --load
  --rt               run the tracker, the plant peer, the echo and ddsperf under SCHED_FIFO
                     priority 10 (root or CAP_SYS_NICE), as a control loop would be deployed;
                     the load process stays SCHED_OTHER
  --pin              every benchmark process on CPU 0 and the load (--load) on CPU 1: the
                     control loop on one core, the other core loaded; misses are then also
                     matched against the stalls of CPU 0 alone
  --domain N         DDS domain of every process (default 189)
  --tracker PATH     vtt_tracker executable (default: the one built with this benchmark)
  --source-dir DIR   read config/ (vendor XML, QoS, tracker.yaml, scenario) from DIR
                     (default: the source tree this benchmark was built from)
  -h, --help         this text

Progress goes to stderr; child process logs to /tmp/vtt_bench_latency.<pid>.*.log.
Exit status: 0 every mix measured, 1 a mix failed (no answer from the tracker), 2 bad usage.
)";

namespace {

double positive(const std::string& option, const std::string& value, bool zero_ok) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !(v > 0 || (zero_ok && v == 0)) || v > 1e6) {
    throw std::invalid_argument(option + ": expected a " + (zero_ok ? "non-negative" : "positive") +
                                " number of seconds, got '" + value + "'");
  }
  return v;
}

std::vector<VendorMix> parse_mixes(const std::string& list) {
  std::vector<VendorMix> known = {{"cyclone-cyclone", "cyclonedds", "cyclonedds"},
                                  {"fastdds-fastdds", "fastdds", "fastdds"},
                                  {"fastdds-cyclone", "fastdds", "cyclonedds"},
                                  {"cyclone-fastdds", "cyclonedds", "fastdds"}};
  if (list.empty()) return known;
  std::vector<VendorMix> out;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    bool found = false;
    for (const VendorMix& m : known) {
      if (m.name == name) {
        out.push_back(m);
        found = true;
      }
    }
    if (!found) {
      throw std::invalid_argument("--mix: unknown vendor mix '" + name +
                                  "' (cyclone-cyclone, fastdds-fastdds, fastdds-cyclone, "
                                  "cyclone-fastdds)");
    }
  }
  return out;
}

int parse_domain(const std::string& v) {
  std::size_t used = 0;
  int domain = -1;
  try {
    domain = std::stoi(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || domain < 0 || domain > 232) {
    throw std::invalid_argument("--domain: expected an integer in [0, 232], got '" + v + "'");
  }
  return domain;
}

/// The options the benchmark passes to its own child processes; false if `a` is none of them.
bool parse_internal_option(const std::string& a, const std::function<std::string()>& value,
                           LatencyOptions& o) {
  if (a == "--single-mix") {  // one mix, in its own process
    o.mode = Mode::kSingleMix;
  } else if (a == "--ddsperf-result") {  // "<median us>/<bytes>", median may be "-"
    const std::string v = value();
    const auto slash = v.find('/');
    if (slash == std::string::npos) throw std::invalid_argument("--ddsperf-result: bad value " + v);
    if (v.substr(0, slash) != "-") o.ddsperf_us = std::stod(v.substr(0, slash));
    o.ddsperf_bytes = std::stoul(v.substr(slash + 1));
  } else if (a == "--echo") {  // the ping-pong peer
    o.mode = Mode::kEcho;
  } else if (a == "--busy") {  // the load process
    o.mode = Mode::kBusy;
  } else if (a == "--vendor") {
    o.vendor = value();
  } else if (a == "--poll-ms") {
    o.poll_ms = static_cast<int>(positive(a, value(), true));
  } else if (a == "--topic-prefix") {
    o.topic_prefix = value();
  } else if (a == "--steps") {
    o.steps = static_cast<std::size_t>(positive(a, value(), false));
  } else {
    return false;
  }
  return true;
}

}  // namespace

LatencyOptions parse_latency_options(const std::vector<std::string>& args, bool& help) {
  LatencyOptions o;
  std::string mixes;
  help = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + ": missing value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      help = true;
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--load") {
      o.load = true;
    } else if (a == "--rt") {
      o.rt = true;
    } else if (a == "--pin") {
      o.pin = true;
    } else if (a == "--soak") {
      o.duration_s = 300;
      o.load = true;
    } else if (a == "--mix") {
      mixes = value();
    } else if (a == "--duration-s") {
      o.duration_s = positive(a, value(), false);
    } else if (a == "--warmup-s") {
      o.warmup_s = positive(a, value(), true);
    } else if (a == "--pingpong-s") {
      o.pingpong_s = positive(a, value(), false);
    } else if (a == "--ddsperf-s") {
      o.ddsperf_s = positive(a, value(), true);
    } else if (a == "--domain") {
      o.domain = parse_domain(value());
    } else if (a == "--tracker") {
      o.tracker = value();
    } else if (a == "--source-dir") {
      o.source_dir = value();
    } else if (!parse_internal_option(a, value, o)) {
      throw std::invalid_argument("unknown option '" + a + "'");
    }
  }
  o.mixes = parse_mixes(mixes);
  return o;
}

}  // namespace vtt::bench
