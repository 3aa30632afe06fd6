#include "core/ode/tape_jacobian.hpp"

namespace vtt {

TapeJacobian::TapeJacobian(const ExpressionTape& tape)
    : tape_(&tape),
      n_(tape.state_dimension() + tape.parameter_dimension()),
      value_(tape.nodes().size()),
      grad_(tape.nodes().size() * static_cast<std::size_t>(n_)) {}

void TapeJacobian::evaluate(std::span<const Interval> x, std::span<const Interval> p) {
  const auto& nodes = tape_->nodes();
  for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
    const TapeNode& nd = nodes[k];
    Interval& v = value_[k];
    switch (nd.op) {
      case TapeOp::kState:
        v = x[nd.a];
        for (int j = 0; j < n_; ++j) g(k, j) = Interval(j == nd.a ? 1.0 : 0.0);
        break;
      case TapeOp::kParam: {
        v = p[nd.a];
        const int self = tape_->state_dimension() + nd.a;
        for (int j = 0; j < n_; ++j) g(k, j) = Interval(j == self ? 1.0 : 0.0);
        break;
      }
      case TapeOp::kConst:
        v = tape_->constant(k);
        for (int j = 0; j < n_; ++j) g(k, j) = Interval(0.0);
        break;
      case TapeOp::kAdd:
        v = value_[nd.a] + value_[nd.b];
        for (int j = 0; j < n_; ++j) g(k, j) = g(nd.a, j) + g(nd.b, j);
        break;
      case TapeOp::kSub:
        v = value_[nd.a] - value_[nd.b];
        for (int j = 0; j < n_; ++j) g(k, j) = g(nd.a, j) - g(nd.b, j);
        break;
      case TapeOp::kNeg:
        v = -value_[nd.a];
        for (int j = 0; j < n_; ++j) g(k, j) = -g(nd.a, j);
        break;
      case TapeOp::kMul:
        v = value_[nd.a] * value_[nd.b];
        for (int j = 0; j < n_; ++j) {
          g(k, j) = g(nd.a, j) * value_[nd.b] + value_[nd.a] * g(nd.b, j);
        }
        break;
      case TapeOp::kSqr: {
        v = sqr(value_[nd.a]);
        const Interval twice = Interval(2.0) * value_[nd.a];
        for (int j = 0; j < n_; ++j) g(k, j) = twice * g(nd.a, j);
        break;
      }
      case TapeOp::kSin: {
        v = sin(value_[nd.a]);
        const Interval c = cos(value_[nd.a]);
        for (int j = 0; j < n_; ++j) g(k, j) = c * g(nd.a, j);
        break;
      }
      case TapeOp::kCos: {
        v = cos(value_[nd.a]);
        const Interval s = -sin(value_[nd.a]);
        for (int j = 0; j < n_; ++j) g(k, j) = s * g(nd.a, j);
        break;
      }
    }
  }
}

}  // namespace vtt
