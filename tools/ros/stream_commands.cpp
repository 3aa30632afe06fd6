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
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include "ros2/bridge/raw_endpoints.hpp"
#include "ros2/interfaces/dynamic_message.hpp"
#include "ros2/interfaces/message_format.hpp"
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
  std::vector<dds::DiscoveredEndpoint> writers;
};

// `seconds` after the command began; never for 0.
Clock::time_point deadline_after(const CommonOptions& o, double seconds) {
  return seconds > 0 ? o.started + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(seconds))
                     : Clock::time_point::max();
}

// Waits for a publisher of `topic`: it decides the type (when not given) and the QoS to request.
// After the spin time without one, warns as ros2 does; with the type given it then subscribes
// with the default QoS, as ros2 does, and without it keeps waiting until `deadline` (nullopt
// then, or on a signal). `command` is "echo" or "hz", for the hint.
std::optional<TopicTarget> find_target(GraphSession& s, const CommonOptions& o,
                                       const std::string& topic, const std::string& type,
                                       Clock::time_point deadline, const char* command) {
  if (!type.empty() && !ros2::is_raw_type(type)) {  // bad use: say so before any waiting
    std::string known;
    for (const auto& k : ros2::raw_types()) {
      known += (known.empty() ? "" : ", ") + k;
    }
    throw std::invalid_argument("message type '" + type +
                                "' is not one vtt carries (known: " + known + ")");
  }
  TopicTarget t{dds_topic_of(topic), type, {}};
  const auto warn_at = std::min(deadline, deadline_after(o, o.spin_time_s));
  bool warned = false;
  while (true) {
    for (const auto& e : s.snapshot().endpoints) {
      if (e.is_writer && e.dds_topic == t.dds_topic) {
        t.writers.push_back(e);
      }
    }
    if (!t.writers.empty()) {
      break;
    }
    const auto now = Clock::now();
    if (!warned && now >= warn_at) {
      warned = true;
      std::cerr << "WARNING: topic [" << topic << "] does not appear to be published yet\n";
      if (!type.empty()) {
        break;
      }
      std::cerr << "vtt_ros: waiting for a publisher to learn the type of " << topic
                << " (or give it: vtt_ros topic " << command << " " << topic << " TYPE)\n";
    }
    if (now >= deadline || g_stop != 0) {
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (t.type.empty()) {
    t.type = ros2::dds_type_to_ros(t.writers.front().dds_type);
  }
  return t;
}

// What a waiting command says when it ends without a publisher of an unknown type (nothing
// more on a signal).
int no_publisher(const std::string& topic, const char* command) {
  if (g_stop != 0) {
    return 1;
  }
  std::cerr << "vtt_ros: no publisher of " << topic
            << " was discovered, so its type is unknown (give it: vtt_ros topic " << command << " "
            << topic << " TYPE)\n";
  return 1;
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
  const auto deadline = deadline_after(o, e.timeout_s);
  const std::optional<TopicTarget> found = find_target(s, o, e.topic, e.type, deadline, "echo");
  if (!found) {
    return no_publisher(e.topic, "echo");
  }
  const TopicTarget& t = *found;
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
  wait_or_stop(lock, cv, deadline,
               [&] { return !error.empty() || (e.count > 0 && printed >= e.count); });
  if (!error.empty()) {
    std::cerr << "vtt_ros: " << error << "\n";
    return 1;
  }
  if (printed == 0 || (e.count > 0 && printed < e.count)) {
    std::cerr << "vtt_ros: " << printed << " message" << (printed == 1 ? "" : "s") << " on "
              << e.topic << (e.count > 0 ? " of " + std::to_string(e.count) + " wanted" : "")
              << "\n";
    return 1;
  }
  return 0;
}

int topic_hz(GraphSession& s, const CommonOptions& o, const HzOptions& h, std::ostream& out) {
  const auto end = deadline_after(o, h.duration_s);
  const std::optional<TopicTarget> found = find_target(s, o, h.topic, h.type, end, "hz");
  if (!found) {
    out << "received 0 messages\n";
    return no_publisher(h.topic, "hz");
  }
  const TopicTarget& t = *found;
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
