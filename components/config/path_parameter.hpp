#pragma once
/// File-path parameters of the node settings (scenario_file, qos_file, ...).
#include <string>
#include <string_view>

#include "config/parameter_set.hpp"

namespace vtt::config {

/// The path parameter `name`, a relative path taken relative to the folder of the file that set
/// it (as a path on the command line is taken relative to the working directory). Required: a
/// missing or empty value is a ConfigError at its line. Not required: unset or empty gives "".
std::string path_parameter(const ParameterSet& p, std::string_view name, bool required = true);

}  // namespace vtt::config
