// The plant as a real process: a test participant plays the tracker on the real topics and
// checks, from the ground truth and the plant's status, that bad commands (late, expired, out
// of bounds, non-finite, old) are refused and change nothing, that valid ones move the robot,
// that silence brakes it at once, that it resumes, that the goal ends the run with status 0,
// and that SIGINT ends it cleanly.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>

#include "../launch/launcher_process.hpp"
#include "../launch/temp_dir.hpp"
#include "../stall_probe.hpp"
#include "../timing_rule.hpp"
#include "domain_lease.hpp"
#include "plant_peer.hpp"

namespace vtt::plant_node::testing {
namespace {

using launch::testing::LauncherProcess;
using launch::testing::TempDir;
using Lease = ::vtt::testing::DomainLease;
using ::vtt::testing::expect_deadline_misses_explained;
using ::vtt::testing::expect_only_timing_refusals;
using ::vtt::testing::refusal_counts;

/// The plant tests' domains: 140-149, one per running test (domain_lease.hpp).
constexpr int kFirstDomain = 140;
constexpr int kDomains = 10;

const std::string kSource = VTT_SOURCE_DIR;

std::string vendor_xml() { return kSource + "/config/dds/loopback.{vendor}.xml"; }

/// vtt_plant on `vendor` in `domain` with config/plant.yaml and `params` (-p overrides).
std::unique_ptr<LauncherProcess> start_plant(const std::string& vendor, int domain,
                                             const std::vector<std::string>& params,
                                             const std::string& scenario = "") {
  std::vector<std::string> args = {"--dds",        vendor,      "--domain", std::to_string(domain),
                                   "--dds-config", vendor_xml()};
  if (!scenario.empty()) args.insert(args.end(), {"--scenario", scenario});
  args.insert(args.end(), {"--ros-args", "--params-file", kSource + "/config/plant.yaml"});
  for (const std::string& p : params) args.insert(args.end(), {"-p", p});
  return std::make_unique<LauncherProcess>(VTT_PLANT_EXE, args);
}

bool stationary(const std::vector<Truth>& t, std::int64_t from_ns) {
  std::optional<Truth> first;
  for (const Truth& s : t) {
    if (s.stamp_ns < from_ns) continue;
    if (!first) first = s;
    if (s.x != first->x || s.y != first->y || s.theta != first->theta) return false;
  }
  return first.has_value();
}

/// The stamp of the last ground-truth sample that differs from its predecessor (0: none).
std::int64_t last_motion_ns(const std::vector<Truth>& t) {
  std::int64_t last = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i].x != t[i - 1].x || t[i].y != t[i - 1].y || t[i].theta != t[i - 1].theta) {
      last = t[i].stamp_ns;
    }
  }
  return last;
}

/// The plant's worst pose delay [ms]: how long the plant itself was kept off the CPU.
double max_pose_lateness_ms(const PlantPeer& peer) {
  return std::strtod(peer.value(std::string(status_key::kMaxPoseLateness)).c_str(), nullptr);
}

/// The plant's refusals for timing so far (../timing_rule.hpp).
std::uint64_t timing_refusals(const PlantPeer& peer) {
  std::uint64_t n = 0;
  for (const std::string_view reason : ::vtt::testing::kTimingRefusals) {
    n += peer.count(std::string(status_key::kRefusedPrefix) + std::string(reason));
  }
  return n;
}

/// Sends command(seq, v, 0, lead_ms, horizon_ms) until the plant accepts one: a command that a
/// stall of the machine made late is timing (../timing_rule.hpp), reported, and a fresh one is
/// sent; any other verdict ends it. The verdict is read from the plant's status (every 0.2 s).
bool send_until_accepted(PlantPeer& peer, std::uint64_t& seq, double v, std::int64_t lead_ms,
                         std::int64_t horizon_ms) {
  constexpr int kTries = 5;
  for (int k = 0; k < kTries; ++k) {
    const std::uint64_t received = peer.count("commands_received");
    const std::uint64_t timing = timing_refusals(peer);
    peer.send(command(++seq, v, 0.0, lead_ms, horizon_ms));
    if (!PlantPeer::wait_until([&] { return peer.count("commands_received") > received; }, 10)) {
      return false;
    }
    if (peer.count("commands_accepted") > 0) return true;
    if (timing_refusals(peer) == timing) return false;
    std::cout << "[ TIMING   ] " << peer.value("last_refusal") << ": sent again" << std::endl;
  }
  return false;
}

