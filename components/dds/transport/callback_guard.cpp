#include "dds/transport/callback_guard.hpp"

#include <cstdio>

namespace vtt::dds::detail {

void CallbackGuard::report(const std::string& what) noexcept {
  try {
    if (on_error_) {
      on_error_(what);
      return;
    }
  } catch (...) {
    // fall through: the error handler itself failed; stderr is the last resort.
  }
  std::fprintf(stderr, "vtt::dds: exception in a DDS callback: %s\n", what.c_str());
}

}  // namespace vtt::dds::detail
