#pragma once
/// The plant's defence in depth (issue 7): every command is checked against the tube by the plant
/// itself, so a buggy or rogue tracker cannot drive the robot out of the tube. Two rules, applied
/// by CommandGate after its own (timing, bounds, sequence) rules:
///  (a) the claim: every step of the command's claimed horizon enclosure must be inside the tube;
///  (b) the proof: the plant re-validates the command from ITS OWN latest pose enclosure, with the
///      same core check the tracker uses (tracking::CommandValidator: validated integration with
///      every disturbance of the scenario's bounds): first under the controls the plant has
///      scheduled from the pose's time to the command's start, then under the command itself up
///      to its horizon end. Every whole-step enclosure must be inside the tube. After the horizon
///      the plant brakes and holds its pose (dubins_plant.hpp), so this proves the robot stays in
///      the tube whatever the tracker sends next. Rule (b) alone is the safety argument; rule (a)
///      is cheap and catches a tracker whose own proof does not hold.
///
/// "Inside the tube" is what the tracker's validation means by it (core/tracking/README.md): the
/// union of a window of tube boxes around the robot's box, found by the core TubeLocator from the
/// plant's own pose, pose or position components as the tracker's `containment`. The boxes' time
/// intervals are the planner's schedule, which the tracker deliberately does not follow (it caps
/// the reference speed below the planner's), so the window is chosen by position along the tube,
/// not by time: every box is obstacle-free over its whole time interval, and the obstacles do not
/// move. The window ignores the command's target_box (a rogue value must not widen the search).
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/planning/validity_checker.hpp"
#include "core/tracking/command_validator.hpp"
#include "core/tracking/tube_locator.hpp"
#include "core/tube/tube.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::plant_node {

/// A control the plant has scheduled: in force on [start_ns, end_ns) unless the next scheduled
/// one starts earlier; braked (the pose held exactly) where none is in force.
struct ScheduledControl {
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 0;
  double v = 0.0;  ///< [m/s]
  double u = 0.0;  ///< [rad/s]
};

/// What the plant knows of its own motion, for rule (b).
struct OwnMotion {
  std::optional<StateBox> pose;  ///< the latest pose enclosure (none measured yet: refused)
  std::int64_t pose_ns = 0;      ///< its time (ns since the epoch)
  /// Every control that may be in force at or after pose_ns, sorted by start.
  std::span<const ScheduledControl> schedule;
};

struct TubeCheckSettings {
  /// Disturbance bounds (the plant's scenario), integrator and containment (the tracker's
  /// `containment` must mean the same, or honest commands are refused).
  tracking::ValidatorSettings validator;
  /// Tube boxes before and after the robot's box that count as "the tube" for one command: at
  /// least the tracker's window (check_behind = 8 before its box; its spline target at most
  /// max_lookahead_boxes = 12 ahead, plus check_ahead = 4).
  std::size_t behind_boxes = 8;
  std::size_t ahead_boxes = 24;
  /// What a tube must fit before it replaces the current one (a rogue tube in another frame, or
  /// through an obstacle, must not become what commands are checked against): the plant's
  /// frame (empty: any), every box's (x, y) inside the scenario's workspace and disjoint from
  /// each of its obstacles (planning::BoxWorldValidityChecker, the planner's own test; no
  /// workspace: not checked). The obstacles the message carries are the sender's claim.
  std::string frame_id;
  std::optional<PlanarBox> workspace;
  std::vector<PlanarBox> obstacles;
};

/// The CPU cost of rule (b), measured with steady_clock per command checked [ns].
struct CheckCost {
  std::uint64_t count = 0;
  std::int64_t total_ns = 0;
  std::int64_t max_ns = 0;
};

/// "x [lo, hi] y [lo, hi] theta [lo, hi]" (6 significant digits), for diagnostics.
std::string box_text(const StateBox& b);

/// A tube sample converted to the core's types (TubeCheck::prepare), ready to install.
struct PreparedTube {
  std::uint64_t plan_id = 0;
  std::optional<Tube> tube;  ///< none: refused (problem says why)
  StateBox goal;             ///< the tube's goal (Tube.goal; theta may be entire)
  std::string problem;
};

/// Why a command failed one of the rules; empty if it passed.
using TubeProblem = std::optional<std::string>;

class TubeCheck {
 public:
  /// Throws std::invalid_argument for bad validator settings.
  explicit TubeCheck(const TubeCheckSettings& settings);

  /// Converts a tube sample (edge-validated by the transport) and checks it against the
  /// settings: refused if it has no boxes, a box is empty or not finite, it is in another frame,
  /// a box leaves the workspace or meets an obstacle, or its first box does not contain its
  /// start box `initial`. Reads nothing but the settings, so a
  /// node may run it outside its lock while other calls run (a tube may have 10^5 boxes).
  PreparedTube prepare(const msg::Tube& tube) const;
  /// A new plan id replaces the current tube if the plant's own latest pose (when it has one) is
  /// inside one of its boxes (a search of the whole tube, once): otherwise no command could be
  /// proved in it. The same plan id again is ignored; a refused tube leaves the current one.
  /// Returns a log line.
  std::string install(PreparedTube tube, const std::optional<StateBox>& own_pose);
  /// A tube sample the transport's edge validation dropped (counted as refused).
  std::string on_malformed_tube(const std::string& reason);

  bool has_tube() const { return tube_.has_value(); }
  std::uint64_t plan_id() const { return tube_ ? tube_->plan_id : 0; }
  std::size_t boxes() const { return tube_ ? tube_->boxes.size() : 0; }
  std::uint64_t tubes_refused() const { return tubes_refused_; }

  /// Finds the robot's own pose along the tube and the window of boxes the rules check against.
  /// Precondition: has_tube(). Returns the problem if the pose is in no tube box near the last
  /// one found (nothing can be proved then).
  TubeProblem locate(const StateBox& pose);
  /// Rule (a). Precondition: locate() succeeded.
  TubeProblem check_claim(const msg::Command& c) const;
  /// Rule (b), timed into cost(). Precondition: locate(*own.pose) succeeded; the command's start
  /// is not before own.pose_ns.
  TubeProblem revalidate(const msg::Command& c, const OwnMotion& own);

  const CheckCost& cost() const { return cost_; }

 private:
  TubeProblem simulate(const msg::Command& c, const OwnMotion& own);
  /// One validated piece from `box`; false (problem set) if it leaves the window.
  bool piece(StateBox& box, const tracking::Segment& s, const char* what, std::string& problem);
  std::string window_text() const;

  /// The problem of box k of a tube in the settings' world, if any.
  std::optional<std::string> box_problem(std::size_t k, const StateBox& b) const;

  TubeCheckSettings settings_;
  std::optional<planning::BoxWorldValidityChecker> world_;
  std::optional<Tube> tube_;
  bool relocate_ = true;             // search the whole tube at the next locate()
  std::span<const TubeBox> window_;  // set by locate()
  tracking::TubeLocator locator_;
  tracking::CommandValidator validator_;
  tracking::SegmentCheck scratch_;
  std::uint64_t tubes_refused_ = 0;
  CheckCost cost_;
};

}  // namespace vtt::plant_node
