// A Fast DDS node killed by SIGKILL leaves /dev/shm/fastrtps_* behind; vtt_launch must run
// `fastdds shm clean` so that nothing of it is left. The control run with --no-shm-clean
// shows that the check below does see such leftovers.

#include <signal.h>

#include <set>

#include "launch_test_fixture.hpp"
#include "shm_files.hpp"

namespace vtt::launch::testing {
namespace {

class FastDdsShmTest : public LaunchTest {
 protected:
  // Starts a Fast DDS node, SIGKILLs it once it runs; returns the zombies left afterwards.
  std::vector<std::string> kill_fastdds_node(std::vector<std::string> options) {
    const std::set<std::string> before = shm_files();
    // A domain of our own, so no other test shares (and keeps alive) our port files.
    const std::string domain = std::to_string(100 + ::getpid() % 100);
    auto l = launch("launch:\n  - node: {exec: vtt_fake_fastdds_node, name: dds, args: \"" +
                        domain + "\", dds: fastdds}\n",
                    std::move(options));
    EXPECT_TRUE(l->wait_for("[dds-1] ready", 60)) << l->err();
    const std::set<std::string> during = shm_files();
    EXPECT_GT(during.size(), before.size()) << "the node made no shared-memory files";
    ::kill(started_pid(l->err(), "dds-1"), SIGKILL);
    EXPECT_EQ(l->wait(60), 1) << l->err();  // killed without respawn: a failed run
    err_ = l->err();
    return new_zombies(before);
  }
  std::string err_;
};

TEST_F(FastDdsShmTest, LauncherCleansSharedMemoryOfAKilledNode) {
  const std::vector<std::string> zombies = kill_fastdds_node({});
  EXPECT_TRUE(zombies.empty()) << zombies.size() << " leftovers, e.g. " << zombies.front();
  EXPECT_NE(err_.find("fastdds shm clean: shm.clean:"), std::string::npos) << err_;
  for (const std::string& z : zombies) {
    remove_zombie(z);
  }
}

TEST_F(FastDdsShmTest, WithoutTheCleanUpLeftoversRemain) {
  const std::vector<std::string> zombies = kill_fastdds_node({"--no-shm-clean"});
  EXPECT_FALSE(zombies.empty());
  EXPECT_EQ(err_.find("fastdds shm clean"), std::string::npos) << err_;
  for (const std::string& z : zombies) {
    remove_zombie(z);  // what the launcher would have done
  }
}

}  // namespace
}  // namespace vtt::launch::testing
