#pragma once
/// Loads a planning scenario (config/scenarios/*.yaml). Outside core on purpose: core stays
/// I/O-free; this library turns a file into the plain vtt::Scenario struct.
///
/// Format (lengths m, angles rad, times s; every key listed here, unknown keys are errors):
///
///   name: reference
///   workspace: {x: [0, 10], y: [0, 10]}
///   obstacles:                                  # axis-aligned boxes, may be empty: []
///     - {x: [2.5, 3.5], y: [0, 6]}
///   # or, in place of workspace and obstacles (an error with either of them):
///   map: ../maps/depot.yaml    # Nav2 map_server YAML, relative to this file: workspace = the
///                              # map's extent (rounded inward), obstacles = its occupied and
///                              # unknown cells as boxes (rounded outward; core/map/README.md)
///   initial: {x: [0.9, 1.1], y: [0.9, 1.1], theta: [1.5207963267948965, 1.6207963267948966]}
///   goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}   # theta: any, or [lower, upper]
///   controls: {v: [0.2, 1.0], u: [-1, 1]}            # commanded bounds, v > 0
///   disturbance: {speed_relative: 0.02, turn_rate: 0.02}   # |d| <= dv, |e| <= du [rad/s]
///   sensor: {x: 0.02, y: 0.02, theta: 0.01}          # pose enclosure half-widths
///   tracking_margin: {x: 0.25, y: 0.25, theta: 0.15} # > sensor, per component
///   planner:                                         # optional; BoxRrtParams defaults
///     seed: 1
///     max_iterations: 20000
///     max_time_s: .inf
///     edge_duration_s: 1.0
///     steps_per_edge: 4
///     goal_bias: 0.1
///     speeds: [1.0, 0.6]                             # optional candidate controls
///     turn_rates: [-1, -0.5, 0, 0.5, 1]
///     heading_weight: 0.5
///     max_edge_attempts: 3
///     progress_every: 500
///     mode: tracking_margin                          # or open_loop
///     enclosure: closed_form                         # or taylor_model (core/ode integrator)
///
/// Numbers are the specification: a decimal is read as the closest double on the side that keeps
/// the proof sound for what the key means, whatever double is nearest to it (`0.1` is covered;
/// exact decimals such as 0.5 or 2.5 stay exact; scenario/directed_read.hpp):
///   obstacles          outward (lower down, upper up): what must be avoided only grows
///   workspace, goal    inward (lower up, upper down): where the plan may go, what it must reach;
///                      goal theta too (`any` stays any)
///   initial            outward, theta too: every start state the decimals allow is planned for
///   controls v, u      inward: they limit what may be commanded (the tracker clamps its commands
///                      to them, the plant's gate refuses commands outside them, the planner's
///                      candidates lie within them), so every command sent is within the decimals;
///                      candidate speeds and turn rates written at a bound are moved onto it
///   disturbance        up: bounds the proof assumes on what the plant's actuators do
///   sensor             up: the pose enclosure's half-widths must cover the sensor's error
///   tracking_margin    up: soundness does not depend on it (the planner proves each margin box
///                      clear with the doubles, the tracker proves the robot stays in the boxes
///                      it receives); up so that the corridor reserved around the nominal path is
///                      at least the one written, like the sensor half-widths it must exceed
///   planner            to nearest: tuning, used as the doubles they become
/// Pi expressions are not part of the format: headings are decimals, rounded as above.
///
/// Where a value is wrong the error says file:line:column, the key path and what is wrong
/// (vtt::config::ConfigError). A start in collision is NOT a load error: it is a planner status.
#include <filesystem>
#include <string>
#include <string_view>

#include "config/config_node.hpp"
#include "core/scenario/scenario.hpp"

namespace vtt::scenario {

/// Throws vtt::config::ConfigError.
Scenario load_scenario(const std::filesystem::path& path);
/// The same from a parsed document (for tests and embedded scenarios).
Scenario scenario_from(const config::ConfigNode& root);

/// Parses a planner mode name ("tracking_margin", "open_loop"); nullopt-like false if unknown.
bool parse_mode(std::string_view text, planning::NodeBoxMode& mode);
std::string_view mode_name(planning::NodeBoxMode mode);

}  // namespace vtt::scenario
