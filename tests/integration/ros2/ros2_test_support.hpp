#pragma once
// Helpers of the ROS 2 view tests: run vtt_ros / vtt_bag / probes on the loopback configuration,
// and compare what vtt_ros echoes (YAML) with the values sent (JSON), field by field.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "probe_process.hpp"

namespace vtt::test {

/// --dds VENDOR --domain D --dds-config <loopback config>.
std::vector<std::string> dds_args(const std::string& vendor, int domain);

/// Runs `program args...` to completion (killed after `timeout`); returns its stdout lines and
/// sets `status` to the exit status (-1 on timeout).
std::vector<std::string> run(const std::string& program, const std::vector<std::string>& args,
                             int& status, std::chrono::seconds timeout = std::chrono::seconds(60));

/// Messages of `topic echo` output: the text between "---" lines.
std::vector<std::string> echoed_messages(const std::vector<std::string>& lines);

/// Empty when the YAML `echo` holds exactly the values of the JSON `expected` (same fields in the
/// same order, same sequence lengths, numbers equal as doubles including the sign of zero and
/// infinities, strings equal); otherwise the path and values of the first difference.
std::string compare_yaml_to_json(const std::string& echo, const std::string& expected);

}  // namespace vtt::test
