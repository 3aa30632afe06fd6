#pragma once
/// The tracker's own checks of a received tube, after the transport's edge validation
/// (dds/messages/validate.cpp: finite numbers, ordered intervals, time chain, sizes) and before
/// the tube reaches TrackerLoop. They use what only the tracker knows: its frame and the
/// scenario's workspace and obstacles. A tube from a buggy or rogue publisher is refused with a
/// reason that names the field and the offending values; the tube in use is kept.
///
/// Checks, in this order (the first that fails is the reason):
///  - header.frame_id is the tracker's frame (a tube in another frame would be followed in the
///    wrong coordinates);
///  - the first box's state contains the tube's start box `initial` (Tube.msg: the tube leads
///    from the initial box to the goal; a tube that does not contain its own start is not one);
///  - every box's (x, y) projection lies in the scenario's closed workspace and is disjoint from
///    every closed obstacle box of the scenario: exact comparisons of the interval bounds, the
///    same test the planner proved its boxes with (planning/validity_checker.hpp), so a real
///    tube always passes and a box that touches an obstacle is refused.
/// The obstacles the tube message carries are the sender's claim and are not trusted.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/planning/obstacle_index.hpp"
#include "core/scenario/scenario.hpp"
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::tracker_node {

namespace intake_key {
/// Status keys added to the tracker's DiagnosticStatus (see TrackerNode).
inline constexpr std::string_view kRefused = "tubes_refused_at_intake";       ///< count
inline constexpr std::string_view kLastRefusal = "last_tube_intake_refusal";  ///< text
}  // namespace intake_key

class TubeIntake {
 public:
  /// frame_id: the tracker's frame; scenario: its workspace and obstacles. Throws
  /// std::invalid_argument for an empty frame_id.
  TubeIntake(std::string frame_id, const Scenario& scenario);

  /// Why `m` must not reach the tracker, naming the field and the values, or nothing.
  /// Precondition: `m` passed vtt::msg::validate (finite, ordered intervals, at least one box).
  std::optional<std::string> check(const msg::Tube& m) const;

  /// Counts a refusal (by check(), or a sample the transport's edge validation dropped) and
  /// returns the log line "refused tube ...: <reason>".
  std::string refuse(const std::string& source, const std::string& reason);

  /// Appends the intake's keys (intake_key) to `status`.
  void add_status(msg::DiagnosticStatus& status) const;

  std::uint64_t refused() const { return refused_; }
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  std::optional<std::string> check_start(const msg::Tube& m) const;
  std::optional<std::string> check_box(std::size_t k, const msg::TubeBox& b) const;

  std::string frame_id_;
  PlanarBox workspace_;
  std::vector<PlanarBox> obstacles_;
  planning::ObstacleIndex index_;  // over obstacles_
  std::uint64_t refused_ = 0;
  std::string last_refusal_;
};

}  // namespace vtt::tracker_node
