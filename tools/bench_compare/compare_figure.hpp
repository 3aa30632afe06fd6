#pragma once
/// The comparison's figure (issue 21): the scenario, the tube, and the true paths of some runs
/// of each tracker overlaid, the first point of every tube exit marked.
#include <string>
#include <vector>

#include "bench_compare/compare_loop.hpp"
#include "core/scenario/scenario.hpp"

namespace vtt::bench_compare {

/// The runs of one tracker to draw.
struct DrawnRuns {
  std::string label;
  std::vector<LoopResult> runs;  ///< with path and exit_marks recorded
};

/// Writes a PNG (or SVG, by extension) to `path`; throws std::runtime_error if it cannot.
void write_compare_figure(const std::string& path, const Scenario& scenario, const Tube& tube,
                          const std::vector<DrawnRuns>& trackers, const std::string& caption);

}  // namespace vtt::bench_compare
