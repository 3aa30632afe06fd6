#pragma once
// The message of the LaunchError a piece of parsing throws, for the parser tests.

#include <string>

#include "launch/launch_error.hpp"

namespace vtt::launch {

/// What `parse()` throws as LaunchError ("" when it throws nothing).
template <class Parse>
std::string launch_error_text(Parse parse) {
  try {
    (void)parse();
  } catch (const LaunchError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vtt::launch
