#include "launch/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <vector>

#include "launch/launch_error.hpp"

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX, not in a header

namespace vtt::launch {

namespace {

// environ with the overrides applied (later entries win), as "NAME=value" strings.
std::vector<std::string> child_environment(const std::vector<EnvVar>& overrides) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    env.emplace_back(*e);
  }
  for (const EnvVar& v : overrides) {
    const std::string prefix = v.name + "=";
    std::erase_if(env,
                  [&](const std::string& s) { return s.compare(0, prefix.size(), prefix) == 0; });
    env.push_back(prefix + v.value);
  }
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  out.reserve(strings.size() + 1);
  for (std::string& s : strings) {
    out.push_back(s.data());
  }
  out.push_back(nullptr);
  return out;
}

UniqueFd open_or_throw(const char* path, int flags) {
  UniqueFd fd(::open(path, flags | O_CLOEXEC));
  if (!fd.valid()) {
    throw LaunchError(std::string("cannot open ") + path + ": " + std::strerror(errno));
  }
  return fd;
}

void make_pipe(UniqueFd& read_end, UniqueFd& write_end) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw LaunchError(std::string("pipe2 failed: ") + std::strerror(errno));
  }
  read_end.reset(fds[0]);
  write_end.reset(fds[1]);
}

// Runs in the forked child: only async-signal-safe calls from here to exec.
[[noreturn]] void exec_child(pid_t parent, int in, int out, int err, int report, char** argv,
                             char** envp) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) {
    ::_exit(127);  // the launcher died before prctl took effect
  }
  for (int s = 1; s < NSIG; ++s) {
    if (s != SIGKILL && s != SIGSTOP) {
      ::signal(s, SIG_DFL);  // ignored dispositions would survive exec
    }
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::dup2(in, STDIN_FILENO);
  ::dup2(out, STDOUT_FILENO);
  ::dup2(err, STDERR_FILENO);
  ::execvpe(argv[0], argv, envp);
  const int e = errno;
  [[maybe_unused]] const ssize_t n = ::write(report, &e, sizeof e);
  ::_exit(127);
}

}  // namespace

SpawnedProcess spawn_process(const ChildCommand& cmd) {
  std::vector<std::string> args = cmd.argv;
  std::vector<std::string> env = child_environment(cmd.env);
  std::vector<char*> argv = pointers(args);
  std::vector<char*> envp = pointers(env);
  UniqueFd devnull = open_or_throw("/dev/null", O_RDONLY);
  SpawnedProcess p;
  UniqueFd out_w;
  UniqueFd err_w;
  UniqueFd report_r;
  UniqueFd report_w;
  make_pipe(p.out, out_w);
  make_pipe(p.err, err_w);
  make_pipe(report_r, report_w);

  // Block signals across fork so the child never runs the launcher's handlers.
  sigset_t all;
  sigset_t old;
  sigfillset(&all);
  ::sigprocmask(SIG_SETMASK, &all, &old);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    exec_child(parent, devnull.get(), out_w.get(), err_w.get(), report_w.get(), argv.data(),
               envp.data());
  }
  const int fork_errno = errno;
  ::sigprocmask(SIG_SETMASK, &old, nullptr);
  if (pid < 0) {
    throw LaunchError(cmd.label + ": fork failed: " + std::strerror(fork_errno));
  }
  ::setpgid(pid, pid);  // also here, so the group exists before we ever signal it
  out_w.reset();
  err_w.reset();
  report_w.reset();

  int exec_errno = 0;
  ssize_t n = 0;
  do {
    n = ::read(report_r.get(), &exec_errno, sizeof exec_errno);
  } while (n < 0 && errno == EINTR);
  if (n > 0) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    throw LaunchError(cmd.label + ": cannot execute " + cmd.argv[0] + ": " +
                      std::strerror(exec_errno));
  }
  ::fcntl(p.out.get(), F_SETFL, O_NONBLOCK);
  ::fcntl(p.err.get(), F_SETFL, O_NONBLOCK);
  p.pid = pid;
  return p;
}

}  // namespace vtt::launch
