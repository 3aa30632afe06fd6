// vtt_launch: the launcher of vtt (bringup/README.md describes the launch file format).

#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "launch/command_line.hpp"
#include "launch/exec_resolver.hpp"
#include "launch/launch_error.hpp"
#include "launch/launch_options.hpp"
#include "launch/launch_parser.hpp"
#include "launch/output_sink.hpp"
#include "launch/supervisor.hpp"
#include "launch/timing_check.hpp"

namespace {

namespace fs = std::filesystem;
using vtt::launch::LaunchError;

constexpr int kUsageError = 2;

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);  // NOLINT(concurrency-mt-unsafe): single-threaded
  return v != nullptr && *v != '\0' ? std::string(v) : fallback;
}

// An install has <prefix>/bin/vtt_launch and <prefix>/share/vtt; a build tree has neither, and
// then the source tree it was configured from holds bringup/ and config/.
std::string default_share_dir(const std::string& self_exe) {
  if (!self_exe.empty()) {
    const fs::path installed = fs::path(self_exe).parent_path().parent_path() / "share" / "vtt";
    std::error_code ec;
    if (fs::is_directory(installed, ec)) {
      return installed.lexically_normal().string();
    }
  }
  return VTT_LAUNCH_SOURCE_DIR;
}

// ROS 2's choice of log folder, with one subfolder per run.
std::string default_log_dir() {
  const std::string home = env_or("HOME", "/tmp");
  const std::string root = env_or("ROS_LOG_DIR", env_or("ROS_HOME", home + "/.ros") + "/log");
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  ::localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d-%H-%M-%S", &local);
  return root + "/vtt_launch-" + stamp + "-" + std::to_string(::getpid());
}

std::string find_launch_file(const std::string& given, const std::string& share_dir) {
  std::error_code ec;
  if (fs::exists(given, ec) || fs::path(given).is_absolute()) {
    return given;
  }
  const fs::path in_share = fs::path(share_dir) / "bringup" / given;
  return fs::exists(in_share, ec) ? in_share.string() : given;
}

std::vector<vtt::launch::NodeSpec> resolve_nodes(const vtt::launch::LaunchDescription& desc,
                                                 const vtt::launch::ExecResolver& resolver) {
  std::vector<vtt::launch::NodeSpec> specs;
  int index = 0;
  for (const vtt::launch::NodeDescription& node : desc.nodes) {
    std::string exec;
    try {
      exec = resolver.resolve(node.exec);
    } catch (const LaunchError& e) {
      throw LaunchError(node.where.file + ":" + std::to_string(node.where.line) + ": " + e.what());
    }
    specs.push_back({node, vtt::launch::build_command(node, ++index, exec, desc.env)});
  }
  return specs;
}

int run(const vtt::launch::LaunchOptions& options) {
  const std::string self = vtt::launch::self_executable_path();
  const std::string share = options.share_dir.value_or(default_share_dir(self));
  vtt::launch::ParseOptions parse;
  parse.arg_overrides = options.arg_overrides;
  parse.packages = {{"vtt", share}};
  vtt::launch::LaunchParser parser(find_launch_file(options.launch_file, share), parse);
  const vtt::launch::LaunchDescription desc = parser.parse_file();

  std::vector<std::string> dirs = options.exec_path;
  dirs.push_back(env_or("VTT_EXEC_PATH", ""));
  const vtt::launch::ExecResolver resolver(dirs, self, env_or("PATH", ""));
  std::vector<vtt::launch::NodeSpec> specs = resolve_nodes(desc, resolver);
  vtt::launch::check_shared_timing(specs);
  if (options.dry_run) {
    for (const auto& [name, value] : desc.args) {
      std::cout << "# " << name << " = " << value << "\n";
    }
    for (const vtt::launch::NodeSpec& s : specs) {
      std::cout << "[" << s.cmd.label << "] " << vtt::launch::format_command(s.cmd) << "\n";
    }
    return 0;
  }
  vtt::launch::OutputSink sink(options.log_dir.value_or(default_log_dir()));
  vtt::launch::Supervisor supervisor(std::move(specs), options.supervisor, sink);
  return supervisor.run();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const vtt::launch::LaunchOptions options =
        vtt::launch::parse_launch_options(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) {
      std::cout << vtt::launch::launch_usage();
      return 0;
    }
    return run(options);
  } catch (const LaunchError& e) {
    std::cerr << "vtt_launch: " << e.what() << "\n";
    return kUsageError;
  } catch (const std::exception& e) {
    std::cerr << "vtt_launch: internal error: " << e.what() << "\n";
    return 1;
  }
}
