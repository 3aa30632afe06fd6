#include "tools/bag/recorder.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "dds/transport/dds_graph.hpp"
#include "ros2/bag/rosbag2_writer.hpp"
#include "ros2/bridge/raw_endpoints.hpp"
#include "ros2/graph/node_graph.hpp"
#include "ros2/graph/ros_graph.hpp"
#include "tools/bag/signals.hpp"

namespace vtt::bag {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// rosbag2's adapt_request_to_offers: reliable/transient local only if every offer is.
dds::QosProfile request_for(const std::vector<ros2::OfferedQos>& offers) {
  dds::QosProfile q;
  q.reliability =
      std::all_of(offers.begin(), offers.end(),
                  [](const auto& o) { return o.qos.reliability == dds::Reliability::kReliable; })
          ? dds::Reliability::kReliable
          : dds::Reliability::kBestEffort;
  q.durability = std::all_of(offers.begin(), offers.end(),
                             [](const auto& o) {
                               return o.qos.durability == dds::Durability::kTransientLocal;
                             })
                     ? dds::Durability::kTransientLocal
                     : dds::Durability::kVolatile;
  return q;
}

class Recorder {
 public:
  Recorder(const RecordOptions& o, const dds::ParticipantOptions& p)
      : options_(o), participant_(p), node_(participant_), graph_(p), bag_(o.output) {
    graph_.ignore(participant_.guid());
  }

  // Subscribes to every wanted topic that has a publisher of a type vtt carries.
  void discover() {
    std::map<std::string, std::pair<std::string, std::vector<ros2::OfferedQos>>> found;
    for (const auto& e : graph_.snapshot().endpoints) {
      const auto topic = ros2::dds_topic_to_ros(e.dds_topic);
      if (!e.is_writer || !topic || !wanted(*topic) || readers_.contains(*topic)) {
        continue;
      }
      auto& [type, offers] = found[*topic];
      type = ros2::dds_type_to_ros(e.dds_type);
      offers.push_back({e.qos, false});
    }
    for (const auto& [topic, entry] : found) {
      const auto& [type, offers] = entry;
      if (!ros2::is_raw_type(type)) {
        if (warned_.insert(topic).second) {
          std::cerr << "vtt_bag: not recording " << topic << ": type " << type << " unknown\n";
        }
        continue;
      }
      bag_.add_topic(topic, type, offers);
      readers_.emplace(topic, std::make_unique<ros2::RawReader>(
                                  participant_, topic, type, request_for(offers),
                                  [this, topic = topic](std::span<const std::uint8_t> cdr,
                                                        const dds::SampleInfo& info) {
                                    on_sample(topic, cdr, info);
                                  }));
      node_.add_reader(readers_.at(topic)->guid());
      std::cerr << "vtt_bag: recording " << topic << " [" << type << "]\n";
    }
  }

  std::uint64_t count() const { return count_.load(); }
  std::size_t topic_count() const { return readers_.size(); }

  // Readers first (no callback may run while the file closes), then the summary.
  void finish() {
    readers_.clear();
    bag_.close();
  }

 private:
  bool wanted(const std::string& topic) const {
    if (options_.all) {
      return options_.include_hidden || !ros2::is_hidden_name(topic);
    }
    return std::find(options_.topics.begin(), options_.topics.end(), topic) !=
           options_.topics.end();
  }

  void on_sample(const std::string& topic, std::span<const std::uint8_t> cdr,
                 const dds::SampleInfo& info) {
    if (options_.max_messages > 0 && count_.load() >= options_.max_messages) {
      return;
    }
    const std::int64_t received = now_ns();
    bag_.write(topic, cdr, received,
               info.source_timestamp_ns > 0 ? info.source_timestamp_ns : received);
    ++count_;
  }

  RecordOptions options_;
  dds::Participant participant_;
  ros2::NodeGraph node_;
  dds::DdsGraph graph_;
  ros2::Rosbag2Writer bag_;
  std::map<std::string, std::unique_ptr<ros2::RawReader>> readers_;
  std::set<std::string> warned_;
  std::atomic<std::uint64_t> count_{0};
};

}  // namespace

int record(const RecordOptions& options, const dds::ParticipantOptions& participant) {
  Recorder recorder(options, participant);
  const auto start = Clock::now();
  const auto limit = std::chrono::duration<double>(options.duration_s);
  while (!stop_requested()) {
    recorder.discover();
    if (options.duration_s > 0 && Clock::now() - start >= limit) {
      break;
    }
    if (options.max_messages > 0 && recorder.count() >= options.max_messages) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const std::size_t topics = recorder.topic_count();
  recorder.finish();
  std::cerr << "vtt_bag: recorded " << recorder.count() << " messages on " << topics
            << " topics to " << options.output << "\n";
  return recorder.count() > 0 ? 0 : 1;
}

}  // namespace vtt::bag
