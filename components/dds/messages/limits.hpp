#pragma once
/// Size limits that validate() enforces on received vtt messages. They are far above what the
/// planner and tracker produce and exist to reject corrupt or hostile samples before they reach
/// the method (a tube with 10^9 boxes is an error, not a plan).
#include <cstddef>
#include <cstdint>

namespace vtt::msg {

/// Most boxes a Tube may carry: twice the largest tube the system must carry (issue 7: 10^5
/// boxes to a tracker on the other vendor). A tube of 10^6 copies of a real box passes every
/// other check and would replace the real plan in the tracker and the plant; this limit refuses
/// it (tests/integration/rogue sends one).
inline constexpr std::size_t kMaxTubeBoxes = 200'000;
/// Most obstacles a Tube may carry.
inline constexpr std::size_t kMaxTubeObstacles = 100'000;
/// Most steps in a Command's validated enclosure.
inline constexpr std::size_t kMaxCommandEnclosureSteps = 100'000;
/// Most cells an OccupancyGrid may carry: 10^8 (10 km x 10 km at 1 m, 500 m x 500 m at 5 cm).
inline constexpr std::uint64_t kMaxMapCells = 100'000'000;
/// Nanosecond fields of Time and Duration must be below this (ROS 2 normalised form).
inline constexpr std::uint32_t kNanosecondsPerSecond = 1'000'000'000;

}  // namespace vtt::msg
