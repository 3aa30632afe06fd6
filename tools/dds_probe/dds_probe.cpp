// dds_probe: a small process for the multi-process transport tests (see --help). A writer
// publishes make_sample<T>(0..N-1) on every requested type; a reader checks each received
// sample against the same deterministic samples and reports events, then exits 0 once every
// expectation given on the command line is met.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "tools/dds_probe/probe_log.hpp"
#include "tools/dds_probe/probe_options.hpp"
#include "tools/dds_probe/type_probe.hpp"

namespace vtt::probe {
namespace {

using Clock = std::chrono::steady_clock;
using Probes = std::vector<std::unique_ptr<TypeProbe>>;

// SIGINT/SIGTERM end every wait early, so the probe shuts down cleanly (as under ros2 launch).
volatile std::sig_atomic_t g_stop = 0;  // NOLINT: written by the signal handler only
void on_signal(int /*signal*/) { g_stop = 1; }

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

bool wait_until(const Clock::time_point deadline, const auto& condition) {
  while (!condition()) {
    if (Clock::now() >= deadline || g_stop != 0) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

bool all(const Probes& probes, const auto& predicate) {
  for (const auto& p : probes) {
    if (!predicate(*p)) return false;
  }
  return true;
}

// Both roles: succeed on an incompatible-QoS event, then stay for the linger time (or until a
// signal), so that the peer, which may discover this endpoint later, can report it too.
int run_until_incompatible(const ProbeOptions& o, Probes& probes, ProbeLog& log) {
  const bool ok = wait_until(Clock::now() + seconds(o.timeout_s),
                             [&] { return all(probes, [](auto& p) { return p.satisfied(); }); });
  if (ok) wait_until(Clock::now() + seconds(o.linger_s), [] { return false; });
  log.line(ok ? "done" : "timeout");
  return ok ? 0 : 1;
}

int run_writer(const ProbeOptions& o, Probes& probes, ProbeLog& log) {
  const auto start = Clock::now();
  if (o.wait_incompatible) return run_until_incompatible(o, probes, log);
  if (o.wait_match_s > 0) {
    const auto until = start + seconds(o.wait_match_s);
    if (!wait_until(until,
                    [&] { return all(probes, [](auto& p) { return p.matched_count() > 0; }); })) {
      log.line("timeout waiting for readers");
      return 1;
    }
  }
  for (int i = 0; i < o.count; ++i) {
    for (auto& p : probes) p->write(i);
    std::this_thread::sleep_for(std::chrono::milliseconds(o.period_ms));
  }
  log.line("written");
  // Linger: a signal (the test, or a launcher) or all readers leaving ends it early.
  const auto linger = Clock::now() + seconds(o.linger_s);
  wait_until(linger, [&] {
    return all(probes, [](auto& p) { return p.ever_matched() && p.matched_count() == 0; });
  });
  log.line("done");
  return 0;
}

int run_reader(const ProbeOptions& o, Probes& probes, ProbeLog& log) {
  if (o.wait_incompatible) return run_until_incompatible(o, probes, log);
  const auto timeout = Clock::now() + seconds(o.timeout_s);
  const bool ok =
      wait_until(timeout, [&] { return all(probes, [](auto& p) { return p.satisfied(); }); });
  if (ok) std::this_thread::sleep_for(std::chrono::milliseconds(o.settle_ms));
  for (const auto& p : probes) p->print_summary();
  const bool clean = all(probes, [](auto& p) { return !p.failed(); });
  log.line(!ok ? "timeout" : clean ? "done" : "mismatch");
  return !ok ? 1 : clean ? 0 : 3;
}

int run(const ProbeOptions& o) {
  ProbeLog log;
  const dds::QosProfile qos =
      o.qos_file.empty() ? dds::QosProfile{} : dds::load_qos_profiles(o.qos_file).at(o.profile);
  dds::Participant participant(o.participant);
  log.line("participant vendor=" + std::string(dds::to_string(participant.vendor())) + " domain=" +
           std::to_string(participant.domain_id()) + " guid=" + dds::to_string(participant.guid()));
  Probes probes;
  for (const auto& type : o.types) {
    probes.push_back(make_type_probe(type, participant, qos, o, log));
  }
  const int rc = o.role == Role::kWriter ? run_writer(o, probes, log) : run_reader(o, probes, log);
  probes.clear();  // endpoints before the participant
  return rc;
}

}  // namespace
}  // namespace vtt::probe

int main(int argc, char** argv) {
  std::signal(SIGINT, vtt::probe::on_signal);
  std::signal(SIGTERM, vtt::probe::on_signal);
  vtt::probe::ProbeOptions options;
  try {
    bool help = false;
    options =
        vtt::probe::parse_probe_options(std::vector<std::string>(argv + 1, argv + argc), help);
    if (help) {
      std::fputs(vtt::probe::kProbeUsage, stdout);
      for (const std::string& type : vtt::probe::all_probe_types())
        std::printf(" %s", type.c_str());
      std::fputs("\n", stdout);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_probe: %s (try --help)\n", e.what());
    return 2;
  }
  try {
    return vtt::probe::run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_probe: %s\n", e.what());
    return 1;
  }
}
