#pragma once
// The one error type of the launcher: a message that already says where and what.

#include <stdexcept>
#include <string>

namespace vtt::launch {

/// Bad launch file, bad command line or an executable that cannot be found. The message is
/// complete (for launch files it starts with "file:line:column: ").
class LaunchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtt::launch
