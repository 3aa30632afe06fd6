#include "truth_motion.hpp"

#include <algorithm>
#include <cmath>

namespace vtt::faults {

namespace {

bool moved(const demo::TruthSample& a, const demo::TruthSample& b) {
  return std::hypot(b.x - a.x, b.y - a.y) > kStillM;
}

}  // namespace

std::optional<std::int64_t> still_from(const std::vector<demo::TruthSample>& truth,
                                       std::int64_t from_ns, std::int64_t until_ns) {
  std::optional<std::int64_t> still;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const demo::TruthSample& s = truth[i];
    if (s.stamp_ns < from_ns) continue;
    if (s.stamp_ns > until_ns) break;
    if (moved(truth[i - 1], s)) {
      still.reset();
    } else if (!still) {
      still = s.stamp_ns;
    }
  }
  return still;
}

std::optional<std::int64_t> first_motion_after(const std::vector<demo::TruthSample>& truth,
                                               std::int64_t from_ns) {
  for (std::size_t i = 1; i < truth.size(); ++i) {
    if (truth[i].stamp_ns > from_ns && moved(truth[i - 1], truth[i])) return truth[i].stamp_ns;
  }
  return std::nullopt;
}

double max_speed(const std::vector<demo::TruthSample>& truth, std::int64_t from_ns,
                 std::int64_t until_ns) {
  double fastest = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const demo::TruthSample& a = truth[i - 1];
    const demo::TruthSample& b = truth[i];
    if (a.stamp_ns < from_ns || b.stamp_ns > until_ns || b.stamp_ns <= a.stamp_ns) continue;
    const double dt = static_cast<double>(b.stamp_ns - a.stamp_ns) * 1e-9;
    fastest = std::max(fastest, std::hypot(b.x - a.x, b.y - a.y) / dt);
  }
  return fastest;
}

std::vector<demo::TruthSample> by_stamp(std::vector<demo::TruthSample> truth) {
  std::stable_sort(truth.begin(), truth.end(),
                   [](const auto& a, const auto& b) { return a.stamp_ns < b.stamp_ns; });
  return truth;
}

}  // namespace vtt::faults
