#include "core/tracking/tube_cover.hpp"

#include <array>

namespace vtt::tracking {

namespace {

/// Fixed-capacity stack of pieces (no allocation in the control cycle).
template <int N>
struct PieceStack {
  static constexpr int kCapacity = 256;
  std::array<IBox<N>, kCapacity> items;
  int size = 0;
  bool push(const IBox<N>& b) {
    if (size == kCapacity) return false;
    items[static_cast<std::size_t>(size++)] = b;
    return true;
  }
  IBox<N> pop() { return items[static_cast<std::size_t>(--size)]; }
};

template <int N>
bool inside(const IBox<N>& b, const StateBox& tube) {
  for (int i = 0; i < N; ++i) {
    if (!b(i).subset_of(tube(i))) return false;
  }
  return true;
}

/// Fraction of b's extent that lies inside tube (product over components, 0 if disjoint).
template <int N>
double overlap(const IBox<N>& b, const StateBox& tube) {
  double f = 1.0;
  for (int i = 0; i < N; ++i) {
    const Interval c = intersect(b(i), tube(i));
    if (c.is_empty()) return 0.0;
    const double w = b(i).width();
    if (w > 0.0) f *= c.width() / w;
  }
  return f;
}

template <int N>
bool cover(const IBox<N>& box, std::span<const TubeBox> candidates, int max_pieces) {
  PieceStack<N> stack;
  stack.push(box);
  int examined = 0;
  while (stack.size > 0) {
    const IBox<N> b = stack.pop();
    if (++examined > max_pieces) return false;
    const StateBox* best = nullptr;
    double best_overlap = 0.0;
    bool done = false;
    for (const TubeBox& t : candidates) {
      if (inside<N>(b, t.state)) {
        done = true;
        break;
      }
      const double f = overlap<N>(b, t.state);
      if (f > best_overlap) {
        best_overlap = f;
        best = &t.state;
      }
    }
    if (done) continue;
    if (best == nullptr) return false;  // some point of b lies in no candidate
    // Split b along the first component where it sticks out of the best box, at that box's
    // faces: the middle piece is inside the best box in that component.
    int d = 0;
    while (d < N && b(d).subset_of((*best)(d))) ++d;
    const Interval bd = b(d);
    const Interval td = (*best)(d);
    IBox<N> piece = b;
    piece(d) = intersect(bd, td);
    if (!stack.push(piece)) return false;
    if (bd.lower() < td.lower()) {
      piece(d) = Interval(bd.lower(), td.lower());
      if (!stack.push(piece)) return false;
    }
    if (bd.upper() > td.upper()) {
      piece(d) = Interval(td.upper(), bd.upper());
      if (!stack.push(piece)) return false;
    }
  }
  return true;
}

}  // namespace

bool covered_by(const StateBox& box, std::span<const TubeBox> candidates,
                const CoverSettings& settings) {
  // An empty enclosure means a failed computation upstream, never "nothing to check".
  if (is_empty(box)) return false;
  if (settings.dims == CoverDims::kPosition) {
    return cover<2>(box.head<2>(), candidates, settings.max_pieces);
  }
  return cover<3>(box, candidates, settings.max_pieces);
}

bool covered_by(const PlanarBox& box, std::span<const TubeBox> candidates, int max_pieces) {
  if (is_empty(box)) return false;
  return cover<2>(box, candidates, max_pieces);
}

}  // namespace vtt::tracking
