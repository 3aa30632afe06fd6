// Rogue publishers against the real system: vtt_planner, vtt_tracker and vtt_plant run as real
// processes (vtt_launch, bringup/demo.launch.yaml) on loopback, and the test process joins the
// domain as a rogue participant on the other vendor than the receiver (tubes: not the
// tracker's vendor; commands: not the plant's). While the robot drives, it publishes on the real
// topics every bad tube and command of rogue_cases.hpp, one at a time. Each must be refused
// with a diagnostic naming the offending value (the tracker: its log line and the
// last_tube_intake_refusal status key on /diagnostics; the plant: its log line and its
// refused.<kind> counter); afterwards every process is alive and still publishing, the tracker
// still follows the planner's plan, the robot reaches the goal, and every ground-truth sample
// of the whole run lies inside the real tube.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <sstream>

#include "../launch/launcher_process.hpp"
#include "../launch/temp_dir.hpp"
#include "../plant/domain_lease.hpp"
#include "../plant/plant_peer.hpp"
#include "../timing_rule.hpp"
#include "dds/messages/limits.hpp"
#include "demo_monitor/tube_containment.hpp"
#include "node/tracker_interface.hpp"
#include "rogue_cases.hpp"
#include "rogue_peer.hpp"
#include "system_watch.hpp"
#include "tracker/tube_intake.hpp"

namespace vtt::rogue::testing {
namespace {

using launch::testing::LauncherProcess;
using launch::testing::TempDir;
using plant_node::testing::PlantPeer;

const std::string kSource = VTT_SOURCE_DIR;
const std::string kVendorXml = kSource + "/config/dds/loopback.{vendor}.xml";
const std::string kQosFile = kSource + "/config/qos/vtt.yaml";

/// The rogue tests' domains: 170-179 (domain_lease.hpp).
constexpr int kFirstDomain = 170;
constexpr int kDomains = 10;
/// Plan ids and sequence numbers of the rogue's messages: far from the real ones, so every
/// log line names which message it is about.
constexpr std::uint64_t kFirstRoguePlan = 9'000'000;
constexpr std::uint64_t kFirstRogueSeq = 4'000'000'000;
/// Offered on /vtt/cmd: below the plant's requested command_deadline_s (80 ms).
constexpr std::chrono::milliseconds kRogueCommandDeadline{50};

struct Mix {
  const char* name;
  dds::Vendor planner, tracker, plant;
};

dds::Vendor other(dds::Vendor v) {
  return v == dds::Vendor::kFastDds ? dds::Vendor::kCycloneDds : dds::Vendor::kFastDds;
}

std::string tail(const std::string& text, std::size_t n = 40) {
  std::size_t pos = text.size();
  for (std::size_t k = 0; k <= n && pos != std::string::npos && pos > 0; ++k) {
    pos = text.rfind('\n', pos - 1);
  }
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

/// The first line of `label`'s output ("[label] ...") containing `text`, "" if none.
std::string line_with(const LauncherProcess& l, const std::string& label, const std::string& text) {
  const std::string prefix = "[" + label + "] ";
  for (const std::string* s : {&l.out(), &l.err()}) {
    for (std::size_t at = s->find(text); at != std::string::npos; at = s->find(text, at + 1)) {
      const std::size_t nl = s->rfind('\n', at);
      const std::size_t begin = nl == std::string::npos ? 0 : nl + 1;
      const std::size_t end = s->find('\n', at);
      std::string line = s->substr(begin, end == std::string::npos ? end : end - begin);
      if (line.starts_with(prefix)) return line;
    }
  }
  return "";
}

/// Reads the launcher's output until line_with(label, text) finds a line or `timeout_s` passes.
std::string wait_line(LauncherProcess& l, const std::string& label, const std::string& text,
                      double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    std::string line = line_with(l, label, text);
    if (!line.empty() || std::chrono::steady_clock::now() > end) return line;
    (void)l.wait_for("\x01 (pump only)", 0.1);  // never printed: just reads for 0.1 s
  }
}

bool contains_all(const std::string& text, const std::vector<std::string>& parts) {
  for (const std::string& p : parts) {
    if (text.find(p) == std::string::npos) return false;
  }
  return true;
}

/// The plant's status key for the plan it checks commands against (plant_topics.hpp, issue 7
/// defence in depth); absent from a plant that does not read the tube.
constexpr std::string_view kPlantTubePlanKey = "tube_plan_id";

/// What a rogue message cost the running system: the plant's safe stops and command deadline
/// misses and the tracker's pose timeouts since construction.
class LoadMarks {
 public:
  explicit LoadMarks(const SystemWatch& w)
      : watch_(w),
        stops_(w.count("/plant", plant_node::status_key::kSafeStops)),
        misses_(w.count("/plant", plant_node::status_key::kDeadlineMisses)),
        timeouts_(w.count("/tracker", tracker_node::status_key::kPoseTimeouts)) {}
  std::string since() const {
    return std::to_string(watch_.count("/plant", plant_node::status_key::kSafeStops) - stops_) +
           " safe stops, " +
           std::to_string(watch_.count("/plant", plant_node::status_key::kDeadlineMisses) -
                          misses_) +
           " command deadline misses, " +
           std::to_string(watch_.count("/tracker", tracker_node::status_key::kPoseTimeouts) -
                          timeouts_) +
           " tracker pose timeouts";
  }

