#pragma once
// ExpressionTape: the right-hand side f(x, p) of an ODE recorded once as a list of elementary
// operations, so that Taylor coefficients in time can be computed for it with any coefficient
// type (double, Interval, TaylorModel) by the classical recurrences of automatic
// differentiation (Moore; Griewank & Walther, ch. 13), without re-evaluating f.
//
// A model's f is written once as a template on its scalar type; calling it with TapeScalar
// arguments records the tape. TapeScalar has no comparisons on purpose: a right-hand side that
// branches on values cannot be recorded (it would be unsound to Taylor-expand across a branch).
#include <cstdint>
#include <vector>

#include "core/interval/interval.hpp"

namespace vtt {

/// The elementary operations a tape can hold.
enum class TapeOp : std::uint8_t {
  kState,  ///< input: state component `a`
  kParam,  ///< input: parameter component `a` (constant in time)
  kConst,  ///< constant (an Interval, so that non-representable constants stay enclosed)
  kAdd,    ///< a + b
  kSub,    ///< a - b
  kMul,    ///< a * b
  kNeg,    ///< -a
  kSqr,    ///< a^2
  kSin,    ///< sin(a); always immediately followed by its kCos partner (shared recurrence)
  kCos,    ///< cos(a); always immediately preceded by its kSin partner
};

/// One tape node; operands are indices of earlier nodes (or input indices for kState/kParam).
struct TapeNode {
  TapeOp op;
  int a = -1;
  int b = -1;
};

/// A recorded right-hand side: nodes in evaluation order, constants, and the output nodes.
class ExpressionTape {
 public:
  ExpressionTape(int state_dimension, int parameter_dimension);

  int state_dimension() const { return state_dimension_; }
  int parameter_dimension() const { return parameter_dimension_; }
  const std::vector<TapeNode>& nodes() const { return nodes_; }
  /// Constant value of a kConst node (indexed by node).
  const Interval& constant(int node) const { return constants_[node]; }
  /// outputs()[i] is the node computing f_i.
  const std::vector<int>& outputs() const { return outputs_; }

  /// Recording interface (used by TapeScalar).
  int add_node(TapeOp op, int a = -1, int b = -1);
  int add_constant(const Interval& value);
  /// sin and cos of node a share one recurrence: returns the index of the kSin node (the kCos
  /// node is the next one). Reuses an existing pair for the same argument.
  int add_sin_cos(int a);
  void set_outputs(std::vector<int> outputs);

 private:
  int state_dimension_;
  int parameter_dimension_;
  std::vector<TapeNode> nodes_;
  std::vector<Interval> constants_;  // parallel to nodes_ (unused entries are 0)
  std::vector<int> outputs_;
};

/// Scalar type that records operations on an ExpressionTape. Supports + - * with TapeScalar,
/// double and Interval operands, unary -, sqr, sin, cos. Division is by constants only.
class TapeScalar {
 public:
  TapeScalar() = default;
  TapeScalar(ExpressionTape* tape, int node) : tape_(tape), node_(node) {}

  ExpressionTape* tape() const { return tape_; }
  int node() const { return node_; }

 private:
  ExpressionTape* tape_ = nullptr;  // non-owning: the tape outlives the recording
  int node_ = -1;
};

TapeScalar operator+(const TapeScalar& x, const TapeScalar& y);
TapeScalar operator-(const TapeScalar& x, const TapeScalar& y);
TapeScalar operator*(const TapeScalar& x, const TapeScalar& y);
TapeScalar operator-(const TapeScalar& x);
TapeScalar operator+(const TapeScalar& x, const Interval& c);
TapeScalar operator+(const Interval& c, const TapeScalar& x);
TapeScalar operator-(const TapeScalar& x, const Interval& c);
TapeScalar operator-(const Interval& c, const TapeScalar& x);
TapeScalar operator*(const TapeScalar& x, const Interval& c);
TapeScalar operator*(const Interval& c, const TapeScalar& x);
/// x / c for a constant c not containing 0 (recorded as x * (1 / c) with 1 / c enclosed).
TapeScalar operator/(const TapeScalar& x, const Interval& c);
inline TapeScalar operator+(const TapeScalar& x, double c) { return x + Interval(c); }
inline TapeScalar operator+(double c, const TapeScalar& x) { return Interval(c) + x; }
inline TapeScalar operator-(const TapeScalar& x, double c) { return x - Interval(c); }
inline TapeScalar operator-(double c, const TapeScalar& x) { return Interval(c) - x; }
inline TapeScalar operator*(const TapeScalar& x, double c) { return x * Interval(c); }
inline TapeScalar operator*(double c, const TapeScalar& x) { return Interval(c) * x; }
inline TapeScalar operator/(const TapeScalar& x, double c) { return x / Interval(c); }
TapeScalar sqr(const TapeScalar& x);
TapeScalar sin(const TapeScalar& x);
TapeScalar cos(const TapeScalar& x);

}  // namespace vtt
