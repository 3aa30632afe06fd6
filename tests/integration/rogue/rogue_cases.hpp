#pragma once
// The rogue's bad messages, built from what the real system published (the real tube, a real
// command), each with the text its refusal must contain: the field and the offending value.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dds/messages/vtt_msgs.hpp"

namespace vtt::rogue::testing {

/// A bad tube, built when it is sent, and what the tracker's refusal (log line and
/// last_tube_intake_refusal) must say.
struct TubeCase {
  std::string name;
  std::function<msg::Tube()> make;
  std::vector<std::string> expect;  ///< every one must appear in the refusal
};

/// Copies of `real` spoiled one way each (first `huge_boxes` boxes, then NaN, infinities,
/// inverted intervals, no boxes, times going back, a box overlapping the first obstacle,
/// another frame, and a tube that starts ahead of the robot: without the start and without the
/// robot, cut at the box `robot_box()` says holds the robot when it is sent), plan ids from
/// `first_plan_id` on. Precondition: `real` has at least 8 boxes and one obstacle.
std::vector<TubeCase> tube_cases(const msg::Tube& real, std::uint64_t first_plan_id,
                                 std::size_t huge_boxes, std::function<std::size_t()> robot_box);

/// A bad command, built when it is sent (its times are relative to the wall clock), and what
/// the plant's refusal (its log line) must say; `kind` is the plant's refusal counter
/// (status key "refused.<kind>").
struct CommandCase {
  std::string name;
  std::function<msg::Command()> make;
  std::string kind;
  std::vector<std::string> expect;
};

/// NaN and infinite controls, an infinite enclosure bound, controls outside the scenario's
/// bounds (v in [0.2, 1], u in [-1, 1]), a replay of `old` (a real command already superseded:
/// an old sequence number and stamp), and starts an hour ahead, an hour ago and just past.
/// Sequence numbers from `first_seq` on (the log line names them).
std::vector<CommandCase> command_cases(const msg::Command& old, std::uint64_t first_seq);

}  // namespace vtt::rogue::testing
