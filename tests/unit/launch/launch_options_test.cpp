#include "launch/launch_options.hpp"

#include <gtest/gtest.h>

#include "launch/launch_error.hpp"

namespace vtt::launch {
namespace {

TEST(LaunchOptions, ParsesEverything) {
  const LaunchOptions o = parse_launch_options(
      {"--dry-run", "demo.launch.yaml", "dds:=cyclonedds", "--exec-path", "/a:/b", "--exec-path=/c",
       "--timeout", "2.5", "--sigterm-timeout=0.5", "--sigkill-timeout", "1", "--log-dir", "/tmp/l",
       "--share-dir", "/s", "--no-shm-clean", "empty:="});
  EXPECT_TRUE(o.dry_run);
  EXPECT_EQ(o.launch_file, "demo.launch.yaml");
  EXPECT_EQ(o.arg_overrides.at("dds"), "cyclonedds");
  EXPECT_EQ(o.arg_overrides.at("empty"), "");
  EXPECT_EQ(o.exec_path, (std::vector<std::string>{"/a:/b", "/c"}));
  EXPECT_DOUBLE_EQ(*o.supervisor.timeout_s, 2.5);
  EXPECT_DOUBLE_EQ(o.supervisor.sigterm_timeout_s, 0.5);
  EXPECT_DOUBLE_EQ(o.supervisor.sigkill_timeout_s, 1.0);
  EXPECT_EQ(*o.log_dir, "/tmp/l");
  EXPECT_EQ(*o.share_dir, "/s");
  EXPECT_FALSE(o.supervisor.shm_clean);
}

TEST(LaunchOptions, DefaultsAreRos2s) {
  const LaunchOptions o = parse_launch_options({"x.yaml"});
  EXPECT_DOUBLE_EQ(o.supervisor.sigterm_timeout_s, 5.0);
  EXPECT_DOUBLE_EQ(o.supervisor.sigkill_timeout_s, 5.0);
  EXPECT_FALSE(o.supervisor.timeout_s.has_value());
  EXPECT_TRUE(o.supervisor.shm_clean);
}

TEST(LaunchOptions, HelpNeedsNoFile) { EXPECT_TRUE(parse_launch_options({"--help"}).help); }

TEST(LaunchOptions, ErrorsNameTheArgument) {
  auto message = [](const std::vector<std::string>& args) {
    try {
      (void)parse_launch_options(args);
    } catch (const LaunchError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({}).find("no launch file"), std::string::npos);
  EXPECT_NE(message({"a.yaml", "--bogus"}).find("'--bogus'"), std::string::npos);
  EXPECT_NE(message({"a.yaml", "--timeout", "soon"}).find("'soon'"), std::string::npos);
  EXPECT_NE(message({"a.yaml", "--timeout", "-1"}).find("'-1'"), std::string::npos);
  EXPECT_NE(message({"a.yaml", "--timeout"}).find("needs a value"), std::string::npos);
  EXPECT_NE(message({"a.yaml", "b.yaml"}).find("'b.yaml'"), std::string::npos);
  EXPECT_NE(message({"a.yaml", ":=x"}).find("needs a name"), std::string::npos);
}

}  // namespace
}  // namespace vtt::launch
