#pragma once
// TapeJacobian: interval enclosure of the Jacobian d f / d (x, p) of a recorded right-hand side
// over boxes (forward-mode automatic differentiation on the ExpressionTape). Used to bound how
// far a solution under time-varying parameters can drift from the nominal one (mean-value
// theorem).
#include <span>
#include <vector>

#include "core/interval/interval.hpp"
#include "core/ode/expression_tape.hpp"

namespace vtt {

class TapeJacobian {
 public:
  /// The tape must outlive this object.
  explicit TapeJacobian(const ExpressionTape& tape);

  /// Evaluates f and its derivatives over x in [x], p in [p]. Afterwards value(i) encloses f_i
  /// and derivative(i, j) encloses d f_i / d x_j for j < n and d f_i / d p_(j-n) for
  /// n <= j < n + m, over the boxes.
  void evaluate(std::span<const Interval> x, std::span<const Interval> p);

  const Interval& value(int i) const { return value_[tape_->outputs()[i]]; }
  const Interval& derivative(int i, int j) const {
    return grad_[static_cast<std::size_t>(tape_->outputs()[i]) * n_ + j];
  }

 private:
  Interval& g(int node, int j) { return grad_[static_cast<std::size_t>(node) * n_ + j]; }

  const ExpressionTape* tape_;
  int n_;
  std::vector<Interval> value_;  // per node
  std::vector<Interval> grad_;   // per node, n_ entries
};

}  // namespace vtt
