#include "tracker/node_settings.hpp"

#include <string>
#include <vector>

#include "config/parameter_table.hpp"

namespace vtt::tracker_node {

namespace {

using S = NodeSettings;
using T = tracking::TrackerSettings;
using Table = config::ParameterTable<S>;
using config::member;
using config::positive_up_to;

// Durations and lengths are capped at a value far beyond any run, so none overflows when the loop
// converts it to nanoseconds or adds it to a clock reading.
constexpr double kMaxValue = 1e6;
constexpr config::Range kPositive = positive_up_to(kMaxValue);

std::string at_least(double value, const char* bound_name, double bound, const char* why) {
  if (value >= bound) return "";
  return "must be >= " + std::string(bound_name) + " (" + config::shown_number(bound) + why +
         "), got " + config::shown_number(value);
}

// Unset, the requested pose deadline is twice the pose period read before it.
Table::Entry pose_deadline() {
  Table::Entry entry = Table::number("pose_deadline_s", &S::pose_deadline_s, kPositive, "s",
                                     "requested deadline on /vtt/pose, >= pose_period_s");
  entry.shown = [](const S&) { return "2 x pose_period_s; in " + kPositive.text(); };
  entry.read = [read = entry.read](const config::ParameterSet& p, S& s) {
    s.pose_deadline_s = 2.0 * s.pose_period_s;
    if (p.has("pose_deadline_s")) read(p, s);
  };
  entry.always = true;
  return entry;
}

// What the core tracker requires of the settings (tracking::check_tracker_settings) beyond the
// ranges of the table, each stated on the parameters it relates.
std::vector<Table::Rule> rules() {
  return {
      {{"pose_deadline_s", "pose_period_s"},
       [](const S& s) {
         return at_least(s.pose_deadline_s, "pose_period_s", s.pose_period_s,
                         ": a shorter deadline is missed on every pose");
       }},
      // One command per pose: the deadline offered on /vtt/cmd (the control period) is missed
      // on every pose when it is shorter than the pose period (the plant checks its side).
      {{"control_period_s", "pose_period_s"},
       [](const S& s) {
         return at_least(s.tracker.control_period_s, "pose_period_s", s.pose_period_s,
                         ": one command comes per pose");
       }},
      {{"horizon_s", "control_period_s"},
       [](const S& s) {
         return at_least(s.tracker.horizon_s, "control_period_s", s.tracker.control_period_s, "");
       }},
      {{"shorter_horizons_s", "horizon_s", "control_period_s"},
       [](const S& s) -> std::string {
         for (const double h : s.tracker.shorter_horizons_s) {
           if (!(h >= s.tracker.control_period_s && h < s.tracker.horizon_s)) {
             return "each must be in [control_period_s, horizon_s) = [" +
                    config::shown_number(s.tracker.control_period_s) + ", " +
                    config::shown_number(s.tracker.horizon_s) + "), got " + config::shown_number(h);
           }
         }
         return "";
       }},
  };
}

// The process cannot know whether the plant refused a command (late arrival): an uncertain
// prefix always; after a restart the plant may still run the earlier instance's last command.
S defaults() {
  S s;
  s.tracker.uncertain_prefix = true;
  s.tracker.unknown_command_s = 1.0;
  s.tracker.control_period_s = config::SharedTiming{}.control_period_s;
  return s;
}

const Table& table() {
  static const Table kTable(
      "/tracker",
      {Table::path("scenario_file", &S::scenario_file, "control and disturbance bounds"),
       Table::path("qos_file", &S::qos_file, "QoS profiles (config/qos/vtt.yaml)"),
       Table::value("frame_id", &S::frame_id, "frame of the markers"),
       Table::number("pose_period_s", &S::pose_period_s, kPositive, "s", "the plant's pose period"),
       pose_deadline(),
       Table::number("pose_timeout_s", &S::pose_timeout_s, kPositive, "s",
                     "no pose for this long: stop commanding and say so"),
       Table::number("min_lead_s", &S::min_lead_s, kPositive, "s",
                     "a command never starts earlier than now + this"),
       Table::number("status_period_s", &S::status_period_s, kPositive, "s", "/diagnostics period"),
       Table::number("max_run_time_s", &S::max_run_time_s, config::between(0, 1e9), "s",
                     "exit after this long (0: until SIGINT/SIGTERM)"),
       Table::number("control_period_s", member(&S::tracker, &T::control_period_s), kPositive, "s",
                     "a command starts this long after its pose; offered deadline"),
       Table::number("horizon_s", member(&S::tracker, &T::horizon_s), kPositive, "s",
                     "validity of a command; the plant brakes after it"),
       Table::value("shorter_horizons_s", member(&S::tracker, &T::shorter_horizons_s),
                    "fallback level 1 horizons [s]"),
       Table::number("stop_horizon_s", member(&S::tracker, &T::stop_horizon_s), kPositive, "s",
                     "horizon of the safe stop command"),
       Table::number("k0", member(&S::tracker, &T::feedback, &tracking::FeedbackSettings::k0),
                     kPositive, "", "gain of s^2 + k1 s + k0 (Hurwitz iff k0 > 0 and k1 > 0)"),
       Table::number("k1", member(&S::tracker, &T::feedback, &tracking::FeedbackSettings::k1),
                     kPositive, "", "gain of s^2 + k1 s + k0"),
       Table::number(
           "lookahead_distance_m",
           member(&S::tracker, &T::reference, &tracking::ReferenceSettings::lookahead_distance_m),
           kPositive, "m", "spline endpoint at least this far ahead"),
       Table::number(
           "max_lookahead_boxes",
           member(&S::tracker, &T::reference, &tracking::ReferenceSettings::max_lookahead_boxes),
           config::between(1, 1'000'000), "", "at most this many boxes ahead"),
       Table::number(
           "max_reference_speed",
           member(&S::tracker, &T::reference, &tracking::ReferenceSettings::max_reference_speed),
           kPositive, "m/s", "cap on the reference speed"),
       Table::number("replan_distance_m", member(&S::tracker, &T::replan_distance_m), kPositive,
                     "m", "re-plan the spline beyond this tracking error"),
       Table::number("integration_step_s",
                     member(&S::tracker, &T::validator, &tracking::ValidatorSettings::integrator,
                            &IntegratorSettings::fixed_step),
                     kPositive, "s", "validated integration step"),
       // The integrator's own limits (IntegratorSettings): checked here, at the line, rather
       // than when the first command is validated.
       Table::number("taylor_order",
                     member(&S::tracker, &T::validator, &tracking::ValidatorSettings::integrator,
                            &IntegratorSettings::taylor_order),
                     config::between(1, 40), "", "order of the validated integrator"),
       Table::number("tm_order",
                     member(&S::tracker, &T::validator, &tracking::ValidatorSettings::integrator,
                            &IntegratorSettings::tm_order),
                     config::between(1, 8), "", "Taylor-model order of the validated integrator"),
       Table::choice(
           "containment",
           member(&S::tracker, &T::validator, &tracking::ValidatorSettings::cover,
                  &tracking::CoverSettings::dims),
           {{"pose", tracking::CoverDims::kPose}, {"position", tracking::CoverDims::kPosition}},
           "(x, y, theta) or (x, y) only in the tube"),
       Table::number("restart_unknown_command_s", member(&S::tracker, &T::unknown_command_s),
                     config::between(0, kMaxValue), "s",
                     "for this long after its first pose the tracker assumes that any\n"
                     "command the plant accepts may be in force (an earlier instance's); must\n"
                     "cover the plant's max_command_lead_s + max_command_horizon_s")},
      rules(), defaults());
  return kTable;
}

}  // namespace

NodeSettings node_settings_from(const config::ParameterSet& p) { return table().read(p); }

std::string tracker_parameters_help() { return table().help(); }

}  // namespace vtt::tracker_node
