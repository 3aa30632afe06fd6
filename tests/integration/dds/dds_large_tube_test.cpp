// A tube of 10^5 boxes (12.8 MB of CDR, ~200 UDP fragments of 64 KB from Fast DDS, ~9500 of
// 1344 bytes from Cyclone) written by one vendor and read by the other, in separate processes on
// loopback, with the socket buffers of config/dds/loopback.*.xml. The reader (dds_probe) compares
// each received tube with operator== against the deterministic tube the writer sent, so "index=i"
// means every one of the 10^5 boxes (time, state and flat-output intervals) arrived bit for bit;
// one differing box makes it "nomatch".
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "../plant/domain_lease.hpp"
#include "probe_test_support.hpp"

namespace vtt::test {
namespace {

using std::chrono::seconds;

/// The latency area's domains 180-188, one per running test (domain_lease.hpp); 189 is
/// vtt_bench_latency's default.
constexpr int kFirstDomain = 180;
constexpr int kDomainCount = 9;
constexpr const char* kBoxes = "100000";

class LargeTube : public ::testing::TestWithParam<VendorPair> {};

TEST_P(LargeTube, HundredThousandBoxesArriveIdenticalOnTheOtherVendor) {
  const VendorPair& vendors = GetParam();
  const testing::DomainLease lease(kFirstDomain, kDomainCount);
  // Two tubes: the second shows the first left no state behind that spoils the next (reassembly
  // buffers, history depth); reliable + transient local so discovery order does not matter.
  const std::vector<std::string> tube = {"--type",        "Tube", "--profile", "exchange",
                                         "--large-boxes", kBoxes, "--count",   "2"};
  std::vector<std::string> r = {"--role", "reader", "--timeout-s", "90"};
  r.insert(r.end(), tube.begin(), tube.end());
  std::vector<std::string> w = {"--role",     "writer", "--wait-match-s", "30",
                                "--linger-s", "90",     "--period-ms",    "20"};
  w.insert(w.end(), tube.begin(), tube.end());
  auto reader = start_probe(vendors.reader, lease.domain(), r);
  auto writer = start_probe(vendors.writer, lease.domain(), w);
  EXPECT_EQ(reader->wait_exit(seconds(120)), 0) << reader->transcript() << "writer:\n"
                                                << writer->transcript();
  writer->interrupt();  // the reader is done; a clean stop, as ros2 launch does it
  EXPECT_EQ(writer->wait_exit(seconds(30)), 0) << writer->transcript();
  EXPECT_EQ(sample_indices(*reader, "Tube"), (std::vector<int>{0, 1})) << reader->transcript();
  EXPECT_TRUE(reader->lines_with({"nomatch"}).empty()) << reader->transcript();
  EXPECT_TRUE(reader->lines_with({"rejected total="}).empty()) << reader->transcript();
}

INSTANTIATE_TEST_SUITE_P(Vendors, LargeTube,
                         ::testing::Values(VendorPair{"fastdds", "cyclonedds"},
                                           VendorPair{"cyclonedds", "fastdds"}),
                         [](const auto& test) { return pair_name(test.param); });

}  // namespace
}  // namespace vtt::test
