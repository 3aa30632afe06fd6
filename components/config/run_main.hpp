#pragma once

#include <functional>
#include <string_view>

namespace vtt::config {

/// Exit code for bad configuration or arguments (like a usage error).
inline constexpr int kExitConfigError = 2;
/// Exit code for any other exception escaping a main.
inline constexpr int kExitFailure = 1;

/// Runs a main's `body` so that bad input never ends in an uncaught exception: a ConfigError or
/// ArgumentError prints `program: <file:line:col: key: problem>` on stderr and returns
/// kExitConfigError; any other std::exception prints `program: error: <what>` and returns
/// kExitFailure. Otherwise returns what `body` returns.
int run_main(std::string_view program, const std::function<int()>& body);

}  // namespace vtt::config
