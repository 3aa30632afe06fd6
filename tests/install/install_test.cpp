// The installed vtt, as a user gets it (issue 15): `cmake --install` of this build tree into a
// temporary prefix, then, from that prefix only: the files a user needs are there, the installed
// headers include nothing that was not installed, an outside CMake project (consumer/) finds the
// package, plans a tube and validates commands with it, and the installed launcher runs the demo
// with the installed nodes and share/vtt to the plant's exit status 0. The prefix is removed at
// the end.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "../integration/launch/launcher_process.hpp"
#include "../integration/launch/temp_dir.hpp"
#include "../integration/plant/domain_lease.hpp"

namespace vtt::install {
namespace {

namespace fs = std::filesystem;
using launch::testing::LauncherProcess;
using launch::testing::TempDir;

/// The install test's DDS domains: 120-129 (domain_lease.hpp).
constexpr int kFirstDomain = 120;
constexpr int kDomains = 10;

/// Runs `exe args...` to its end (killed after `timeout_s`); fails the test unless it exits
/// with `expected`, showing its output.
void run_expecting(int expected, const std::string& exe, const std::vector<std::string>& args,
                   double timeout_s, std::string* out = nullptr) {
  LauncherProcess p(exe, args);
  const int status = p.wait(timeout_s);
  std::string command = exe;
  for (const std::string& a : args) command += " " + a;
  EXPECT_EQ(status, expected) << command << "\n--- stdout ---\n"
                              << p.out() << "\n--- stderr ---\n"
                              << p.err();
  if (out != nullptr) *out = p.out() + p.err();
}

/// One installation for all tests of the suite: <tmp>/prefix, and <tmp> for what they write.
class InstalledVtt : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<TempDir>();
    run_expecting(0, VTT_CMAKE_COMMAND, {"--install", VTT_BUILD_DIR, "--prefix", prefix()}, 300);
  }
  static void TearDownTestSuite() { scratch_.reset(); }  // removes the prefix

  void SetUp() override {
    ASSERT_TRUE(fs::exists(prefix() + "/lib/cmake/vtt/vttConfig.cmake")) << "install failed";
  }

  static std::string prefix() { return scratch_->file("prefix"); }
  static std::string bin(const std::string& name) { return prefix() + "/bin/" + name; }
  static std::string share() { return prefix() + "/share/vtt"; }
  static std::string scratch(const std::string& name) { return scratch_->file(name); }

 private:
  static std::unique_ptr<TempDir> scratch_;
};

std::unique_ptr<TempDir> InstalledVtt::scratch_;

TEST_F(InstalledVtt, HoldsTheProgramsLibrariesHeadersAndShare) {
  for (const char* program : {"vtt_planner", "vtt_tracker", "vtt_plant", "vtt_launch", "vtt_demo",
                              "vtt_ros", "vtt_bag", "vtt_figure5"}) {
    EXPECT_TRUE(fs::is_regular_file(bin(program))) << program;
  }
  for (const char* file :
       {"/lib/libvtt_core.a", "/lib/cmake/vtt/vttTargets.cmake",
        "/include/vtt/core/planning/box_rrt.hpp", "/include/vtt/dds/transport/participant.hpp",
        "/share/vtt/bringup/demo.launch.yaml", "/share/vtt/config/rviz/vtt.rviz",
        "/share/vtt/config/qos/vtt.yaml", "/share/vtt/config/dds/loopback.fastdds.xml",
        "/share/vtt/config/scenarios/reference.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(prefix() + file)) << file;
  }
  // Not public: the vendor backends' headers (they include generated code that stays in the
  // build tree), the node libraries' headers, the tests' launch files.
  for (const char* absent : {"/include/vtt/dds/fastdds", "/include/vtt/dds/cyclonedds",
                             "/include/vtt/planner", "/include/vtt/tracker", "/include/vtt/plant",
                             "/share/vtt/bringup/test", "/lib/libvtt_launcher.a"}) {
    EXPECT_FALSE(fs::exists(prefix() + absent)) << absent;
  }
}

TEST_F(InstalledVtt, HeadersIncludeOnlyInstalledHeaders) {
  const fs::path root = prefix() + "/include/vtt";
  const std::regex quoted_include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  int headers = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".hpp") continue;
    ++headers;
    std::ifstream in(e.path());
    std::string line;
    std::smatch m;
    while (std::getline(in, line)) {
      if (!std::regex_search(line, m, quoted_include)) continue;
      const std::string included = m[1];
      EXPECT_TRUE(fs::exists(root / included) || fs::exists(e.path().parent_path() / included))
          << fs::relative(e.path(), root).string() << " includes \"" << included
          << "\", which is not installed";
    }
  }
  EXPECT_GT(headers, 50);
}

