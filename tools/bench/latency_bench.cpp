// vtt_bench_latency: pose-to-command latency of the running system per DDS vendor mix, with a
// plain ping-pong over vtt::dds and Cyclone's ddsperf side by side (see --help, BENCHMARKS.md).
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "latency_ddsperf.hpp"
#include "latency_echo.hpp"
#include "latency_options.hpp"
#include "latency_plant_peer.hpp"
#include "latency_process.hpp"
#include "latency_stall_probe.hpp"
#include "scenario/scenario_loader.hpp"

namespace vtt::bench {
namespace {

using std::chrono::seconds;

std::atomic<bool> g_stop{false};  // lock-free: async-signal-safe
extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }

constexpr double kPeriodS = 0.01;       // control period and pose period
constexpr double kMaxRobotSpeed = 0.7;  // max_reference_speed 0.6 m/s + disturbance
constexpr double kTargetSlackUs = 50.0;
// Enclosure steps of the tracker's commands with config/tracker.yaml (horizon 0.1 s in 0.02 s
// integration steps): sizes ddsperf's samples, which run before the mixes measure the real size.
constexpr std::size_t kExpectedSteps = 5;
constexpr int kRtPriority = 10;                 // --rt: SCHED_FIFO, above every SCHED_OTHER process
constexpr std::int64_t kPeriodNs = 10'000'000;  // kPeriodS: a stall longer is a missed period
// The stall probe above everything the benchmark runs, --rt or not: it measures the machine.
constexpr int kStallProbePriority = kRtPriority + 20;
// The paired ping-pong's topics (latency_plant_peer.hpp): apart from the tracker's /vtt/...
const std::string kPairedPrefix = "/vtt_bench";
constexpr int kControlCpu = 0;  // --pin: every benchmark process; the load on kLoadCpu
constexpr int kLoadCpu = 1;

std::optional<double> quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

std::string json_number(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return "null";
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << *v;
  return s.str();
}

std::string self_exe() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return {buf.data(), static_cast<std::size_t>(n)};
}

/// CDR size of a Command with `steps` enclosure steps and frame "map" (encapsulation included).
std::size_t command_bytes(std::size_t steps) { return 4 + 80 + 64 * steps; }

struct MixResult {
  VendorMix mix;
  PeerResult tracker;
  PeerResult pingpong;
  PeerResult pingpong_poll;  ///< the echo polling every 1 ms, as the tracker's loop
  bool ok = false;
  std::string error;
  long tracker_hwm_kb = -1, tracker_rss_first_kb = -1, tracker_rss_last_kb = -1;
  // At the middle of the window: growth over the second half tells a leak (still growing) from
  // a one-time fill such as Cyclone's receive buffer in the first minute (BENCHMARKS.md).
  long tracker_rss_half_kb = -1;
  long echo_hwm_kb = -1, bench_hwm_kb = -1;
  int tracker_exit = -1;
  // The machine's own stalls during the tracker's measured window (latency_stall_probe.hpp).
  std::size_t machine_stalls = 0;      ///< wake-ups of the probe more than a period late
  std::uint64_t misses_in_stalls = 0;  ///< misses whose pose period overlaps such a stall
  // --pin: the same for the stalls of kControlCpu alone, the CPU every benchmark process is on.
  std::size_t control_cpu_stalls = 0;
  std::uint64_t misses_in_control_cpu_stalls = 0;
  double longest_wakeup_ms = 0;  ///< the probe's latest wake-up, stall or not
  bool probe_realtime = false;   ///< the probe ran SCHED_FIFO above the benchmark
};

dds::ParticipantOptions participant(const LatencyOptions& o, const std::string& vendor) {
  dds::ParticipantOptions p;
  p.vendor = dds::parse_vendor(vendor);
  p.domain_id = o.domain;
  p.node_name = "plant";
  p.config_file = o.source_dir + "/config/dds/loopback.{vendor}.xml";
  return p;
}

