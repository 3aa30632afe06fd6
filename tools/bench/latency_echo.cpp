#include "latency_echo.hpp"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "node/wire_time.hpp"

namespace vtt::bench {

int run_echo(const dds::ParticipantOptions& participant, const std::string& qos_file,
             double period_s, std::size_t steps, int poll_ms, const std::string& topic_prefix,
             const std::atomic<bool>& stop) {
  const dds::QosProfiles qos = dds::load_qos_profiles(qos_file);
  const std::int64_t period_ns = node::seconds_to_ns(period_s);
  dds::QosProfile command_qos = qos.at("command");
  command_qos.deadline = std::chrono::nanoseconds(period_ns);
  dds::Participant p(participant);
  dds::Writer<msg::Command> command =
      p.create_writer<msg::Command>(topic_prefix + "/cmd", command_qos);
  msg::Command reply;
  reply.header.frame_id = "map";
  // A command that passes validate(): the enclosure's time chain covers [0, horizon].
  const std::size_t n = steps > 0 ? steps : 1;
  reply.horizon = node::duration_from_ns(10 * period_ns);
  const double dt = 10 * period_s / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double t1 = k + 1 == n ? 10 * period_s + 1e-6 : static_cast<double>(k + 1) * dt;
    reply.enclosure.push_back({{t, t1}, {{0, 0.1}, {0, 0.1}, {-0.1, 0.1}}});
  }
  auto answer = [&](const msg::StateEnclosure& m) {
    reply.header.stamp = node::time_from_ns(node::wall_clock_ns());
    reply.seq = m.seq;
    reply.start = node::time_from_ns(node::to_ns(m.header.stamp) + period_ns);
    command.write(reply);
  };
  std::mutex mutex;
  std::optional<msg::StateEnclosure> newest;  // poll mode: the callback only stores the pose
  auto pose = p.create_reader<msg::StateEnclosure>(
      topic_prefix + "/pose", qos.at("pose"),
      [&](const msg::StateEnclosure& m, const dds::SampleInfo&) {
        if (poll_ms <= 0) {
          answer(m);  // only this reader's callbacks touch `reply`; they never overlap
          return;
        }
        const std::lock_guard lock(mutex);
        newest = m;
      });
  std::printf("echo ready on %s/pose: %zu enclosure steps, %s\n", topic_prefix.c_str(), n,
              poll_ms > 0 ? "answering from a loop that polls every poll_ms"
                          : "answering from the reader callback");
  std::fflush(stdout);
  while (!stop.load()) {
    if (poll_ms <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    std::optional<msg::StateEnclosure> m;
    {
      const std::lock_guard lock(mutex);
      m.swap(newest);
    }
    if (m) answer(*m);
    // The tracker's run loop (components/tracker/tracker_node.cpp) sleeps 1 ms between polls.
    std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
  }
  return 0;
}

}  // namespace vtt::bench
