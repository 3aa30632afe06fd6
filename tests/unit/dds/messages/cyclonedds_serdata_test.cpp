// cyclonedds::serialize() must be exactly what a Cyclone DataWriter puts on the wire: a sample
// written through a real writer is taken back as its serialized form (dds_takecdr) and compared
// with serialize() and with the golden PoseStamped. Local delivery only (loopback, no multicast).
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "dds/cyclonedds/types/cdr.hpp"
#include "dds/cyclonedds/types/wire_sample.hpp"
#include "dds/messages/traits.hpp"
#include "golden.hpp"
#include "sample_messages.hpp"

namespace vtt::dds::cyclonedds {
namespace {

namespace t = msg::test;

constexpr dds_domainid_t kDomain = 231;  // away from the default 0 used by demos

class CycloneSerdata : public ::testing::Test {
 protected:
  void SetUp() override {
    // Cyclone reads CYCLONEDDS_URI when the domain is created; a fragment is accepted.
    ::setenv("CYCLONEDDS_URI",
             "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
             "<AllowMulticast>false</AllowMulticast></General>",
             1);
    participant_ = dds_create_participant(kDomain, nullptr, nullptr);
    ASSERT_GT(participant_, 0) << dds_strretcode(participant_);
  }
  void TearDown() override {
    if (participant_ > 0) {
      dds_delete(participant_);
    }
  }

  /// Writes `message` through a real writer and returns the serialized form the reader got.
  template <class T>
  std::vector<std::uint8_t> written_bytes(const T& message) {
    const std::string topic_name = "vtt_serdata_" + std::to_string(++topics_);
    const dds_entity_t topic = dds_create_topic(participant_, TypeSupport<T>::descriptor(),
                                                topic_name.c_str(), nullptr, nullptr);
    EXPECT_GT(topic, 0) << dds_strretcode(topic);
    const dds_entity_t reader = dds_create_reader(participant_, topic, nullptr, nullptr);
    const dds_entity_t writer = dds_create_writer(participant_, topic, nullptr, nullptr);
    const WireSample<T> wire(message);
    EXPECT_EQ(dds_write(writer, &wire.get()), DDS_RETCODE_OK);
    ddsi_serdata* serdata = nullptr;
    dds_sample_info_t info;
    EXPECT_EQ(dds_takecdr(reader, &serdata, 1, &info, DDS_ANY_STATE), 1);
    if (serdata == nullptr) {
      return {};
    }
    std::vector<std::uint8_t> bytes(ddsi_serdata_size(serdata));
    ddsi_serdata_to_ser(serdata, 0, bytes.size(), bytes.data());
    ddsi_serdata_unref(serdata);
    return bytes;
  }

  template <class T>
  void expect_serialize_is_wire(const T& message) {
    EXPECT_EQ(serialize(message), written_bytes(message)) << msg::MessageTraits<T>::kRosName;
  }

 private:
  dds_entity_t participant_ = 0;
  int topics_ = 0;
};

TEST_F(CycloneSerdata, GoldenPoseStampedFromARealWriter) {
  EXPECT_EQ(written_bytes(t::golden_pose()),
            std::vector<std::uint8_t>(t::kGoldenPoseStamped.begin(), t::kGoldenPoseStamped.end()));
}

TEST_F(CycloneSerdata, SerializeIsWhatTheWriterSends) {
  expect_serialize_is_wire(t::pose_stamped(1));
  expect_serialize_is_wire(t::twist());
  expect_serialize_is_wire(t::twist_stamped());
  expect_serialize_is_wire(t::path());
  expect_serialize_is_wire(t::marker_array());  // padded tail
  expect_serialize_is_wire(t::diagnostic_array());
  expect_serialize_is_wire(t::participant_entities_info());
  expect_serialize_is_wire(t::tube(4));
  expect_serialize_is_wire(t::state_enclosure());
  expect_serialize_is_wire(t::command(5));
  expect_serialize_is_wire(t::state_stamped());
}

}  // namespace
}  // namespace vtt::dds::cyclonedds