 private:
  const SystemWatch& watch_;
  std::uint64_t stops_, misses_, timeouts_;
};

class RogueRun : public ::testing::TestWithParam<Mix> {
 protected:
  void SetUp() override {
    lease_.emplace(kFirstDomain, kDomains);
    ::setenv("ROS_DOMAIN_ID", std::to_string(lease_->domain()).c_str(), 1);
    ::setenv("VTT_DDS_CONFIG", kVendorXml.c_str(), 1);
  }

  dds::ParticipantOptions participant(dds::Vendor v, const std::string& name) const {
    return {v, lease_->domain(), name, "/", kVendorXml};
  }

  /// Publishes every bad tube; each must be refused by the tracker, which keeps the real plan.
  void send_tubes(RoguePeer& rogue, const SystemWatch& watch, LauncherProcess& launch,
                  const msg::Tube& real) {
    const std::string plan = std::to_string(real.plan_id);
    // The tube box holding the robot now (by its newest ground-truth sample).
    const auto robot_box = [&watch, &real] {
      const std::vector<demo::TruthSample> truth = watch.truth();
      demo::TubeContainment tube(real);
      const auto box = truth.empty()
                           ? std::nullopt
                           : tube.locate(truth.back().x, truth.back().y, truth.back().theta).box;
      return box.value_or(0);
    };
    for (const TubeCase& c : tube_cases(real, kFirstRoguePlan, 1'000'000, robot_box)) {
      SCOPED_TRACE("tube case: " + c.name);
      const std::uint64_t before = watch.count("/tracker", tracker_node::intake_key::kRefused);
      const LoadMarks load(watch);
      const auto t0 = std::chrono::steady_clock::now();
      rogue.send(c.make());
      const double sent_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // The diagnostics topic: the intake's counter and its last refusal.
      const bool refused = PlantPeer::wait_until(
          [&] {
            return watch.count("/tracker", tracker_node::intake_key::kRefused) > before &&
                   contains_all(watch.value("/tracker", tracker_node::intake_key::kLastRefusal),
                                c.expect);
          },
          30);
      EXPECT_TRUE(refused) << "last refusal on /diagnostics: "
                           << watch.value("/tracker", tracker_node::intake_key::kLastRefusal);
      // The tracker's log line.
      const std::string line = wait_line(launch, "tracker-2", c.expect.front(), 5);
      EXPECT_TRUE(contains_all(line, c.expect)) << "line: " << line << "\n" << tail(launch.out());
      EXPECT_EQ(watch.value("/tracker", tracker_node::status_key::kPlanId), plan);
      // The plant subscribes to the tube too (defence in depth) and reports the plan it checks
      // commands against; adopting a rogue tube would stop the robot for good.
      const std::string plant_plan = watch.value("/plant", kPlantTubePlanKey);
      EXPECT_TRUE(plant_plan.empty() || plant_plan == plan)
          << "the plant adopted rogue tube " << plant_plan
          << ": it then refuses every real command (components/plant tube check)";
      const double refused_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "[rogue] tube case \"" << c.name << "\": written in " << sent_s
                << " s, refused after " << refused_s << " s: " << line << "; meanwhile "
                << load.since() << std::endl;
    }
  }

