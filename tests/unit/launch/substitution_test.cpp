#include "launch/substitution.hpp"

#include <gtest/gtest.h>

#include "launch/launch_error.hpp"

namespace vtt::launch {
namespace {

Substitutor make() {
  Substitutor s("/launch/dir", {{"vtt", "/share/vtt"}},
                [](const std::string& name) -> std::optional<std::string> {
                  if (name == "HOME") {
                    return "/home/me";
                  }
                  return std::nullopt;
                });
  s.set_var("dds", "cyclonedds");
  s.set_var("name", "HOME");
  return s;
}

TEST(Substitution, PlainTextIsUnchanged) {
  EXPECT_EQ(make().resolve("no subst here ) ("), "no subst here ) (");
}

TEST(Substitution, VarEnvFindPkgShareAndDirname) {
  const Substitutor s = make();
  EXPECT_EQ(s.resolve("x-$(var dds)-y"), "x-cyclonedds-y");
  EXPECT_EQ(s.resolve("$(env HOME)/a"), "/home/me/a");
  EXPECT_EQ(s.resolve("$(env UNSET fallback value)"), "fallback value");
  EXPECT_EQ(s.resolve("[$(optenv UNSET)]"), "[]");
  EXPECT_EQ(s.resolve("$(find-pkg-share vtt)/config/a.yaml"), "/share/vtt/config/a.yaml");
  EXPECT_EQ(s.resolve("$(dirname)/x"), "/launch/dir/x");
}

TEST(Substitution, Nested) { EXPECT_EQ(make().resolve("$(env $(var name))"), "/home/me"); }

TEST(Substitution, ErrorsNameTheProblem) {
  const Substitutor s = make();
  auto message = [&](const std::string& text) {
    try {
      (void)s.resolve(text);
    } catch (const LaunchError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("$(var nope)").find("nope"), std::string::npos);
  EXPECT_NE(message("$(env UNSET)").find("not set"), std::string::npos);
  EXPECT_NE(message("$(find-pkg-share other)").find("unknown package"), std::string::npos);
  EXPECT_NE(message("$(eval 1+1)").find("unsupported substitution"), std::string::npos);
  EXPECT_NE(message("$(var dds").find("unbalanced"), std::string::npos);
}

}  // namespace
}  // namespace vtt::launch
