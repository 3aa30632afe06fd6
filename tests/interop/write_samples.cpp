// Writes samples of every message type the transport carries into an MCAP file through the
// recorder's writer (Rosbag2Writer), serialized by the project's Fast DDS type support exactly as
// they go on the wire, plus the JSON of the values sent, for the npm oracle (check_mcap.mjs).
//
// usage: vtt_interop_write_samples OUT.mcap EXPECTED.json [SAMPLES_PER_TOPIC]
#include <fstream>
#include <iostream>
#include <string>

#include "dds/messages/traits.hpp"
#include "dds/transport/cdr.hpp"
#include "expected_json.hpp"
#include "ros2/bag/rosbag2_writer.hpp"
#include "sample_values.hpp"

namespace {

using vtt::ros2::OfferedQos;

class SampleBag {
 public:
  SampleBag(const std::string& path, int samples) : bag_(path), samples_(samples) {}

  template <class T, class Make>
  void topic(const std::string& name, Make make, const vtt::dds::QosProfile& qos) {
    const std::string type(vtt::msg::MessageTraits<T>::kRosName);
    bag_.add_topic(name, type, {OfferedQos{qos, false}});
    json_ += std::string(first_ ? "" : ",") + "\n{\"topic\":\"" + name + "\",\"type\":\"" + type +
             "\",\"values\":[";
    first_ = false;
    for (int k = 0; k < samples_; ++k) {
      const T message = make(k);
      const auto cdr = vtt::dds::serialize(message, vtt::dds::Vendor::kFastDds);
      const std::int64_t t = 1'700'000'000'000'000'000LL + 1'000'000LL * count_++;
      bag_.write(name, cdr, t, t - 1000);
      json_ += (k == 0 ? "" : ",") + vtt::test::expected_json(message);
    }
    json_ += "]}";
  }

  std::string finish() {
    bag_.close();
    return "{\"topics\":[" + json_ + "\n]}\n";
  }

 private:
  vtt::ros2::Rosbag2Writer bag_;
  int samples_;
  std::string json_;
  bool first_ = true;
  std::int64_t count_ = 0;
};

int run(const std::string& mcap, const std::string& json_path, int samples) {
  namespace t = vtt::test;
  namespace m = vtt::msg;
  vtt::dds::QosProfile reliable;
  vtt::dds::QosProfile latched;
  latched.durability = vtt::dds::Durability::kTransientLocal;
  latched.history_depth = 1;
  vtt::dds::QosProfile sensor;
  sensor.reliability = vtt::dds::Reliability::kBestEffort;
  sensor.history_depth = 5;
  sensor.deadline = std::chrono::milliseconds(100);

  SampleBag bag(mcap, samples);
  bag.topic<m::PoseStamped>("/vtt/pose_stamped", t::pose_stamped, sensor);
  bag.topic<m::Twist>("/vtt/twist", t::twist, reliable);
  bag.topic<m::TwistStamped>("/vtt/twist_stamped", t::twist_stamped, reliable);
  bag.topic<m::Path>("/vtt/path", t::path, latched);
  bag.topic<m::MarkerArray>("/vtt/markers", t::marker_array, reliable);
  bag.topic<m::DiagnosticArray>("/diagnostics", t::diagnostic_array, reliable);
  vtt::dds::QosProfile rosout = latched;  // rclcpp's /rosout profile
  rosout.history_depth = 1000;
  rosout.lifespan = std::chrono::seconds(10);
  bag.topic<m::Log>("/rosout", t::log_record, rosout);
  bag.topic<m::ParticipantEntitiesInfo>("ros_discovery_info", t::participant_entities_info,
                                        latched);
  bag.topic<m::Tube>("/vtt/tube", t::tube, latched);
  bag.topic<m::StateEnclosure>("/vtt/pose", t::state_enclosure, sensor);
  bag.topic<m::Command>("/vtt/command", t::command, reliable);
  bag.topic<m::StateStamped>("/vtt/debug/true_state", t::state_stamped, sensor);
  std::ofstream(json_path) << bag.finish();
  std::cout << "wrote " << mcap << " and " << json_path << " (" << samples
            << " samples per topic, 12 topics)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: vtt_interop_write_samples OUT.mcap EXPECTED.json [SAMPLES]\n";
  if (argc == 2 && std::string(argv[1]) == "--help") {
    std::cout << usage
              << "Writes samples of every vtt and standard message type vtt sends into a\n"
                 "rosbag2-style MCAP file, and the values sent as JSON (for check_mcap.mjs).\n";
    return 0;
  }
  if (argc < 3 || argc > 4) {
    std::cerr << usage;
    return 2;
  }
  try {
    return run(argv[1], argv[2], argc == 4 ? std::stoi(argv[3]) : 3);
  } catch (const std::exception& e) {
    std::cerr << "vtt_interop_write_samples: " << e.what() << "\n";
    return 1;
  }
}
