#include "demo_monitor/child_launch.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vtt::demo {

namespace {

int decode(int wstatus) {
  if (WIFEXITED(wstatus)) return WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) return 128 + WTERMSIG(wstatus);
  return -1;
}

}  // namespace

ChildLaunch::ChildLaunch(const std::string& exe, const std::vector<std::string>& args) {
  std::vector<std::string> words{exe};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(words.size() + 1);
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::array<int, 2> out{-1, -1};
  std::array<int, 2> err{-1, -1};
  if (::pipe2(out.data(), O_CLOEXEC) != 0 || ::pipe2(err.data(), O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::dup2(out[1], STDOUT_FILENO);  // dup2 clears O_CLOEXEC on the copies
    ::dup2(err[1], STDERR_FILENO);
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the demo died before prctl took effect
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also from the parent: no race with an early signal()
  ::close(out[1]);
  ::close(err[1]);
  out_.fd = out[0];
  err_.fd = err[0];
  for (const int fd : {out_.fd, err_.fd}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

ChildLaunch::~ChildLaunch() {
  if (pid_ > 0 && !status_) {
    ::kill(-pid_, SIGKILL);
    int wstatus = 0;
    ::waitpid(pid_, &wstatus, 0);
  }
  for (const int fd : {out_.fd, err_.fd}) {
    if (fd >= 0) ::close(fd);
  }
}

std::optional<int> ChildLaunch::poll() {
  if (status_ || pid_ <= 0) return status_;
  int wstatus = 0;
  const pid_t r = ::waitpid(pid_, &wstatus, WNOHANG);
  if (r == pid_) status_ = decode(wstatus);
  return status_;
}

void ChildLaunch::read_lines(const LineSink& sink) {
  read_pipe(out_, false, sink);
  read_pipe(err_, true, sink);
}

void ChildLaunch::read_pipe(Pipe& pipe, bool from_stderr, const LineSink& sink) {
  if (pipe.fd < 0) return;
  const auto to_sink = [&](std::string_view line) { sink(line, from_stderr); };
  // Once the child has exited nothing more comes: read to the end, not only what is there.
  const bool to_end = status_.has_value();
  if (to_end) ::fcntl(pipe.fd, F_SETFL, ::fcntl(pipe.fd, F_GETFL) & ~O_NONBLOCK);
  std::array<char, 4096> buffer{};
  for (;;) {
    const ssize_t n = ::read(pipe.fd, buffer.data(), buffer.size());
    if (n > 0) {
      pipe.lines.feed(std::string_view(buffer.data(), static_cast<std::size_t>(n)), to_sink);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0 || (n < 0 && errno != EAGAIN)) {  // end of the stream (or a broken pipe)
      pipe.lines.flush(to_sink);
      ::close(pipe.fd);
      pipe.fd = -1;
    }
    return;  // EAGAIN: nothing more for now
  }
}

void ChildLaunch::signal(int signo) const {
  if (pid_ > 0 && !status_) ::kill(pid_, signo);
}

}  // namespace vtt::demo
