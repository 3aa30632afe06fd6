// topic echo / topic hz: subscribe by type name through the raw readers.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

#include "ros2/bridge/raw_endpoints.hpp"
#include "ros2/dynamic_message.hpp"
#include "ros2/message_format.hpp"
#include "tools/ros/commands.hpp"

namespace vtt::ros_cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;  // NOLINT: written by the signal handler only
void on_signal(int /*signal*/) { g_stop = 1; }

using Clock = std::chrono::steady_clock;

// The topic's type (given, or the one its endpoints carry) and the writers found on it.
struct TopicTarget {
  std::string dds_topic;
  std::string type;
  std::vector<ros2::DiscoveredEndpoint> writers;
};

TopicTarget find_target(GraphSession& s, const CommonOptions& o, const std::string& topic,
                        const std::string& type) {
  TopicTarget t{dds_topic_of(topic), type, {}};
  // Wait for a publisher: it decides the type and the QoS to request (a loaded machine can take
  // seconds to discover it, hence the margin over the spin time).
  const auto deadline = Clock::now() + std::chrono::duration<double>(o.spin_time_s + 10.0);
  while (true) {
    t.writers.clear();
    for (const auto& e : s.snapshot().endpoints) {
      if (e.is_writer && e.dds_topic == t.dds_topic) {
        t.writers.push_back(e);
      }
    }
    if (!t.writers.empty() || Clock::now() >= deadline || g_stop != 0) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (t.type.empty() && !t.writers.empty()) {
    t.type = ros2::dds_type_to_ros(t.writers.front().dds_type);
  }
  if (t.type.empty()) {
    throw std::invalid_argument("no publisher on " + topic +
                                " was discovered: give its type (vtt_ros topic echo TOPIC TYPE)");
  }
  return t;
}

bool wait_or_stop(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                  Clock::time_point deadline, const auto& done) {
  while (!done()) {
    if (g_stop != 0 || Clock::now() >= deadline) {
      return false;
    }
    cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  return true;
}

}  // namespace

bool stop_requested() { return g_stop != 0; }

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int topic_echo(GraphSession& s, const CommonOptions& o, const EchoOptions& e, std::ostream& out) {
  const TopicTarget t = find_target(s, o, e.topic, e.type);
  std::mutex mutex;
  std::condition_variable cv;
  int printed = 0;
  std::string error;
  ros2::RawReader reader(
      s.participant(), t.dds_topic, t.type, adapt_to_offers(t.writers),
      [&](std::span<const std::uint8_t> cdr, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex);
        if (e.count > 0 && printed >= e.count) {
          return;
        }
        try {
          out << ros2::to_yaml(ros2::decode_cdr(t.type, cdr)) << "---\n" << std::flush;
          ++printed;
        } catch (const std::exception& ex) {
          error = ex.what();
        }
        cv.notify_all();
      },
      dds::TopicNaming::kRaw);
  std::unique_lock lock(mutex);
  const auto deadline = e.timeout_s > 0
                            ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(e.timeout_s))
                            : Clock::time_point::max();
  wait_or_stop(lock, cv, deadline,
               [&] { return !error.empty() || (e.count > 0 && printed >= e.count); });
  if (!error.empty()) {
    std::cerr << "vtt_ros: " << error << "\n";
    return 1;
  }
  return e.count > 0 && printed < e.count ? 1 : 0;
}

int topic_hz(GraphSession& s, const CommonOptions& o, const HzOptions& h, std::ostream& out) {
  const TopicTarget t = find_target(s, o, h.topic, h.type);
  dds::QosProfile qos;  // ros2 topic hz subscribes best effort: it matches every publisher
  qos.reliability = dds::Reliability::kBestEffort;
  std::mutex mutex;
  std::deque<Clock::time_point> arrivals;
  std::uint64_t total = 0;
  ros2::RawReader reader(
      s.participant(), t.dds_topic, t.type, qos,
      [&](std::span<const std::uint8_t>, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex);
        arrivals.push_back(Clock::now());
        if (arrivals.size() > h.window + 1) {
          arrivals.pop_front();
        }
        ++total;
      },
      dds::TopicNaming::kRaw);
  const auto end = h.duration_s > 0
                       ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(h.duration_s))
                       : Clock::time_point::max();
  auto next_report = Clock::now() + std::chrono::seconds(1);
  while (g_stop == 0 && Clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (Clock::now() < next_report) {
      continue;
    }
    next_report += std::chrono::seconds(1);
    const std::lock_guard lock(mutex);
    if (arrivals.size() < 2) {
      out << "no new messages\n" << std::flush;
      continue;
    }
    std::vector<double> gaps;
    for (std::size_t i = 1; i < arrivals.size(); ++i) {
      gaps.push_back(std::chrono::duration<double>(arrivals[i] - arrivals[i - 1]).count());
    }
    double mean = 0;
    for (const double g : gaps) {
      mean += g / static_cast<double>(gaps.size());
    }
    double var = 0;
    for (const double g : gaps) {
      var += (g - mean) * (g - mean) / static_cast<double>(gaps.size());
    }
    const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "average rate: " << 1.0 / mean
         << "\n\tmin: " << *lo << "s max: " << *hi << "s std dev: " << std::setprecision(5)
         << std::sqrt(var) << "s window: " << gaps.size() + 1 << "\n";
    out << line.str() << std::flush;
  }
  const std::lock_guard lock(mutex);
  out << "received " << total << " messages\n";
  return total > 0 ? 0 : 1;
}

}  // namespace vtt::ros_cli
