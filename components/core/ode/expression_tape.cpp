#include "core/ode/expression_tape.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace vtt {

ExpressionTape::ExpressionTape(int state_dimension, int parameter_dimension)
    : state_dimension_(state_dimension), parameter_dimension_(parameter_dimension) {
  if (state_dimension < 1 || parameter_dimension < 0) {
    throw std::invalid_argument("ExpressionTape: bad dimensions (state " +
                                std::to_string(state_dimension) + ", parameters " +
                                std::to_string(parameter_dimension) + ")");
  }
}

int ExpressionTape::add_node(TapeOp op, int a, int b) {
  nodes_.push_back(TapeNode{op, a, b});
  constants_.emplace_back(0.0);
  return static_cast<int>(nodes_.size()) - 1;
}

int ExpressionTape::add_constant(const Interval& value) {
  if (value.is_empty() || !value.is_bounded()) {
    throw std::invalid_argument("ExpressionTape: constant must be a bounded non-empty interval");
  }
  const int n = add_node(TapeOp::kConst);
  constants_[n] = value;
  return n;
}

int ExpressionTape::add_sin_cos(int a) {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].op == TapeOp::kSin && nodes_[i].a == a) return static_cast<int>(i);
  }
  const int s = add_node(TapeOp::kSin, a);
  add_node(TapeOp::kCos, a);
  return s;
}

void ExpressionTape::set_outputs(std::vector<int> outputs) {
  if (static_cast<int>(outputs.size()) != state_dimension_) {
    throw std::invalid_argument("ExpressionTape: " + std::to_string(outputs.size()) +
                                " outputs for state dimension " + std::to_string(state_dimension_));
  }
  for (int o : outputs) {
    if (o < 0 || o >= static_cast<int>(nodes_.size())) {
      throw std::invalid_argument("ExpressionTape: output node " + std::to_string(o) +
                                  " does not exist");
    }
  }
  outputs_ = std::move(outputs);
}

namespace {

ExpressionTape* common_tape(const TapeScalar& x, const TapeScalar& y) {
  if (x.tape() == nullptr || x.tape() != y.tape()) {
    throw std::logic_error("TapeScalar: operands from different (or no) tapes");
  }
  return x.tape();
}

ExpressionTape* tape_of(const TapeScalar& x) {
  if (x.tape() == nullptr) throw std::logic_error("TapeScalar: operand without a tape");
  return x.tape();
}

TapeScalar binary(TapeOp op, const TapeScalar& x, const TapeScalar& y) {
  ExpressionTape* t = common_tape(x, y);
  return {t, t->add_node(op, x.node(), y.node())};
}

TapeScalar constant_like(const TapeScalar& x, const Interval& c) {
  ExpressionTape* t = tape_of(x);
  return {t, t->add_constant(c)};
}

}  // namespace

TapeScalar operator+(const TapeScalar& x, const TapeScalar& y) {
  return binary(TapeOp::kAdd, x, y);
}
TapeScalar operator-(const TapeScalar& x, const TapeScalar& y) {
  return binary(TapeOp::kSub, x, y);
}
TapeScalar operator*(const TapeScalar& x, const TapeScalar& y) {
  return binary(TapeOp::kMul, x, y);
}
TapeScalar operator-(const TapeScalar& x) {
  ExpressionTape* t = tape_of(x);
  return {t, t->add_node(TapeOp::kNeg, x.node())};
}
TapeScalar operator+(const TapeScalar& x, const Interval& c) { return x + constant_like(x, c); }
TapeScalar operator+(const Interval& c, const TapeScalar& x) { return constant_like(x, c) + x; }
TapeScalar operator-(const TapeScalar& x, const Interval& c) { return x - constant_like(x, c); }
TapeScalar operator-(const Interval& c, const TapeScalar& x) { return constant_like(x, c) - x; }
TapeScalar operator*(const TapeScalar& x, const Interval& c) { return x * constant_like(x, c); }
TapeScalar operator*(const Interval& c, const TapeScalar& x) { return constant_like(x, c) * x; }
TapeScalar operator/(const TapeScalar& x, const Interval& c) {
  if (c.is_empty() || c.contains(0.0)) {
    throw std::invalid_argument("TapeScalar: division by a constant containing 0");
  }
  return x * (Interval(1.0) / c);
}
TapeScalar sqr(const TapeScalar& x) {
  ExpressionTape* t = tape_of(x);
  return {t, t->add_node(TapeOp::kSqr, x.node())};
}
TapeScalar sin(const TapeScalar& x) {
  ExpressionTape* t = tape_of(x);
  return {t, t->add_sin_cos(x.node())};
}
TapeScalar cos(const TapeScalar& x) {
  ExpressionTape* t = tape_of(x);
  return {t, t->add_sin_cos(x.node()) + 1};
}

}  // namespace vtt
