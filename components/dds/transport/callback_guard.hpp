#pragma once
/// The vendor-callback boundary used by both backends: serialises one endpoint's callbacks,
/// stops them once the endpoint is closing, and turns exceptions into `error` reports so none
/// escapes into a vendor thread.
#include <functional>
#include <mutex>
#include <string>

namespace vtt::dds::detail {

class CallbackGuard {
 public:
  explicit CallbackGuard(std::function<void(const std::string&)> on_error)
      : on_error_(std::move(on_error)) {}

  /// Runs f() unless closed, under the endpoint's callback mutex, catching everything.
  template <class F>
  void run(F&& f) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    try {
      std::forward<F>(f)();
    } catch (const std::exception& e) {
      report(e.what());
    } catch (...) {
      report("unknown exception");
    }
  }

  /// After close() returns, no callback is running and none will start. Call it before the
  /// vendor entity is deleted. Must not be called from inside a callback.
  void close() noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }

 private:
  // Reports through on_error_, or stderr if there is none or it throws itself.
  void report(const std::string& what) noexcept;

  std::function<void(const std::string&)> on_error_;
  std::mutex mutex_;
  bool closed_ = false;
};

}  // namespace vtt::dds::detail
