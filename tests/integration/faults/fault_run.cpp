#include "fault_run.hpp"

#include <stdlib.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "demo_monitor/run_summary.hpp"
#include "node/wire_time.hpp"
#include "truth_motion.hpp"

namespace vtt::faults {

namespace {

/// Sets the environment every node inherits, before anything is started: the domain and the
/// vendor XML (the launcher passes its environment on).
int leased_domain(const ::vtt::testing::DomainLease& lease, const std::string& vendor_xml) {
  ::setenv("ROS_DOMAIN_ID", std::to_string(lease.domain()).c_str(), 1);
  ::setenv("VTT_DDS_CONFIG", vendor_xml.c_str(), 1);
  return lease.domain();
}

dds::ParticipantOptions observer(const ::vtt::testing::DomainLease& lease,
                                 const std::string& vendor_xml, const char* name) {
  return {dds::Vendor::kCycloneDds, leased_domain(lease, vendor_xml), name, "/", vendor_xml};
}

std::vector<std::string> launch_args(const Arrangement& a, std::vector<std::string> args,
                                     const std::string& log_dir) {
  std::vector<std::string> all = {"--timeout",
                                  "240",
                                  "--log-dir",
                                  log_dir,
                                  kSource + "/bringup/test/faults.launch.yaml",
                                  std::string("planner_dds:=") + a.planner,
                                  std::string("tracker_dds:=") + a.tracker,
                                  std::string("plant_dds:=") + a.plant};
  all.insert(all.end(), args.begin(), args.end());
  return all;
}

std::string tail(const std::string& text, std::size_t n) {
  std::size_t pos = text.size();
  for (std::size_t k = 0; k <= n && pos != std::string::npos && pos > 0; ++k) {
    pos = text.rfind('\n', pos - 1);
  }
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

// The launcher's stdout/stderr never contain this: reading "until" it just drains the pipes.
constexpr const char* kNever = "\x01 faults: never printed \x01";

}  // namespace

FaultRun::FaultRun(const Arrangement& arrangement, std::vector<std::string> args,
                   const std::string& vendor_xml)
    : lease_(160, 10),
      monitor_({observer(lease_, vendor_xml, "faults_monitor"), kSource + "/config/qos/vtt.yaml"}),
      probe_(observer(lease_, vendor_xml, "faults_probe"), kSource + "/config/qos/vtt.yaml"),
      launch_(VTT_LAUNCH_EXE, launch_args(arrangement, std::move(args), logs_.path())) {}

void FaultRun::pump(double s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
  launch_.wait_for(kNever, s);
  // Once the launcher's pipes are closed wait_for returns at once: do not spin.
  std::this_thread::sleep_until(end);
}

bool FaultRun::wait_until(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    pump(0.02);
  }
  return true;
}

bool FaultRun::wait_moving(double robot_s, double timeout_s) {
  return wait_until(
      [&] {
        const demo::RunRecord r = monitor_.snapshot();
        return r.first_motion_ns > 0 &&
               seconds_between(r.first_motion_ns, r.last_truth_ns) >= robot_s;
      },
      timeout_s);
}

bool FaultRun::wait_speed(double speed, double timeout_s) {
  return wait_until(
      [&] {
        const std::vector<demo::TruthSample> truth = by_stamp(monitor_.snapshot().truth);
        if (truth.empty()) return false;
        const std::int64_t last = truth.back().stamp_ns;
        return max_speed(truth, last - 100'000'000, last) > speed;
      },
      timeout_s);
}

pid_t FaultRun::pid_of(const std::string& label, int nth, double timeout_s) {
  pid_t pid = -1;
  wait_until(
      [&] {
        pid = launch::testing::started_pid(launch_.err(), label, nth);
        return pid > 0;
      },
      timeout_s);
  return pid;
}

std::string FaultRun::lines_of(const std::string& label) const {
  const std::string prefix = "[" + label + "] ";
  std::string lines;
  for (const std::string* text : {&launch_.out(), &launch_.err()}) {
    std::istringstream in(*text);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind(prefix, 0) == 0) lines += line + "\n";
    }
  }
  return lines;
}

std::string FaultRun::context() const {
  const demo::RunSummary s = demo::summarize(monitor_.snapshot());
  return demo::to_text(s) + "\n--- launcher stderr (tail) ---\n" + tail(launch_.err(), 60) +
         "\n--- launcher stdout (tail) ---\n" + tail(launch_.out(), 40);
}

std::int64_t now_ns() { return node::wall_clock_ns(); }

}  // namespace vtt::faults
