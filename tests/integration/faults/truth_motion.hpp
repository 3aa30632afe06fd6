#pragma once
// Motion of the robot read from the plant's ground truth (/vtt/debug/ground_truth, every
// 10 ms): when it stopped and when it moved again. A braked plant holds its pose exactly
// (dubins_plant.hpp), so "still" means consecutive samples at the same position, not a small
// speed.
#include <cstdint>
#include <optional>
#include <vector>

#include "demo_monitor/run_record.hpp"

namespace vtt::faults {

/// Positions closer than this are the same (the brake's 1 ns turn is far below it) [m].
inline constexpr double kStillM = 1e-9;

/// The stamp of the first sample in [from_ns, until_ns] from which the robot holds still up to
/// until_ns (every later sample in the range at the same position as its predecessor); nullopt
/// if it still moves at until_ns or no sample lies in the range. Samples in stamp order.
std::optional<std::int64_t> still_from(const std::vector<demo::TruthSample>& truth,
                                       std::int64_t from_ns, std::int64_t until_ns);

/// The stamp of the first sample after from_ns at another position than its predecessor.
std::optional<std::int64_t> first_motion_after(const std::vector<demo::TruthSample>& truth,
                                               std::int64_t from_ns);

/// Largest speed between consecutive samples stamped in [from_ns, until_ns] [m/s].
double max_speed(const std::vector<demo::TruthSample>& truth, std::int64_t from_ns,
                 std::int64_t until_ns);

/// The samples sorted by stamp (arrival order may differ slightly from stamp order).
std::vector<demo::TruthSample> by_stamp(std::vector<demo::TruthSample> truth);

}  // namespace vtt::faults
