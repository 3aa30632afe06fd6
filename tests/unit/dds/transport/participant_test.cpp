// The public API on real participants of each vendor, in one process: delivery, GUIDs, names,
// edge validation (rejected samples are counted and never delivered) and the callback boundary
// (an exception in user code becomes an `error` event, and delivery goes on).
#include "dds/transport/participant.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "dds/transport/qos_profile.hpp"
#include "tools/dds_probe/probe_samples.hpp"

namespace vtt::dds {
namespace {

using std::chrono::seconds;

// Collects what callbacks report, for waiting on from the test thread.
struct Inbox {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<msg::Tube> tubes;
  std::vector<std::string> rejected;
  std::vector<std::string> errors;

  template <class F>
  bool wait(F&& done) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, seconds(20), std::forward<F>(done));
  }
};

struct VendorCase {
  Vendor vendor;
  int domain;
};

class ParticipantTest : public ::testing::TestWithParam<VendorCase> {
 protected:
  ParticipantOptions options(const std::string& node = "unit") const {
    ParticipantOptions o;
    o.vendor = GetParam().vendor;
    o.domain_id = GetParam().domain;
    o.node_name = node;
    o.node_namespace = "/robot1";
    o.config_file = VTT_SOURCE_DIR "/config/dds/loopback.{vendor}.xml";
    return o;
  }
  static QosProfile reliable() {
    QosProfile q;
    q.durability = Durability::kTransientLocal;
    q.history_depth = 16;
    return q;
  }
};

TEST_P(ParticipantTest, GuidsAndNames) {
  Participant p(options());
  EXPECT_EQ(p.vendor(), GetParam().vendor);
  EXPECT_EQ(p.node_namespace(), "/robot1");
  const Guid pg = p.guid();
  EXPECT_EQ((std::array<std::uint8_t, 4>{pg[12], pg[13], pg[14], pg[15]}),
            (std::array<std::uint8_t, 4>{0x00, 0x00, 0x01, 0xc1}))
      << to_string(pg);
  auto w = p.create_writer<msg::Tube>("vtt/tube", reliable());
  auto r = p.create_reader<msg::PoseStamped>("/pose", reliable(), nullptr);
  auto raw = p.create_writer<msg::ParticipantEntitiesInfo>("ros_discovery_info", reliable(), {},
                                                           TopicNaming::kRaw);
  EXPECT_EQ(w.dds_topic(), "rt/robot1/vtt/tube");
  EXPECT_EQ(r.dds_topic(), "rt/pose");
  EXPECT_EQ(raw.dds_topic(), "ros_discovery_info");
  // Endpoints share the participant's 12-byte prefix and differ in the entity id.
  EXPECT_TRUE(std::equal(pg.begin(), pg.begin() + 12, w.guid().begin()));
  EXPECT_TRUE(std::equal(pg.begin(), pg.begin() + 12, r.guid().begin()));
  EXPECT_NE(w.guid(), r.guid());
  EXPECT_NE(w.guid(), raw.guid());
}

