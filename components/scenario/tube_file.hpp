#pragma once
/// The tube file written by `vtt_planner --save-tube FILE` and read by the figure tool and tests.
/// YAML, every double written in the shortest form that reads back to the same double (so a
/// tube read back is bit-identical and still proved):
///
///   format: vtt_tube
///   version: 1
///   scenario: reference
///   plan_id: 0
///   workspace: {x: [0, 10], y: [0, 10]}
///   obstacles: [{x: [2.5, 3.5], y: [0, 6]}, ...]
///   initial: {x: [..], y: [..], theta: [..]}
///   goal: {x: [..], y: [..], theta: any}
///   boxes:      # time-ordered; z = (x, y), z' = (dz1, dz2)
///     - {t: [0, 0.25], x: [..], y: [..], theta: [..], dz1: [..], dz2: [..]}
///   edges:      # the open-loop certificates (plan.hpp)
///     - {v: 1, u: 0.5, t_start: 0, step: 0.25, first_box: 0, box_count: 4, chained: true,
///        nominal: [1, 1, 1.5707963267948966], start: {x: [..], y: [..], theta: [..]}}
#include <filesystem>
#include <string>
#include <vector>

#include "config/config_node.hpp"
#include "core/planning/plan.hpp"
#include "core/scenario/scenario.hpp"
#include "core/tube/tube.hpp"

namespace vtt::scenario {

struct TubeFile {
  std::string scenario_name;
  PlanarBox workspace;
  std::vector<PlanarBox> obstacles;
  StateBox initial;
  StateBox goal;
  Tube tube;
  std::vector<planning::PlanEdge> edges;
};

/// The file's content for a solved plan of `scenario`.
TubeFile make_tube_file(const Scenario& scenario, const planning::PlanResult& plan);

/// YAML text of the file.
std::string tube_file_text(const TubeFile& file);
/// Writes the file; throws std::runtime_error naming the path when it cannot.
void write_tube_file(const std::filesystem::path& path, const TubeFile& file);
/// Reads a file; throws vtt::config::ConfigError (file:line:column) for a malformed one.
TubeFile read_tube_file(const std::filesystem::path& path);
/// The same from a parsed document (for tests and the config fuzzer).
TubeFile tube_file_from(const config::ConfigNode& root);

}  // namespace vtt::scenario
