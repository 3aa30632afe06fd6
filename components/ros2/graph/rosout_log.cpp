#include "ros2/graph/rosout_log.hpp"

#include <chrono>

namespace vtt::ros2 {

dds::QosProfile rosout_qos() {
  dds::QosProfile q = discovery_qos();  // reliable, transient local, keep last
  q.history_depth = 1000;
  q.lifespan = std::chrono::seconds(10);
  return q;
}

msg::Log to_log_message(const config::LogRecord& record) {
  constexpr std::int64_t kNsPerSecond = 1'000'000'000;
  msg::Log m;
  m.stamp.sec = static_cast<std::int32_t>(record.time_ns / kNsPerSecond);
  m.stamp.nanosec = static_cast<std::uint32_t>(record.time_ns % kNsPerSecond);
  m.level = static_cast<std::uint8_t>(record.severity);
  m.name = record.name;
  m.msg = record.message;
  m.file = record.file;
  m.function = record.function;
  m.line = record.line;
  return m;
}

RosoutLog::RosoutLog(config::Logger& logger, dds::Participant& participant, NodeGraph& graph)
    : logger_(logger),
      graph_(graph),
      writer_(participant.create_writer<msg::Log>(kRosoutTopic, rosout_qos())) {
  graph_.add(writer_);
  logger_.set_sink([this](const config::LogRecord& r) { writer_.write(to_log_message(r)); });
}

RosoutLog::~RosoutLog() {
  logger_.set_sink({});
  graph_.remove(writer_.guid());
}

}  // namespace vtt::ros2
