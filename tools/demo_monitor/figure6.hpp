#pragma once
/// The paper's Figure 6 from a recorded run: obstacles red, goal blue, tube black, the centres of
/// the robot's pose enclosures green, the tracker's spline reference points red, and the true
/// path (from the ground truth) as a thin dark line.
#include <string>

#include "demo_monitor/run_record.hpp"

namespace vtt::demo {

/// Writes the figure to `path` (".svg" or ".png", by extension). `caption` goes at the bottom.
/// Throws std::invalid_argument when the record has no tube (nothing to draw the run against),
/// std::runtime_error when the file cannot be written.
void write_figure6(const RunRecord& record, const std::string& path, const std::string& caption);

}  // namespace vtt::demo
