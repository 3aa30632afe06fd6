#include "core/model/model.hpp"

#include <stdexcept>
#include <vector>

namespace vtt {

ExpressionTape Model::record_tape() const {
  const int n = state_dimension();
  const int m = parameter_dimension();
  ExpressionTape tape(n, m);
  std::vector<TapeScalar> x;
  std::vector<TapeScalar> p;
  x.reserve(n);
  p.reserve(m);
  for (int i = 0; i < n; ++i) x.emplace_back(&tape, tape.add_node(TapeOp::kState, i));
  for (int j = 0; j < m; ++j) p.emplace_back(&tape, tape.add_node(TapeOp::kParam, j));
  std::vector<TapeScalar> dx(n);
  rhs(std::span<const TapeScalar>(x), std::span<const TapeScalar>(p), std::span<TapeScalar>(dx));
  std::vector<int> outputs;
  outputs.reserve(n);
  for (int i = 0; i < n; ++i) {
    if (dx[i].tape() != &tape) {
      throw std::logic_error("Model '" + name() + "': rhs left component " + std::to_string(i) +
                             " unset (assign every dx[i] from the inputs)");
    }
    outputs.push_back(dx[i].node());
  }
  tape.set_outputs(std::move(outputs));
  return tape;
}

namespace {
[[noreturn]] void not_flat(const Model& m) {
  throw std::logic_error("Model '" + m.name() + "' does not provide a flat output");
}
}  // namespace

void Model::flat_output(std::span<const double> /*x*/, std::span<double> /*z*/) const {
  not_flat(*this);
}
void Model::flat_output(std::span<const Interval> /*x*/, std::span<Interval> /*z*/) const {
  not_flat(*this);
}
bool Model::state_from_flat(std::span<const double> /*z*/, std::span<double> /*x*/) const {
  not_flat(*this);
}
bool Model::state_from_flat(std::span<const Interval> /*z*/, std::span<Interval> /*x*/) const {
  not_flat(*this);
}
bool Model::controls_from_flat(std::span<const double> /*z*/, std::span<double> /*u*/) const {
  not_flat(*this);
}
bool Model::controls_from_flat(std::span<const Interval> /*z*/, std::span<Interval> /*u*/) const {
  not_flat(*this);
}

}  // namespace vtt