double tube_length_m(const LatencyOptions& o) {
  // Long enough that the robot never reaches the goal (the tracker stops commanding there).
  return 3.0 + kMaxRobotSpeed * (o.warmup_s + o.duration_s + 60.0);
}

/// The reference scenario's control, disturbance and sensor bounds (and planner block) around a
/// workspace that holds the bench's straight tube: the tracker refuses a tube outside its
/// scenario's workspace. Written to /tmp; returns the path.
std::string write_bench_scenario(const LatencyOptions& o) {
  const std::string reference = o.source_dir + "/config/scenarios/reference.yaml";
  const Scenario sc = scenario::load_scenario(reference);
  std::string path = "/tmp/vtt_bench_latency." + std::to_string(::getpid()) + ".yaml";
  const double length = tube_length_m(o);
  std::ofstream out(path);
  out.precision(17);
  out << "# vtt_bench_latency: " << reference << " around the bench's straight tube\n"
      << "name: bench_latency\n"
      << "workspace: {x: [-2, " << length + 2 << "], y: [-2, 2]}\n"
      << "obstacles: []\n"
      << "initial: {x: [-0.1, 0.1], y: [-0.1, 0.1], theta: [-0.05, 0.05]}\n"
      << "goal: {x: [" << length - 0.25 << ", " << length + 0.25
      << "], y: [-0.25, 0.25], theta: any}\n"
      << "controls: {v: [" << sc.controls.v_min << ", " << sc.controls.v_max << "], u: ["
      << sc.controls.u_min << ", " << sc.controls.u_max << "]}\n"
      << "disturbance: {speed_relative: " << sc.disturbance.dv
      << ", turn_rate: " << sc.disturbance.du << "}\n"
      << "sensor: {x: " << sc.sensor.x << ", y: " << sc.sensor.y << ", theta: " << sc.sensor.theta
      << "}\n"
      << "tracking_margin: {x: " << sc.tracking_margin.x << ", y: " << sc.tracking_margin.y
      << ", theta: " << sc.tracking_margin.theta << "}\n";
  // The planner block as it is (the tracker does not plan; the loader wants it complete).
  std::ifstream in(reference);
  bool planner = false;
  for (std::string line; std::getline(in, line);) {
    planner = planner || line.rfind("planner:", 0) == 0;
    if (planner) out << line << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

PeerSettings peer_settings(const LatencyOptions& o, const std::string& vendor, bool simulate) {
  PeerSettings s;
  s.participant = participant(o, vendor);
  s.qos_file = o.source_dir + "/config/qos/vtt.yaml";
  s.period_s = kPeriodS;
  s.simulate = simulate;
  s.scenario = scenario::load_scenario(o.scenario_file);
  s.tube_length_m = tube_length_m(o);
  return s;
}

std::vector<std::string> tracker_argv(const LatencyOptions& o, const std::string& vendor) {
  return {o.tracker,
          "--scenario",
          o.scenario_file,
          "--dds",
          vendor,
          "--domain",
          std::to_string(o.domain),
          "--dds-config",
          o.source_dir + "/config/dds/loopback.{vendor}.xml",
          "--ros-args",
          "--params-file",
          o.source_dir + "/config/tracker.yaml",
          "-p",
          "control_period_s:=0.01",
          "-p",
          "pose_period_s:=0.01"};
}

/// How many of the tracker's misses the machine explains: a pose whose period [sent, sent + T]
/// overlaps a stall of either CPU could not be answered in time by any control loop.
void count_machine_stalls(const StallProbe& probe, MixResult& r) {
  const std::vector<StallProbe::Stall> stalls = probe.stalls();
  r.machine_stalls = stalls.size();
  r.longest_wakeup_ms = static_cast<double>(probe.longest_ns()) * 1e-6;
  r.probe_realtime = probe.realtime();
  std::vector<StallProbe::Stall> control;
  std::copy_if(stalls.begin(), stalls.end(), std::back_inserter(control),
               [](const StallProbe::Stall& s) { return s.cpu == kControlCpu; });
  r.control_cpu_stalls = control.size();
  for (const std::int64_t sent : r.tracker.missed_sent_ns) {
    if (StallProbe::overlaps(stalls, sent, sent + kPeriodNs)) ++r.misses_in_stalls;
    if (StallProbe::overlaps(control, sent, sent + kPeriodNs)) ++r.misses_in_control_cpu_stalls;
  }
}

/// The echo process for a ping-pong on <prefix>/pose and <prefix>/cmd; poll_ms as in run_echo.
ChildProcess start_echo(const LatencyOptions& o, const MixResult& r, int poll_ms, std::size_t steps,
                        const std::string& prefix) {
  return {{self_exe(), "--echo", "--vendor", r.mix.tracker, "--domain", std::to_string(o.domain),
           "--steps", std::to_string(std::max<std::size_t>(steps, 1)), "--poll-ms",
           std::to_string(poll_ms), "--topic-prefix", prefix, "--source-dir", o.source_dir},
          {},
          temp_log_path(r.mix.name + ".echo" + std::to_string(poll_ms) +
                        (prefix == "/vtt" ? "" : ".paired"))};
}

void measure_tracker(const LatencyOptions& o, MixResult& r) {
  ChildProcess tracker(tracker_argv(o, r.mix.tracker), {}, temp_log_path(r.mix.name + ".tracker"));
  // The paired echo answers with the tracker's command size under config/tracker.yaml; the
  // size the tracker really sent is reported beside it (command_bytes vs pingpong_bytes).
  ChildProcess echo = start_echo(o, r, 0, kExpectedSteps, kPairedPrefix);
  {
    PeerSettings settings = peer_settings(o, r.mix.plant, true);
    settings.paired_echo_prefix = kPairedPrefix;
    PlantPeer peer(settings);
    if (!peer.wait_for_answer(60)) {
      r.error = "no command from the tracker or no answer from the paired echo within 60 s; logs " +
                tracker.log_path() + ":\n" + tracker.log_tail(15) + "\n" + echo.log_path() + ":\n" +
                echo.log_tail(5);
      return;
    }
    std::cerr << "  " << r.mix.name << ": tracker answers; measuring " << o.duration_s << " s\n";
    StallProbe probe(kPeriodNs, kStallProbePriority);
    r.tracker = peer.run(o.warmup_s, o.duration_s, [&](double t) {
      const long rss = proc_status_kb(tracker.pid(), "VmRSS:");
      if (r.tracker_rss_first_kb < 0) r.tracker_rss_first_kb = rss;
      if (r.tracker_rss_half_kb < 0 && t >= o.duration_s / 2) r.tracker_rss_half_kb = rss;
      r.tracker_rss_last_kb = rss;
      const auto whole = static_cast<long>(t);
      if (whole % (o.duration_s > 60 ? 30 : 5) == 0) {
        std::cerr << "  " << r.mix.name << ": " << whole << " s, tracker RSS " << rss << " kB\n";
      }
    });
    r.tracker_hwm_kb = proc_status_kb(tracker.pid(), "VmHWM:");
    r.echo_hwm_kb = proc_status_kb(echo.pid(), "VmHWM:");
    count_machine_stalls(probe, r);
  }
  r.tracker_exit = tracker.stop(seconds(5));
  echo.stop(seconds(5));
  r.ok = true;
}

/// The plain ping-pong (echo answering from the callback), then the same with the echo polling
/// every millisecond like the tracker's loop. One plant peer for both: a third Fast DDS
/// participant in one process would grow its RSS by hundreds of MB (see run_bench).
void measure_pingpong(const LatencyOptions& o, MixResult& r) {
  PlantPeer peer(peer_settings(o, r.mix.plant, false));
  for (const int poll_ms : {0, 1}) {
    ChildProcess echo = start_echo(o, r, poll_ms, r.tracker.enclosure_steps, "/vtt");
    if (!peer.wait_for_answer(60)) {
      r.error = "no answer from the echo within 60 s; its log " + echo.log_path() + ":\n" +
                echo.log_tail(15);
      r.ok = false;
      return;
    }
    (poll_ms == 0 ? r.pingpong : r.pingpong_poll) = peer.run(0.5, o.pingpong_s, {});
    r.echo_hwm_kb = std::max(r.echo_hwm_kb, proc_status_kb(echo.pid(), "VmHWM:"));
    echo.stop(seconds(5));
  }
}

MixResult run_mix(const LatencyOptions& o, const VendorMix& mix) {
  MixResult r;
  r.mix = mix;
  std::cerr << "mix " << mix.name << " (plant " << mix.plant << ", tracker " << mix.tracker
            << ")\n";
  measure_tracker(o, r);
  if (r.ok) measure_pingpong(o, r);
  r.bench_hwm_kb = proc_status_kb(::getpid(), "VmHWM:");
  return r;
}

/// The tracker's RSS growth over the second half of the window (0 if it was never sampled).
long rss_growth_second_half_kb(const MixResult& r) {
  return r.tracker_rss_half_kb < 0 ? 0 : r.tracker_rss_last_kb - r.tracker_rss_half_kb;
}

/// The target is judged against the paired ping-pong (same seconds as the tracker); the
/// sequential one, measured after the tracker's window, is reported beside it.
struct Verdict {
  std::optional<double> median, p99, pp_median, pp_p99, cycle_median, cycle_p99, added;
  std::optional<double> seq_median, seq_p99, seq_added;
  bool met = false;
  std::uint64_t misses = 0;
};

Verdict verdict(const MixResult& r) {
  Verdict v;
  v.median = quantile(r.tracker.latency_us, 0.5);
  v.p99 = quantile(r.tracker.latency_us, 0.99);
  v.pp_median = quantile(r.tracker.paired_latency_us, 0.5);
  v.pp_p99 = quantile(r.tracker.paired_latency_us, 0.99);
  v.seq_median = quantile(r.pingpong.latency_us, 0.5);
  v.seq_p99 = quantile(r.pingpong.latency_us, 0.99);
  v.cycle_median = quantile(r.tracker.tracker_cycle_us, 0.5);
  v.cycle_p99 = quantile(r.tracker.tracker_cycle_us, 0.99);
  v.misses = r.tracker.misses;
  if (v.median && v.pp_median) v.added = *v.median - *v.pp_median;
  if (v.median && v.seq_median) v.seq_added = *v.median - *v.seq_median;
  v.met = r.ok && v.added && v.cycle_median && *v.added <= *v.cycle_median + kTargetSlackUs &&
          v.misses == 0;
  return v;
}

std::string json_line(const LatencyOptions& o, const MixResult& r) {
  const Verdict v = verdict(r);
  const PeerResult& t = r.tracker;
  std::ostringstream s;
  s << "{\"mix\":\"" << r.mix.name << "\",\"samples\":" << t.latency_us.size()
    << ",\"median_us\":" << json_number(v.median) << ",\"p99_us\":" << json_number(v.p99)
    << ",\"pingpong_median_us\":" << json_number(v.pp_median)
    << ",\"ddsperf_median_us\":" << json_number(o.ddsperf_us) << ",\"deadline_misses\":" << v.misses
    << ",\"pingpong_p99_us\":" << json_number(v.pp_p99)
    << ",\"pingpong_samples\":" << t.paired_latency_us.size()
    << ",\"pingpong_deadline_misses\":" << t.paired_misses
    << ",\"pingpong_bytes\":" << command_bytes(kExpectedSteps)
    << ",\"pingpong_sequential_median_us\":" << json_number(v.seq_median)
    << ",\"pingpong_sequential_p99_us\":" << json_number(v.seq_p99)
    << ",\"pingpong_sequential_samples\":" << r.pingpong.latency_us.size()
    << ",\"pingpong_sequential_deadline_misses\":" << r.pingpong.misses
    << ",\"added_sequential_us\":" << json_number(v.seq_added)
    << ",\"pingpong_poll1ms_median_us\":" << json_number(quantile(r.pingpong_poll.latency_us, 0.5))
    << ",\"pingpong_poll1ms_p99_us\":" << json_number(quantile(r.pingpong_poll.latency_us, 0.99))
    << ",\"longest_miss_run\":" << t.longest_miss_run
    << ",\"tracker_cycle_median_us\":" << json_number(v.cycle_median)
    << ",\"tracker_cycle_p99_us\":" << json_number(v.cycle_p99)
    << ",\"tracker_cycle_samples\":" << t.tracker_cycle_us.size()
    << ",\"added_us\":" << json_number(v.added) << ",\"target_met\":" << (v.met ? "true" : "false")
    << ",\"poses\":" << t.poses << ",\"unmatched_commands\":" << t.unmatched
    << ",\"peer_reader_deadline_events\":" << t.deadline_events
    << ",\"refused_by_plant\":" << t.refused_by_plant
    << ",\"plant_late_wakeups\":" << t.late_wakeups
    << ",\"command_bytes\":" << command_bytes(t.enclosure_steps)
    << ",\"ddsperf_bytes\":" << o.ddsperf_bytes << ",\"distance_m\":" << json_number(t.distance_m)
    << ",\"duration_s\":" << o.duration_s << ",\"load\":" << (o.load ? "true" : "false")
    << ",\"rt\":" << (o.rt ? "true" : "false") << ",\"tracker_rss_peak_kb\":" << r.tracker_hwm_kb
    << ",\"tracker_rss_growth_kb\":" << (r.tracker_rss_last_kb - r.tracker_rss_first_kb)
    << ",\"tracker_rss_growth_second_half_kb\":" << (rss_growth_second_half_kb(r))
    << ",\"echo_rss_peak_kb\":" << r.echo_hwm_kb << ",\"bench_rss_peak_kb\":" << r.bench_hwm_kb
    << ",\"tracker_exit\":" << r.tracker_exit << ",\"machine_stalls\":" << r.machine_stalls
    << ",\"misses_in_machine_stalls\":" << r.misses_in_stalls
    << ",\"pinned\":" << (o.pin ? "true" : "false")
    << ",\"control_cpu_stalls\":" << r.control_cpu_stalls
    << ",\"misses_in_control_cpu_stalls\":" << r.misses_in_control_cpu_stalls
    << ",\"longest_wakeup_ms\":" << json_number(r.longest_wakeup_ms)
    << ",\"stall_probe_realtime\":" << (r.probe_realtime ? "true" : "false");
  if (!r.error.empty()) s << ",\"error\":\"failed (see stderr)\"";
  s << "}";
  return s.str();
}

void print_human(const LatencyOptions& o, const MixResult& r) {
  const Verdict v = verdict(r);
  std::printf(
      "%-16s samples %5zu  median %7s us  p99 %7s us | paired ping-pong median %6s p99 %6s us | "
      "ddsperf %6s us | tracker cycle median %6s us | added %6s us | misses %llu | %s\n",
      r.mix.name.c_str(), r.tracker.latency_us.size(), json_number(v.median).c_str(),
      json_number(v.p99).c_str(), json_number(v.pp_median).c_str(), json_number(v.pp_p99).c_str(),
      json_number(o.ddsperf_us).c_str(), json_number(v.cycle_median).c_str(),
      json_number(v.added).c_str(), static_cast<unsigned long long>(v.misses),
      v.met ? "target met" : "target NOT met");
  std::printf(
      "%-16s ping-pong after the tracker's window: median %s us (added %s us); with the echo "
      "polling every 1 ms (as the tracker's loop once did): median %s us\n",
      "", json_number(v.seq_median).c_str(), json_number(v.seq_added).c_str(),
      json_number(quantile(r.pingpong_poll.latency_us, 0.5)).c_str());
  std::printf(
      "%-16s machine: %zu stalls over one period (longest wake-up %.1f ms, probe %s); "
      "%llu of the misses overlap one; %zu on CPU %d (%llu misses)%s\n",
      "", r.machine_stalls, r.longest_wakeup_ms, r.probe_realtime ? "SCHED_FIFO" : "not real-time",
      static_cast<unsigned long long>(r.misses_in_stalls), r.control_cpu_stalls, kControlCpu,
      static_cast<unsigned long long>(r.misses_in_control_cpu_stalls),
      o.pin ? ", every benchmark process on it" : "");
  std::printf(
      "%-16s RSS peak kB: tracker %ld (growth %ld, over the second half %ld), echo %ld, bench "
      "%ld\n",
      "", r.tracker_hwm_kb, r.tracker_rss_last_kb - r.tracker_rss_first_kb,
      rss_growth_second_half_kb(r), r.echo_hwm_kb, r.bench_hwm_kb);
}

/// One mix in this process (the orchestrator's child): the plant peer's participants are the
/// only ones of this process, so its peak RSS is the mix's own.
int run_single_mix(LatencyOptions o) {
  o.scenario_file = write_bench_scenario(o);
  const MixResult r = run_mix(o, o.mixes.at(0));
  if (!r.ok) std::cerr << "  " << r.mix.name << ": " << r.error << "\n";
  if (o.json) {
    std::cout << json_line(o, r) << std::endl;
  } else {
    print_human(o, r);
  }
  return r.ok ? 0 : 1;
}

std::vector<std::string> single_mix_argv(const LatencyOptions& o, const VendorMix& mix,
                                         const DdsperfResult& perf, std::size_t bytes) {
  std::vector<std::string> a = {
      self_exe(),
      "--single-mix",
      "--mix",
      mix.name,
      "--duration-s",
      std::to_string(o.duration_s),
      "--warmup-s",
      std::to_string(o.warmup_s),
      "--pingpong-s",
      std::to_string(o.pingpong_s),
      "--domain",
      std::to_string(o.domain),
      "--tracker",
      o.tracker,
      "--source-dir",
      o.source_dir,
      "--ddsperf-result",
      (perf.median_us ? std::to_string(*perf.median_us) : "-") + "/" + std::to_string(bytes)};
  if (o.json) a.emplace_back("--json");
  if (o.load) a.emplace_back("--load");  // in the child: only reported, the load runs here
  if (o.rt) a.emplace_back("--rt");      // in the child: only reported, inherited from here
  if (o.pin) a.emplace_back("--pin");    // in the child: only reported, inherited from here
  return a;
}

/// Pins process `pid` (0: this one, and every child it starts after) to `cpu`.
void pin_to_cpu(pid_t pid, int cpu) {
  if (std::thread::hardware_concurrency() < 2) throw std::runtime_error("--pin needs two CPUs");
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (::sched_setaffinity(pid, sizeof set, &set) != 0) {
    throw std::runtime_error("--pin: sched_setaffinity(CPU " + std::to_string(cpu) +
                             "): " + std::strerror(errno));
  }
}

/// Starts the load, runs ddsperf, then every mix in a process of its own (a third Fast DDS
/// participant created in one process grows its RSS by hundreds of MB, BENCHMARKS.md "Figures
/// behind code comments", which would pollute the peak RSS of the later mixes), and copies each
/// mix's output to stdout.
int run_bench(const LatencyOptions& o) {
  std::optional<ChildProcess> load;
  if (o.load) {
    load.emplace(std::vector<std::string>{self_exe(), "--busy"}, std::vector<std::string>{},
                 temp_log_path("load"));
    std::cerr << "load: busy-loop process " << load->pid() << "\n";
  }
  if (o.pin) {
    // Before any benchmark child starts: they inherit CPU 0 from here.
    pin_to_cpu(0, kControlCpu);
    if (load) pin_to_cpu(load->pid(), kLoadCpu);
    std::cerr << "pin: benchmark processes on CPU " << kControlCpu << ", load on CPU " << kLoadCpu
              << "\n";
  }
  if (o.rt) {
    // After the load has started, so that it stays SCHED_OTHER; every later child inherits it.
    sched_param p{};
    p.sched_priority = kRtPriority;
    if (::sched_setscheduler(0, SCHED_FIFO, &p) != 0) {
      throw std::runtime_error(std::string("--rt: sched_setscheduler(SCHED_FIFO): ") +
                               std::strerror(errno) + " (needs root or CAP_SYS_NICE)");
    }
    std::cerr << "rt: SCHED_FIFO priority " << kRtPriority << " for every benchmark process\n";
  }
  DdsperfResult perf;
  const std::size_t bytes = command_bytes(kExpectedSteps);
  if (o.ddsperf_s > 0) {
    std::cerr << "ddsperf ping/pong, " << bytes << " bytes at 100 Hz, " << o.ddsperf_s << " s\n";
    perf = run_ddsperf(o.domain, bytes, 1.0 / kPeriodS, o.ddsperf_s,
                       o.source_dir + "/config/dds/loopback.cyclonedds.xml");
    if (!perf.median_us) std::cerr << "  ddsperf: " << perf.note << "\n";
  }
  bool all_ok = true;
  for (const VendorMix& mix : o.mixes) {
    if (g_stop.load()) break;
    ChildProcess child(single_mix_argv(o, mix, perf, bytes), std::vector<std::string>{},
                       temp_log_path(mix.name + ".result"), true);
    const auto status = child.wait_exit(std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::duration<double>(o.warmup_s + o.duration_s + o.pingpong_s + 300)));
    if (!status) child.stop(seconds(5));
    all_ok = all_ok && status && *status == 0;
    std::ifstream in(child.log_path());
    for (std::string line; std::getline(in, line);) std::cout << line << '\n';
    std::cout.flush();
  }
  if (load) load->stop(seconds(2));
  return all_ok ? 0 : 1;
}

int run_echo_mode(const LatencyOptions& o) {
  dds::ParticipantOptions p = participant(o, o.vendor);
  p.node_name = "echo";
  return run_echo(p, o.source_dir + "/config/qos/vtt.yaml", kPeriodS, o.steps, o.poll_ms,
                  o.topic_prefix, g_stop);
}

int run_busy() {
  // The other core's load: a pure busy loop (no memory traffic) until SIGINT/SIGTERM.
  volatile std::uint64_t spin = 0;
  while (!g_stop.load(std::memory_order_relaxed)) spin = spin + 1;
  return 0;
}

}  // namespace
}  // namespace vtt::bench

int main(int argc, char** argv) {
  using namespace vtt::bench;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  LatencyOptions options;
  try {
    bool help = false;
    options = parse_latency_options(std::vector<std::string>(argv + 1, argv + argc), help);
    if (help) {
      std::fputs(kLatencyUsage, stdout);
      return 0;
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "vtt_bench_latency: %s (try --help)\n", e.what());
    return 2;
  }
  if (options.source_dir.empty()) options.source_dir = VTT_SOURCE_DIR;
  if (options.tracker.empty()) options.tracker = VTT_TRACKER_EXE;
  try {
    switch (options.mode) {
      case Mode::kEcho:
        return run_echo_mode(options);
      case Mode::kBusy:
        return run_busy();
      case Mode::kBench:
        return run_bench(options);
      case Mode::kSingleMix:
        return run_single_mix(options);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtt_bench_latency: %s\n", e.what());
  }
  return 1;
}
