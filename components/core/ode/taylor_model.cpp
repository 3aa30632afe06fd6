#include "core/ode/taylor_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "core/interval/rounding.hpp"

namespace vtt {

namespace {

using rounding::add_up;
using rounding::mul_up;

constexpr double kTwoU = 0x1p-52;  // 2u: gamma_n <= n * 2u while n u <= 1/2
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

/// Upper bound of gamma_n = n u / (1 - n u) (n is far below 2^50 here).
double gamma_up(int n) { return static_cast<double>(n) * kTwoU; }

/// Absolute error bound for `ops` floating-point operations that may underflow (each loses at
/// most half the smallest subnormal; their relative bounds do not cover that).
double underflow_bound(long long ops) { return static_cast<double>(ops + 1) * kTiny; }

Interval symmetric(double r) { return Interval(-r, r); }

void check_same_basis(const TaylorModel& a, const TaylorModel& b) {
  if (&a.basis() != &b.basis()) {
    throw std::logic_error("TaylorModel: operands on different bases");
  }
}

/// sum_{m >= 1} |c_m| rounded upward.
double linear_l1(const TaylorModel& a) {
  double s = 0.0;
  for (int m = 1; m < a.size(); ++m) s = add_up(s, std::fabs(a[m]));
  return s;
}

/// Cheap enclosure of the range of the polynomial part only.
Interval poly_range_cheap(const TaylorModel& a) { return Interval(a[0]) + symmetric(linear_l1(a)); }

/// Exact range (enclosed) of a xi + b xi^2 over xi in [-1, 1].
Interval quadratic_range(double a, double b) {
  if (b == 0.0) return symmetric(std::fabs(a));
  const Interval ia(a);
  const Interval ib(b);
  Interval r = hull(ib + ia, ib - ia);
  r = hull(r, Interval(0.0));
  // Vertex at -a / (2b): include its value whenever it might lie in [-1, 1] (including it when
  // it does not only widens the enclosure).
  if (std::fabs(a) <= 2.0 * std::fabs(b) * (1.0 + 1e-9)) {
    r = hull(r, -sqr(ia) / (Interval(4.0) * ib));
  }
  return r;
}

}  // namespace

void TaylorModel::reset(const MonomialBasis& basis) {
  basis_ = &basis;
  c_.assign(basis.size(), 0.0);
  rem_ = Interval(0.0);
}

void TaylorModel::set_zero() {
  std::fill(c_.begin(), c_.end(), 0.0);
  rem_ = Interval(0.0);
}

void TaylorModel::set_constant(const Interval& c) {
  set_zero();
  const double m = c.mid();
  c_[0] = m;
  rem_ = c - m;
}

void TaylorModel::set_variable(const Interval& x, int var) {
  set_zero();
  c_[0] = x.mid();
  c_[MonomialBasis::linear(var)] = x.rad();
}

bool TaylorModel::is_zero() const {
  if (!(rem_.lower() == 0.0 && rem_.upper() == 0.0)) return false;
  return std::all_of(c_.begin(), c_.end(), [](double v) { return v == 0.0; });
}

namespace {

constexpr int kLdbMaxVars = 16;
constexpr int kLdbMaxOrder = 12;
constexpr int kLdbIterations = 4;

/// Range of the polynomial part over the sub-box `dom` of [-1, 1]^n, the linear part exactly,
/// every other monomial by its exact range over the box (one occurrence of each variable).
/// Returns the nonlinear part's range in `nonlinear`.
Interval poly_range_on(const TaylorModel& t, const Interval* dom, Interval& nonlinear) {
  const MonomialBasis& b = t.basis();
  const int n = b.variables();
  std::array<std::array<Interval, kLdbMaxOrder + 1>, kLdbMaxVars> pw;
  for (int v = 0; v < n; ++v) {
    pw[v][0] = Interval(1.0);
    for (int k = 1; k <= b.order(); ++k) pw[v][k] = pow(dom[v], k);
  }
  Interval lin(t[0]);
  for (int v = 0; v < n; ++v) {
    const double a = t[MonomialBasis::linear(v)];
    if (a != 0.0) lin += Interval(a) * dom[v];
  }
  nonlinear = Interval(0.0);
  for (int m = 1 + n; m < t.size(); ++m) {
    if (t[m] == 0.0) continue;
    Interval mono(1.0);
    const std::uint8_t* e = b.exponents(m);
    for (int v = 0; v < n; ++v) {
      if (e[v] > 0) mono *= pw[v][e[v]];
    }
    nonlinear += Interval(t[m]) * mono;
  }
  return lin + nonlinear;
}

/// One side (lower: side = -1, upper: side = +1) of the range of the polynomial part by the
/// linear dominated bounder (Makino & Berz, Int. J. Pure Appl. Math. 2005): the linear part
/// takes its extreme at the corner xi*_i = side * sign(a_i); with W the width of the nonlinear
/// part's range over the current domain, any extremal point satisfies
/// |a_i| |xi_i - xi*_i| <= W for every i (the linear part's excess over its extreme is a sum of
/// such non-negative terms), so the domain shrinks towards the corner and the bound is
/// re-evaluated on it. Every iterate is a valid bound; the best one is returned.
double ldb_side(const TaylorModel& t, int side) {
  const int n = t.basis().variables();
  std::array<Interval, kLdbMaxVars> dom;
  dom.fill(Interval(-1.0, 1.0));
  double best = side < 0 ? -Interval::kInf : Interval::kInf;
  for (int it = 0; it < kLdbIterations; ++it) {
    Interval nonlinear;
    const Interval r = poly_range_on(t, dom.data(), nonlinear);
    best = side < 0 ? std::fmax(best, r.lower()) : std::fmin(best, r.upper());
    const double w = nonlinear.width();
    // Shrinking can gain at most w: stop once that is negligible against the range itself.
    if (!(w < Interval::kInf) || w <= 1e-9 * r.width()) break;
    bool shrunk = false;
    for (int v = 0; v < n; ++v) {
      const double a = t[MonomialBasis::linear(v)];
      if (a == 0.0) continue;
      const double corner = (a > 0.0) == (side > 0) ? 1.0 : -1.0;
      const double reach = (Interval(w) / Interval(std::fabs(a))).upper();
      if (reach >= 2.0) continue;
      // Directed rounding keeps the kept set a superset of the exact one.
      const Interval keep = corner > 0 ? Interval(rounding::sub_down(1.0, reach), 1.0)
                                       : Interval(-1.0, rounding::add_up(-1.0, reach));
      const Interval next = intersect(dom[v], keep);
      if (!next.is_empty() && next.width() < dom[v].width()) {
        dom[v] = next;
        shrunk = true;
      }
    }
    if (!shrunk) break;
  }
  return best;
}

/// The former bound: constant, exact a xi + b xi^2 per variable, other monomials by range.
Interval quadratic_aware_bound(const TaylorModel& t) {
  const MonomialBasis& b = t.basis();
  Interval r(t[0]);
  for (int v = 0; v < b.variables(); ++v) {
    const double lin = t[MonomialBasis::linear(v)];
    const int sq = b.square(v);
    const double quad = sq >= 0 ? t[sq] : 0.0;
    if (lin != 0.0 || quad != 0.0) r += quadratic_range(lin, quad);
  }
  const Interval unit(-1.0, 1.0);
  const Interval half_unit(0.0, 1.0);
  for (int m = 1 + b.variables(); m < t.size(); ++m) {
    if (t[m] == 0.0 || b.is_square(m)) continue;
    r += Interval(t[m]) * (b.all_even(m) ? half_unit : unit);
  }
  return r;
}

}  // namespace

Interval TaylorModel::bound() const {
  const MonomialBasis& b = *basis_;
  Interval r = quadratic_aware_bound(*this);
  if (b.variables() > 0 && b.variables() <= kLdbMaxVars && b.order() <= kLdbMaxOrder) {
    r = intersect(r, Interval(ldb_side(*this, -1), ldb_side(*this, +1)));
  }
  return r + rem_;
}

Interval TaylorModel::bound_fast() const { return quadratic_aware_bound(*this) + rem_; }

Interval TaylorModel::bound_cheap() const { return poly_range_cheap(*this) + rem_; }

Interval TaylorModel::evaluate(std::span<const double> xi) const {
  const MonomialBasis& b = *basis_;
  Interval r = rem_;
  for (int m = 0; m < size(); ++m) {
    if (c_[m] == 0.0) continue;
    Interval term(c_[m]);
    const std::uint8_t* e = b.exponents(m);
    for (int v = 0; v < b.variables(); ++v) {
      if (e[v] > 0) term *= pow(Interval(xi[v]), e[v]);
    }
    r += term;
  }
  return r;
}

void tm_add(const TaylorModel& a, const TaylorModel& b, TaylorModel& out) {
  check_same_basis(a, b);
  if (&out != &a && &out != &b) check_same_basis(a, out);
  double err = 0.0;
  for (int m = 0; m < a.size(); ++m) {
    const double x = a[m];
    const double y = b[m];
    const double s = x + y;
    err = add_up(err, std::fabs(rounding::two_sum_error(x, y, s)));
    out[m] = s;
  }
  out.set_remainder(a.remainder() + b.remainder() + symmetric(err));
}

void tm_neg(const TaylorModel& a, TaylorModel& out) {
  for (int m = 0; m < a.size(); ++m) out[m] = -a[m];
  out.set_remainder(-a.remainder());
}

void tm_sub(const TaylorModel& a, const TaylorModel& b, TaylorModel& out) {
  check_same_basis(a, b);
  double err = 0.0;
  for (int m = 0; m < a.size(); ++m) {
    const double x = a[m];
    const double y = -b[m];
    const double s = x + y;
    err = add_up(err, std::fabs(rounding::two_sum_error(x, y, s)));
    out[m] = s;
  }
  out.set_remainder(a.remainder() - b.remainder() + symmetric(err));
}

void tm_mul_add(const TaylorModel& a, const TaylorModel& b, TaylorModel& out) {
  check_same_basis(a, b);
  check_same_basis(a, out);
  if (&out == &a || &out == &b) throw std::logic_error("tm_mul_add: out aliases an operand");
  const MonomialBasis& basis = a.basis();
  const int size = basis.size();
  // Deliberately not value-initialised (zeroing 12 KB per call would dominate the cost for small
  // bases): only the first na / nb (+1) entries are written and then read.
  std::array<std::int16_t, MonomialBasis::kMaxSize> ia;
  std::array<std::int16_t, MonomialBasis::kMaxSize> ib;
  std::array<double, MonomialBasis::kMaxSize + 1> suffix_b;  // sum of |b| over ib[s..]
  int na = 0;
  int nb = 0;
  double la = 0.0;
  double lb = 0.0;
  double lout = 0.0;
  for (int m = 0; m < size; ++m) {
    if (a[m] != 0.0) {
      ia[na++] = static_cast<std::int16_t>(m);
      la = add_up(la, std::fabs(a[m]));
    }
    if (b[m] != 0.0) {
      ib[nb++] = static_cast<std::int16_t>(m);
      lb = add_up(lb, std::fabs(b[m]));
    }
    lout = add_up(lout, std::fabs(out[m]));
  }
  suffix_b[nb] = 0.0;
  for (int s = nb - 1; s >= 0; --s) suffix_b[s] = suffix_b[s + 1] + std::fabs(b[ib[s]]);

  // Polynomial part: terms within the order go to the coefficients, the rest is bounded.
  double truncated = 0.0;
  for (int t = 0; t < na; ++t) {
    const int i = ia[t];
    const double ai = a[i];
    const int limit = basis.end_of_degree(basis.order() - basis.degree(i));
    int s = 0;
    for (; s < nb && ib[s] < limit; ++s) {
      const int j = ib[s];
      out[basis.product(i, j)] += ai * b[j];
    }
    if (s < nb) truncated += std::fabs(ai) * suffix_b[s];
  }
  const long long ops = static_cast<long long>(na) * nb;
  const double rounding_err = add_up(
      mul_up(gamma_up(std::min(na, nb) + 1), add_up(lout, mul_up(la, lb))), underflow_bound(ops));
  // truncated was summed in round-to-nearest from <= na + nb rounded terms per path.
  const double truncated_up =
      add_up(mul_up(truncated, 1.0 + gamma_up(na + nb + 2)), underflow_bound(ops));
  Interval rem = out.remainder() + symmetric(add_up(rounding_err, truncated_up));

  const bool ra_zero = a.remainder().lower() == 0.0 && a.remainder().upper() == 0.0;
  const bool rb_zero = b.remainder().lower() == 0.0 && b.remainder().upper() == 0.0;
  if (!ra_zero || !rb_zero) {
    const Interval pa = symmetric(la);  // |P_a| <= sum |a_k| on [-1, 1]^n
    const Interval pb = symmetric(lb);
    rem += pa * b.remainder() + a.remainder() * pb + a.remainder() * b.remainder();
  }
  out.set_remainder(rem);
}

void tm_scale(const TaylorModel& a, const Interval& s, TaylorModel& out) {
  if (&out != &a) check_same_basis(a, out);
  const double m = s.mid();
  const double rs = (s - m).mag();  // |s - m| <= rs
  double la = 0.0;                  // |P_a| <= sum |a_k| on [-1, 1]^n
  double l1 = 0.0;
  for (int k = 0; k < a.size(); ++k) {
    const double ak = a[k];  // out may alias a
    la = add_up(la, std::fabs(ak));
    out[k] = ak * m;
    l1 = add_up(l1, std::fabs(out[k]));
  }
  const double err =
      add_up(add_up(mul_up(gamma_up(1), l1), underflow_bound(a.size())), mul_up(la, rs));
  out.set_remainder(a.remainder() * s + symmetric(err));
}

void tm_add_scaled(const TaylorModel& a, const Interval& s, TaylorModel& out) {
  check_same_basis(a, out);
  if (&out == &a) throw std::logic_error("tm_add_scaled: out aliases the operand");
  const double m = s.mid();
  const double rs = (s - m).mag();  // |s - m| <= rs
  double la = 0.0;                  // |P_a| <= sum |a_k| on [-1, 1]^n
  double lout = 0.0;
  double l1 = 0.0;
  for (int k = 0; k < a.size(); ++k) {
    lout = add_up(lout, std::fabs(out[k]));
    la = add_up(la, std::fabs(a[k]));
    const double p = a[k] * m;
    l1 = add_up(l1, std::fabs(p));
    out[k] += p;
  }
  // Each coefficient is an inner product of length 2 (old value * 1 + a_k * m).
  const double err = add_up(
      add_up(mul_up(gamma_up(2), add_up(lout, l1)), underflow_bound(a.size())), mul_up(la, rs));
  out.set_remainder(out.remainder() + a.remainder() * s + symmetric(err));
}

namespace {

/// k-th derivative of sin (which = 0) or cos (which = 1) at a0, from enclosures of sin(a0) and
/// cos(a0): the cycle sin, cos, -sin, -cos.
Interval sin_cos_derivative(int which, int k, const Interval& s0, const Interval& c0) {
  switch ((k + which) % 4) {
    case 0:
      return s0;
    case 1:
      return c0;
    case 2:
      return -s0;
    default:
      return -c0;
  }
}

}  // namespace

void tm_sin_cos(const TaylorModel& a, TaylorModel& s, TaylorModel& c,
                std::span<TaylorModel, 3> scratch) {
  TaylorModel& delta = scratch[0];
  TaylorModel& power = scratch[1];
  TaylorModel& next = scratch[2];
  const int order = a.basis().order();
  const double a0 = a[0];
  delta = a;
  delta[0] = 0.0;
  const double r = delta.bound_fast().mag();  // |a - a0| <= r over the domain
  const Interval s0 = sin(Interval(a0));
  const Interval c0 = cos(Interval(a0));
  s.set_constant(s0);
  c.set_constant(c0);
  if (!(r < 1e6)) {  // nothing useful from the expansion (or NaN): the trivial enclosures
    s.set_constant(Interval(-1.0, 1.0));
    c.set_constant(Interval(-1.0, 1.0));
    return;
  }
  power = delta;
  Interval inv_factorial(1.0);
  for (int k = 1; k <= order; ++k) {
    inv_factorial /= Interval(static_cast<double>(k));
    tm_add_scaled(power, sin_cos_derivative(0, k, s0, c0) * inv_factorial, s);
    tm_add_scaled(power, sin_cos_derivative(1, k, s0, c0) * inv_factorial, c);
    if (k < order) {
      next.set_zero();
      tm_mul_add(power, delta, next);
      std::swap(power, next);
    }
  }
  // Lagrange remainder: |sin^(q+1)|, |cos^(q+1)| <= 1 on the whole line.
  inv_factorial /= Interval(static_cast<double>(order + 1));
  const Interval lagrange = pow(Interval(r), order + 1) * inv_factorial * Interval(-1.0, 1.0);
  s.add_remainder(lagrange);
  c.add_remainder(lagrange);
  // sin, cos lie in [-1, 1]: if the model says less, the trivial enclosure is tighter.
  if (s.bound_fast().width() > 2.0) s.set_constant(Interval(-1.0, 1.0));
  if (c.bound_fast().width() > 2.0) c.set_constant(Interval(-1.0, 1.0));
}

}  // namespace vtt