/// Phase 1 of the refusal test: seven bad commands, each refused for its own reason, and the
/// robot does not move.
void send_only_bad_commands(PlantPeer& peer, std::uint64_t& seq, LauncherProcess& plant) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  peer.send(command(++seq, 0.5, 0.0, -20, 300));    // late: started 20 ms ago
  peer.send(command(++seq, 0.5, 0.0, -2000, 300));  // expired
  peer.send(command(++seq, 3.0, 0.0, 150, 300));    // v out of bounds
  peer.send(command(++seq, 0.5, -7.0, 150, 300));   // u out of bounds
  peer.send(command(++seq, nan, 0.0, 150, 300));    // non-finite
  peer.send(command(++seq, 0.5, std::numeric_limits<double>::infinity(), 150, 300));
  peer.send(command(++seq, 0.5, 0.0, 5000, 300));  // too far ahead
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("commands_received") >= 7; }, 10))
      << plant.err();
  EXPECT_EQ(peer.count("commands_accepted"), 0u);
  EXPECT_EQ(peer.count("refused.late"), 1u);
  EXPECT_EQ(peer.count("refused.expired"), 1u);
  EXPECT_EQ(peer.count("refused.out_of_bounds"), 2u);
  EXPECT_EQ(peer.count("refused.non_finite"), 2u);
  EXPECT_EQ(peer.count("refused.too_early"), 1u);
  EXPECT_TRUE(stationary(peer.truths(), 0)) << "a refused command moved the robot";
}

class PlantRefusal : public ::testing::TestWithParam<const char*> {};

