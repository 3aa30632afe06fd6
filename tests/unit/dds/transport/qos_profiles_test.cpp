// QoS profile YAML: values map to the right fields, and every kind of mistake is reported with
// file, line and key.
#include "dds/transport/qos_profiles.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

namespace vtt::dds {
namespace {

using std::chrono::milliseconds;

using config::ConfigError;

ConfigError error_of(const std::string& yaml) {
  try {
    parse_qos_profiles(yaml, "test.yaml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return ConfigError({}, "", "");
}

TEST(QosProfiles, ParsesEveryKey) {
  const QosProfiles p = parse_qos_profiles(R"(profiles:
  tube:
    reliability: best_effort
    durability: transient_local
    history: keep_all
    depth: 3
    deadline: 20 ms
    lifespan: 1.5 s
    liveliness: manual_by_topic
    lease: 250us
)",
                                           "t.yaml");
  const QosProfile& q = p.at("tube");
  EXPECT_EQ(q.reliability, Reliability::kBestEffort);
  EXPECT_EQ(q.durability, Durability::kTransientLocal);
  EXPECT_EQ(q.history, HistoryKind::kKeepAll);
  EXPECT_EQ(q.history_depth, 3);
  EXPECT_EQ(q.deadline, milliseconds(20));
  EXPECT_EQ(q.lifespan, milliseconds(1500));
  EXPECT_EQ(q.liveliness, Liveliness::kManualByTopic);
  EXPECT_EQ(q.liveliness_lease, std::chrono::microseconds(250));
}

TEST(QosProfiles, DefaultsAreRosDefaultAndInfinite) {
  const QosProfiles p = parse_qos_profiles("profiles:\n  empty: {}\n", "t.yaml");
  EXPECT_EQ(p.at("empty"), QosProfile{});
  EXPECT_FALSE(p.at("empty").deadline.has_value());
  EXPECT_EQ(p.at("empty").history_depth, 10);
}

TEST(QosProfiles, BaseProfileIsCopiedThenOverridden) {
  const QosProfiles p = parse_qos_profiles(R"(profiles:
  a: {reliability: best_effort, depth: 5, deadline: 1 s}
  b: {base: a, depth: 7, deadline: infinite}
)",
                                           "t.yaml");
  EXPECT_EQ(p.at("b").reliability, Reliability::kBestEffort);
  EXPECT_EQ(p.at("b").history_depth, 7);
  EXPECT_FALSE(p.at("b").deadline.has_value());
  EXPECT_EQ(p.at("a").history_depth, 5);
}

TEST(QosProfiles, UnknownKeyGivesFileLineAndKey) {
  const auto e = error_of("profiles:\n  tube:\n    depth: 1\n    reliabilty: reliable\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key_path(), "profiles.tube.reliabilty");
  EXPECT_NE(std::string(e.what()).find("test.yaml:4:"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
}

TEST(QosProfiles, BadEnumValueNamesTheChoices) {
  const auto e = error_of("profiles:\n  p:\n    durability: persistent\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key_path(), "profiles.p.durability");
  EXPECT_NE(std::string(e.what()).find("volatile | transient_local"), std::string::npos)
      << e.what();
}

TEST(QosProfiles, WrongTypesAreRejected) {
  EXPECT_EQ(error_of("profiles:\n  p:\n    depth: [1, 2]\n").key_path(), "profiles.p.depth");
  EXPECT_EQ(error_of("profiles:\n  p:\n    depth: 0\n").key_path(), "profiles.p.depth");
  EXPECT_EQ(error_of("profiles:\n  p:\n    depth: 2.5\n").key_path(), "profiles.p.depth");
  EXPECT_EQ(error_of("profiles:\n  p:\n    depth: \"3\"\n").key_path(), "profiles.p.depth");
  EXPECT_EQ(error_of("profiles:\n  p: reliable\n").key_path(), "profiles.p");
  EXPECT_EQ(error_of("profiles: [a]\n").key_path(), "profiles");
  EXPECT_EQ(error_of("profile:\n  p: {}\n").key_path(), "profile");
}

TEST(QosProfiles, DurationsNeedAUnit) {
  const auto e = error_of("profiles:\n  p:\n    depth: 1\n    deadline: 20\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key_path(), "profiles.p.deadline");
  EXPECT_NE(std::string(e.what()).find("unit"), std::string::npos) << e.what();
  EXPECT_EQ(error_of("profiles:\n  p: {lease: -1 ms}\n").key_path(), "profiles.p.lease");
  EXPECT_EQ(error_of("profiles:\n  p: {lifespan: 3 minutes}\n").key_path(), "profiles.p.lifespan");
}

TEST(QosProfiles, DuplicatesAndUnknownBase) {
  EXPECT_NE(std::string(error_of("profiles:\n  p: {depth: 1, depth: 2}\n").what()).find("depth"),
            std::string::npos);
  EXPECT_EQ(error_of("profiles:\n  p: {}\n  p: {}\n").line(), 3);
  const auto e = error_of("profiles:\n  b: {base: a}\n  a: {}\n");
  EXPECT_EQ(e.key_path(), "profiles.b.base");
  EXPECT_EQ(e.line(), 2);
}

TEST(QosProfiles, SyntaxErrorHasLine) {
  const auto e = error_of("profiles:\n  p: {depth: 1\n  q: {}\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_GE(e.line(), 2);
}

TEST(QosProfiles, MissingFileAndMissingProfile) {
  EXPECT_THROW(load_qos_profiles("/nonexistent/qos.yaml"), ConfigError);
  const QosProfiles p = parse_qos_profiles("profiles:\n  a: {}\n", "t.yaml");
  try {
    p.at("b");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("known: a"), std::string::npos);
  }
}

// The shipped profile file loads, and has the profiles the nodes rely on.
TEST(QosProfiles, ShippedFileLoads) {
  const QosProfiles p = load_qos_profiles(VTT_SOURCE_DIR "/config/qos/vtt.yaml");
  for (const char* name : {"default", "sensor_data", "tube", "pose", "command", "markers", "status",
                           "discovery_info"}) {
    EXPECT_TRUE(p.contains(name)) << name;
  }
  EXPECT_EQ(p.at("tube").durability, Durability::kTransientLocal);
  EXPECT_EQ(p.at("tube").reliability, Reliability::kReliable);
  EXPECT_EQ(p.at("sensor_data").reliability, Reliability::kBestEffort);
  EXPECT_EQ(p.at("sensor_data").history_depth, 5);
  EXPECT_EQ(p.at("discovery_info").history_depth, 1);
  // Pose and command: best effort, newest sample only, so a lost one costs one control period
  // and never holds the next back until a repair (config/qos/vtt.yaml).
  for (const char* name : {"pose", "command"}) {
    EXPECT_EQ(p.at(name).reliability, Reliability::kBestEffort) << name;
    EXPECT_EQ(p.at(name).history, HistoryKind::kKeepLast) << name;
    EXPECT_EQ(p.at(name).history_depth, 1) << name;
    EXPECT_EQ(p.at(name).durability, Durability::kVolatile) << name;
    EXPECT_TRUE(p.at(name).deadline.has_value()) << name;
  }
  EXPECT_EQ(p.at("status").reliability, Reliability::kReliable);
}

TEST(Duration, Parses) {
  EXPECT_EQ(parse_duration("20 ms"), milliseconds(20));
  EXPECT_EQ(parse_duration("1s"), std::chrono::seconds(1));
  EXPECT_EQ(parse_duration("7 ns"), std::chrono::nanoseconds(7));
  EXPECT_EQ(parse_duration("infinite"), std::nullopt);
  EXPECT_THROW(parse_duration("nan s"), std::invalid_argument);
  EXPECT_THROW(parse_duration("inf s"), std::invalid_argument);
  EXPECT_THROW(parse_duration("1e30 s"), std::invalid_argument);
  EXPECT_THROW(parse_duration(""), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::dds
