#include "latency_ddsperf.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "latency_process.hpp"

namespace vtt::bench {

namespace {

// ddsperf ping prints once a second, e.g.
// "[1442] 2.000  vm:1425 size 600 mean 97.802us min 56.972us 50% 94.323us 90% ... cnt 100".
std::vector<double> per_second_medians(const std::string& log_path) {
  std::vector<double> out;
  std::ifstream in(log_path);
  for (std::string line; std::getline(in, line);) {
    const auto size = line.find(" size ");
    const auto median = line.find(" 50% ");
    if (size == std::string::npos || median == std::string::npos) continue;
    try {
      out.push_back(std::stod(line.substr(median + 5)));
    } catch (const std::exception&) {  // a line of another shape: not a report
    }
  }
  return out;
}

}  // namespace

DdsperfResult run_ddsperf(int domain, std::size_t size_bytes, double rate_hz, double duration_s,
                          const std::string& cyclone_config) {
  DdsperfResult r;
  const std::vector<std::string> env =
      cyclone_config.empty() ? std::vector<std::string>{}
                             : std::vector<std::string>{"CYCLONEDDS_URI=file://" + cyclone_config};
  const auto whole = static_cast<int>(std::ceil(duration_s));
  try {
    ChildProcess pong(
        {"ddsperf", "-D", std::to_string(whole + 4), "-i", std::to_string(domain), "pong"}, env,
        temp_log_path("ddsperf_pong"));
    ChildProcess ping(
        {"ddsperf", "-D", std::to_string(whole + 1), "-i", std::to_string(domain), "ping",
         std::to_string(static_cast<int>(rate_hz)) + "Hz", "size", std::to_string(size_bytes)},
        env, temp_log_path("ddsperf_ping"));
    const auto status = ping.wait_exit(std::chrono::seconds(whole + 30));
    pong.stop(std::chrono::seconds(2));
    std::vector<double> medians = per_second_medians(ping.log_path());
    if (!status || *status != 0 || medians.size() < 2) {
      r.note = "ddsperf ping: exit " + (status ? std::to_string(*status) : "timeout") + ", " +
               std::to_string(medians.size()) + " reports; log " + ping.log_path();
      return r;
    }
    medians.erase(medians.begin());  // the first second includes discovery
    std::sort(medians.begin(), medians.end());
    r.seconds = medians.size();
    r.median_us = medians[medians.size() / 2];
  } catch (const std::runtime_error& e) {
    r.note = e.what();
  }
  return r;
}

}  // namespace vtt::bench
