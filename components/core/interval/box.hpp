#pragma once
// Interval boxes (vectors of intervals) and their set operations.
//
// IBox<N> is a column vector of Intervals; a box is the Cartesian product of its components,
// so it is empty as soon as one component is. The helpers take any Eigen expression of
// Interval scalars (MatrixBase) and return plain matrices, so they also apply to IMatrix.
#include <Eigen/Core>
#include <type_traits>
#include <utility>

#include "core/interval/eigen.hpp"
#include "core/interval/interval.hpp"

namespace vtt {

template <int N>
using IBox = Eigen::Matrix<Interval, N, 1>;
using IVector = Eigen::Matrix<Interval, Eigen::Dynamic, 1>;
using IMatrix = Eigen::Matrix<Interval, Eigen::Dynamic, Eigen::Dynamic>;

namespace detail {
template <typename Derived>
using PlainInterval =
    Eigen::Matrix<Interval, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime>;
template <typename Derived>
using PlainDouble = Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime>;
template <typename Derived>
constexpr void require_interval() {
  static_assert(std::is_same_v<typename Derived::Scalar, Interval>, "needs Interval scalars");
}
}  // namespace detail

/// A box of n entire components (n defaults to N; pass it for Dynamic).
template <int N>
IBox<N> entire_box(int n = N) {
  return IBox<N>::Constant(n, Interval::entire());
}

/// A box of point intervals around a double vector.
template <typename Derived>
detail::PlainInterval<Derived> to_box(const Eigen::MatrixBase<Derived>& x) {
  return x.template cast<Interval>();
}

/// True if some component is empty (then the box, as a product set, is empty).
template <typename Derived>
bool is_empty(const Eigen::MatrixBase<Derived>& b) {
  detail::require_interval<Derived>();
  return b.unaryExpr([](const Interval& x) { return x.is_empty(); }).any();
}

/// Componentwise hull (the smallest box containing both; an empty box is neutral).
template <typename DA, typename DB>
detail::PlainInterval<DA> hull(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  detail::require_interval<DA>();
  if (is_empty(a)) return b;
  if (is_empty(b)) return a;
  return a.binaryExpr(b, [](const Interval& x, const Interval& y) { return hull(x, y); });
}

/// Componentwise intersection (empty components when disjoint).
template <typename DA, typename DB>
detail::PlainInterval<DA> intersect(const Eigen::MatrixBase<DA>& a,
                                    const Eigen::MatrixBase<DB>& b) {
  detail::require_interval<DA>();
  return a.binaryExpr(b, [](const Interval& x, const Interval& y) { return intersect(x, y); });
}

/// a is a subset of b (an empty box is a subset of everything).
template <typename DA, typename DB>
bool subset_of(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  detail::require_interval<DA>();
  if (is_empty(a)) return true;
  return a.binaryExpr(b, [](const Interval& x, const Interval& y) { return x.subset_of(y); }).all();
}

/// a lies in the interior of b, componentwise.
template <typename DA, typename DB>
bool interior_subset_of(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  detail::require_interval<DA>();
  if (is_empty(a)) return true;
  return a
      .binaryExpr(b, [](const Interval& x, const Interval& y) { return x.interior_subset_of(y); })
      .all();
}

/// The double point p lies in the box b.
template <typename DB, typename DP>
bool contains(const Eigen::MatrixBase<DB>& b, const Eigen::MatrixBase<DP>& p) {
  detail::require_interval<DB>();
  return b.binaryExpr(p, [](const Interval& x, double v) { return x.contains(v); }).all();
}

/// Componentwise midpoints (each inside its component).
template <typename Derived>
detail::PlainDouble<Derived> mid(const Eigen::MatrixBase<Derived>& b) {
  detail::require_interval<Derived>();
  return b.unaryExpr([](const Interval& x) { return x.mid(); });
}

/// Componentwise widths, rounded upward.
template <typename Derived>
detail::PlainDouble<Derived> width(const Eigen::MatrixBase<Derived>& b) {
  detail::require_interval<Derived>();
  return b.unaryExpr([](const Interval& x) { return x.width(); });
}

/// Largest component width (0 for a zero-size box; NaN if a component is empty).
template <typename Derived>
double max_width(const Eigen::MatrixBase<Derived>& b) {
  detail::require_interval<Derived>();
  double w = 0.0;
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    const double wi = b(i).width();
    if (wi != wi) return wi;
    w = wi > w ? wi : w;
  }
  return w;
}

/// Index of the widest component (the first on ties); -1 for a zero-size box.
template <typename Derived>
Eigen::Index widest_dim(const Eigen::MatrixBase<Derived>& b) {
  detail::require_interval<Derived>();
  Eigen::Index best = b.size() > 0 ? 0 : -1;
  for (Eigen::Index i = 1; i < b.size(); ++i) {
    if (b(i).width() > b(best).width()) best = i;
  }
  return best;
}

/// Splits the box along component dim (precondition 0 <= dim < size) at ratio of its width.
template <typename Derived>
std::pair<detail::PlainInterval<Derived>, detail::PlainInterval<Derived>> bisect(
    const Eigen::MatrixBase<Derived>& b, Eigen::Index dim, double ratio = 0.5) {
  detail::require_interval<Derived>();
  std::pair<detail::PlainInterval<Derived>, detail::PlainInterval<Derived>> halves{b, b};
  const auto [lo, hi] = bisect(b(dim), ratio);
  halves.first(dim) = lo;
  halves.second(dim) = hi;
  return halves;
}

/// Splits the box along its widest component at its midpoint.
template <typename Derived>
std::pair<detail::PlainInterval<Derived>, detail::PlainInterval<Derived>> bisect(
    const Eigen::MatrixBase<Derived>& b) {
  return bisect(b, widest_dim(b));
}

/// Componentwise inflate(x, abs, rel).
template <typename Derived>
detail::PlainInterval<Derived> inflate(const Eigen::MatrixBase<Derived>& b, double abs,
                                       double rel = 0.0) {
  detail::require_interval<Derived>();
  return b.unaryExpr([abs, rel](const Interval& x) { return inflate(x, abs, rel); });
}

}  // namespace vtt
