#include "tools/dds_probe/probe_options.hpp"

#include <stdexcept>

#include "dds/messages/message_types.hpp"
#include "dds/transport/command_line.hpp"

namespace vtt::probe {

const char* const kProbeUsage =
    R"(dds_probe: write deterministic vtt samples, or read and check them (transport tests).

  dds_probe --role writer|reader --type T[,T...]|all [options]

  --dds fastdds|cyclonedds   vendor (default: VTT_DDS_VENDOR, RMW_IMPLEMENTATION, cyclonedds)
  --domain N                 DDS domain id (default ROS_DOMAIN_ID or 0)
  --dds-config FILE          vendor XML ("{vendor}" is replaced by the vendor name)
  --topic NAME               ROS topic prefix; each type uses NAME/<type> (default /vtt_probe)
  --qos-file FILE --profile NAME   QoS profile (default: ROS 2 default QoS)
  --count N                  writer: samples 0..N-1; reader: valid samples expected per type
  --period-ms P              writer: pause between samples (default 10)
  --wait-match-s S           writer: wait up to S s for a reader before writing (0: don't)
  --linger-s S               writer: stay S s after writing, less once all readers left;
                             with --wait-incompatible (either role): stay S s after the event
  --corrupt K[,K...]         writer: spoil samples 1, 2, ... with K = nan | inverted
  --large-boxes B            Tube only: B boxes per tube (large-sample test)
  --rejects N                reader: rejected samples expected per type
  --deadline-misses N        reader: deadline misses expected after the last expected sample
  --wait-incompatible        succeed on an incompatible-QoS event (either role)
  --wait-liveliness-lost     reader: succeed once a matched writer is reported not alive
  --timeout-s S              give up (exit 1) after S s (default 20)
  --settle-ms M              reader: keep listening M ms after success (default 300)

Output: one line per event, "<ms since start> <what> <type> key=value...". Exit 0 when every
expectation is met, 1 on timeout, 2 on bad usage.
Types (every topic type vtt has):)";

std::vector<std::string> all_probe_types() {
  std::vector<std::string> names;
  // NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_PROBE_NAME(T) \
  names.emplace_back(     \
      msg::MessageTraits<T>::kRosName.substr(msg::MessageTraits<T>::kRosName.rfind('/') + 1));
  VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_PROBE_NAME)
#undef VTT_PROBE_NAME
  // NOLINTEND(bugprone-macro-parentheses)
  return names;
}

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

template <class Number>
Number number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  try {
    double v = std::stod(text, &used);
    if (used == text.size() && v >= 0) return static_cast<Number>(v);
  } catch (const std::exception&) {
    // reported below
  }
  throw std::invalid_argument(flag + ": '" + text + "' is not a non-negative number");
}

bool take_flag(std::vector<std::string>& args, const std::string& flag) {
  for (auto it = args.begin() + 1; it != args.end(); ++it) {
    if (*it == flag) {
      args.erase(it);
      return true;
    }
  }
  return false;
}

}  // namespace

ProbeOptions parse_probe_options(std::vector<std::string> args, bool& help) {
  args.insert(args.begin(), "dds_probe");  // consume_option keeps args[0]
  ProbeOptions o;
  help = take_flag(args, "--help") || take_flag(args, "-h");
  if (help) return o;
  o.participant = dds::participant_options_from_environment("dds_probe");
  dds::consume_participant_args(args, o.participant);
  auto opt = [&](const char* flag) { return dds::consume_option(args, flag); };
  const auto role = opt("--role");
  if (!role || (*role != "writer" && *role != "reader")) {
    throw std::invalid_argument("--role writer|reader is required");
  }
  o.role = *role == "writer" ? Role::kWriter : Role::kReader;
  const auto types = opt("--type");
  if (!types) throw std::invalid_argument("--type is required");
  o.types = *types == "all" ? all_probe_types() : split(*types);
  if (auto v = opt("--topic")) o.topic = *v;
  if (auto v = opt("--qos-file")) o.qos_file = *v;
  if (auto v = opt("--profile")) o.profile = *v;
  if (auto v = opt("--count")) o.count = number<int>("--count", *v);
  if (auto v = opt("--period-ms")) o.period_ms = number<int>("--period-ms", *v);
  if (auto v = opt("--wait-match-s")) o.wait_match_s = number<double>("--wait-match-s", *v);
  if (auto v = opt("--linger-s")) o.linger_s = number<double>("--linger-s", *v);
  if (auto v = opt("--corrupt")) {
    for (const auto& k : split(*v)) o.corrupt.push_back(parse_corruption(k));
  }
  if (auto v = opt("--large-boxes")) o.large_boxes = number<std::size_t>("--large-boxes", *v);
  if (auto v = opt("--rejects")) o.rejects = number<int>("--rejects", *v);
  if (auto v = opt("--deadline-misses")) o.deadline_misses = number<int>("--deadline-misses", *v);
  if (auto v = opt("--timeout-s")) o.timeout_s = number<double>("--timeout-s", *v);
  if (auto v = opt("--settle-ms")) o.settle_ms = number<int>("--settle-ms", *v);
  o.wait_incompatible = take_flag(args, "--wait-incompatible");
  o.wait_liveliness_lost = take_flag(args, "--wait-liveliness-lost");
  if (args.size() > 1) throw std::invalid_argument("unknown argument '" + args[1] + "'");
  return o;
}

}  // namespace vtt::probe
