#pragma once
// Eigen support for vtt::Interval: NumTraits and mixed Interval/double expressions.
//
// With these, Eigen::Matrix<vtt::Interval, N, M> supports +, -, scalar and matrix products,
// .sum(), .dot(), and mixed products with double matrices (the result scalar is Interval).
// Eigen evaluates products by sums of Interval products, each rounded outward, so the result
// encloses the exact product of any real matrices inside the operands. Dynamic-size products
// go through Eigen's gemm/gemv, which multiplies by alpha = [1, 1]: still sound, possibly one
// ulp wider. abs2 (squaredNorm, norm, cwiseAbs2) uses sqr, not x * x, so it is non-negative
// and tight for intervals around 0. Algorithms that compare scalars (pivoting LU, isApprox,
// maxCoeff) do not compile: Interval deliberately has no operator<.
#include <Eigen/Core>
#include <limits>

#include "core/interval/interval.hpp"

namespace Eigen {

template <>
struct NumTraits<vtt::Interval> : GenericNumTraits<vtt::Interval> {
  using Real = vtt::Interval;
  using NonInteger = vtt::Interval;
  using Nested = vtt::Interval;
  using Literal = vtt::Interval;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 4,
    MulCost = 8,
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static Real infinity() { return vtt::Interval::entire(); }
  static Real quiet_NaN() { return vtt::Interval::empty(); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
  static int digits() { return std::numeric_limits<double>::digits; }
};

// Interval (op) double and double (op) Interval are Interval.
template <typename BinaryOp>
struct ScalarBinaryOpTraits<vtt::Interval, double, BinaryOp> {
  using ReturnType = vtt::Interval;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, vtt::Interval, BinaryOp> {
  using ReturnType = vtt::Interval;
};

namespace internal {
// |x|^2 of a real interval is sqr(x): Eigen's default x * x would let the lower bound go
// negative for intervals around 0.
template <>
struct abs2_impl<vtt::Interval> {
  static vtt::Interval run(const vtt::Interval& x) { return vtt::sqr(x); }
};
}  // namespace internal

}  // namespace Eigen
