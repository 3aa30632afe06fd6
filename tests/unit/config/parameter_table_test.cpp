// ParameterTable: one declaration per parameter gives reading, unknown-parameter errors, the
// errors of rules between parameters (each at the line that set the value) and the --help rows.
#include "config/parameter_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "error_matchers.hpp"

namespace vtt::config {
namespace {

using testing::expect_config_error;

enum class Mode { kFast, kSafe };

struct Inner {
  int order = 5;
};

struct Settings {
  double period_s = 0.02;
  double deadline_s = 0.04;
  std::optional<std::uint64_t> seed;
  std::string frame_id = "map";
  Mode mode = Mode::kSafe;
  Inner inner;
};

using Table = ParameterTable<Settings>;

const Table& table() {
  static const Table kTable(
      "/node",
      {Table::number("period_s", &Settings::period_s, positive_up_to(10.0), "s", "loop period"),
       Table::number("deadline_s", &Settings::deadline_s, positive_up_to(10.0), "s", "deadline"),
       Table::value("seed", &Settings::seed, "random seed"),
       Table::value("frame_id", &Settings::frame_id, "frame"),
       Table::choice("mode", &Settings::mode, {{"fast", Mode::kFast}, {"safe", Mode::kSafe}},
                     "how to run"),
       Table::number("order", member(&Settings::inner, &Inner::order), between(1, 8), "",
                     "integrator order")},
      {{{"deadline_s", "period_s"}, [](const Settings& s) {
          return s.deadline_s >= s.period_s ? std::string() : std::string("must be >= period_s");
        }}});
  return kTable;
}

ParameterSet set_at_lines(const std::vector<std::pair<std::string, ParameterValue>>& values) {
  ParameterSet p("/node", "node.yaml");
  int line = 3;
  for (const auto& [name, value] : values) p.set({name, value, {"node.yaml", line++, 5}});
  return p;
}

TEST(ParameterTable, ReadsSetValuesOverTheStructDefaults) {
  const Settings s = table().read(set_at_lines({{"period_s", 0.01},
                                                {"seed", std::int64_t{7}},
                                                {"mode", std::string("fast")},
                                                {"order", std::int64_t{3}}}));
  EXPECT_EQ(s.period_s, 0.01);
  EXPECT_EQ(s.deadline_s, 0.04);  // unset: the default
  EXPECT_EQ(s.seed, std::optional<std::uint64_t>(7));
  EXPECT_EQ(s.frame_id, "map");
  EXPECT_EQ(s.mode, Mode::kFast);
  EXPECT_EQ(s.inner.order, 3);
  EXPECT_FALSE(table().read(set_at_lines({})).seed.has_value());
}

TEST(ParameterTable, ErrorsAreAtTheLineThatSetTheValue) {
  expect_config_error(
      [] {
        (void)table().read(set_at_lines({{"frame_id", std::string("m")}, {"perod_s", 0.01}}));
      },
      "node.yaml", 4, 5, "perod_s", "did you mean \"period_s\"");
  expect_config_error(
      [] {
        (void)table().read(set_at_lines({{"period_s", -1.0}}));
      },
      "node.yaml", 3, 5, "period_s", "expected a positive number");
  expect_config_error(
      [] {
        (void)table().read(set_at_lines({{"order", std::int64_t{9}}}));
      },
      "node.yaml", 3, 5, "order", "expected a value in [1, 8]");
  expect_config_error(
      [] {
        (void)table().read(set_at_lines({{"mode", std::string("slow")}}));
      },
      "node.yaml", 3, 5, "mode", "expected fast | safe, got \"slow\"");
}

TEST(ParameterTable, ABrokenRuleIsReportedAtTheFirstOfItsParametersThatIsSet) {
  // deadline_s kept its default: the rule is reported at period_s, which broke it.
  expect_config_error(
      [] {
        (void)table().read(set_at_lines({{"period_s", 0.5}}));
      },
      "node.yaml", 3, 5, "period_s", "must be >= period_s");
  expect_config_error(
      [] {
        (void)table().read(set_at_lines({{"period_s", 0.5}, {"deadline_s", 0.1}}));
      },
      "node.yaml", 4, 5, "deadline_s", "must be >= period_s");
}

TEST(ParameterTable, HelpShowsEveryParameterWithUnitDefaultAndRange) {
  const std::string help = table().help();
  EXPECT_NE(help.find("block /node"), std::string::npos) << help;
  EXPECT_NE(help.find("period_s    loop period [s] (0.02; in (0, 10])"), std::string::npos) << help;
  EXPECT_NE(help.find("mode        fast | safe: how to run (safe)"), std::string::npos) << help;
  EXPECT_NE(help.find("order       integrator order (5; in [1, 8])"), std::string::npos) << help;
  EXPECT_NE(help.find("frame_id    frame (map)"), std::string::npos) << help;
}

}  // namespace
}  // namespace vtt::config