  /// Publishes every bad command; each must be refused by the plant. Commands are best effort
  /// (config/qos/vtt.yaml): a sample written before the plant's reader has matched this writer
  /// on its side is dropped, as a real tracker's would be, so a case is sent again (at most
  /// kCommandTries times, 0.5 s apart) until the plant's counter for it moves. Adds to `sent`
  /// how many were sent of each kind: at most that many refusals of the kind are the rogue's.
  void send_commands(RoguePeer& rogue, const SystemWatch& watch, LauncherProcess& launch,
                     const msg::Command& old, ::vtt::testing::ProvokedRefusals& sent) {
    constexpr int kCommandTries = 10;
    ASSERT_TRUE(PlantPeer::wait_until([&] { return rogue.command_readers() >= 1; }, 30))
        << "the plant's command reader never matched the rogue writer";
    for (const CommandCase& c : command_cases(old, kFirstRogueSeq)) {
      SCOPED_TRACE("command case: " + c.name);
      const std::string key = std::string(plant_node::status_key::kRefusedPrefix) + c.kind;
      const std::uint64_t before = watch.count("/plant", key);
      bool counted = false;
      for (int k = 0; k < kCommandTries && !counted; ++k) {
        rogue.send(c.make());
        ++sent[c.kind];
        counted = PlantPeer::wait_until([&] { return watch.count("/plant", key) > before; }, 0.5);
      }
      EXPECT_TRUE(counted ||
                  PlantPeer::wait_until([&] { return watch.count("/plant", key) > before; }, 5))
          << key << " stayed at " << before << " after " << kCommandTries << " sends";
      const std::string line = wait_line(launch, "plant-3", c.expect.front(), 5);
      EXPECT_TRUE(contains_all(line, c.expect)) << "line: " << line << "\n" << tail(launch.err());
      std::cout << "[rogue] command case \"" << c.name << "\": refused: " << line << std::endl;
    }
  }

