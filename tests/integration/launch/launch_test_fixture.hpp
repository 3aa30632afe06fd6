#pragma once
// Shared set-up of the launcher integration tests: a temp folder for launch files, pid files
// and logs, and a helper that starts vtt_launch on a launch file written there.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "launcher_process.hpp"
#include "temp_dir.hpp"

namespace vtt::launch::testing {

class LaunchTest : public ::testing::Test {
 protected:
  /// Writes `yaml` as test.launch.yaml and starts vtt_launch on it with `extra` options.
  std::unique_ptr<LauncherProcess> launch(const std::string& yaml,
                                          std::vector<std::string> extra = {}) {
    const std::string file = dir_.write("test.launch.yaml", yaml);
    std::vector<std::string> args = {"--exec-path", VTT_FAKE_NODE_DIR, "--log-dir",
                                     dir_.file("logs")};
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back(file);
    return std::make_unique<LauncherProcess>(VTT_LAUNCH_EXE, args);
  }

  /// Runs the launch to its end (at most `timeout_s`) and returns the exit status.
  int run(const std::string& yaml, std::vector<std::string> extra = {}, double timeout_s = 60) {
    last_ = launch(yaml, std::move(extra));
    return last_->wait(timeout_s);
  }

  /// "[label] " + text: a line as the launcher forwards it.
  static std::string line(const std::string& label, const std::string& text) {
    return "[" + label + "] " + text + "\n";
  }

  TempDir dir_;
  std::unique_ptr<LauncherProcess> last_;
};

}  // namespace vtt::launch::testing
