#pragma once
/// The planner's own random number generator. std::mt19937_64 is fully specified by the C++
/// standard, and the conversion to doubles is done here (the standard distributions are
/// implementation-defined), so a seed gives the same sequence on every conforming platform.
#include <cstdint>
#include <random>

namespace vtt::planning {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform double in [0, 1): the top 53 bits of one engine draw.
  double uniform01() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform double in [lo, hi) (lo <= hi, both finite).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [0, n) for n >= 1 (rejection sampling, no modulo bias).
  std::uint64_t below(std::uint64_t n) noexcept;

 private:
  std::mt19937_64 engine_;
};

}  // namespace vtt::planning