  std::optional<::vtt::testing::DomainLease> lease_;
};

/// Every stream still grows: the plant's ground truth, poses and status, the tracker's commands
/// and status.
void expect_still_publishing(const SystemWatch& watch) {
  const auto of = [](const Counts& c, const std::string& node) {
    const auto it = c.status.find(node);
    return it == c.status.end() ? std::size_t{0} : it->second;
  };
  const Counts before = watch.counts();
  const auto grew = [&] {
    const Counts now = watch.counts();
    return now.truth > before.truth && now.poses > before.poses && now.commands > before.commands &&
           of(now, "/plant") > of(before, "/plant") && of(now, "/tracker") > of(before, "/tracker");
  };
  EXPECT_TRUE(PlantPeer::wait_until(grew, 15)) << "a stream stopped";
}

/// Ground-truth samples of the whole run outside the real tube; expects a run's worth of them.
std::size_t truth_outside(const SystemWatch& watch, const msg::Tube& real) {
  demo::TubeContainment tube(real);
  std::size_t outside = 0;
  const std::vector<demo::TruthSample> truth = watch.truth();
  for (const demo::TruthSample& s : truth) {
    if (!tube.locate(s.x, s.y, s.theta).box) ++outside;
  }
  EXPECT_GT(truth.size(), 500u);
  EXPECT_EQ(outside, 0u) << "of " << truth.size() << " ground-truth samples";
  return outside;
}

TEST_P(RogueRun, EveryRogueMessageIsRefusedAndTheRobotStaysInTheRealTube) {
  const Mix mix = GetParam();
  SystemWatch watch(participant(dds::Vendor::kCycloneDds, "rogue_watch"), kQosFile);
  RoguePeer tube_rogue(participant(other(mix.tracker), "rogue_tubes"), kQosFile,
                       kRogueCommandDeadline);
  RoguePeer command_rogue(participant(other(mix.plant), "rogue_commands"), kQosFile,
                          kRogueCommandDeadline);
  TempDir logs;
  LauncherProcess launch(
      VTT_LAUNCH_EXE,
      {"--timeout", "150", "--log-dir", logs.path(), kSource + "/bringup/demo.launch.yaml",
       "planner_dds:=" + std::string(dds::to_string(mix.planner)),
       "tracker_dds:=" + std::string(dds::to_string(mix.tracker)),
       "plant_dds:=" + std::string(dds::to_string(mix.plant))});
  // The robot is on its way: the real tube is out and the plant has applied commands.
  ASSERT_TRUE(PlantPeer::wait_until(
      [&] {
        // The watch's own command reader may match the tracker later than its status reader
        // matches the plant (cross-vendor discovery): wait for real commands seen too.
        return !watch.tubes().empty() && watch.counts().commands >= 5 &&
               watch.count("/plant", plant_node::status_key::kAccepted) >= 25;
      },
      60))
      << tail(launch.err());
  const msg::Tube real = watch.tubes().front();
  ASSERT_GE(real.boxes.size(), 8u);
  ASSERT_FALSE(real.obstacles.empty());
  const msg::Command old = watch.commands().at(3);  // superseded long ago

  // Commands first: the huge tube at the end of the tube cases stops the robot for a while.
  ::vtt::testing::ProvokedRefusals rogue_commands;
  send_commands(command_rogue, watch, launch, old, rogue_commands);
  send_tubes(tube_rogue, watch, launch, real);

  // Every process alive and still publishing, the tracker on the planner's plan.
  for (const char* label : {"planner-1", "tracker-2", "plant-3"}) {
    const pid_t pid = launch::testing::started_pid(launch.err(), label);
    EXPECT_TRUE(pid > 0 && launch::testing::process_exists(pid)) << label << " pid " << pid;
  }
  EXPECT_EQ(launch::testing::count_of(launch.err(), "process has died"), 0) << tail(launch.err());
  expect_still_publishing(watch);
  EXPECT_EQ(watch.value("/tracker", tracker_node::status_key::kPlanId),
            std::to_string(real.plan_id));

  // The run ends at the goal (the plant exits 0, the launcher with it), inside the real tube.
  const int status = launch.wait(180);
  EXPECT_EQ(status, 0) << tail(launch.err()) << "\n" << tail(launch.out());
  EXPECT_EQ(watch.value("/plant", plant_node::status_key::kGoalReached), "true");
  const std::size_t outside = truth_outside(watch, real);
  // The real tracker's commands: refused only for timing (../timing_rule.hpp), the rogue's aside.
  const auto plant = watch.status("/plant");
  ASSERT_TRUE(plant.has_value());
  ::vtt::testing::expect_only_timing_refusals(::vtt::testing::refusal_counts(plant->values),
                                              tail(launch.err()), rogue_commands);
  std::cout << "[rogue] " << mix.name << ": " << watch.counts().truth << " ground-truth samples, "
            << outside << " outside the real tube; tracker refused "
            << watch.value("/tracker", tracker_node::intake_key::kRefused)
            << " tubes at intake; plant refused "
            << watch.value("/plant", plant_node::status_key::kRefused) << " commands; plant "
            << watch.value("/plant", plant_node::status_key::kSafeStops) << " safe stops, "
            << watch.value("/plant", plant_node::status_key::kDeadlineMisses)
            << " command deadline misses" << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Vendors, RogueRun,
                         ::testing::Values(
                             // Planner and plant on Fast DDS, tracker on Cyclone: rogue tubes Fast
                             // DDS -> Cyclone, rogue commands Cyclone -> Fast DDS.
                             Mix{"tubes_fastdds_commands_cyclonedds", dds::Vendor::kFastDds,
                                 dds::Vendor::kCycloneDds, dds::Vendor::kFastDds},
                             // The other way round.
                             Mix{"tubes_cyclonedds_commands_fastdds", dds::Vendor::kCycloneDds,
                                 dds::Vendor::kFastDds, dds::Vendor::kCycloneDds}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace vtt::rogue::testing
