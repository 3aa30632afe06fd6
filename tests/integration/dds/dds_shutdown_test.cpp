// Fast DDS with its default transports (shared memory between local Fast DDS processes): a
// normal exit leaves nothing in /dev/shm; a SIGKILLed process does leave segments, which shows
// the check can fail (the test then removes exactly those files).
#include <dirent.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "probe_test_support.hpp"

namespace vtt::test {
namespace {

using std::chrono::seconds;
namespace fs = std::filesystem;

std::set<std::string> fastdds_shm_files() {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator("/dev/shm")) {
    const std::string name = e.path().filename().string();
    if (name.find("fastrtps_") != std::string::npos) out.insert(name);
  }
  return out;
}

// Names of /dev/shm files some live process still maps (other users of Fast DDS on this machine).
std::set<std::string> mapped_shm_files() {
  std::set<std::string> out;
  for (const auto& proc : fs::directory_iterator("/proc")) {
    std::ifstream maps(proc.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) out.insert(line.substr(at + 9));
    }
  }
  return out;
}

// Files created since `before` that no live process maps: what a run left behind. Port files
// of our domain (fastrtps_port<7400 + 250 d + ...>) count even if mapped, since no other test
// uses the domain.
std::set<std::string> leftovers(const std::set<std::string>& before) {
  const auto mapped = mapped_shm_files();
  std::set<std::string> out;
  for (const auto& f : fastdds_shm_files()) {
    if (before.count(f) == 0 && mapped.count(f) == 0) out.insert(f);
  }
  return out;
}

std::vector<std::string> shm_args(int domain) {
  return {"--dds-config", VTT_SOURCE_DIR "/config/dds/default.fastdds.xml", "--domain",
          std::to_string(domain)};
}

TEST(FastDdsShutdown, NormalExitLeavesNoSharedMemory) {
  const auto before = fastdds_shm_files();
  auto args_r = shm_args(208);
  args_r.insert(args_r.end(), {"--role", "reader", "--type", "Tube", "--profile", "exchange",
                               "--count", "3", "--timeout-s", "30"});
  auto args_w = shm_args(208);
  args_w.insert(args_w.end(), {"--role", "writer", "--type", "Tube", "--profile", "exchange",
                               "--count", "3", "--wait-match-s", "20", "--linger-s", "30"});
  auto reader = start_probe("fastdds", 208, args_r);
  auto writer = start_probe("fastdds", 208, args_w);
  ASSERT_TRUE(writer->wait_for_line(" ready ", seconds(20)));
  EXPECT_NE(fastdds_shm_files(), before)
      << "Fast DDS created no shared memory: the check below would prove nothing";
  EXPECT_EQ(reader->wait_exit(seconds(45)), 0) << reader->transcript();
  writer->interrupt();  // the reader is done; a clean stop, as ros2 launch does it
  EXPECT_EQ(writer->wait_exit(seconds(30)), 0) << writer->transcript();
  const auto left = leftovers(before);
  std::string names;
  for (const auto& f : left) names += f + " ";
  EXPECT_TRUE(left.empty()) << "left in /dev/shm: " << names;
}

TEST(FastDdsShutdown, KilledProcessLeavesSegmentsThatTheCheckSees) {
  const auto before = fastdds_shm_files();
  auto args = shm_args(209);
  args.insert(args.end(), {"--role", "writer", "--type", "Tube", "--profile", "exchange", "--count",
                           "1", "--wait-match-s", "0", "--linger-s", "30"});
  auto writer = start_probe("fastdds", 209, args);
  ASSERT_TRUE(writer->wait_for_line(" written", seconds(20))) << writer->transcript();
  writer->kill_now();
  writer->wait_exit(seconds(10));
  const auto left = leftovers(before);
  EXPECT_FALSE(left.empty()) << "SIGKILL left nothing: Fast DDS cleans up differently than "
                                "measured (dds-facts.md)";
  for (const auto& f : left) fs::remove(fs::path("/dev/shm") / f);
}

}  // namespace
}  // namespace vtt::test
