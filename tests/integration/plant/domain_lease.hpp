#pragma once
// A DDS domain id for one test, exclusive on this machine: the first id of a range whose lock
// file (/tmp/vtt-dds-domain-<id>.lock) this process can flock. Fixed ids alone are not enough:
// the same test run at the same time from another build tree (a second checkout, CI next to a
// developer) would share the domain and read the other run's commands. The lock goes with the
// process, so a crashed test never leaves a domain taken.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

namespace vtt::testing {

class DomainLease {
 public:
  /// Takes a free id in [first, first + count), waiting up to `wait_s` for one.
  DomainLease(int first, int count, double wait_s = 600) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    for (;;) {
      for (int d = first; d < first + count; ++d) {
        const std::string path = "/tmp/vtt-dds-domain-" + std::to_string(d) + ".lock";
        const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
        if (fd < 0) continue;
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
          fd_ = fd;
          domain_ = d;
          return;
        }
        ::close(fd);
      }
      if (std::chrono::steady_clock::now() > end) {
        throw std::runtime_error("no free DDS domain in [" + std::to_string(first) + ", " +
                                 std::to_string(first + count) + ")");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
  ~DomainLease() { ::close(fd_); }
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;

  [[nodiscard]] int domain() const { return domain_; }

 private:
  int fd_ = -1;
  int domain_ = -1;
};

}  // namespace vtt::testing