TEST_P(PlantRefusal, RefusesBadCommandsStopsAtOnceWhenCommandsStopAndResumes) {
  const char* vendor = GetParam();
  const Lease lease(kFirstDomain, kDomains);
  const int domain = lease.domain();
  // A 300 ms deadline and commands sent every 50 ms, starting 150 ms ahead: a loaded machine
  // neither misses the deadline nor delivers a valid command late unless it stalls that long
  // (then the timing rule, ../timing_rule.hpp, reports it).
  constexpr double kDeadlineMs = 300;
  constexpr std::chrono::milliseconds kCommandPeriod{50};
  const ::vtt::testing::StallProbe stalls;
  auto plant = start_plant(
      vendor, domain,
      {"command_deadline_s:=" + std::to_string(kDeadlineMs * 1e-3), "max_run_time_s:=120.0"});
  PlantPeer peer(dds::Vendor::kCycloneDds, domain, vendor_xml(), kSource + "/config/qos/vtt.yaml");
  peer.send_tube(open_tube());
  ASSERT_TRUE(PlantPeer::wait_until(
      [&] { return peer.truths().size() > 3 && peer.count("tube_plan_id") == 1; }, 30))
      << plant->err();
  const Truth start = peer.truths().front();

  // 1. Bad commands alone: every one refused, the robot does not move.
  std::uint64_t seq = 100;
  send_only_bad_commands(peer, seq, *plant);

  // 2. Valid commands: the robot moves; bad ones in between change nothing.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const msg::Command first_valid = command(++seq, 0.5, 0.0, 150, 300);
  peer.send(first_valid);
  for (int k = 0; k < 20; ++k) {
    std::this_thread::sleep_for(kCommandPeriod);
    peer.send(command(++seq, 0.5, 0.1, 150, 300));
    if (k == 5) peer.send(first_valid);                          // a replay: old sequence
    if (k == 8) peer.send(command(++seq, 0.5, 0.0, -30, 300));   // late
    if (k == 11) peer.send(command(++seq, nan, nan, 150, 300));  // non-finite
  }
  const std::int64_t last_sent_ns = node::wall_clock_ns();
  ASSERT_TRUE(PlantPeer::wait_until(
      [&] { return peer.value("state") == "moving" || peer.count("safe_stops") > 0; }, 5));
  EXPECT_GE(peer.count("refused.old_sequence"), 1u);
  // The two sent late, and a valid one only if the machine stalled 150 ms (the timing rule,
  // ../timing_rule.hpp, judges every refusal at the end).
  EXPECT_GE(peer.count("refused.late"), 2u);
  EXPECT_EQ(peer.count("refused.non_finite"), 3u);
  expect_deadline_misses_explained(
      peer.count("command_deadline_misses"), {max_pose_lateness_ms(peer), stalls.worst_stall_ms()},
      kDeadlineMs, static_cast<double>(kCommandPeriod.count()), peer.value("last_refusal"));

  // 3. Silence: the deadline is missed and the plant brakes at once, before the window of the
  // last command would have ended (sent at last_sent_ns, it ran until last_sent_ns + 450 ms).
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("command_deadline_misses") == 1; }, 10))
      << plant->err();
  EXPECT_NE(peer.value("state").find("deadline missed"), std::string::npos) << peer.value("state");
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const std::vector<Truth> after_stop = peer.truths();
  const std::int64_t stopped_ns = last_motion_ns(after_stop);
  ASSERT_GT(stopped_ns, 0) << "the robot never moved";
  EXPECT_GT(std::hypot(after_stop.back().x - start.x, after_stop.back().y - start.y), 0.2);
  EXPECT_TRUE(stationary(after_stop, stopped_ns));
  const double stop_after_s = static_cast<double>(stopped_ns - last_sent_ns) * 1e-9;
  RecordProperty("stop_after_last_command_ms", std::to_string(stop_after_s * 1e3));
  EXPECT_LT(stop_after_s, 0.45) << "stopped only when the last command expired";

  // 4. Valid commands again: it resumes (the first ones may fall in the cancelled window).
  for (int k = 0; k < 12; ++k) {
    peer.send(command(++seq, 0.5, 0.0, 150, 300));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("resumes") >= 1; }, 5))
      << peer.value("state") << " " << peer.value("last_refusal");
  EXPECT_GT(last_motion_ns(peer.truths()), stopped_ns);
  // Nothing refused but what was sent to be refused, and timing (the first commands of step 4
  // may fall in the window the brake cancelled).
  const auto status = peer.status();
  ASSERT_TRUE(status.has_value());
  expect_only_timing_refusals(refusal_counts(status->values), plant->err(),
                              {{"late", 2},
                               {"expired", 1},
                               {"out_of_bounds", 2},
                               {"non_finite", 3},
                               {"too_early", 1},
                               {"old_sequence", 1}});

  // 5. SIGINT: a clean exit, promptly.
  plant->signal(SIGINT);
  EXPECT_EQ(plant->wait(10), 0) << plant->err();
  EXPECT_NE(plant->out().find("shutdown requested"), std::string::npos) << plant->out();
}

INSTANTIATE_TEST_SUITE_P(Vendors, PlantRefusal, ::testing::Values("cyclonedds", "fastdds"),
                         [](const auto& p) { return std::string(p.param); });

