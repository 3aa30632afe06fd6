#pragma once
/// Lets a backend destroy a vendor listener safely: every vendor callback passes through the
/// gate (concurrently with others: no lock order with vendor mutexes is imposed), and close()
/// waits for the callbacks in flight and turns later ones into no-ops.
#include <mutex>
#include <shared_mutex>
#include <utility>

namespace vtt::dds::detail {

class ListenerGate {
 public:
  template <class F>
  void pass(F&& f) noexcept {
    const std::shared_lock<std::shared_mutex> lock(mutex_);
    if (!closed_) std::forward<F>(f)();
  }
  /// Must not be called from inside a callback.
  void close() noexcept {
    const std::unique_lock<std::shared_mutex> lock(mutex_);
    closed_ = true;
  }

 private:
  std::shared_mutex mutex_;
  bool closed_ = false;
};

}  // namespace vtt::dds::detail
