#include "launch/launch_options.hpp"

#include <cmath>
#include <cstdlib>

#include "launch/launch_error.hpp"

namespace vtt::launch {

namespace {

double parse_seconds(const std::string& option, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v) || v < 0.0) {
    throw LaunchError(option + ": '" + value + "' is not a number of seconds >= 0");
  }
  return v;
}

// "--name=value" or "--name value".
bool take_value(const std::vector<std::string>& args, size_t& i, const std::string& name,
                std::string& value) {
  const std::string& a = args[i];
  if (a == name) {
    if (i + 1 >= args.size()) {
      throw LaunchError(name + " needs a value (try --help)");
    }
    value = args[++i];
    return true;
  }
  if (a.compare(0, name.size() + 1, name + "=") == 0) {
    value = a.substr(name.size() + 1);
    return true;
  }
  return false;
}

void add_override(LaunchOptions& o, const std::string& a) {
  const size_t sep = a.find(":=");
  const std::string name = a.substr(0, sep);
  if (name.empty()) {
    throw LaunchError("launch argument '" + a + "' needs a name before ':='");
  }
  o.arg_overrides[name] = a.substr(sep + 2);
}

}  // namespace

LaunchOptions parse_launch_options(const std::vector<std::string>& args) {
  LaunchOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--dry-run") {
      o.dry_run = true;
    } else if (a == "--no-shm-clean") {
      o.supervisor.shm_clean = false;
    } else if (take_value(args, i, "--exec-path", v)) {
      o.exec_path.push_back(v);
    } else if (take_value(args, i, "--share-dir", v)) {
      o.share_dir = v;
    } else if (take_value(args, i, "--log-dir", v)) {
      o.log_dir = v;
    } else if (take_value(args, i, "--timeout", v)) {
      o.supervisor.timeout_s = parse_seconds("--timeout", v);
    } else if (take_value(args, i, "--sigterm-timeout", v)) {
      o.supervisor.sigterm_timeout_s = parse_seconds("--sigterm-timeout", v);
    } else if (take_value(args, i, "--sigkill-timeout", v)) {
      o.supervisor.sigkill_timeout_s = parse_seconds("--sigkill-timeout", v);
    } else if (a.size() > 1 && a[0] == '-') {
      throw LaunchError("unknown option '" + a + "' (try --help)");
    } else if (a.find(":=") != std::string::npos) {
      add_override(o, a);
    } else if (o.launch_file.empty()) {
      o.launch_file = a;
    } else {
      throw LaunchError("unexpected argument '" + a +
                        "': one launch file only (launch "
                        "arguments are written name:=value)");
    }
  }
  if (!o.help && o.launch_file.empty()) {
    throw LaunchError("no launch file given (try --help)");
  }
  return o;
}

std::string launch_usage() {
  return R"(vtt_launch: start the processes of a launch file, forward their output, shut them down.

usage: vtt_launch [options] LAUNCH_FILE [name:=value ...]

LAUNCH_FILE is a ROS 2 style YAML launch file (format: bringup/README.md). A relative name
that does not exist is also looked up in <share-dir>/bringup/. name:=value sets a declared
launch argument ($(var name)).

options:
  -h, --help             this text
  --dry-run              print each process's environment and command line, start nothing
  --exec-path DIRS       folders (':'-separated, repeatable) searched first for executables;
                         $VTT_EXEC_PATH is searched next, then vtt_launch's own folder, the
                         CMake build tree vtt_launch was built in, then $PATH
  --share-dir DIR        what $(find-pkg-share vtt) means (default: <prefix>/share/vtt when
                         installed, else the source tree vtt_launch was built from)
  --log-dir DIR          folder for output: log|both files and launch.log (default:
                         $ROS_LOG_DIR, else $ROS_HOME/log, else ~/.ros/log, in a subfolder
                         vtt_launch-<date>-<time>-<pid>); created only when needed
  --timeout S            shut the launch down after S seconds (exit status 124)
  --sigterm-timeout S    seconds from SIGINT to SIGTERM during shutdown (default 5)
  --sigkill-timeout S    seconds from SIGTERM to SIGKILL during shutdown (default 5)
  --no-shm-clean         do not run 'fastdds shm clean' after a Fast DDS process was killed

exit status: the status of the on_exit: shutdown node that ended the launch if non-zero; 1 if
a node failed (non-zero exit or signal, not recovered by respawn) or needed SIGTERM/SIGKILL
to stop; 128+N when the launcher got signal N; 124 on --timeout; 2 for a bad command line,
launch file or missing executable; else 0.
)";
}

}  // namespace vtt::launch
