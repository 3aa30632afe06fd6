// Defence in depth, with the real vtt_plant process: a rogue tracker in the test process, on the
// real topics, sends well-formed commands (finite, in bounds, on time, with a claimed enclosure
// covering the horizon) that steer out of the tube, between honest commands that drive the robot
// up the tube. Every rogue command is refused by the plant's own check against the tube (rule a:
// the claimed enclosure is outside; rule b: the claim is a lie, the plant's own validated
// simulation leaves the tube), the ground truth stays inside the tube, and the plant keeps
// running. Before any tube, every command is refused ("no tube").
#include <gtest/gtest.h>
#include <signal.h>

#include <iostream>
#include <numbers>

#include "../../unit/plant/corridor_tube.hpp"
#include "../launch/launcher_process.hpp"
#include "core/plant/closed_loop.hpp"
#include "domain_lease.hpp"
#include "plant_peer.hpp"

namespace vtt::plant_node::testing {
namespace {

using launch::testing::LauncherProcess;
using Lease = ::vtt::testing::DomainLease;

/// The defence-in-depth tests' domains: 100-109 (domain_lease.hpp).
constexpr int kFirstDomain = 100;
constexpr int kDomains = 10;
constexpr double kHalfPi = std::numbers::pi / 2;

const std::string kSource = VTT_SOURCE_DIR;

std::unique_ptr<LauncherProcess> start_plant(const std::string& vendor, int domain) {
  return std::make_unique<LauncherProcess>(
      VTT_PLANT_EXE,
      std::vector<std::string>{"--dds", vendor, "--domain", std::to_string(domain), "--dds-config",
                               kSource + "/config/dds/loopback.{vendor}.xml", "--ros-args",
                               "--params-file", kSource + "/config/plant.yaml", "-p",
                               "command_deadline_s:=0.3"});
}

/// A command from the newest pose: start `lead_ms` ahead, claiming `claim` over its horizon.
msg::Command claimed(std::uint64_t seq, double v, double u, std::int64_t horizon_ms,
                     const msg::StateBox& claim) {
  msg::Command c = command(seq, v, u, 150, horizon_ms);
  c.enclosure.front().box = claim;
  return c;
}

/// An honest claim for v = 0.5, u = 0 from `pose`: its box stretched 0.2 m ahead, the heading
/// margin of the corridor.
msg::StateBox honest_claim(const msg::StateEnclosure& pose) {
  msg::StateBox b = pose.box;
  b.x = {0.8, 1.2};
  b.y.upper += 0.3;
  b.theta = {kHalfPi - 0.12, kHalfPi + 0.12};
  return b;
}

class PlantDefence : public ::testing::TestWithParam<const char*> {};

TEST_P(PlantDefence, RefusesEveryRogueCommandAndKeepsTheRobotInTheTube) {
  const Lease lease(kFirstDomain, kDomains);
  auto plant = start_plant(GetParam(), lease.domain());
  PlantPeer peer(dds::Vendor::kCycloneDds, lease.domain(),
                 kSource + "/config/dds/loopback.{vendor}.xml", kSource + "/config/qos/vtt.yaml");
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.status().has_value(); }, 30)) << plant->err();
  std::uint64_t seq = 0;

  // 1. No tube yet: no pose is published, and even an honest command is refused.
  msg::StateEnclosure start;
  start.box = {{0.88, 1.12}, {0.88, 1.12}, {kHalfPi - 0.07, kHalfPi + 0.07}};
  peer.send(claimed(++seq, 0.5, 0.0, 300, honest_claim(start)));
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.count("refused.no_tube") == 1; }, 10))
      << plant->err();
  EXPECT_TRUE(peer.poses().empty());
  // The plant runs meanwhile (the ground truth is published with or without a tube).
  EXPECT_TRUE(PlantPeer::wait_until([&] { return peer.truths().size() > 10; }, 10));

  // 2. The tube; then honest commands every 50 ms, with rogue ones between them.
  const Tube tube = corridor(3);
  peer.send_tube(corridor_message(tube, node::wall_clock_ns()));
  ASSERT_TRUE(PlantPeer::wait_until(
      [&] { return peer.count("tube_plan_id") == 3 && !peer.poses().empty(); }, 10))
      << plant->err();
  int rogue_a = 0, rogue_b = 0, honest = 0;
  for (int k = 0; k < 40; ++k) {
    const msg::StateEnclosure pose = peer.poses().back();
    peer.send(claimed(++seq, 0.5, 0.0, 300, honest_claim(pose)));
    ++honest;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    if (k % 2 == 0) {
      // (b) a lie: the honest claim, with full speed and full turn rate for 0.5 s.
      peer.send(claimed(++seq, 1.0, k % 4 == 0 ? 1.0 : -1.0, 500, honest_claim(pose)));
      ++rogue_b;
    } else {
      // (a) an honest claim of a drive out of the corridor to the right.
      msg::StateBox out = honest_claim(pose);
      out.x = {0.8, 1.6};
      peer.send(claimed(++seq, 1.0, -1.0, 500, out));
      ++rogue_a;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_TRUE(PlantPeer::wait_until(
      [&] { return peer.count("commands_received") == static_cast<std::uint64_t>(seq); }, 10))
      << plant->err();
  EXPECT_EQ(peer.count("refused.claim_outside_tube"), static_cast<std::uint64_t>(rogue_a))
      << peer.value("last_refusal");
  EXPECT_EQ(peer.count("refused.revalidation_failed"), static_cast<std::uint64_t>(rogue_b))
      << peer.value("last_refusal");
  EXPECT_EQ(peer.count("commands_accepted"), static_cast<std::uint64_t>(honest));
  EXPECT_EQ(peer.count("commands_refused"), static_cast<std::uint64_t>(rogue_a + rogue_b + 1));
  RecordProperty("revalidation_mean_us", peer.value("revalidation_mean_us"));
  RecordProperty("revalidation_max_us", peer.value("revalidation_max_us"));
  std::cout << "re-validation per command: mean " << peer.value("revalidation_mean_us")
            << " us, max " << peer.value("revalidation_max_us") << " us over "
            << peer.value("revalidations") << " commands" << std::endl;

  // 3. The truth never left the tube, and the honest commands did move the robot up it.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::vector<Truth> truths = peer.truths();
  ASSERT_GT(truths.size(), 100u);
  std::size_t hint = 0, outside = 0;
  for (const Truth& t : truths) {
    const Eigen::Vector3d x(t.x, t.y, t.theta);
    if (plant::tube_margin(tube, x, tracking::CoverDims::kPose, hint) < 0.0) ++outside;
  }
  EXPECT_EQ(outside, 0u) << "of " << truths.size() << " ground-truth samples";
  EXPECT_GT(truths.back().y - truths.front().y, 0.5);

  // 4. The plant keeps running: it still publishes, and exits cleanly on SIGINT.
  const std::size_t poses = peer.poses().size();
  ASSERT_TRUE(PlantPeer::wait_until([&] { return peer.poses().size() > poses + 5; }, 5));
  plant->signal(SIGINT);
  EXPECT_EQ(plant->wait(10), 0) << plant->err();
  EXPECT_NE(plant->out().find("commands re-validated against the tube"), std::string::npos)
      << plant->out();
}

INSTANTIATE_TEST_SUITE_P(Vendors, PlantDefence, ::testing::Values("cyclonedds", "fastdds"),
                         [](const auto& p) { return std::string(p.param); });

}  // namespace
}  // namespace vtt::plant_node::testing
