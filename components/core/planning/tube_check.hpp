#pragma once
/// Independent checks of a tube's promises, used by the planner before it reports success, by
/// the planner process before publishing, and by the tests. Every geometric test is an exact
/// comparison of interval bounds (no rounding), so "no issue" is a proof, not a sample.
#include <string>
#include <vector>

#include "core/planning/validity_checker.hpp"
#include "core/tube/tube.hpp"

namespace vtt::planning {

/// Every way `tube` breaks its contract, as messages naming the box index (empty: all good):
/// non-empty; every state box non-empty and bounded, flat (z1, z2) equal to the state's (x, y);
/// times non-empty, sorted, contiguous (each box starts no later than the previous one ends) and
/// starting at 0; consecutive state boxes overlap; every box is valid for `checker`; the first box
/// contains `initial`; the last box lies inside `goal` (theta modulo 2 pi).
std::vector<std::string> check_tube(const Tube& tube, const StateValidityChecker& checker,
                                    const StateBox& initial, const StateBox& goal);

}  // namespace vtt::planning