TEST_F(InstalledVtt, OutsideProjectFindsItPlansAndValidates) {
  const std::string build = scratch("consumer");
  std::string configured;
  run_expecting(0, VTT_CMAKE_COMMAND,
                {"-S", VTT_CONSUMER_DIR, "-B", build, "-G", VTT_CMAKE_GENERATOR,
                 std::string("-DCMAKE_CXX_COMPILER=") + VTT_CXX_COMPILER,
                 std::string("-DCMAKE_BUILD_TYPE=") + VTT_BUILD_TYPE,
                 "-DCMAKE_PREFIX_PATH=" + prefix(), "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"},
                300, &configured);
  // The package came from the prefix, not from the build or source tree.
  EXPECT_NE(configured.find("vtt targets from " + prefix() + "/lib/cmake/vtt"), std::string::npos)
      << configured;
  run_expecting(0, VTT_CMAKE_COMMAND, {"--build", build}, 600);
  run_expecting(0, build + "/link_every_library", {}, 30);
  std::string out;
  run_expecting(0, build + "/plan_and_validate", {share() + "/config/scenarios/reference.yaml"},
                120, &out);
  EXPECT_NE(out.find("plan: solved"), std::string::npos) << out;
  EXPECT_NE(out.find("verdicts as expected"), std::string::npos) << out;
}

TEST_F(InstalledVtt, LaunchDryRunNamesOnlyInstalledFiles) {
  std::string out;
  run_expecting(0, bin("vtt_launch"), {"--dry-run", "demo.launch.yaml"}, 30, &out);
  for (const char* node : {"vtt_planner", "vtt_tracker", "vtt_plant"}) {
    EXPECT_NE(out.find(" " + bin(node) + " --scenario "), std::string::npos)
        << node << " not run from " << prefix() << "/bin:\n"
        << out;
  }
  EXPECT_NE(out.find("--params-file " + share() + "/config/planner.yaml"), std::string::npos)
      << out;
  EXPECT_NE(out.find("--scenario " + share() + "/config/scenarios/reference.yaml"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find(VTT_SOURCE_DIR), std::string::npos) << "a source path:\n" << out;
}

TEST_F(InstalledVtt, DemoLaunchEndsWithThePlantsExitStatus) {
  const ::vtt::testing::DomainLease lease(kFirstDomain, kDomains);
  ::setenv("ROS_DOMAIN_ID", std::to_string(lease.domain()).c_str(), 1);
  ::setenv("VTT_DDS_CONFIG", (share() + "/config/dds/loopback.{vendor}.xml").c_str(), 1);
  std::string out;
  run_expecting(0, bin("vtt_launch"),
                {"--timeout", "240", "--log-dir", scratch("launch_logs"), "demo.launch.yaml"}, 300,
                &out);
  EXPECT_NE(out.find("plant-3 (on_exit: shutdown) exited with status 0"), std::string::npos) << out;
}

TEST_F(InstalledVtt, DemoProgramUsesTheInstalledLaunchAndConfig) {
  const ::vtt::testing::DomainLease lease(kFirstDomain, kDomains);
  std::string out;
  // Stopped after 3 s, long before the goal: exit status 1, with a summary all the same.
  run_expecting(1, bin("vtt_demo"),
                {"--timeout", "3", "--domain", std::to_string(lease.domain()), "--dds-config",
                 share() + "/config/dds/loopback.{vendor}.xml", "--out", scratch("demo")},
                120, &out);
  EXPECT_NE(out.find("launching " + share() + "/bringup/demo.launch.yaml"), std::string::npos)
      << out;
  EXPECT_TRUE(fs::is_regular_file(scratch("demo") + "/summary.json")) << out;
}

}  // namespace
}  // namespace vtt::install
