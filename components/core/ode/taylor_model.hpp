#pragma once
// TaylorModel: a polynomial P in normalised variables xi in [-1, 1]^n with double coefficients,
// plus an interval remainder I, standing for the set of functions {xi -> P(xi) + r(xi) : r(xi)
// in I} (Berz & Makino, Reliable Computing 4, 1998). Here the xi are the uncertain initial
// state and parameter components, so a Taylor model tracks the dependence of the flow on them
// to high order and the wrapping effect only acts on the (tiny) remainder.
//
// Soundness: coefficients are computed in round-to-nearest; every operation adds to the
// remainder a rigorous bound on its rounding errors (exact TwoSum errors for sums, the
// classical gamma_n bound for inner products, Higham, Accuracy and Stability, ch. 3), on the
// terms truncated above the basis order, and on the products involving remainders; all bounds
// are computed with upward rounding (core/interval/rounding.hpp).
//
// Storage is a std::vector sized once per basis: operations never allocate once the operands
// have been reset() to the basis. Operands of one operation must share the basis.
#include <span>
#include <vector>

#include "core/interval/interval.hpp"
#include "core/ode/monomial_basis.hpp"

namespace vtt {

class TaylorModel {
 public:
  TaylorModel() = default;
  explicit TaylorModel(const MonomialBasis& basis) { reset(basis); }

  /// Rebinds to `basis` and sets to 0 (allocates only if the storage must grow).
  void reset(const MonomialBasis& basis);
  const MonomialBasis& basis() const { return *basis_; }
  bool has_basis() const { return basis_ != nullptr; }
  int size() const { return static_cast<int>(c_.size()); }

  double operator[](int m) const { return c_[m]; }
  double& operator[](int m) { return c_[m]; }
  const Interval& remainder() const { return rem_; }
  void set_remainder(const Interval& r) { rem_ = r; }
  void add_remainder(const Interval& r) { rem_ += r; }

  /// The zero model.
  void set_zero();
  /// The constant model c (midpoint as coefficient, the rest in the remainder).
  void set_constant(const Interval& c);
  /// mid(x) + rad(x) * xi_var, which covers x exactly as xi_var ranges over [-1, 1].
  void set_variable(const Interval& x, int var);
  /// True if all coefficients and the remainder are exactly 0.
  bool is_zero() const;

  /// Tight enclosure of the range over [-1, 1]^n plus the remainder: the intersection of
  /// bound_fast() with the linear dominated bounder (domain shrinking towards the extremal
  /// corners of the linear part, Makino & Berz 2005). Costlier than bound_fast() (BENCHMARKS.md,
  /// "Figures behind code comments"): the integrator uses it for step-end boxes only.
  Interval bound() const;
  /// Enclosure of the range: constant, linear and pure quadratic terms of each variable exactly
  /// (a xi + b xi^2), the other monomials by their interval range, plus the remainder.
  Interval bound_fast() const;
  /// Cheaper, wider enclosure: c0 +- sum |c_m| + remainder.
  Interval bound_cheap() const;
  /// Enclosure of the value set at one point xi (size n, entries in [-1, 1]).
  Interval evaluate(std::span<const double> xi) const;

 private:
  const MonomialBasis* basis_ = nullptr;  // non-owning: the basis outlives its models
  std::vector<double> c_;
  Interval rem_{0.0};
};

/// out = a + b (out may alias a or b).
void tm_add(const TaylorModel& a, const TaylorModel& b, TaylorModel& out);
/// out = a - b (out may alias a or b).
void tm_sub(const TaylorModel& a, const TaylorModel& b, TaylorModel& out);
/// out = -a (out may alias a).
void tm_neg(const TaylorModel& a, TaylorModel& out);
/// out += a * b (out must not alias a or b).
void tm_mul_add(const TaylorModel& a, const TaylorModel& b, TaylorModel& out);
/// out = a * s (out may alias a).
void tm_scale(const TaylorModel& a, const Interval& s, TaylorModel& out);
/// out += a * s (out must not alias a).
void tm_add_scaled(const TaylorModel& a, const Interval& s, TaylorModel& out);
/// s = sin(a), c = cos(a) by Taylor expansion at the constant term with Lagrange remainder.
/// scratch: three models on the same basis (clobbered). s, c must not alias a or scratch.
void tm_sin_cos(const TaylorModel& a, TaylorModel& s, TaylorModel& c,
                std::span<TaylorModel, 3> scratch);

}  // namespace vtt
