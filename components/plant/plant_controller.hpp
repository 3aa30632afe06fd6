#pragma once
/// The plant process's logic without middleware (so tests drive it with explicit times): the
/// simulated car (vtt::plant::DubinsPlant, true state in closed form, seeded disturbances), the
/// pose sensor, the command gate, the safe stop and the goal check.
///
/// Times are int64 nanoseconds of ROS time (ros_time.hpp). The simulation runs on seconds
/// relative to `epoch_ns`, the process start, so its doubles stay small and exact enough.
///
/// Safe stop: with no valid command in force the car is braked and holds its pose exactly
/// (dubins_plant.hpp). When the command topic falls silent while the plant still expects
/// commands (a deadline miss on the reader, or the tracker's writer gone) the plant brakes AT
/// ONCE, cancelling the command in force and any scheduled one; the pose it holds lies on the
/// trajectory the tracker validated, so it is inside the tube. Because the tracker may still
/// believe a cancelled command runs, commands starting before the end of a cancelled window are
/// refused (CommandGate kCancelled). "Expecting commands" means a moving command (v != 0) is in
/// force or scheduled: after the tracker's final stop command silence is normal.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/stop_model.hpp"
#include "core/plant/dubins_plant.hpp"
#include "core/plant/pose_sensor.hpp"
#include "plant/command_gate.hpp"

namespace vtt::plant_node {

struct ControllerSettings {
  GateLimits gate;
  /// The declared bounds (the scenario's: what the proof assumes; the plant's own re-check
  /// declares the same in gate.tube.validator).
  ActuationDisturbance disturbance;
  /// The simulated car applies the declared bounds times this (>= 0): above 1 it simulates
  /// beyond the declared bounds (negative tests), which the constructor reports as a warning.
  double applied_disturbance_scale = 1.0;
  /// kWorstCase pushes away from the centre of the tube box the car is in
  /// (plant::away_from_tube_centre over the tube in force; before one: a random corner).
  /// kAdversarial is refused (it would need an adversary before the first tube).
  plant::DisturbanceMode disturbance_mode = plant::DisturbanceMode::kWorstCase;
  double switch_period_s = 0.005;  ///< the disturbance is redrawn this often [s] (> 0)
  plant::SensorBounds sensor;      ///< half-widths of the pose enclosure
  plant::SensorMode sensor_mode = plant::SensorMode::kCorner;
  StateBox goal;
  /// Each tube the plant adopts brings its goal (Tube.goal), which replaces `goal`, and a
  /// reached goal is left behind: a robot sent from goal to goal.
  bool goal_from_tube = false;
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero();  ///< true initial state (x, y, theta)
  std::uint64_t seed = 1;
};

/// Why the command stream is silent.
enum class Silence { kDeadlineMissed, kTrackerGone };

struct PlantCounters {
  std::uint64_t received = 0;  ///< commands that reached the plant (incl. malformed ones)
  std::uint64_t accepted = 0;
  std::array<std::uint64_t, kRefusalKinds> refused{};
  std::uint64_t deadline_misses = 0;  ///< command deadline missed while commands were expected
  std::uint64_t tracker_lost = 0;     ///< the command writer went away while commands were expected
  std::uint64_t idle_silences = 0;    ///< deadline/writer events while nothing was expected
  std::uint64_t safe_stops = 0;       ///< brakes not asked for by a stop command (silence, expiry)
  std::uint64_t resumes = 0;          ///< moving again after a safe stop
  std::uint64_t poses = 0;            ///< pose enclosures measured
  std::uint64_t refused_total() const;
};

/// Something worth a log line; `warning` for safe stops and refusals.
struct PlantEvent {
  bool warning = false;
  std::string text;
};

class PlantController {
 public:
  /// Throws std::invalid_argument for bad settings (non-finite x0, bad bounds, ...).
  PlantController(const ControllerSettings& settings, std::int64_t epoch_ns);

