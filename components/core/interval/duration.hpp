#pragma once
/// Time inside proofs: instants and durations are exact integers of nanoseconds (the wire's and
/// the plant's clock); a duration enters interval arithmetic as the enclosure of ns / 10^9 s,
/// never as a double rounded to nearest. A horizon given in seconds is rounded DOWN to whole
/// nanoseconds, so that the plant never runs a command longer than it was validated for.
#include <cmath>
#include <cstdint>

#include "core/interval/interval.hpp"

namespace vtt {

inline constexpr std::int64_t kNsPerSecond = 1'000'000'000;

/// The enclosure of ns nanoseconds in seconds (outward rounded; a point where exact). Exact in
/// the integers for |ns| < 2^53 (about 104 days).
inline Interval seconds_of_ns(std::int64_t ns) noexcept {
  return Interval(static_cast<double>(ns)) / Interval(1e9);
}

/// The largest whole number of nanoseconds not longer than s seconds (exact, finite s with
/// |s| < 9e9).
inline std::int64_t ns_floor(double s) noexcept {
  const std::int64_t n = std::llround(s * 1e9);
  // s * 1e9 - n rounded once: its sign is exact, so n is kept only if n <= s * 1e9.
  return std::fma(s, 1e9, -static_cast<double>(n)) < 0.0 ? n - 1 : n;
}

/// Seconds of ns nanoseconds, rounded to nearest: only for what no proof depends on (the
/// reference spline, logs).
inline double approx_seconds(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-9; }

}  // namespace vtt
