#pragma once
/// Names of every message type on the wire (MessageTraits, generated into message_types.hpp),
/// and edge validation of incoming samples.
#include <optional>
#include <string>

#include "dds/messages/message_types.hpp"  // IWYU pragma: export

namespace vtt::msg {

/// Edge validation: returns why a received sample must not reach the method (NaN or infinite
/// numbers, inverted intervals, absurd sizes), or nothing when it is well formed. The message
/// names the field and the offending value, e.g. "boxes[12].state.x: lower 3 > upper 2".
/// Types without semantic constraints (markers, diagnostics) always pass.
std::optional<std::string> validate(const Tube& m);
std::optional<std::string> validate(const StateEnclosure& m);
std::optional<std::string> validate(const Command& m);
std::optional<std::string> validate(const StateStamped& m);
/// A log record: its level is one of the five of rcl_interfaces/msg/Log, no text holds a NUL.
std::optional<std::string> validate(const Log& m);
/// A map: finite resolution > 0 and origin, a rotation about z, width x height cells (at most
/// kMaxMapCells), the data exactly that many.
std::optional<std::string> validate(const OccupancyGrid& m);
template <class T>
std::optional<std::string> validate(const T&) {
  return std::nullopt;
}

}  // namespace vtt::msg
