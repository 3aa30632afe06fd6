#pragma once
// Fast DDS shared-memory files in /dev/shm, and which of them a dead process left behind: Fast
// DDS holds an flock on "<segment>_el" for as long as the segment's owner lives, so a lock file
// whose lock is free belongs to nobody.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace vtt::launch::testing {

/// Names of the files in /dev/shm now.
inline std::set<std::string> shm_files() {
  std::set<std::string> names;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator("/dev/shm", ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    names.insert(it->path().filename().string());
  }
  return names;
}

/// True while some process holds the flock of /dev/shm/`name`.
inline bool lock_held(const std::string& name) {
  const int fd = ::open(("/dev/shm/" + name).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return false;
  }
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

/// True for a Fast DDS lock file ("fastrtps_..._el").
inline bool fastdds_lock_file(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 && name.size() > 3 &&
         name.compare(name.size() - 3, 3, "_el") == 0;
}

/// Lock files created since `before` that still exist and whose owner is gone.
inline std::vector<std::string> new_zombies(const std::set<std::string>& before) {
  std::vector<std::string> zombies;
  for (const std::string& name : shm_files()) {
    if (fastdds_lock_file(name) && before.count(name) == 0 && !lock_held(name)) {
      zombies.push_back(name);
    }
  }
  return zombies;
}

/// Removes a zombie's lock file, segment and mutex (what `fastdds shm clean` does).
inline void remove_zombie(const std::string& lock_name) {
  const std::string base = lock_name.substr(0, lock_name.size() - 3);
  std::error_code ec;
  for (const std::string& f : {lock_name, base, "sem." + base + "_mutex"}) {
    std::filesystem::remove("/dev/shm/" + f, ec);
  }
}

}  // namespace vtt::launch::testing
