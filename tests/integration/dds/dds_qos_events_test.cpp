// QoS behaviour and events across processes and vendors: late joiner, deadline, incompatible
// QoS, edge validation of malformed samples, a peer that dies. Real participants, loopback only;
// each vendor pair has its own domain id (see CMakeLists.txt) so parallel ctest runs do not meet.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "probe_test_support.hpp"

namespace vtt::test {
namespace {

using std::chrono::seconds;

struct QosCase {
  VendorPair vendors;
  int domain;  // one per vendor pair: the tests of this binary run one after the other
};

class QosEvents : public ::testing::TestWithParam<QosCase> {};

// The reader is done (or the test is over): a clean stop, as ros2 launch does it.
void expect_clean_stop(ProbeProcess& probe) {
  probe.interrupt();
  EXPECT_EQ(probe.wait_exit(seconds(30)), 0) << probe.transcript();
}

// A reader and a writer of `type` whose profiles cannot match: each reports incompatible QoS
// naming `policy`. Each side reports when it has discovered the other, which need not happen at
// the same time: both stay (--linger-s) until both have reported, then stop on SIGINT. Returns
// the stopped probes for further checks.
std::pair<std::unique_ptr<ProbeProcess>, std::unique_ptr<ProbeProcess>> expect_incompatible(
    const QosCase& c, const std::string& type, const std::string& reader_profile,
    const std::string& writer_profile, const std::string& policy) {
  const std::vector<std::string> wait = {"--wait-incompatible", "--timeout-s", "30", "--linger-s",
                                         "30"};
  std::vector<std::string> r = {"--role", "reader", "--type", type, "--profile", reader_profile};
  r.insert(r.end(), wait.begin(), wait.end());
  std::vector<std::string> w = {"--role", "writer", "--type", type, "--profile", writer_profile};
  w.insert(w.end(), wait.begin(), wait.end());
  auto reader = start_probe(c.vendors.reader, c.domain, r);
  auto writer = start_probe(c.vendors.writer, c.domain, w);
  for (ProbeProcess* probe : {reader.get(), writer.get()}) {
    EXPECT_TRUE(probe->wait_for_line("incompatible_qos", seconds(30))) << probe->transcript();
  }
  for (ProbeProcess* probe : {reader.get(), writer.get()}) {
    expect_clean_stop(*probe);
    EXPECT_FALSE(probe->lines_with({"incompatible_qos policy=" + policy}).empty())
        << probe->transcript();
  }
  return {std::move(reader), std::move(writer)};
}

// Reliable + transient local, keep last 1: a reader that joins after five tubes were written
// gets exactly the last one.
TEST_P(QosEvents, LateJoinerGetsLastTube) {
  const auto& [vendors, domain] = GetParam();
  auto writer =
      start_probe(vendors.writer, domain,
                  {"--role", "writer", "--type", "Tube", "--profile", "last_tube", "--count", "5",
                   "--period-ms", "5", "--wait-match-s", "0", "--linger-s", "40"});
  ASSERT_TRUE(writer->wait_for_line(" written", seconds(30))) << writer->transcript();
  auto reader = start_probe(vendors.reader, domain,
                            {"--role", "reader", "--type", "Tube", "--profile", "last_tube",
                             "--count", "1", "--settle-ms", "500", "--timeout-s", "30"});
  EXPECT_EQ(reader->wait_exit(seconds(45)), 0) << reader->transcript();
  EXPECT_EQ(sample_indices(*reader, "Tube"), std::vector<int>{4}) << reader->transcript();
  expect_clean_stop(*writer);
}

// A 20 ms deadline: once the writer stops (it stays alive), the reader reports missed
// deadlines, and the writer its offered deadline missed.
TEST_P(QosEvents, DeadlineMissedAfterWriterStops) {
  const auto& [vendors, domain] = GetParam();
  const int d = domain;
  auto reader =
      start_probe(vendors.reader, d,
                  {"--role", "reader", "--type", "StateEnclosure", "--profile", "deadline",
                   "--count", "40", "--deadline-misses", "2", "--timeout-s", "40"});
  auto writer = start_probe(
      vendors.writer, d,
      {"--role", "writer", "--type", "StateEnclosure", "--profile", "deadline", "--count", "50",
       "--period-ms", "5", "--wait-match-s", "30", "--linger-s", "40"});
  ASSERT_EQ(reader->wait_exit(seconds(60)), 0) << reader->transcript() << "writer:\n"
                                               << writer->transcript();
  expect_clean_stop(*writer);
  const auto samples = reader->lines_with({" sample StateEnclosure "});
  ASSERT_EQ(samples.size(), 50U) << reader->transcript();
  const double last_sample_ms = line_time_ms(samples.back());
  std::vector<double> misses_after;
  for (const auto& l : reader->lines_with({"deadline_missed"})) {
    if (line_time_ms(l) > last_sample_ms) misses_after.push_back(line_time_ms(l));
  }
  ASSERT_GE(misses_after.size(), 2U) << reader->transcript();
  const double gap_ms = misses_after.front() - last_sample_ms;
  RecordProperty("first_miss_after_last_sample_ms", std::to_string(gap_ms));
  std::printf("first deadline miss %.1f ms after the last sample (deadline 20 ms)\n", gap_ms);
  // Generous margins around the nominal 20 ms (measured 19-23 ms): not a spurious early event,
  // and not so late that it is no deadline at all, even on a loaded 2-core machine.
  EXPECT_GT(gap_ms, 10.0) << reader->transcript();
  EXPECT_LT(gap_ms, 1000.0) << reader->transcript();
  EXPECT_FALSE(writer->lines_with({"offered_deadline_missed"}).empty()) << writer->transcript();
}

// A best-effort writer and a reliable reader never match; both sides say why.
TEST_P(QosEvents, IncompatibleReliabilityReportedOnBothSides) {
  const auto [reader, writer] =
      expect_incompatible(GetParam(), "StateEnclosure", "reliable", "best_effort", "RELIABILITY");
  EXPECT_TRUE(reader->lines_with({"matched", "current=1"}).empty()) << reader->transcript();
}

// A reader asking for a deadline the writer does not offer: DEADLINE is the reason.
TEST_P(QosEvents, IncompatibleDeadlineReported) {
  expect_incompatible(GetParam(), "Command", "deadline_volatile", "reliable", "DEADLINE");
}

// Samples 1 (a NaN) and 2 (an inverted interval) are rejected at the reader's edge, counted and
// reported with the field; samples 0 and 3 are delivered.
TEST_P(QosEvents, MalformedSamplesRejectedAtTheEdge) {
  const auto& [vendors, domain] = GetParam();
  const int d = domain;
  const std::string types = "Tube,StateEnclosure,Command";
  auto reader = start_probe(vendors.reader, d,
                            {"--role", "reader", "--type", types, "--profile", "exchange",
                             "--count", "2", "--rejects", "2", "--timeout-s", "40"});
  auto writer =
      start_probe(vendors.writer, d,
                  {"--role", "writer", "--type", types, "--profile", "exchange", "--count", "4",
                   "--corrupt", "nan,inverted", "--wait-match-s", "30", "--linger-s", "40"});
  EXPECT_EQ(reader->wait_exit(seconds(60)), 0) << reader->transcript() << "writer:\n"
                                               << writer->transcript();
  expect_clean_stop(*writer);
  for (const std::string type : {"Tube", "StateEnclosure", "Command"}) {
    EXPECT_EQ(sample_indices(*reader, type), (std::vector<int>{0, 3})) << type;
    EXPECT_EQ(reader->lines_with({"event " + type + " rejected"}).size(), 2U) << type;
    EXPECT_EQ(reader->lines_with({"event " + type + " rejected", "NaN"}).size(), 1U) << type;
    EXPECT_EQ(reader->lines_with({"event " + type + " rejected", "lower"}).size(), 1U) << type;
    EXPECT_EQ(reader->lines_with({"summary " + type + " accepted=2 rejected=2"}).size(), 1U)
        << type << "\n"
        << reader->transcript();
  }
}

// SIGKILL the writer: the reader notices through liveliness (lease 200 ms), does not crash and
// ends normally.
TEST_P(QosEvents, DeadPeerIsReportedAndSurvived) {
  const auto& [vendors, domain] = GetParam();
  const int d = domain;
  auto reader = start_probe(vendors.reader, d,
                            {"--role", "reader", "--type", "StateEnclosure", "--profile", "lease",
                             "--count", "3", "--wait-liveliness-lost", "--timeout-s", "40"});
  auto writer = start_probe(vendors.writer, d,
                            {"--role", "writer", "--type", "StateEnclosure", "--profile", "lease",
                             "--count", "3", "--wait-match-s", "30", "--linger-s", "60"});
  ASSERT_TRUE(reader->wait_for_line("sample StateEnclosure index=2", seconds(40)))
      << reader->transcript();
  const auto killed = std::chrono::steady_clock::now();
  writer->kill_now();
  writer->wait_exit(seconds(10));
  EXPECT_EQ(reader->wait_exit(seconds(45)), 0) << reader->transcript();
  const double noticed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - killed).count();
  std::printf("dead writer noticed and reader exited %.0f ms after SIGKILL (lease 200 ms)\n",
              noticed_ms);
  EXPECT_FALSE(reader->lines_with({"liveliness", "not_alive=1"}).empty()) << reader->transcript();
}

INSTANTIATE_TEST_SUITE_P(Vendors, QosEvents,
                         ::testing::Values(QosCase{{"fastdds", "cyclonedds"}, 204},
                                           QosCase{{"cyclonedds", "fastdds"}, 205},
                                           QosCase{{"fastdds", "fastdds"}, 206},
                                           QosCase{{"cyclonedds", "cyclonedds"}, 207}),
                         [](const auto& test) { return pair_name(test.param.vendors); });

}  // namespace
}  // namespace vtt::test
