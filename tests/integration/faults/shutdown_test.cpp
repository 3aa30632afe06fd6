// SIGINT to the launcher in the middle of a run: every node stops on SIGINT within the
// launcher's first timeout (no SIGTERM, no SIGKILL), the launcher exits with 130
// (bringup/README.md: 128 + SIGINT), no process of the run is left, and no shared-memory file
// is left behind. Fast DDS runs here with its shared-memory transport on (the loopback XML plus
// an SHM transport), so that its /dev/shm files exist and the check can fail.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../launch/shm_files.hpp"
#include "fault_run.hpp"

namespace vtt::faults {
namespace {

using launch::testing::count_of;
using launch::testing::TempDir;

/// config/dds/loopback.fastdds.xml with Fast DDS's shared-memory transport added, and the
/// loopback Cyclone XML, as "<dir>/shm.{vendor}.xml".
std::string shm_vendor_xml(const TempDir& dir) {
  std::ifstream in(kSource + "/config/dds/loopback.fastdds.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string descriptors = "<transport_descriptors>";
  const std::string users = "<userTransports>";
  const auto d = xml.find(descriptors);
  const auto u = xml.find(users);
  if (d == std::string::npos || u == std::string::npos || u < d) return {};
  xml.insert(u + users.size(), "<transport_id>vtt_shm</transport_id>");
  xml.insert(d + descriptors.size(),
             "<transport_descriptor><transport_id>vtt_shm</transport_id><type>SHM</type>"
             "</transport_descriptor>");
  dir.write("shm.fastdds.xml", xml);
  std::filesystem::create_symlink(kSource + "/config/dds/loopback.cyclonedds.xml",
                                  dir.file("shm.cyclonedds.xml"));
  return dir.file("shm.{vendor}.xml");
}

std::size_t new_fastdds_files(const std::set<std::string>& before,
                              const std::set<std::string>& now) {
  std::size_t n = 0;
  for (const std::string& f : now) {
    if (f.rfind("fastrtps_", 0) == 0 && before.count(f) == 0) ++n;
  }
  return n;
}

class Shutdown : public ::testing::TestWithParam<Arrangement> {};

TEST_P(Shutdown, EveryNodeStopsOnSigintAndNothingIsLeft) {
  const TempDir dir;
  const std::string xml = shm_vendor_xml(dir);
  ASSERT_FALSE(xml.empty()) << "loopback.fastdds.xml changed: no <userTransports> to extend";
  const std::set<std::string> before = launch::testing::shm_files();
  FaultRun run(GetParam(), {}, xml);
  ASSERT_TRUE(run.wait_moving(2.0)) << run.context();
  std::vector<pid_t> pids;
  for (const char* label : {"planner-1", "tracker-2", "plant-3"}) pids.push_back(run.pid_of(label));
  const std::size_t shm_during = new_fastdds_files(before, launch::testing::shm_files());
  EXPECT_GT(shm_during, 0u) << "Fast DDS made no shared-memory files: the check below is void";

  const auto t0 = std::chrono::steady_clock::now();
  run.launch().signal(SIGINT);
  const int status = run.launch().wait(30);
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string& err = run.launch().err();
  EXPECT_EQ(status, 130) << run.context();
  EXPECT_EQ(count_of(err, "process has finished cleanly"), 3) << run.context();
  EXPECT_EQ(count_of(err, "SIGTERM"), 0) << run.context();
  EXPECT_EQ(count_of(err, "SIGKILL"), 0) << run.context();
  EXPECT_EQ(count_of(err, "last exit code 0"), 3) << run.context();
  EXPECT_NE(err.find("exit status 130: the launcher received SIGINT"), std::string::npos) << err;
  for (const pid_t pid : pids) {
    ASSERT_GT(pid, 0);
    EXPECT_FALSE(launch::testing::process_exists(pid)) << "pid " << pid << " is left";
  }
  const std::vector<std::string> zombies = launch::testing::new_zombies(before);
  EXPECT_TRUE(zombies.empty()) << zombies.size() << " shared-memory files left, e.g. "
                               << zombies.front();
  for (const std::string& z : zombies) launch::testing::remove_zombie(z);
  std::size_t iceoryx = 0;  // Cyclone's shared memory (iceoryx), if a config ever turns it on
  for (const std::string& f : launch::testing::shm_files()) {
    if (before.count(f) == 0 && (f.rfind("iceoryx", 0) == 0 || f.rfind("iox", 0) == 0)) ++iceoryx;
  }
  EXPECT_EQ(iceoryx, 0u);
  std::printf(
      "[faults] %s: SIGINT to exit %.3f s, %zu Fast DDS shm files during the run, %zu left\n",
      GetParam().name, took_s, shm_during, zombies.size());
  RecordProperty("shutdown_s", std::to_string(took_s));
}

INSTANTIATE_TEST_SUITE_P(Vendors, Shutdown, ::testing::Values(kMixed, kAllFastDds),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace vtt::faults
