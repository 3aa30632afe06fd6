// Every transported message type, written by one process and read by another, on every pair of
// vendors (real participants, loopback only). The reader compares each sample field by field
// (operator==) with the deterministic sample the writer sent; any difference is a "nomatch".
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "dds/messages/message_types.hpp"
#include "probe_test_support.hpp"

namespace vtt::test {
namespace {

using std::chrono::seconds;

// Every topic type (the transport's one list), by the name dds_probe knows it by.
std::vector<std::string> all_types() {
  std::vector<std::string> names;
  // NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_TYPE_NAME(T) \
  names.emplace_back(    \
      msg::MessageTraits<T>::kRosName.substr(msg::MessageTraits<T>::kRosName.rfind('/') + 1));
  VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_TYPE_NAME)
#undef VTT_TYPE_NAME
  // NOLINTEND(bugprone-macro-parentheses)
  return names;
}
const std::vector<std::string> kTypes = all_types();

struct InteropCase {
  VendorPair vendors;
  int domain;
};

class Interop : public ::testing::TestWithParam<InteropCase> {};

TEST_P(Interop, EveryTypeArrivesIdentical) {
  const auto& [vendors, domain] = GetParam();
  auto reader = start_probe(vendors.reader, domain,
                            {"--role", "reader", "--type", "all", "--profile", "exchange",
                             "--count", "3", "--timeout-s", "40"});
  auto writer = start_probe(vendors.writer, domain,
                            {"--role", "writer", "--type", "all", "--profile", "exchange",
                             "--count", "3", "--wait-match-s", "30", "--linger-s", "40"});
  EXPECT_EQ(reader->wait_exit(seconds(60)), 0) << reader->transcript() << "writer:\n"
                                               << writer->transcript();
  writer->interrupt();  // the reader is done; a clean stop, as ros2 launch does it
  EXPECT_EQ(writer->wait_exit(seconds(30)), 0) << writer->transcript();
  for (const auto& type : kTypes) {
    EXPECT_EQ(sample_indices(*reader, type), (std::vector<int>{0, 1, 2})) << type << "\n"
                                                                          << reader->transcript();
  }
  EXPECT_TRUE(reader->lines_with({"nomatch"}).empty()) << reader->transcript();
  EXPECT_TRUE(reader->lines_with({"error"}).empty()) << reader->transcript();
}

// A 2500-box tube (~330 KB, fragmented on the wire) in both directions: needs the raised socket
// buffers on Fast DDS (dds-facts.md).
TEST_P(Interop, LargeTubeArrivesIdentical) {
  const auto& [vendors, domain] = GetParam();
  const std::vector<std::string> tube = {"--type",        "Tube", "--profile", "exchange",
                                         "--large-boxes", "2500", "--count",   "3"};
  std::vector<std::string> r = {"--role", "reader", "--timeout-s", "40"};
  r.insert(r.end(), tube.begin(), tube.end());
  std::vector<std::string> w = {"--role",     "writer", "--wait-match-s", "30",
                                "--linger-s", "40",     "--period-ms",    "20"};
  w.insert(w.end(), tube.begin(), tube.end());
  auto reader = start_probe(vendors.reader, domain, r);
  auto writer = start_probe(vendors.writer, domain, w);
  EXPECT_EQ(reader->wait_exit(seconds(60)), 0) << reader->transcript() << "writer:\n"
                                               << writer->transcript();
  writer->interrupt();  // the reader is done; a clean stop, as ros2 launch does it
  EXPECT_EQ(writer->wait_exit(seconds(30)), 0) << writer->transcript();
  EXPECT_EQ(sample_indices(*reader, "Tube"), (std::vector<int>{0, 1, 2})) << reader->transcript();
}

// One domain id per vendor pair (tests of one binary run one after the other, and every probe
// has exited before the next test starts); see CMakeLists.txt for the ids of each binary.
INSTANTIATE_TEST_SUITE_P(Vendors, Interop,
                         ::testing::Values(InteropCase{{"fastdds", "cyclonedds"}, 200},
                                           InteropCase{{"cyclonedds", "fastdds"}, 201},
                                           InteropCase{{"fastdds", "fastdds"}, 202},
                                           InteropCase{{"cyclonedds", "cyclonedds"}, 203}),
                         [](const auto& test) { return pair_name(test.param.vendors); });

}  // namespace
}  // namespace vtt::test
