#include "probe_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <stdexcept>

extern char** environ;  // NOLINT: POSIX

namespace vtt::test {

ProbeProcess::ProbeProcess(const std::string& program, const std::vector<std::string>& args) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<std::string> argv_storage{program};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw std::runtime_error("cannot start " + program);
  }
  reader_ = std::thread([this, fd = fds[0]] { collect(fd); });
}

ProbeProcess::~ProbeProcess() {
  if (!status_) {
    kill(pid_, SIGKILL);
    wait_exit(std::chrono::seconds(10));
  }
  if (reader_.joinable()) reader_.join();
}

void ProbeProcess::collect(int fd) {
  std::string pending;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    pending.append(buffer, static_cast<std::size_t>(n));
    std::size_t nl = 0;
    while ((nl = pending.find('\n')) != std::string::npos) {
      const std::lock_guard<std::mutex> lock(mutex_);
      lines_.push_back(pending.substr(0, nl));
      pending.erase(0, nl + 1);
      changed_.notify_all();
    }
  }
  close(fd);
  const std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

std::optional<std::string> ProbeProcess::wait_for_line(const std::string& text,
                                                       std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  std::optional<std::string> found;
  changed_.wait_for(lock, timeout, [&] {
    for (const auto& l : lines_) {
      if (l.find(text) != std::string::npos) {
        found = l;
        return true;
      }
    }
    return closed_;
  });
  return found;
}

std::optional<int> ProbeProcess::wait_exit(std::chrono::milliseconds timeout) {
  if (status_) return status_;
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return status_;
    }
    if (std::chrono::steady_clock::now() >= until) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      status_ = 128 + SIGKILL;
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void ProbeProcess::kill_now() { kill(pid_, SIGKILL); }

void ProbeProcess::interrupt() { kill(pid_, SIGINT); }

std::vector<std::string> ProbeProcess::lines() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return lines_;
}

std::vector<std::string> ProbeProcess::lines_with(const std::vector<std::string>& parts) const {
  std::vector<std::string> out;
  for (const auto& l : lines()) {
    if (std::all_of(parts.begin(), parts.end(),
                    [&](const std::string& p) { return l.find(p) != std::string::npos; })) {
      out.push_back(l);
    }
  }
  return out;
}

std::string ProbeProcess::transcript() const {
  std::string out;
  for (const auto& l : lines()) out += "  | " + l + "\n";
  return out;
}

double line_time_ms(const std::string& line) { return std::stod(line); }

}  // namespace vtt::test
