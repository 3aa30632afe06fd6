#pragma once
/// Sufficient checks that a state box lies inside the tube, i.e. inside the union of a window of
/// tube boxes (the tube is a union of boxes; the tracker never needs the whole tube at once).
///
/// A box inside one tube box is inside the tube. A box that straddles several boxes is split at
/// the faces of the tube box it overlaps most, and every piece is checked again, up to a budget
/// of pieces: the pieces are closed boxes whose union is the original box, so "every piece is
/// inside some tube box" proves containment in the union. Running out of budget answers false
/// (the check is sufficient, not necessary).
#include <cstddef>
#include <span>

#include "core/tube/tube.hpp"

namespace vtt::tracking {

/// Which state components the containment covers.
enum class CoverDims {
  kPose,      ///< (x, y, theta): the tube as a set of states
  kPosition,  ///< (x, y) only: what obstacle avoidance needs
};

struct CoverSettings {
  CoverDims dims = CoverDims::kPose;
  int max_pieces = 64;  ///< budget of boxes examined per query (>= 1)
};

/// True if `box` is proved inside the union of the state boxes of `candidates`.
bool covered_by(const StateBox& box, std::span<const TubeBox> candidates,
                const CoverSettings& settings);

/// True if the planar box (x, y) is proved inside the union of the candidates' (x, y) boxes.
bool covered_by(const PlanarBox& box, std::span<const TubeBox> candidates, int max_pieces);

}  // namespace vtt::tracking
