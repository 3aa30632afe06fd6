#include "core/ode/monomial_basis.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace vtt {

namespace {

// Appends all exponent vectors of total degree exactly d (lexicographically decreasing).
void append_degree(int n, int d, std::vector<std::uint8_t>& current, int var,
                   std::vector<std::vector<std::uint8_t>>& out) {
  if (var == n - 1) {
    current[var] = static_cast<std::uint8_t>(d);
    out.push_back(current);
    return;
  }
  for (int e = d; e >= 0; --e) {
    current[var] = static_cast<std::uint8_t>(e);
    append_degree(n, d - e, current, var + 1, out);
  }
}

long long binomial(int n, int k) {
  long long r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

MonomialBasis::MonomialBasis(int variables, int order) : variables_(variables), order_(order) {
  if (variables < 0 || order < 1 || binomial(variables + order, order) > kMaxSize) {
    throw std::invalid_argument("MonomialBasis: " + std::to_string(variables) +
                                " variables of order " + std::to_string(order) + " exceed " +
                                std::to_string(kMaxSize) + " monomials (or bad arguments)");
  }
  std::vector<std::vector<std::uint8_t>> monomials;
  monomials.emplace_back(variables, 0);
  end_of_degree_.assign(order + 1, 1);
  for (int d = 1; d <= order && variables > 0; ++d) {
    std::vector<std::uint8_t> current(variables, 0);
    append_degree(variables, d, current, 0, monomials);
    end_of_degree_[d] = static_cast<int>(monomials.size());
  }
  if (variables == 0) end_of_degree_.assign(order + 1, 1);
  size_ = static_cast<int>(monomials.size());

  std::map<std::vector<std::uint8_t>, int> index;
  exponents_.reserve(static_cast<std::size_t>(size_) * variables);
  square_.assign(variables, -1);
  for (int m = 0; m < size_; ++m) {
    const auto& e = monomials[m];
    index[e] = m;
    int deg = 0;
    int nonzero = 0;
    bool even = true;
    for (int v = 0; v < variables; ++v) {
      exponents_.push_back(e[v]);
      deg += e[v];
      nonzero += e[v] > 0 ? 1 : 0;
      even = even && (e[v] % 2 == 0);
    }
    degree_.push_back(static_cast<std::uint8_t>(deg));
    all_even_.push_back(even ? 1 : 0);
    const bool square = deg == 2 && nonzero == 1;
    is_square_.push_back(square ? 1 : 0);
    if (square) {
      for (int v = 0; v < variables; ++v) {
        if (e[v] == 2) square_[v] = m;
      }
    }
  }

  product_.assign(static_cast<std::size_t>(size_) * size_, -1);
  std::vector<std::uint8_t> sum(variables);
  for (int i = 0; i < size_; ++i) {
    for (int j = 0; j < size_; ++j) {
      if (degree_[i] + degree_[j] > order) continue;
      for (int v = 0; v < variables; ++v) {
        sum[v] = static_cast<std::uint8_t>(monomials[i][v] + monomials[j][v]);
      }
      product_[static_cast<std::size_t>(i) * size_ + j] = static_cast<std::int16_t>(index.at(sum));
    }
  }
}

}  // namespace vtt
