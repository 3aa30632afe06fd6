// A stand-in node for the launcher tests: prints what it is told to, exits when told to,
// and reacts to (or ignores) SIGINT/SIGTERM, reporting each signal with a CLOCK_MONOTONIC
// time stamp so a test can check the escalation order and spacing.

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace {

volatile sig_atomic_t g_sigint = 0;   // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
volatile sig_atomic_t g_sigterm = 0;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

extern "C" void on_sigint(int /*signo*/) { g_sigint = 1; }
extern "C" void on_sigterm(int /*signo*/) { g_sigterm = 1; }

struct Options {
  bool print_args = false;
  std::vector<std::string> print_env;
  int lines = 0;
  std::string text = "line";
  bool to_stderr = false;
  int partial = 0;
  std::string tail;  // written without '\n' just before exiting
  double exit_after = -1.0;
  int exit_code = 0;
  double abort_after = -1.0;
  bool ignore_sigint = false;
  bool ignore_sigterm = false;
  std::string pid_file;
  std::string count_file;
  std::string grandchild_file;
};

double monotonic_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void usage() {
  std::cout << "fake_node: test child of vtt_launch\n"
               "  --print-args --print-env NAME --lines N --text T --stderr --partial N\n"
               "  --tail T --exit-after S --exit-code C --abort-after S --ignore-sigint\n"
               "  --ignore-sigterm --pid-file F --count-file F --grandchild F\n"
               "Without --exit-after it runs until SIGINT/SIGTERM (then exits with --exit-code).\n";
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "fake_node: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help") {
      usage();
      std::exit(0);
    } else if (a == "--ros-args" || a == "--dds") {
      break;
    }  // the rest is the launcher's
    else if (a == "--print-args") {
      o.print_args = true;
    } else if (a == "--print-env") {
      o.print_env.push_back(next());
    } else if (a == "--lines") {
      o.lines = std::stoi(next());
    } else if (a == "--text") {
      o.text = next();
    } else if (a == "--stderr") {
      o.to_stderr = true;
    } else if (a == "--partial") {
      o.partial = std::stoi(next());
    } else if (a == "--tail") {
      o.tail = next();
    } else if (a == "--exit-after") {
      o.exit_after = std::stod(next());
    } else if (a == "--exit-code") {
      o.exit_code = std::stoi(next());
    } else if (a == "--abort-after") {
      o.abort_after = std::stod(next());
    } else if (a == "--ignore-sigint") {
      o.ignore_sigint = true;
    } else if (a == "--ignore-sigterm") {
      o.ignore_sigterm = true;
    } else if (a == "--pid-file") {
      o.pid_file = next();
    } else if (a == "--count-file") {
      o.count_file = next();
    } else if (a == "--grandchild") {
      o.grandchild_file = next();
    } else {
      std::cerr << "fake_node: unknown option " << a << "\n";
      std::exit(2);
    }
  }
  return o;
}

void write_raw(int fd, const std::string& s) {
  [[maybe_unused]] const ssize_t n = ::write(fd, s.data(), s.size());
}

// A helper process that ignores everything but SIGKILL and leaves the node's process group,
// as a badly behaved daemon would: the launcher must still find and stop it.
void spawn_grandchild(const std::string& pid_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setsid();
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    ::signal(SIGHUP, SIG_IGN);
    for (;;) {
      ::pause();
    }
  }
  std::ofstream(pid_file) << pid << "\n";
}

void print_startup(const Options& o, int argc, char** argv) {
  const int fd = o.to_stderr ? STDERR_FILENO : STDOUT_FILENO;
  if (o.print_args) {
    for (int i = 1; i < argc; ++i) {
      write_raw(fd, std::string("arg: ") + argv[i] + "\n");
    }
  }
  for (const std::string& name : o.print_env) {
    const char* v = std::getenv(name.c_str());
    write_raw(fd, "env " + name + "=" + (v != nullptr ? v : "<unset>") + "\n");
  }
  for (int i = 0; i < o.lines; ++i) {
    write_raw(fd, o.text + " " + std::to_string(i) + "\n");
  }
  // Each line in three writes with pauses: a launcher that forwards reads, not lines, tears it.
  for (int i = 0; i < o.partial; ++i) {
    write_raw(fd, "part-a ");
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    write_raw(fd, "part-b ");
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    write_raw(fd, "part-c " + std::to_string(i) + "\n");
  }
  write_raw(STDOUT_FILENO, "ready\n");
}

[[noreturn]] void finish(const Options& o) {
  if (!o.tail.empty()) {
    write_raw(STDOUT_FILENO, o.tail);
  }
  std::_Exit(o.exit_code);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  // "Ignoring" a signal still notices and reports it; it just does not end the process.
  ::signal(SIGINT, on_sigint);
  ::signal(SIGTERM, on_sigterm);
  if (!o.pid_file.empty()) {
    std::ofstream(o.pid_file) << ::getpid() << "\n";
  }
  if (!o.count_file.empty()) {
    std::ofstream(o.count_file, std::ios::app) << "start " << ::getpid() << "\n";
  }
  if (!o.grandchild_file.empty()) {
    spawn_grandchild(o.grandchild_file);
  }
  print_startup(o, argc, argv);
  const double start = monotonic_s();
  for (;;) {
    if (g_sigint != 0) {
      g_sigint = 0;
      char line[96];
      std::snprintf(line, sizeof line, "signal SIGINT t=%.6f%s\n", monotonic_s(),
                    o.ignore_sigint ? " ignored" : "");
      write_raw(STDOUT_FILENO, line);
      if (!o.ignore_sigint) {
        finish(o);
      }
    }
    if (g_sigterm != 0) {
      g_sigterm = 0;
      char line[96];
      std::snprintf(line, sizeof line, "signal SIGTERM t=%.6f%s\n", monotonic_s(),
                    o.ignore_sigterm ? " ignored" : "");
      write_raw(STDOUT_FILENO, line);
      if (!o.ignore_sigterm) {
        finish(o);
      }
    }
    const double elapsed = monotonic_s() - start;
    if (o.exit_after >= 0.0 && elapsed >= o.exit_after) {
      finish(o);
    }
    if (o.abort_after >= 0.0 && elapsed >= o.abort_after) {
      std::abort();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}
