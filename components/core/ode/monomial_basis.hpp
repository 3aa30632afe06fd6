#pragma once
// MonomialBasis: the monomials xi^alpha in n variables of total degree <= order, in graded
// order (constant, then the n linear ones, then degree 2, ...), with a precomputed product
// table so that Taylor-model multiplication is a table lookup per coefficient pair.
#include <cstdint>
#include <vector>

namespace vtt {

class MonomialBasis {
 public:
  /// Upper bound on size() (keeps the product table <= 2 MB).
  static constexpr int kMaxSize = 1024;

  /// Preconditions: 0 <= variables, 1 <= order, C(variables + order, order) <= kMaxSize
  /// (throws std::invalid_argument otherwise).
  MonomialBasis(int variables, int order);

  int variables() const { return variables_; }
  int order() const { return order_; }
  /// Number of monomials.
  int size() const { return size_; }
  int degree(int m) const { return degree_[m]; }
  /// Index of the monomial xi_var (the linear ones are 1..n).
  static int linear(int var) { return 1 + var; }
  /// Index of xi_var^2, -1 if order < 2.
  int square(int var) const { return square_[var]; }
  /// True if every exponent is even (the monomial is >= 0 on [-1, 1]^n).
  bool all_even(int m) const { return all_even_[m] != 0; }
  /// True for xi_i^2 (handled exactly together with xi_i by range bounding).
  bool is_square(int m) const { return is_square_[m] != 0; }
  /// Index of the product of monomials i and j, or -1 if its degree exceeds order().
  int product(int i, int j) const { return product_[static_cast<std::size_t>(i) * size_ + j]; }
  /// First index of degree > d (indices of degree <= d are a prefix).
  int end_of_degree(int d) const { return d >= order_ ? size_ : end_of_degree_[d]; }
  /// Exponents of monomial m (variables() entries).
  const std::uint8_t* exponents(int m) const {
    return exponents_.data() + static_cast<std::size_t>(m) * variables_;  // also for n = 0
  }

 private:
  int variables_;
  int order_;
  int size_ = 0;
  std::vector<std::uint8_t> exponents_;
  std::vector<std::uint8_t> degree_;
  std::vector<std::uint8_t> all_even_;
  std::vector<std::uint8_t> is_square_;
  std::vector<int> square_;
  std::vector<int> end_of_degree_;
  std::vector<std::int16_t> product_;
};

}  // namespace vtt
