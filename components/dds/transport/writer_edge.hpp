#pragma once
/// The writer's side of the vendor-callback boundary: forwards writer events behind a
/// CallbackGuard (see reader_edge.hpp for the reader's).
#include <utility>

#include "dds/transport/callback_guard.hpp"
#include "dds/transport/events.hpp"

namespace vtt::dds::detail {

class WriterEdge {
 public:
  explicit WriterEdge(WriterEvents events) : events_(std::move(events)), guard_(events_.error) {}
  template <class Member, class Status>
  void event(Member member, const Status& status) noexcept {
    guard_.run([&] {
      if (events_.*member) (events_.*member)(status);
    });
  }
  void close() noexcept { guard_.close(); }

 private:
  WriterEvents events_;
  CallbackGuard guard_;
};

}  // namespace vtt::dds::detail