TEST(PlantProcess, StopsWhenTheOnlyCommandExpires) {
  const Lease lease(kFirstDomain, kDomains);
  // A deadline longer than the test: only the command's own window can stop the robot.
  auto plant = start_plant("cyclonedds", lease.domain(), {"command_deadline_s:=30.0"});
  PlantPeer peer(dds::Vendor::kCycloneDds, lease.domain(), vendor_xml(),
                 kSource + "/config/qos/vtt.yaml");
  peer.send_tube(open_tube());
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("tube_plan_id") == 1; }, 30))
      << plant->err();
  std::uint64_t seq = 0;
  ASSERT_TRUE(send_until_accepted(peer, seq, 0.8, 150, 400)) << peer.value("last_refusal");
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("safe_stops") == 1; }, 10))
      << plant->err();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::vector<Truth> t = peer.truths();
  const Truth& a = t.front();
  const Truth& b = t.back();
  // 0.4 s at 0.8 m/s (1 + d), |d| <= 0.02: 0.3136 to 0.3264 m.
  const double travelled = std::hypot(b.x - a.x, b.y - a.y);
  EXPECT_GT(travelled, 0.31);
  EXPECT_LT(travelled, 0.33);
  EXPECT_EQ(peer.count("command_deadline_misses"), 0u);
  EXPECT_NE(peer.value("state").find("expired"), std::string::npos) << peer.value("state");
  plant->signal(SIGINT);
  EXPECT_EQ(plant->wait(10), 0) << plant->err();
}

class PlantTrackerGone : public ::testing::TestWithParam<const char*> {};

TEST_P(PlantTrackerGone, StopsAtOnceWhenTheTrackerGoesAway) {
  // Long deadline and horizon: only the writer's disappearance can stop the robot early. A
  // Cyclone reader learns it from the writer's removal at once; a Fast DDS reader of a Cyclone
  // writer only when the liveliness lease (500 ms, QoS "command") expires.
  const char* vendor = GetParam();
  const Lease lease(kFirstDomain, kDomains);
  const int domain = lease.domain();
  auto plant =
      start_plant(vendor, domain, {"command_deadline_s:=30.0", "max_command_horizon_s:=3.0"});
  PlantPeer peer(dds::Vendor::kCycloneDds, domain, vendor_xml(), kSource + "/config/qos/vtt.yaml");
  peer.send_tube(open_tube());
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("tube_plan_id") == 1; }, 30))
      << plant->err();
  std::uint64_t seq = 0;
  ASSERT_TRUE(send_until_accepted(peer, seq, 0.5, 100, 3000)) << peer.value("last_refusal");
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.value("state") == "moving"; }, 10));
  const std::int64_t dropped_ns = node::wall_clock_ns();
  peer.drop_command_writer();
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("tracker_lost") == 1; }, 10))
      << plant->err() << "\nstate: " << peer.value("state");
  EXPECT_NE(peer.value("state").find("gone"), std::string::npos) << peer.value("state");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::vector<Truth> t = peer.truths();
  const std::int64_t stopped_ns = last_motion_ns(t);
  EXPECT_TRUE(stationary(t, stopped_ns));
  // The command's window ran until 3 s after it was sent; the plant stopped long before.
  const double stop_after_s = static_cast<double>(stopped_ns - dropped_ns) * 1e-9;
  RecordProperty("stop_after_writer_gone_ms", std::to_string(stop_after_s * 1e3));
  EXPECT_LT(stop_after_s, 1.5);
  EXPECT_EQ(peer.count("command_deadline_misses"), 0u);
  plant->signal(SIGINT);
  EXPECT_EQ(plant->wait(10), 0) << plant->err();
}

INSTANTIATE_TEST_SUITE_P(Vendors, PlantTrackerGone, ::testing::Values("cyclonedds", "fastdds"),
                         [](const auto& p) { return std::string(p.param); });

TEST(PlantProcess, ReportsTheGoalAndExitsWithStatusZero) {
  const Lease lease(kFirstDomain, kDomains);
  // A scenario whose goal contains the start box: the braked robot is in the goal at once.
  TempDir dir;
  std::ifstream in(kSource + "/config/scenarios/reference.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string goal = "goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}";
  ASSERT_NE(yaml.find(goal), std::string::npos);
  yaml.replace(yaml.find(goal), goal.size(), "goal: {x: [0.5, 1.5], y: [0.5, 1.5], theta: any}");
  const std::string scenario = dir.write("goal_at_start.yaml", yaml);
  // The peer first, and a linger of 2 s: on a loaded machine discovery took over 1 s, and the
  // plant (goal reached at once) had exited before the peer saw any status.
  PlantPeer peer(dds::Vendor::kCycloneDds, lease.domain(), vendor_xml(),
                 kSource + "/config/qos/vtt.yaml");
  auto plant = start_plant("fastdds", lease.domain(), {"linger_s:=2.0"}, scenario);
  EXPECT_EQ(plant->wait(30), 0) << plant->err();
  EXPECT_NE(plant->out().find("goal reached"), std::string::npos) << plant->out();
  EXPECT_EQ(peer.value("goal_reached"), "true");
}

