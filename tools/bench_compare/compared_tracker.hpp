#pragma once
/// The three trackers of the comparison (issue 21) behind one interface, so that one closed loop
/// (compare_loop.hpp) runs them on the same tube, plant, disturbance and sensor:
///  - ValidatedTracker: vtt's tracking::Tracker, unchanged (every command proved before it is
///    sent; fallbacks; the model monitor);
///  - NominalFlatTracker: the same tube locator, Hermite spline and flatness feedback with the
///    same settings, but the nominal command is always sent, never checked;
///  - PurePursuitTracker: Nav2-shaped regulated pure pursuit on the tube's box centres.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "bench_compare/pure_pursuit.hpp"
#include "core/tracking/tracker.hpp"

namespace vtt::bench_compare {

/// What a tracker decided in one cycle.
struct Decision {
  struct Command {
    double v = 0.0, u = 0.0;      ///< [m/s], [rad/s]
    std::int64_t start_ns = 0;    ///< absolute start [ns]
    std::int64_t horizon_ns = 0;  ///< validity [ns]; the plant brakes after it
  };
  std::optional<Command> command;
  bool arrived = false;    ///< stopping at the goal (the run ends after this stop)
  bool safe_stop = false;  ///< a stop outside the goal (vtt's level 3)
  bool halted = false;     ///< the tracker gave up for good (vtt: the plant left its model)
};

class ComparedTracker {
 public:
  virtual ~ComparedTracker() = default;
  /// One cycle: the pose enclosure measured at pose_ns, for a command starting at start_ns.
  virtual Decision cycle(const StateBox& pose, std::int64_t pose_ns, std::int64_t start_ns) = 0;
  /// Model violations detected so far (only vtt monitors the model).
  virtual std::uint64_t model_violations() const { return 0; }
};

/// vtt's tracker (tracking::Tracker), its decisions translated.
class ValidatedTracker final : public ComparedTracker {
 public:
  ValidatedTracker(const tracking::TrackerSettings& settings, const Tube& tube,
                   const StateBox& goal);
  Decision cycle(const StateBox& pose, std::int64_t pose_ns, std::int64_t start_ns) override;
  std::uint64_t model_violations() const override { return tracker_.counters().model_violations; }
  const tracking::Tracker& tracker() const noexcept { return tracker_; }

 private:
  tracking::Tracker tracker_;
};

/// Algorithm 1 without line 1.8's check: locate, spline (re-planned on the tracker's rules),
/// feedback, send. The state at the command's start is predicted from the pose box's centre
/// under the command in force (closed-form flow, no disturbance); the goal test is the pose box,
/// moved by that prediction, inside the goal box.
class NominalFlatTracker final : public ComparedTracker {
 public:
  NominalFlatTracker(const tracking::TrackerSettings& settings, Tube tube, const StateBox& goal);
  Decision cycle(const StateBox& pose, std::int64_t pose_ns, std::int64_t start_ns) override;

 private:
  bool needs_replan(const tracking::FlatState& x, double t_s, std::size_t box) const;

  tracking::TrackerSettings settings_;
  Tube tube_;
  StateBox goal_;
  tracking::FlatFeedback feedback_;
  tracking::ReferencePlanner planner_;
  tracking::TubeLocator locator_;
  std::optional<tracking::SplinePlan> spline_;
  std::optional<Decision::Command> last_;
  std::int64_t origin_ns_ = -1;
  bool arrived_ = false;
};

/// Regulated pure pursuit on the polyline of the tube's box centres (x, y), from the pose box's
/// centre predicted to the command's start as NominalFlatTracker does; the same goal test.
class PurePursuitTracker final : public ComparedTracker {
 public:
  PurePursuitTracker(const PurePursuitSettings& settings, const Tube& tube, const StateBox& goal,
                     double horizon_s);
  Decision cycle(const StateBox& pose, std::int64_t pose_ns, std::int64_t start_ns) override;

 private:
  PurePursuitSettings settings_;
  PursuitPath path_;
  StateBox goal_;
  std::int64_t horizon_ns_;
  std::optional<Decision::Command> last_;
  bool arrived_ = false;
};

/// The box centres (x, y) of the tube, consecutive duplicates dropped.
std::vector<Eigen::Vector2d> box_centres(const Tube& tube);

}  // namespace vtt::bench_compare