  /// Integrates the true state up to now_ns (no-op for a time not after the plant's).
  void advance(std::int64_t now_ns);
  /// Judges a received command at now_ns (after advancing there) and schedules it if valid.
  /// Before any tube the newest command waits for one (its verdict says kNoTube): on_tube
  /// judges it by every rule; if its start passes first it is refused (kNoTube).
  Verdict on_command(const msg::Command& c, std::int64_t now_ns);
  /// A tube sample: a new plan id replaces the tube every command is checked against
  /// (CommandGate, tube_check.hpp); logged as an event.
  /// Received at now_ns (advances there first).
  void on_tube(PreparedTube tube, std::int64_t now_ns);
  void on_tube(const msg::Tube& tube, std::int64_t now_ns) { on_tube(prepare_tube(tube), now_ns); }
  /// CommandGate::prepare_tube (may run concurrently with the other calls).
  PreparedTube prepare_tube(const msg::Tube& tube) const { return gate_.prepare_tube(tube); }
  /// A tube sample the transport's edge validation dropped: refused, the tube kept.
  void on_malformed_tube(const std::string& reason);
  /// A command the transport's edge validation dropped (the reason names the field): counted as
  /// kNonFinite when the reason is a NaN or infinite number, else kMalformed.
  void on_malformed_command(const std::string& reason);
  /// The command stream fell silent (see the file comment): brakes at once if commands were
  /// expected, and counts it.
  void on_silence(Silence cause, std::int64_t now_ns);
  /// The pose enclosure of the true state at time_ns(): a box containing it, not centred on it.
  /// Also checks the goal: reached when the car is braked with nothing scheduled and the
  /// enclosure lies inside the goal box.
  StateBox measure();

  const ControllerSettings& settings() const { return settings_; }
  Eigen::Vector3d true_state() const { return plant_.state(); }
  std::int64_t time_ns() const { return time_ns_; }
  /// A command (moving or stop) is in force now.
  bool commanded() const { return commanded_at(time_ns_); }
  bool goal_reached() const { return goal_reached_; }
  std::int64_t goal_time_ns() const { return goal_time_ns_; }
  /// "waiting for commands", "moving", "stopped: ...", "goal reached".
  const std::string& state_text() const { return state_text_; }
  const PlantCounters& counters() const { return counters_; }
  const std::string& last_refusal() const { return last_refusal_; }
  /// The tube the commands are checked against, and the cost of the re-validation.
  const TubeCheck& tube_check() const { return gate_.tube(); }
  /// Events since the last call, oldest first.
  std::vector<PlantEvent> take_events();

 private:
  using Window = ScheduledControl;
  /// The tracker's stop (or the plant's brake); silence after it is expected.
  static bool is_stop(const Window& w) { return is_stop_command(w.v, w.u); }

  double rel(std::int64_t ns) const { return static_cast<double>(ns - epoch_ns_) * 1e-9; }
  bool commanded_at(std::int64_t t) const;
  bool expecting_at(std::int64_t t) const;
  std::int64_t next_change_after(std::int64_t t) const;
  void step_to(std::int64_t t);
  /// Schedules an accepted command (refused after all if the simulation will not take it), or
  /// counts the refusal.
  Verdict apply(const msg::Command& c, Verdict verdict);
  void refuse(const msg::Command& c, const Verdict& verdict);
  /// Refuses the command waiting for the tube once its start has passed.
  void drop_stale_awaiting();
  void note_motion(std::int64_t t);
  void schedule(const Window& w);
  void prune(std::int64_t t);
  void event(bool warning, const std::string& text);

  ControllerSettings settings_;
  std::int64_t epoch_ns_;
  std::int64_t time_ns_;
  plant::DubinsPlant plant_;
  plant::PoseSensor sensor_;
  CommandGate gate_;
  // Mirrors the DubinsPlant schedule, sorted by start, from the latest pose's time on.
  std::vector<Window> windows_;
  std::optional<StateBox> pose_;               // the latest pose enclosure (rule b starts from it)
  std::optional<msg::Command> awaiting_tube_;  // received before any tube (see on_command)
  std::int64_t pose_ns_ = 0;
  bool was_moving_ = false;
  bool was_stopped_by_fault_ = false;
  bool silence_brake_ = false;  // the current brake came from on_silence (already reported)
  bool ever_moved_ = false;
  bool goal_reached_ = false;
  std::int64_t goal_time_ns_ = 0;
  std::string state_text_ = "waiting for commands";
  std::string last_refusal_;
  PlantCounters counters_;
  std::vector<PlantEvent> events_;
};

}  // namespace vtt::plant_node
