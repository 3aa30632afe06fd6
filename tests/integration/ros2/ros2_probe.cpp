// vtt_ros2_probe: a stand-in ROS 2 node for the graph, echo and bag tests. It owns a NodeGraph
// (ros_discovery_info), publishes the deterministic samples of tests/interop/sample_values.hpp
// (sample k = i % 4 for the i-th message) on each --publish topic, subscribes to each --subscribe
// topic, prints "ready" once its endpoints exist, and "received TOPIC" per sample it gets.
//
// usage: vtt_ros2_probe --node NAME [--ns NS] [--publish=TOPIC=TYPE]... [--subscribe=TOPIC=TYPE]...
//                       [--rate HZ] [--duration S] [--dds V] [--domain D] [--dds-config F]
#include <chrono>
#include <csignal>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds/messages/traits.hpp"
#include "dds/transport/cdr.hpp"
#include "dds/transport/command_line.hpp"
#include "ros2/bridge/raw_endpoints.hpp"
#include "ros2/graph/node_graph.hpp"
#include "sample_values.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;  // NOLINT: written by the signal handler only
void on_signal(int /*signal*/) { g_stop = 1; }

using SampleMaker = std::function<std::vector<std::uint8_t>(int)>;

template <class T, class Make>
std::pair<std::string, SampleMaker> maker(Make make) {
  return {std::string(vtt::msg::MessageTraits<T>::kRosName),
          [make](int k) { return vtt::dds::serialize(make(k), vtt::dds::Vendor::kFastDds); }};
}

const std::map<std::string, SampleMaker>& makers() {
  namespace t = vtt::test;
  namespace m = vtt::msg;
  static const std::map<std::string, SampleMaker> kMakers = {
      maker<m::PoseStamped>(t::pose_stamped),
      maker<m::Twist>(t::twist),
      maker<m::TwistStamped>(t::twist_stamped),
      maker<m::Path>(t::path),
      maker<m::MarkerArray>(t::marker_array),
      maker<m::DiagnosticArray>(t::diagnostic_array),
      maker<m::ParticipantEntitiesInfo>(t::participant_entities_info),
      maker<m::Tube>(t::tube),
      maker<m::StateEnclosure>(t::state_enclosure),
      maker<m::Command>(t::command),
      maker<m::StateStamped>(t::state_stamped),
  };
  return kMakers;
}

std::pair<std::string, std::string> split(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos) {
    throw std::invalid_argument("expected TOPIC=TYPE, got '" + spec + "'");
  }
  return {spec.substr(0, eq), spec.substr(eq + 1)};
}

int run(std::vector<std::string> args) {
  auto options = vtt::dds::participant_options_from_environment("probe");
  vtt::dds::consume_participant_args(args, options);
  options.node_name = vtt::dds::consume_option(args, "--node").value_or("probe");
  options.node_namespace = vtt::dds::consume_option(args, "--ns").value_or("/");
  const double rate = std::stod(vtt::dds::consume_option(args, "--rate").value_or("10"));
  const double duration = std::stod(vtt::dds::consume_option(args, "--duration").value_or("60"));
  std::vector<std::pair<std::string, std::string>> publish;
  std::vector<std::pair<std::string, std::string>> subscribe;
  // Repeatable options (consume_option keeps only the last occurrence).
  for (auto it = args.begin() + 1; it != args.end();) {
    const bool pub = it->starts_with("--publish=");
    const bool sub = it->starts_with("--subscribe=");
    if (!pub && !sub) {
      ++it;
      continue;
    }
    (pub ? publish : subscribe).push_back(split(it->substr(it->find('=') + 1)));
    it = args.erase(it);
  }
  if (args.size() > 1) {
    throw std::invalid_argument("unexpected argument '" + args[1] + "'");
  }

  vtt::dds::Participant participant(options);
  vtt::ros2::NodeGraph graph(participant);
  std::mutex out_mutex;
  std::vector<vtt::ros2::RawWriter> writers;
  std::vector<vtt::ros2::RawReader> readers;
  writers.reserve(publish.size());
  readers.reserve(subscribe.size());
  for (const auto& [topic, type] : publish) {
    writers.emplace_back(participant, topic, type, vtt::dds::QosProfile{});
    graph.add_writer(writers.back().guid());
  }
  for (const auto& [topic, type] : subscribe) {
    readers.emplace_back(
        participant, topic, type, vtt::dds::QosProfile{},
        [&out_mutex, topic = topic](std::span<const std::uint8_t>, const vtt::dds::SampleInfo&) {
          const std::lock_guard lock(out_mutex);
          std::cout << "received " << topic << std::endl;
        });
    graph.add_reader(readers.back().guid());
  }
  {
    const std::lock_guard lock(out_mutex);
    std::cout << "ready" << std::endl;
  }
  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate);
  for (int i = 0; g_stop == 0; ++i) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(i * period));
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        duration) {
      break;
    }
    for (std::size_t w = 0; w < writers.size(); ++w) {
      writers[w].write(makers().at(publish[w].second)(i % 4));
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  if (argc == 2 && args[1] == "--help") {
    std::cout << "usage: vtt_ros2_probe --node NAME [--ns NS] [--publish TOPIC=TYPE]...\n"
                 "       [--subscribe TOPIC=TYPE]... [--rate HZ] [--duration S]\n"
                 "A stand-in ROS 2 node publishing the interop samples (sample i % 4).\n";
    return 0;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::cerr << "vtt_ros2_probe: " << e.what() << "\n";
    return 2;
  }
}
