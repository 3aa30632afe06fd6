// A Fast DDS node killed by SIGKILL leaves /dev/shm/fastrtps_* behind; vtt_launch must run
// `fastdds shm clean` so that nothing of it is left. The control run with --no-shm-clean
// shows that the check below does see such leftovers.

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "launch_test_fixture.hpp"

namespace vtt::launch::testing {
namespace {

namespace fs = std::filesystem;

std::set<std::string> shm_files() {
  std::set<std::string> names;
  std::error_code ec;
  for (auto it = fs::directory_iterator("/dev/shm", ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    names.insert(it->path().filename().string());
  }
  return names;
}

// Fast DDS holds an flock on "<segment>_el" for as long as the segment's owner lives.
bool lock_held(const std::string& name) {
  const int fd = ::open(("/dev/shm/" + name).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return false;
  }
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

// Lock files created since `before` that still exist and whose owner is gone.
std::vector<std::string> new_zombies(const std::set<std::string>& before) {
  std::vector<std::string> zombies;
  for (const std::string& name : shm_files()) {
    const bool lock_file = name.rfind("fastrtps_", 0) == 0 && name.size() > 3 &&
                           name.compare(name.size() - 3, 3, "_el") == 0;
    if (lock_file && before.count(name) == 0 && !lock_held(name)) {
      zombies.push_back(name);
    }
  }
  return zombies;
}

void remove_zombie(const std::string& lock_name) {
  const std::string base = lock_name.substr(0, lock_name.size() - 3);
  std::error_code ec;
  for (const std::string& f : {lock_name, base, "sem." + base + "_mutex"}) {
    fs::remove("/dev/shm/" + f, ec);
  }
}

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
