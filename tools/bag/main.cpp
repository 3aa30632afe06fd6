// vtt_bag: record ROS topics to MCAP as rosbag2 does, and play such files back.
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/transport/command_line.hpp"
#include "dds/transport/participant_options.hpp"
#include "tools/bag/bag_info.hpp"
#include "tools/bag/player.hpp"
#include "tools/bag/recorder.hpp"
#include "tools/bag/signals.hpp"

namespace {

constexpr const char* kHelp =
    R"(usage: vtt_bag record -o FILE.mcap (-a | TOPIC...) [--include-hidden]
                      [--duration S] [--max-messages N]
       vtt_bag play FILE.mcap [--topics TOPIC...] [--rate R] [--wait-for-subscribers S]
       vtt_bag info FILE.mcap

record  subscribes to the topics (all with -a) as their publishers are discovered, with the QoS
        rosbag2 requests (reliable / transient local only if every publisher offers it), and
        writes an MCAP file in rosbag2's layout: profile ros2, ros2msg schemas, cdr messages,
        offered_qos_profiles and topic_type_hash channel metadata. Stops on SIGINT/SIGTERM,
        after --duration seconds or --max-messages messages.
play    republishes every message (of the types vtt carries) with the recorded timing, scaled
        by 1/--rate, with the QoS the original publishers offered.
info    what ros2 bag info prints: file, size, storage, duration, start and end (receive times,
        local time zone and seconds since the epoch), message count, and per topic its type,
        message count and serialization format. Checks the file (CRCs, indexes) on the way.

options: --dds VENDOR, --domain ID, --dds-config FILE (as every vtt process), -h/--help.
Exit status: 0 on success, 1 when nothing was recorded/published or the file is unreadable,
2 on bad use.
)";

double number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < 0) {
    throw std::invalid_argument(what + ": expected a non-negative number, got '" + text + "'");
  }
  return v;
}

int run(std::vector<std::string> args, vtt::dds::ParticipantOptions options) {
  if (args.size() < 2) {
    throw std::invalid_argument("missing command (see --help)");
  }
  const std::string command = args[1];
  args.erase(args.begin() + 1);
  if (command == "record") {
    vtt::bag::RecordOptions r;
    r.output = vtt::dds::consume_option(args, "-o").value_or("");
    if (const auto d = vtt::dds::consume_option(args, "--duration"))
      r.duration_s = number(*d, "--duration");
    if (const auto m = vtt::dds::consume_option(args, "--max-messages")) {
      r.max_messages = static_cast<std::uint64_t>(number(*m, "--max-messages"));
    }
    for (std::size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "-a" || args[i] == "--all") {
        r.all = true;
      } else if (args[i] == "--include-hidden") {
        r.include_hidden = true;
      } else if (args[i].starts_with("-")) {
        throw std::invalid_argument("unknown option '" + args[i] + "'");
      } else {
        r.topics.push_back(args[i]);
      }
    }
    if (r.output.empty() || (r.all == !r.topics.empty())) {
      throw std::invalid_argument("record needs -o FILE and either -a or topics");
    }
    options.node_name = "vtt_bag_recorder";
    return vtt::bag::record(r, options);
  }
  if (command == "play") {
    vtt::bag::PlayOptions p;
    if (const auto r = vtt::dds::consume_option(args, "--rate")) p.rate = number(*r, "--rate");
    if (const auto w = vtt::dds::consume_option(args, "--wait-for-subscribers")) {
      p.wait_for_subscribers_s = number(*w, "--wait-for-subscribers");
    }
    bool topics = false;
    for (std::size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "--topics") {
        topics = true;
      } else if (args[i].starts_with("-")) {
        throw std::invalid_argument("unknown option '" + args[i] + "'");
      } else if (topics) {
        p.topics.push_back(args[i]);
      } else if (p.input.empty()) {
        p.input = args[i];
      } else {
        throw std::invalid_argument("play takes one file, got also '" + args[i] + "'");
      }
    }
    if (p.input.empty() || p.rate <= 0) {
      throw std::invalid_argument("play needs FILE.mcap and --rate > 0");
    }
    options.node_name = "vtt_bag_player";
    return vtt::bag::play(p, options);
  }
  throw std::invalid_argument("unknown command '" + command + "' (see --help)");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  for (const auto& a : args) {
    if (a == "-h" || a == "--help") {
      std::cout << kHelp;
      return 0;
    }
  }
  vtt::bag::install_signal_handlers();
  try {
    if (args.size() >= 2 && args[1] == "info") {  // a file only: no DDS participant
      if (args.size() != 3 || args[2].starts_with("-")) {
        throw std::invalid_argument("info takes one file: vtt_bag info FILE.mcap");
      }
      return vtt::bag::info(args[2], std::cout);
    }
    auto options = vtt::dds::participant_options_from_environment("vtt_bag");
    vtt::dds::consume_participant_args(args, options);
    return run(args, options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "vtt_bag: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vtt_bag: " << e.what() << "\n";
    return 1;
  }
}
