#include "tools/bag/player.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "ros2/bag/qos_yaml.hpp"
#include "ros2/bridge/raw_endpoints.hpp"
#include "ros2/graph/node_graph.hpp"
#include "ros2/mcap/mcap_reader.hpp"
#include "tools/bag/signals.hpp"

namespace vtt::bag {
namespace {

using Clock = std::chrono::steady_clock;

// rosbag2's adapt_offer_to_recorded_offers: the recorded offer when all publishers agreed
// (history back to the default), the default profile otherwise.
dds::QosProfile offer_for(const mcap::Channel& channel) {
  const auto it = channel.metadata.find("offered_qos_profiles");
  const auto offers = it == channel.metadata.end() ? std::vector<dds::QosProfile>{}
                                                   : ros2::parse_offered_qos_profiles(it->second);
  if (offers.empty()) {
    return {};
  }
  for (const auto& o : offers) {
    if (o.reliability != offers[0].reliability || o.durability != offers[0].durability ||
        o.deadline != offers[0].deadline || o.liveliness != offers[0].liveliness ||
        o.liveliness_lease != offers[0].liveliness_lease) {
      std::cerr << "vtt_bag: publishers of " << channel.topic
                << " offered different QoS: playing with the default profile\n";
      return {};
    }
  }
  dds::QosProfile q = offers[0];
  q.history = dds::HistoryKind::kKeepLast;
  q.history_depth = 10;
  return q;
}

}  // namespace

int play(const PlayOptions& options, const dds::ParticipantOptions& participant_options) {
  const mcap::McapFile file = mcap::read_mcap(options.input);
  dds::Participant participant(participant_options);
  ros2::NodeGraph node(participant);
  std::map<std::uint16_t, std::unique_ptr<ros2::RawWriter>> writers;
  for (const auto& [id, channel] : file.channels) {
    const bool selected = options.topics.empty() ||
                          std::find(options.topics.begin(), options.topics.end(), channel.topic) !=
                              options.topics.end();
    const auto schema = file.schemas.find(channel.schema_id);
    if (!selected || schema == file.schemas.end() || !channel.topic.starts_with("/")) {
      continue;
    }
    if (channel.message_encoding != "cdr" || !ros2::is_raw_type(schema->second.name)) {
      std::cerr << "vtt_bag: skipping " << channel.topic << " (" << schema->second.name << ", "
                << channel.message_encoding << ")\n";
      continue;
    }
    auto writer = std::make_unique<ros2::RawWriter>(participant, channel.topic, schema->second.name,
                                                    offer_for(channel));
    node.add_writer(writer->guid());
    writers.emplace(id, std::move(writer));
  }
  const auto wait_end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(options.wait_for_subscribers_s));
  while (!stop_requested() && Clock::now() < wait_end &&
         !std::all_of(writers.begin(), writers.end(),
                      [](const auto& w) { return w.second->matched_count() > 0; })) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::vector<const mcap::Message*> order;
  for (const auto& m : file.messages) {
    if (writers.contains(m.channel_id)) {
      order.push_back(&m);
    }
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->log_time < b->log_time; });
  std::size_t published = 0;
  const auto start = Clock::now();
  for (const auto* m : order) {
    const double offset_s = static_cast<double>(m->log_time - order.front()->log_time) * 1e-9;
    std::this_thread::sleep_until(start +
                                  std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(offset_s / options.rate)));
    if (stop_requested()) {
      break;
    }
    writers.at(m->channel_id)->write(m->data);
    ++published;
  }
  // Give reliable readers time to receive the last samples before the writers go away.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::cerr << "vtt_bag: published " << published << " of " << order.size() << " messages on "
            << writers.size() << " topics\n";
  return published == order.size() ? 0 : 1;
}

}  // namespace vtt::bag
