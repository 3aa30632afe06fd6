#pragma once
/// Finds the tube box the robot is in (Algorithm 1, line 1.3) in time independent of the tube's
/// length: the locator remembers the current index and only searches a fixed window forward
/// from it (and one box back, for a robot pushed back across a face).
#include <cstddef>
#include <optional>

#include "core/tracking/tube_cover.hpp"

namespace vtt::tracking {

struct LocatorSettings {
  std::size_t window_ahead = 16;  ///< boxes searched forward of the current index
  CoverDims dims = CoverDims::kPose;
};

class TubeLocator {
 public:
  explicit TubeLocator(LocatorSettings settings = {}) : settings_(settings) {}

  /// Index of the furthest box in [current - 1, current + window_ahead] that contains `box`
  /// (the furthest, so that the robot makes progress where boxes overlap); if none contains it,
  /// the furthest one containing its midpoint; nullopt if none (the robot is lost: the caller
  /// must not move it). Updates the current index on success.
  std::optional<std::size_t> locate(const Tube& tube, const StateBox& box);

  /// Restart at index (e.g. 0 for a new tube).
  void reset(std::size_t index = 0) noexcept { current_ = index; }
  std::size_t current() const noexcept { return current_; }

 private:
  LocatorSettings settings_;
  std::size_t current_ = 0;
};

}  // namespace vtt::tracking
