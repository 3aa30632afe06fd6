#pragma once

namespace vtt::config {

/// A closed interval [lower, upper] read from configuration, e.g. `x: [0.5, 1.5]`. Plain numbers,
/// no rounding semantics: the method turns it into an interval type with its own rules.
/// Invariant after loading: lower <= upper, neither is NaN.
struct Bounds {
  double lower = 0.0;
  double upper = 0.0;

  friend bool operator==(const Bounds&, const Bounds&) = default;
};

}  // namespace vtt::config
