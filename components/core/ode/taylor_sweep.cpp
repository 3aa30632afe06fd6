#include "core/ode/taylor_sweep.hpp"

#include <stdexcept>
#include <string>

namespace vtt {

void TaylorModelPolicy::set_basis(const MonomialBasis& basis) {
  basis_ = &basis;
  for (TaylorModel& s : scratch_) s.reset(basis);
}

template <class Policy>
TaylorSweep<Policy>::TaylorSweep(const ExpressionTape& tape) : tape_(&tape) {
  state_node_.assign(tape.state_dimension(), -1);
  const auto& nodes = tape.nodes();
  for (int n = 0; n < static_cast<int>(nodes.size()); ++n) {
    if (nodes[n].op == TapeOp::kState) state_node_[nodes[n].a] = n;
  }
  for (int i = 0; i < tape.state_dimension(); ++i) {
    if (state_node_[i] < 0) {
      throw std::invalid_argument("TaylorSweep: tape has no input node for state " +
                                  std::to_string(i));
    }
  }
}

template <class Policy>
void TaylorSweep<Policy>::prepare(int order) {
  if (order < 0) throw std::invalid_argument("TaylorSweep: negative order");
  order_ = order;
  const std::size_t count = tape_->nodes().size() * static_cast<std::size_t>(order + 2);
  coef_.resize(count);
  zero_.assign(count, 1);
  for (Coef& c : coef_) policy_.prepare(c);
}

template <class Policy>
void TaylorSweep<Policy>::run(std::span<const Coef> x, std::span<const Coef> p, int order) {
  if (order > order_) {
    throw std::logic_error("TaylorSweep::run: order " + std::to_string(order) +
                           " above the prepared order " + std::to_string(order_));
  }
  const auto& nodes = tape_->nodes();
  const auto& outputs = tape_->outputs();
  const int n_nodes = static_cast<int>(nodes.size());
  for (int i = 0; i < static_cast<int>(state_node_.size()); ++i) {
    Policy::assign(x[i], at(state_node_[i], 0));
    set_zero_flag(state_node_[i], 0, false);
  }
  for (int k = 0; k < order; ++k) {
    for (int n = 0; n < n_nodes; ++n) eval_node(n, k, p);
    // x_{k+1} = f_k / (k + 1)
    const Interval factor = Interval(1.0) / Interval(static_cast<double>(k + 1));
    for (int i = 0; i < static_cast<int>(outputs.size()); ++i) {
      const int out = outputs[i];
      const int sn = state_node_[i];
      if (zero(out, k)) {
        make_zero(sn, k + 1);
      } else if (k == 0) {
        Policy::assign(at(out, k), at(sn, 1));
        set_zero_flag(sn, 1, false);
      } else {
        Policy::scale(at(out, k), factor, at(sn, k + 1));
        set_zero_flag(sn, k + 1, false);
      }
    }
  }
}

template <class Policy>
void TaylorSweep<Policy>::eval_node(int n, int k, std::span<const Coef> p) {
  const TapeNode& node = tape_->nodes()[n];
  switch (node.op) {
    case TapeOp::kState:
      return;  // set by run()
    case TapeOp::kParam:
      if (k == 0) {
        Policy::assign(p[node.a], at(n, 0));
        set_zero_flag(n, 0, false);
      } else {
        make_zero(n, k);
      }
      return;
    case TapeOp::kConst:
      if (k == 0) {
        Policy::set_constant(at(n, 0), tape_->constant(n));
        set_zero_flag(n, 0, false);
      } else {
        make_zero(n, k);
      }
      return;
    case TapeOp::kAdd:
    case TapeOp::kSub: {
      const bool za = zero(node.a, k);
      const bool zb = zero(node.b, k);
      if (za && zb) {
        make_zero(n, k);
        return;
      }
      if (zb) {
        Policy::assign(at(node.a, k), at(n, k));
      } else if (za) {
        if (node.op == TapeOp::kAdd) {
          Policy::assign(at(node.b, k), at(n, k));
        } else {
          Policy::neg(at(node.b, k), at(n, k));
        }
      } else if (node.op == TapeOp::kAdd) {
        Policy::add(at(node.a, k), at(node.b, k), at(n, k));
      } else {
        Policy::sub(at(node.a, k), at(node.b, k), at(n, k));
      }
      set_zero_flag(n, k, false);
      return;
    }
    case TapeOp::kNeg:
      if (zero(node.a, k)) {
        make_zero(n, k);
      } else {
        Policy::neg(at(node.a, k), at(n, k));
        set_zero_flag(n, k, false);
      }
      return;
    case TapeOp::kMul:
      eval_product(n, node.a, node.b, k);
      return;
    case TapeOp::kSqr:
      eval_product(n, node.a, node.a, k);
      return;
    case TapeOp::kSin:
      eval_sin_cos(n, k);
      return;
    case TapeOp::kCos:
      return;  // computed with its kSin partner
  }
}

template <class Policy>
void TaylorSweep<Policy>::eval_product(int n, int a, int b, int k) {
  Coef& out = at(n, k);
  Policy::set_zero(out);
  bool is_zero = true;
  for (int j = 0; j <= k; ++j) {
    if (zero(a, j) || zero(b, k - j)) continue;
    Policy::mul_add(at(a, j), at(b, k - j), out);
    is_zero = false;
  }
  set_zero_flag(n, k, is_zero);
}

template <class Policy>
void TaylorSweep<Policy>::eval_sin_cos(int n, int k) {
  const int a = tape_->nodes()[n].a;
  const int s = n;
  const int c = n + 1;
  if (k == 0) {
    if (zero(a, 0)) {
      make_zero(s, 0);
      Policy::set_constant(at(c, 0), Interval(1.0));
    } else {
      policy_.sin_cos(at(a, 0), at(s, 0), at(c, 0));
      set_zero_flag(s, 0, false);
    }
    set_zero_flag(c, 0, false);
    return;
  }
  Coef& sk = at(s, k);
  Coef& ck = at(c, k);
  Coef& scaled = at(s, order_ + 1);  // scratch slot
  Policy::set_zero(sk);
  Policy::set_zero(ck);
  bool s_zero = true;
  bool c_zero = true;
  for (int j = 1; j <= k; ++j) {
    if (zero(a, j)) continue;
    const Coef* aj = &at(a, j);
    if (j != k) {
      Policy::scale(*aj, Interval(static_cast<double>(j)) / Interval(static_cast<double>(k)),
                    scaled);
      aj = &scaled;
    }
    if (!zero(c, k - j)) {
      Policy::mul_add(*aj, at(c, k - j), sk);
      s_zero = false;
    }
    if (!zero(s, k - j)) {
      Policy::mul_add(*aj, at(s, k - j), ck);
      c_zero = false;
    }
  }
  if (!c_zero) Policy::neg(ck, ck);
  set_zero_flag(s, k, s_zero);
  set_zero_flag(c, k, c_zero);
}

template class TaylorSweep<IntervalPolicy>;
template class TaylorSweep<TaylorModelPolicy>;

}  // namespace vtt
