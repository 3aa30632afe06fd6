#include "launcher_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <stdexcept>

namespace vtt::launch::testing {

LauncherProcess::LauncherProcess(const std::string& exe, const std::vector<std::string>& args) {
  int out[2];
  int err[2];
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe2 failed");
  }
  std::vector<std::string> strings{exe};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : strings) {
    argv.push_back(s.data());
  }
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ == 0) {
    ::setpgid(0, 0);
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(err[1], STDERR_FILENO);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  out_fd_ = out[0];
  err_fd_ = err[0];
}

LauncherProcess::~LauncherProcess() {
  if (!exited_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int st = 0;
    ::waitpid(pid_, &st, 0);
  }
  if (out_fd_ >= 0) {
    ::close(out_fd_);
  }
  if (err_fd_ >= 0) {
    ::close(err_fd_);
  }
}

bool LauncherProcess::pump(int timeout_ms) {
  pollfd fds[2] = {{out_fd_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
  if (out_fd_ < 0 && err_fd_ < 0) {
    return false;
  }
  if (::poll(fds, 2, timeout_ms) <= 0) {
    return true;
  }
  char buf[65536];
  int* fd_of[2] = {&out_fd_, &err_fd_};
  std::string* text_of[2] = {&out_, &err_};
  for (int i = 0; i < 2; ++i) {
    if (*fd_of[i] < 0 || (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) {
      continue;
    }
    const ssize_t n = ::read(*fd_of[i], buf, sizeof buf);
    if (n > 0) {
      text_of[i]->append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      ::close(*fd_of[i]);
      *fd_of[i] = -1;
    }
  }
  return true;
}

bool LauncherProcess::wait_for(const std::string& text, double timeout_s, int count) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (count_of(out_, text) + count_of(err_, text) < count) {
    if (std::chrono::steady_clock::now() > end || !pump(50)) {
      return count_of(out_, text) + count_of(err_, text) >= count;
    }
  }
  return true;
}

void LauncherProcess::signal(int signo) const { ::kill(pid_, signo); }

int LauncherProcess::wait(double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!exited_) {
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      exited_ = true;
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      break;
    }
    if (std::chrono::steady_clock::now() > end) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &st, 0);
      exited_ = true;
      status_ = -1;
      break;
    }
    pump(20);
  }
  // Output written just before the exit is still in the pipes.
  const auto drain_end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (pump(20) && std::chrono::steady_clock::now() < drain_end) {
  }
  return status_;
}

int count_of(const std::string& hay, const std::string& needle) {
  int n = 0;
  for (size_t pos = hay.find(needle); pos != std::string::npos;
       pos = hay.find(needle, pos + needle.size())) {
    ++n;
  }
  return n;
}

bool process_exists(pid_t pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

pid_t started_pid(const std::string& launcher_err, const std::string& label, int nth) {
  const std::string key = "[INFO] [" + label + "]: process started with pid [";
  size_t pos = 0;
  for (int i = 0; i < nth; ++i) {
    pos = launcher_err.find(key, i == 0 ? 0 : pos + 1);
    if (pos == std::string::npos) {
      return -1;
    }
  }
  return static_cast<pid_t>(std::stol(launcher_err.substr(pos + key.size())));
}

}  // namespace vtt::launch::testing