TEST_P(ParticipantTest, DeliversValidRejectsInvalidAndSurvivesThrowingCallback) {
  Participant p(options());
  Inbox inbox;
  ReaderEvents events;
  events.rejected = [&](const RejectedSample& s) {
    const std::lock_guard<std::mutex> lock(inbox.mutex);
    inbox.rejected.push_back(s.reason);
    inbox.changed.notify_all();
  };
  events.error = [&](const std::string& what) {
    const std::lock_guard<std::mutex> lock(inbox.mutex);
    inbox.errors.push_back(what);
    inbox.changed.notify_all();
  };
  auto reader = p.create_reader<msg::Tube>(
      "/vtt/tube", reliable(),
      [&](const msg::Tube& t, const SampleInfo& info) {
        EXPECT_GT(info.source_timestamp_ns, 0);
        const std::lock_guard<std::mutex> lock(inbox.mutex);
        inbox.tubes.push_back(t);
        inbox.changed.notify_all();
        if (t.plan_id == probe::make_sample<msg::Tube>(1).plan_id) {
          throw std::runtime_error("user callback failed on purpose");
        }
      },
      events);
  auto writer = p.create_writer<msg::Tube>("/vtt/tube", reliable());

  msg::Tube bad = probe::make_sample<msg::Tube>(2);
  ASSERT_TRUE(probe::corrupt(bad, probe::Corruption::kNan));
  writer.write(probe::make_sample<msg::Tube>(0));
  writer.write(probe::make_sample<msg::Tube>(1));  // its callback throws
  writer.write(bad);
  writer.write(probe::make_sample<msg::Tube>(3));  // still delivered after the throw

  ASSERT_TRUE(inbox.wait([&] { return inbox.tubes.size() >= 3 && !inbox.rejected.empty(); }))
      << "got " << inbox.tubes.size() << " tubes";
  const std::lock_guard<std::mutex> lock(inbox.mutex);
  ASSERT_EQ(inbox.tubes.size(), 3U);
  EXPECT_EQ(inbox.tubes[0], probe::make_sample<msg::Tube>(0));
  EXPECT_EQ(inbox.tubes[1], probe::make_sample<msg::Tube>(1));
  EXPECT_EQ(inbox.tubes[2], probe::make_sample<msg::Tube>(3));
  ASSERT_EQ(inbox.rejected.size(), 1U);
  EXPECT_NE(inbox.rejected[0].find("boxes[1].state.x"), std::string::npos) << inbox.rejected[0];
  ASSERT_EQ(inbox.errors.size(), 1U);
  EXPECT_NE(inbox.errors[0].find("on purpose"), std::string::npos);
  EXPECT_EQ(reader.accepted_count(), 3U);
  EXPECT_EQ(reader.rejected_count(), 1U);
}

// manual_by_topic liveliness: asserting keeps the writer alive without writing; stopping lets
// the lease expire and the reader reports it not alive.
TEST_P(ParticipantTest, ManualLivelinessAssertedThenLost) {
  Participant p(options());
  QosProfile q = reliable();
  q.liveliness = Liveliness::kManualByTopic;
  q.liveliness_lease = std::chrono::milliseconds(200);
  std::mutex mutex;
  std::condition_variable changed;
  LivelinessChangedStatus last;
  ReaderEvents events;
  events.liveliness_changed = [&](const LivelinessChangedStatus& s) {
    const std::lock_guard<std::mutex> lock(mutex);
    last = s;
    changed.notify_all();
  };
  auto reader = p.create_reader<msg::StateEnclosure>("/pose", q, nullptr, events);
  auto writer = p.create_writer<msg::StateEnclosure>("/pose", q);
  const auto until = std::chrono::steady_clock::now() + seconds(20);
  bool alive = false;
  while (!alive && std::chrono::steady_clock::now() < until) {
    writer.assert_liveliness();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::lock_guard<std::mutex> lock(mutex);
    alive = last.alive_count == 1;
  }
  ASSERT_TRUE(alive) << "asserting liveliness never made the writer alive";
  std::unique_lock<std::mutex> lock(mutex);
  EXPECT_TRUE(changed.wait_for(lock, seconds(20), [&] { return last.not_alive_count == 1; }))
      << "the lease expired without a liveliness change";
}

TEST_P(ParticipantTest, BadOptionsAreClearErrors) {
  ParticipantOptions bad_name = options("9lives");
  EXPECT_THROW(Participant{bad_name}, std::invalid_argument);
  ParticipantOptions bad_domain = options();
  bad_domain.domain_id = 300;
  EXPECT_THROW(Participant{bad_domain}, std::invalid_argument);
  ParticipantOptions missing = options();
  missing.config_file = "/nonexistent/{vendor}.xml";
  try {
    Participant{missing};
    FAIL() << "no error for a missing configuration file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(
        std::string(e.what()).find("/nonexistent/" + std::string(to_string(GetParam().vendor))),
        std::string::npos)
        << e.what();
  }
  Participant p(options());
  EXPECT_THROW(p.create_writer<msg::Tube>("/bad//name", reliable()), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Vendors, ParticipantTest,
                         ::testing::Values(VendorCase{Vendor::kFastDds, 210},
                                           VendorCase{Vendor::kCycloneDds, 211}),
                         [](const auto& test) {
                           return std::string(to_string(test.param.vendor));
                         });

}  // namespace
}  // namespace vtt::dds