TEST(PlantProcess, ExitsWithStatusOneWhenTheGoalIsNotReachedInTime) {
  const Lease lease(kFirstDomain, kDomains);
  auto plant = start_plant("cyclonedds", lease.domain(), {"max_run_time_s:=1.0"});
  EXPECT_EQ(plant->wait(30), 1) << plant->err();
  EXPECT_NE(plant->err().find("goal not reached"), std::string::npos) << plant->err();
}

TEST(PlantProcess, ALongerTubeExtendsTheRunLimitToTwiceItsDuration) {
  // max_run_time_s 1 s, a tube of 3 s: the plant gives up 6 s after the tube, not after 1 s.
  const Lease lease(kFirstDomain, kDomains);
  auto plant = start_plant("cyclonedds", lease.domain(), {"max_run_time_s:=1.0"});
  PlantPeer peer(dds::Vendor::kCycloneDds, lease.domain(), vendor_xml(),
                 kSource + "/config/qos/vtt.yaml");
  msg::Tube tube = open_tube();
  tube.boxes[0].time = {0.0, 3.0};
  peer.send_tube(tube);
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("tube_plan_id") == 1; }, 30))
      << plant->err();
  const auto received = std::chrono::steady_clock::now();
  EXPECT_EQ(plant->wait(60), 1) << plant->err();
  const double after_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - received).count();
  // The tube arrived before its status said so: at most 6 s from here, and at least 6 s minus
  // how late the status came (a status period of 0.2 s, a stall); old rule: ~0.5 s.
  EXPECT_GT(after_s, 4.0) << plant->err();
  EXPECT_LT(after_s, 20.0) << plant->err();
  EXPECT_NE(plant->err().find("twice the tube's duration"), std::string::npos) << plant->err();
}

TEST(PlantProcess, HelpAndConfigurationErrors) {
  LauncherProcess help(VTT_PLANT_EXE, {"--help"});
  EXPECT_EQ(help.wait(10), 0);
  EXPECT_NE(help.out().find("Usage: vtt_plant"), std::string::npos);
  EXPECT_NE(help.out().find("command_deadline_s"), std::string::npos);

  TempDir dir;
  const std::string params = dir.write("plant.yaml",
                                       "/plant:\n  ros__parameters:\n    scenario_file: x.yaml\n"
                                       "    qos_file: q.yaml\n    pose_period: 0.02\n");
  LauncherProcess bad(VTT_PLANT_EXE, {"--ros-args", "--params-file", params});
  EXPECT_EQ(bad.wait(10), 2);
  EXPECT_NE(bad.err().find(params + ":5:"), std::string::npos) << bad.err();
  EXPECT_NE(bad.err().find("unknown parameter \"pose_period\""), std::string::npos) << bad.err();

  LauncherProcess negative(
      VTT_PLANT_EXE,
      {"--ros-args", "--params-file", kSource + "/config/plant.yaml", "-p", "pose_period_s:=-1.0"});
  EXPECT_EQ(negative.wait(10), 2);
  EXPECT_NE(negative.err().find("pose_period_s"), std::string::npos) << negative.err();

  LauncherProcess unknown(VTT_PLANT_EXE, {"--frobnicate"});
  EXPECT_EQ(unknown.wait(10), 2);
  EXPECT_NE(unknown.err().find("--frobnicate"), std::string::npos) << unknown.err();
}

}  // namespace
}  // namespace vtt::plant_node::testing
