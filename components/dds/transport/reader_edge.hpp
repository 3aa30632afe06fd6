#pragma once
/// The receiving edge shared by both backends: converts, validates (vtt::msg::validate),
/// counts, and delivers or rejects each sample, and forwards reader events, all behind a
/// CallbackGuard. Backends call these from their vendor listeners.
#include <atomic>
#include <cstdint>
#include <string>
#include <utility>

#include "dds/messages/traits.hpp"
#include "dds/transport/callback_guard.hpp"
#include "dds/transport/events.hpp"
#include "dds/transport/ports.hpp"

namespace vtt::dds::detail {

class ReaderEdge {
 public:
  explicit ReaderEdge(ReaderEvents events) : events_(std::move(events)), guard_(events_.error) {}

  /// convert(T&) fills the sample from the vendor's wire type (it may throw, e.g. a sequence
  /// longer than a fixed-size field). Then the sample is validated and either passed to
  /// on_sample or counted and reported as rejected.
  template <class T, class Convert>
  void receive(Convert&& convert, const SampleCallback<T>& on_sample,
               const SampleInfo& info) noexcept {
    guard_.run([&] {
      T sample;
      std::forward<Convert>(convert)(sample);
      if (const auto reason = vtt::msg::validate(sample)) {
        const std::uint64_t total = rejected_.fetch_add(1) + 1;
        if (events_.rejected) events_.rejected(RejectedSample{*reason, total});
        return;
      }
      accepted_.fetch_add(1);
      if (on_sample) on_sample(sample, info);
    });
  }

  /// Calls the ReaderEvents member `member` with `status`, if it is set.
  template <class Member, class Status>
  void event(Member member, const Status& status) noexcept {
    guard_.run([&] {
      if (events_.*member) (events_.*member)(status);
    });
  }

  /// Reports a problem found by the backend (e.g. a failed take) through `error`.
  void error(const std::string& what) noexcept {
    guard_.run([&] {
      if (events_.error) events_.error(what);
    });
  }

  void close() noexcept { guard_.close(); }
  std::uint64_t accepted_count() const { return accepted_.load(); }
  std::uint64_t rejected_count() const { return rejected_.load(); }

 private:
  ReaderEvents events_;
  CallbackGuard guard_;
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace vtt::dds::detail
