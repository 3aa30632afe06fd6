#include "launch/exec_resolver.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "launch/launch_error.hpp"

namespace vtt::launch {
namespace {

namespace fs = std::filesystem;

// A fake layout: <root>/first/tool, <root>/build/{CMakeCache.txt, tools/launch/vtt_launch,
// components/planner/vtt_planner, components/planner/CMakeFiles/hidden}, <root>/path/tool2.
class ExecResolverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "vtt_exec_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    make_exe("first/tool");
    make_exe("path/tool");
    make_exe("path/tool2");
    make_exe("build/tools/launch/vtt_launch");
    make_exe("build/components/planner/vtt_planner");
    make_exe("build/components/planner/CMakeFiles/hidden");
    std::ofstream(root_ / "build/CMakeCache.txt") << "\n";
    std::ofstream(root_ / "path/not_exec") << "\n";
  }
  void TearDown() override { fs::remove_all(root_); }

  void make_exe(const std::string& rel) {
    fs::create_directories((root_ / rel).parent_path());
    std::ofstream(root_ / rel) << "#!/bin/sh\n";
    ::chmod((root_ / rel).c_str(), 0755);
  }
  ExecResolver resolver() const {
    return ExecResolver({(root_ / "first").string()},
                        (root_ / "build/tools/launch/vtt_launch").string(),
                        (root_ / "path").string() + ":/nonexistent");
  }

  fs::path root_;
};

TEST_F(ExecResolverTest, SearchOrder) {
  const ExecResolver r = resolver();
  EXPECT_EQ(r.resolve("tool"), (root_ / "first/tool").string());  // --exec-path before PATH
  EXPECT_EQ(r.resolve("vtt_planner"), (root_ / "build/components/planner/vtt_planner").string());
  EXPECT_EQ(r.resolve("tool2"), (root_ / "path/tool2").string());
  EXPECT_EQ(r.resolve((root_ / "path/tool2").string()), (root_ / "path/tool2").string());
}

TEST_F(ExecResolverTest, ErrorsListWhereItLooked) {
  const ExecResolver r = resolver();
  for (const char* missing : {"hidden", "not_exec", "nothing"}) {
    try {
      (void)r.resolve(missing);
      ADD_FAILURE() << missing << " was found";
    } catch (const LaunchError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(std::string("'") + missing + "' not found"), std::string::npos) << msg;
      EXPECT_NE(msg.find("build tree"), std::string::npos) << msg;
    }
  }
  EXPECT_THROW((void)r.resolve((root_ / "path/not_exec").string()), LaunchError);
}

}  // namespace
}  // namespace vtt::launch
