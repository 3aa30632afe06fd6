// vtt_ros: what `ros2 node list|info` and `ros2 topic list|info|echo|hz` show, for people (and
// tests) without ROS 2. Reads the DDS graph (builtin discovery topics) and ros_discovery_info by
// ROS 2's rules, decodes every message type vtt knows from its .msg definition.
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/transport/command_line.hpp"
#include "dds/transport/participant_options.hpp"
#include "tools/ros/commands.hpp"

namespace {

constexpr const char* kHelp = R"(usage: vtt_ros [OPTIONS] COMMAND ...

  dds list                        every DDS participant and endpoint discovered (raw names)
  node list                       the ROS 2 nodes on the domain (ros2 node list)
  node info NODE                  a node's subscribers and publishers (ros2 node info)
  topic list [-t]                 topics, with -t their types (ros2 topic list)
  topic info [-v] TOPIC           type, publisher/subscription counts; -v per endpoint: node,
                                  type hash, GID, QoS (ros2 topic info -v)
  topic echo TOPIC [TYPE] [--once] [--count N] [--timeout S]
                                  messages as YAML, "---" after each (ros2 topic echo); ends
                                  S seconds after the start (discovery included), or on Ctrl-C
  topic hz TOPIC [TYPE] [--window N] [--duration S]
                                  receive rate, printed every second (ros2 topic hz); ends S
                                  seconds after the start, or on Ctrl-C
  echo and hz: without a publisher after the spin time they warn ("WARNING: topic [/x] does
  not appear to be published yet"); with TYPE they then subscribe with the default QoS, without
  it they wait for a publisher to learn the type. node info and topic info wait the spin time,
  then up to 10 s more for the node or topic named.

options:
  --dds VENDOR        fastdds | cyclonedds (default: VTT_DDS_VENDOR, RMW_IMPLEMENTATION, cyclonedds)
  --domain ID         DDS domain (default: ROS_DOMAIN_ID or 0)
  --dds-config FILE   vendor XML; "{vendor}" is replaced by fastdds/cyclonedds
  --spin-time S       how long to wait for discovery (default 2)
  -a, --include-hidden  also show hidden nodes and topics (names starting with '_')
  -h, --help          this text
Exit status: 0 on success, 1 when the node/topic is not found or nothing arrived (echo: fewer
than --count messages, or none), 2 on bad use.
)";

struct Args {
  std::vector<std::string> words;
  bool flag(const std::string& name) {
    for (auto it = words.begin(); it != words.end(); ++it) {
      if (*it == name) {
        words.erase(it);
        return true;
      }
    }
    return false;
  }
  std::optional<std::string> value(const std::string& name) {
    return vtt::dds::consume_option(words, name);
  }
};

double number(const std::optional<std::string>& text, double fallback, const std::string& what) {
  if (!text) {
    return fallback;
  }
  std::size_t used = 0;
  const double v = std::stod(*text, &used);
  if (used != text->size() || v < 0) {
    throw std::invalid_argument(what + ": expected a non-negative number, got '" + *text + "'");
  }
  return v;
}

int dispatch(Args& a, const vtt::dds::ParticipantOptions& options) {
  using namespace vtt::ros_cli;
  CommonOptions common;
  common.spin_time_s = number(a.value("--spin-time"), 2.0, "--spin-time");
  common.include_hidden = a.flag("-a") || a.flag("--include-hidden");
  const bool types = a.flag("-t");
  const bool verbose = a.flag("-v") || a.flag("--verbose");
  const bool once = a.flag("--once");
  const auto count = a.value("--count");
  const auto timeout = a.value("--timeout");
  const auto window = a.value("--window");
  const auto duration = a.value("--duration");
  auto& w = a.words;  // w[0] is the program name
  if (w.size() < 3) {
    throw std::invalid_argument("missing command (see --help)");
  }
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (w[i].starts_with("--")) {
      throw std::invalid_argument("unknown option '" + w[i] + "'");
    }
  }
  const std::string group = w[1];
  const std::string cmd = w[2];
  const std::vector<std::string> rest(w.begin() + 3, w.end());
  GraphSession session(options);
  if (group == "dds" && cmd == "list" && rest.empty()) {
    return dds_endpoints(session, common, std::cout);
  }
  if (group == "node" && cmd == "list" && rest.empty()) {
    return node_list(session, common, std::cout);
  }
  if (group == "node" && cmd == "info" && rest.size() == 1) {
    return node_info(session, common, rest[0], std::cout);
  }
  if (group == "topic" && cmd == "list" && rest.empty()) {
    return topic_list(session, common, types, std::cout);
  }
  if (group == "topic" && cmd == "info" && rest.size() == 1) {
    return topic_info(session, common, rest[0], verbose, std::cout);
  }
  if (group == "topic" && cmd == "echo" && (rest.size() == 1 || rest.size() == 2)) {
    EchoOptions e{rest[0], rest.size() == 2 ? rest[1] : "", once ? 1 : 0, 0};
    e.count = count ? static_cast<int>(number(count, 0, "--count")) : e.count;
    e.timeout_s = number(timeout, 0, "--timeout");
    return topic_echo(session, common, e, std::cout);
  }
  if (group == "topic" && cmd == "hz" && (rest.size() == 1 || rest.size() == 2)) {
    HzOptions h{rest[0], rest.size() == 2 ? rest[1] : "", 10000, 0};
    h.window = static_cast<std::size_t>(number(window, 10000, "--window"));
    h.duration_s = number(duration, 0, "--duration");
    return topic_hz(session, common, h, std::cout);
  }
  throw std::invalid_argument("unknown command '" + group + " " + cmd + "' (see --help)");
}

}  // namespace

int main(int argc, char** argv) {
  Args args{std::vector<std::string>(argv, argv + argc)};
  if (args.flag("-h") || args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  vtt::ros_cli::install_signal_handlers();
  vtt::dds::ParticipantOptions options;
  try {
    options = vtt::dds::participant_options_from_environment("vtt_ros");
    vtt::dds::consume_participant_args(args.words, options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "vtt_ros: " << e.what() << "\n";
    return 2;
  }
  try {
    return dispatch(args, options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "vtt_ros: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vtt_ros: " << e.what() << "\n";
    return 1;
  }
}
