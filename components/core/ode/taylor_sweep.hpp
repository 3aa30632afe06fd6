#pragma once
// TaylorSweep: Taylor coefficients in time of the solution of x' = f(x, p), x(t0) = x0, by the
// recurrences of automatic differentiation run over an ExpressionTape:
//   x_{k+1} = f(x)_k / (k + 1),
// where f(x)_k is the k-th Taylor coefficient of f along the solution, obtained node by node
// (sums, Cauchy products, and for sin/cos the coupled recurrence
//   s_k = (1/k) sum_{j=1..k} j a_j c_{k-j},  c_k = -(1/k) sum_{j=1..k} j a_j s_{k-j}).
// The coefficient type is a policy: IntervalPolicy (enclosures over boxes: used for the a
// priori remainder term and step-size control) or TaylorModelPolicy (dependence on the initial
// state and parameters). Coefficients known to be exactly zero are tracked and skipped, which
// makes constant parameters and linear arguments cheap.
#include <span>
#include <vector>

#include "core/interval/interval.hpp"
#include "core/ode/expression_tape.hpp"
#include "core/ode/taylor_model.hpp"

namespace vtt {

/// Interval coefficients.
struct IntervalPolicy {
  using Coef = Interval;
  void prepare(Interval& c) const { c = Interval(0.0); }
  static void set_zero(Interval& c) { c = Interval(0.0); }
  static void set_constant(Interval& c, const Interval& v) { c = v; }
  static void assign(const Interval& a, Interval& out) { out = a; }
  static void add(const Interval& a, const Interval& b, Interval& out) { out = a + b; }
  static void sub(const Interval& a, const Interval& b, Interval& out) { out = a - b; }
  static void neg(const Interval& a, Interval& out) { out = -a; }
  static void mul_add(const Interval& a, const Interval& b, Interval& out) { out += a * b; }
  static void scale(const Interval& a, const Interval& s, Interval& out) { out = a * s; }
  void sin_cos(const Interval& a, Interval& s, Interval& c) {
    s = sin(a);
    c = cos(a);
  }
};

/// Taylor-model coefficients on one basis.
class TaylorModelPolicy {
 public:
  using Coef = TaylorModel;
  void set_basis(const MonomialBasis& basis);
  void prepare(TaylorModel& c) const { c.reset(*basis_); }
  static void set_zero(TaylorModel& c) { c.set_zero(); }
  static void set_constant(TaylorModel& c, const Interval& v) { c.set_constant(v); }
  static void assign(const TaylorModel& a, TaylorModel& out) { out = a; }
  static void add(const TaylorModel& a, const TaylorModel& b, TaylorModel& out) {
    tm_add(a, b, out);
  }
  static void sub(const TaylorModel& a, const TaylorModel& b, TaylorModel& out) {
    tm_sub(a, b, out);
  }
  static void neg(const TaylorModel& a, TaylorModel& out) { tm_neg(a, out); }
  static void mul_add(const TaylorModel& a, const TaylorModel& b, TaylorModel& out) {
    tm_mul_add(a, b, out);
  }
  static void scale(const TaylorModel& a, const Interval& s, TaylorModel& out) {
    tm_scale(a, s, out);
  }
  void sin_cos(const TaylorModel& a, TaylorModel& s, TaylorModel& c) {
    tm_sin_cos(a, s, c, std::span<TaylorModel, 3>(scratch_));
  }

 private:
  const MonomialBasis* basis_ = nullptr;
  TaylorModel scratch_[3];
};

template <class Policy>
class TaylorSweep {
 public:
  using Coef = typename Policy::Coef;

  /// The tape must outlive the sweep.
  explicit TaylorSweep(const ExpressionTape& tape);

  Policy& policy() { return policy_; }
  /// Sizes the storage for orders 0..order and prepares every coefficient with the policy
  /// (the only place that allocates). Call again after changing the policy's basis.
  void prepare(int order);
  int prepared_order() const { return order_; }

  /// Computes x_k for k = 0..order (order <= prepared_order()). x: n entries, p: m entries.
  void run(std::span<const Coef> x, std::span<const Coef> p, int order);

  /// k-th Taylor coefficient of state component i (valid after run()).
  const Coef& state(int i, int k) const { return at(state_node_[i], k); }
  bool state_is_zero(int i, int k) const { return zero(state_node_[i], k); }

 private:
  Coef& at(int node, int k) { return coef_[static_cast<std::size_t>(node) * (order_ + 2) + k]; }
  const Coef& at(int node, int k) const {
    return coef_[static_cast<std::size_t>(node) * (order_ + 2) + k];
  }
  bool zero(int node, int k) const {
    return zero_[static_cast<std::size_t>(node) * (order_ + 2) + k] != 0;
  }
  void set_zero_flag(int node, int k, bool z) {
    zero_[static_cast<std::size_t>(node) * (order_ + 2) + k] = z ? 1 : 0;
  }
  void eval_node(int n, int k, std::span<const Coef> p);
  void eval_product(int n, int a, int b, int k);
  void eval_sin_cos(int n, int k);
  void make_zero(int n, int k) {
    Policy::set_zero(at(n, k));
    set_zero_flag(n, k, true);
  }

  const ExpressionTape* tape_;
  Policy policy_;
  int order_ = -1;
  std::vector<Coef> coef_;  // node-major, order_ + 2 slots per node (the last one is scratch)
  std::vector<char> zero_;  // parallel to coef_
  std::vector<int> state_node_;
};

extern template class TaylorSweep<IntervalPolicy>;
extern template class TaylorSweep<TaylorModelPolicy>;

}  // namespace vtt
