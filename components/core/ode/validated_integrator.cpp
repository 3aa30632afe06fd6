#include "core/ode/validated_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace vtt {

struct ValidatedIntegrator::Workspace {
  explicit Workspace(const ExpressionTape& tape) : tm_sweep(tape), iv_sweep(tape), jacobian(tape) {}

  TaylorSweep<TaylorModelPolicy> tm_sweep;
  TaylorSweep<IntervalPolicy> iv_sweep;
  TapeJacobian jacobian;
  std::vector<std::unique_ptr<MonomialBasis>> bases;  // indexed by variable count
  const MonomialBasis* basis = nullptr;               // basis the TM workspace is prepared for

  std::vector<TaylorModel> x_tm;         // state at t_k as Taylor models
  std::vector<TaylorModel> p_tm;         // parameters as Taylor models
  std::vector<TaylorModel> next_tm;      // state at t_{k+1}
  std::vector<Interval> box;             // enclosure of the state at t_k
  std::vector<Interval> params;          // parameter box
  std::vector<Interval> params_nominal;  // same, time-varying parameters at their midpoints
  std::vector<char> time_varying;        // per parameter
  bool any_time_varying = false;
  std::vector<Interval> deviation;       // drift from the nominal solution over the step
  std::vector<Interval> deviation_end;   // same, at the step end
  std::vector<Interval> deviation_next;  // Picard iterate for the drift
  std::vector<Interval> forcing;         // J_w (w - w_mid) over the step
  std::vector<Interval> apriori;         // a priori enclosure over the current step
  std::vector<Interval> candidate;       // Picard iterate
  std::vector<Interval> remainder;       // Lagrange remainder coefficient x_{K+1}(apriori)
};

namespace {

void require(bool ok, const std::string& what, double value) {
  if (!ok) {
    std::ostringstream os;
    os << "IntegratorSettings: " << what << " (got " << value << ")";
    throw std::invalid_argument(os.str());
  }
}

void validate(const IntegratorSettings& s) {
  require(s.taylor_order >= 1 && s.taylor_order <= 40, "taylor_order must be in 1..40",
          s.taylor_order);
  require(s.tm_order >= 1 && s.tm_order <= 8, "tm_order must be in 1..8", s.tm_order);
  require(s.tolerance > 0.0 && std::isfinite(s.tolerance), "tolerance must be > 0 and finite",
          s.tolerance);
  require(s.min_step > 0.0 && std::isfinite(s.min_step), "min_step must be > 0", s.min_step);
  require(s.max_step >= s.min_step && std::isfinite(s.max_step), "max_step must be >= min_step",
          s.max_step);
  require(s.fixed_step == 0.0 || (s.fixed_step >= s.min_step && std::isfinite(s.fixed_step)),
          "fixed_step must be 0 (adaptive) or >= min_step", s.fixed_step);
  require(s.picard_iterations >= 1, "picard_iterations must be >= 1", s.picard_iterations);
  require(s.inflation_relative >= 0.0 && s.inflation_absolute > 0.0,
          "inflation_relative must be >= 0 and inflation_absolute > 0", s.inflation_absolute);
  require(s.max_steps >= 1, "max_steps must be >= 1", s.max_steps);
  require(s.max_tm_variables >= 0, "max_tm_variables must be >= 0", s.max_tm_variables);
}

long long binomial(int n, int k) {
  long long r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

bool usable(const Interval& x) { return !x.is_empty() && x.is_bounded(); }

std::string box_string(const std::vector<Interval>& b) {
  std::ostringstream os;
  os << "(";
  for (std::size_t i = 0; i < b.size(); ++i) os << (i ? ", " : "") << b[i];
  os << ")";
  return os.str();
}

}  // namespace

ValidatedIntegrator::ValidatedIntegrator(const Model& model, IntegratorSettings settings)
    : settings_(std::move(settings)),
      n_(model.state_dimension()),
      m_(model.parameter_dimension()),
      tape_(std::make_unique<ExpressionTape>(model.record_tape())),
      ws_(std::make_unique<Workspace>(*tape_)) {
  validate(settings_);
  ws_->iv_sweep.prepare(settings_.taylor_order + 1);
  ws_->bases.resize(static_cast<std::size_t>(n_ + m_) + 1);
  ws_->box.resize(n_);
  ws_->apriori.resize(n_);
  ws_->candidate.resize(n_);
  ws_->remainder.resize(n_);
  ws_->params.resize(m_);
  ws_->params_nominal.resize(m_);
  ws_->time_varying.assign(m_, 0);
  for (int j : settings_.time_varying_parameters) {
    require(j >= 0 && j < m_, "time_varying_parameters: index out of range", j);
    require(ws_->time_varying[j] == 0, "time_varying_parameters: duplicate index", j);
    ws_->time_varying[j] = 1;
    ws_->any_time_varying = true;
  }
  for (auto* v : {&ws_->deviation, &ws_->deviation_end, &ws_->deviation_next, &ws_->forcing}) {
    v->assign(n_, Interval(0.0));
  }
  ws_->x_tm.resize(n_);
  ws_->next_tm.resize(n_);
  ws_->p_tm.resize(m_);
}

ValidatedIntegrator::~ValidatedIntegrator() = default;

const std::vector<TaylorModel>& ValidatedIntegrator::last_taylor_models() const {
  return ws_->x_tm;
}

IntegrationResult ValidatedIntegrator::integrate(const IVector& initial_box,
                                                 const IVector& param_box, double t0,
                                                 double t_end) {
  IntegrationResult result;
  integrate(initial_box, param_box, t0, t_end, result);
  return result;
}

void ValidatedIntegrator::setup_variables(const IVector& initial_box, const IVector& param_box) {
  // Candidates: every component with non-zero width, widest first (ties by index).
  std::vector<int> candidates;  // 0..n-1 state, n..n+m-1 parameters
  auto width_of = [&](int c) {
    return c < n_ ? initial_box(c).width() : param_box(c - n_).width();
  };
  for (int c = 0; c < n_ + m_; ++c) {
    if (width_of(c) > 0.0) candidates.push_back(c);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return width_of(a) > width_of(b); });
  int nv = std::min<int>(static_cast<int>(candidates.size()), settings_.max_tm_variables);
  while (nv > 0 &&
         binomial(nv + settings_.tm_order, settings_.tm_order) > MonomialBasis::kMaxSize) {
    --nv;
  }
  candidates.resize(nv);
  std::sort(candidates.begin(), candidates.end());  // variable order = component order

  auto& slot = ws_->bases[nv];
  if (!slot) slot = std::make_unique<MonomialBasis>(nv, settings_.tm_order);
  const MonomialBasis& basis = *slot;
  if (ws_->basis != &basis) {
    ws_->tm_sweep.policy().set_basis(basis);
    ws_->tm_sweep.prepare(settings_.taylor_order);
    for (auto* v : {&ws_->x_tm, &ws_->next_tm, &ws_->p_tm}) {
      for (TaylorModel& t : *v) t.reset(basis);
    }
    ws_->basis = &basis;
  }
  std::vector<int> var_of(n_ + m_, -1);
  for (int v = 0; v < nv; ++v) var_of[candidates[v]] = v;
  for (int i = 0; i < n_; ++i) {
    if (var_of[i] >= 0) {
      ws_->x_tm[i].set_variable(initial_box(i), var_of[i]);
    } else {
      ws_->x_tm[i].set_constant(initial_box(i));
    }
  }
  for (int j = 0; j < m_; ++j) {
    if (var_of[n_ + j] >= 0) {
      ws_->p_tm[j].set_variable(param_box(j), var_of[n_ + j]);
    } else {
      ws_->p_tm[j].set_constant(param_box(j));
    }
  }
}

double ValidatedIntegrator::choose_step(double h_previous) {
  const IntegratorSettings& s = settings_;
  if (s.fixed_step > 0.0) return s.fixed_step;
  // Jorba & Zou (2005): h = min over the last two terms of (tol / |x_j|)^(1/j), with the
  // coefficients enclosed over the current box.
  const int k = s.taylor_order;
  ws_->iv_sweep.run(ws_->box, ws_->params, k);
  double h = s.max_step;
  for (int i = 0; i < n_; ++i) {
    for (int j = std::max(1, k - 1); j <= k; ++j) {
      if (ws_->iv_sweep.state_is_zero(i, j)) continue;
      const double c = ws_->iv_sweep.state(i, j).mag();
      if (c > 0.0) h = std::min(h, std::pow(s.tolerance / c, 1.0 / j));
      if (!(c < Interval::kInf)) h = s.min_step;  // unbounded coefficient: be cautious
    }
  }
  // Do not grow by more than a factor 4 per step (keeps the Picard test from failing often).
  h = std::min(h, 4.0 * h_previous);
  return std::clamp(h, s.min_step, s.max_step);
}

bool ValidatedIntegrator::a_priori_enclosure(double h) {
  const IntegratorSettings& s = settings_;
  const Interval step(0.0, h);
  auto& sweep = ws_->iv_sweep;
  sweep.run(ws_->box, ws_->params, 1);  // f over the box
  for (int i = 0; i < n_; ++i) {
    const Interval f = sweep.state_is_zero(i, 1) ? Interval(0.0) : sweep.state(i, 1);
    ws_->candidate[i] = inflate(ws_->box[i] + step * f, s.inflation_absolute, s.inflation_relative);
  }
  for (int it = 0; it < s.picard_iterations; ++it) {
    sweep.run(ws_->candidate, ws_->params, 1);
    bool inside = true;
    for (int i = 0; i < n_; ++i) {
      const Interval f = sweep.state_is_zero(i, 1) ? Interval(0.0) : sweep.state(i, 1);
      ws_->apriori[i] = ws_->box[i] + step * f;
      inside =
          inside && ws_->apriori[i].subset_of(ws_->candidate[i]) && ws_->apriori[i].is_bounded();
    }
    if (inside) return true;  // Picard-Lindeloef: the solution exists and stays in apriori
    for (int i = 0; i < n_; ++i) {
      ws_->candidate[i] = inflate(hull(ws_->apriori[i], ws_->candidate[i]), s.inflation_absolute,
                                  s.inflation_relative);
    }
  }
  return false;
}

bool ValidatedIntegrator::deviation_enclosure(const Interval& h) {
  if (!ws_->any_time_varying) return true;  // deviations stay [0, 0]
  const IntegratorSettings& s = settings_;
  // delta = x - x_nominal from the same start point: delta(0) = 0 and
  // delta' = f(x, p, w(t)) - f(x_nom, p, w_mid) = J_x(.) delta + J_w(.) (w(t) - w_mid) by the
  // mean-value theorem, with both solutions in the a priori box (convex) and w in its box.
  TapeJacobian& jac = ws_->jacobian;
  jac.evaluate(ws_->apriori, ws_->params);
  for (int i = 0; i < n_; ++i) {
    Interval g(0.0);
    for (int j = 0; j < m_; ++j) {
      if (ws_->time_varying[j]) {
        g += jac.derivative(i, n_ + j) * (ws_->params[j] - ws_->params_nominal[j]);
      }
    }
    ws_->forcing[i] = g;
  }
  const Interval tau(0.0, h.upper());
  for (int i = 0; i < n_; ++i) {
    ws_->deviation[i] = inflate(tau * ws_->forcing[i], s.inflation_absolute, s.inflation_relative);
  }
  // Picard on the linear inclusion: if tau * G(Delta) is inside Delta, delta stays in it.
  for (int it = 0; it < s.picard_iterations; ++it) {
    bool inside = true;
    for (int i = 0; i < n_; ++i) {
      Interval g = ws_->forcing[i];
      for (int j = 0; j < n_; ++j) g += jac.derivative(i, j) * ws_->deviation[j];
      ws_->deviation_end[i] = h * g;  // delta(h) = integral of delta' over the step
      ws_->deviation_next[i] = tau * g;
      inside = inside && ws_->deviation_next[i].subset_of(ws_->deviation[i]) &&
               ws_->deviation_next[i].is_bounded();
    }
    if (inside) {
      std::swap(ws_->deviation, ws_->deviation_next);
      return true;
    }
    for (int i = 0; i < n_; ++i) {
      ws_->deviation[i] = inflate(hull(ws_->deviation[i], ws_->deviation_next[i]),
                                  s.inflation_absolute, s.inflation_relative);
    }
  }
  return false;
}

void ValidatedIntegrator::taylor_model_step(const Interval& h) {
  const int k = settings_.taylor_order;
  auto& tms = ws_->tm_sweep;
  tms.run(ws_->x_tm, ws_->p_tm, k);
  // Lagrange remainder: x(t_k + h) - sum_{j<=K} x_j h^j = x_{K+1}(zeta) h^{K+1}, zeta in the
  // step, and x_{K+1}(zeta) = f^[K+1](x(zeta)) with x(zeta) in the a priori enclosure.
  ws_->iv_sweep.run(ws_->apriori, ws_->params_nominal, k + 1);
  const Interval h_power = pow(h, k + 1);
  for (int i = 0; i < n_; ++i) {
    ws_->remainder[i] =
        ws_->iv_sweep.state_is_zero(i, k + 1) ? Interval(0.0) : ws_->iv_sweep.state(i, k + 1);
    TaylorModel& acc = ws_->next_tm[i];
    acc.set_zero();
    bool acc_zero = true;
    for (int j = k; j >= 0; --j) {  // Horner in h
      if (!acc_zero) tm_scale(acc, h, acc);
      if (!tms.state_is_zero(i, j)) {
        if (acc_zero) {
          acc = tms.state(i, j);
        } else {
          tm_add(acc, tms.state(i, j), acc);
        }
        acc_zero = false;
      }
    }
    acc.add_remainder(ws_->remainder[i] * h_power + ws_->deviation_end[i]);
  }
}

void ValidatedIntegrator::enclose_over_step(const Interval& h, IVector& over_step) const {
  const int k = settings_.taylor_order;
  const Interval tau(0.0, h.upper());
  const auto& tms = ws_->tm_sweep;
  const Interval tau_power = pow(tau, k + 1);
  for (int i = 0; i < n_; ++i) {
    // x(t_k + tau) = x_0 + sum_{j>=1} x_j tau^j + x_{K+1}(zeta) tau^{K+1} along each solution;
    // x_0 is the solution's own state at t_k, which lies in the (tight) box of t_k.
    Interval y(0.0);
    for (int j = k; j >= 1; --j) {
      if (!tms.state_is_zero(i, j)) y += tms.state(i, j).bound_cheap();
      y = y * tau;
    }
    y += ws_->box[i] + ws_->remainder[i] * tau_power + ws_->deviation[i];
    over_step(i) = intersect(y, ws_->apriori[i]);
  }
}

void ValidatedIntegrator::fail(IntegrationResult& result, IntegrationStatus status, double t,
                               double h, const std::string& what) const {
  result.status = status;
  result.failed_at = t;
  result.failed_step = h;
  result.failed_box.resize(n_);
  for (int i = 0; i < n_; ++i) result.failed_box(i) = ws_->box[i];
  std::ostringstream os;
  os << to_string(status) << ": " << what << " at t = " << t << " with step h = " << h
     << " from box " << box_string(ws_->box);
  result.failure = os.str();
}

void ValidatedIntegrator::integrate(const IVector& initial_box, const IVector& param_box, double t0,
                                    double t_end, IntegrationResult& result) {
  if (initial_box.size() != n_ || param_box.size() != m_) {
    throw std::invalid_argument(
        "ValidatedIntegrator::integrate: box sizes " + std::to_string(initial_box.size()) + ", " +
        std::to_string(param_box.size()) + " do not match the model dimensions " +
        std::to_string(n_) + ", " + std::to_string(m_));
  }
  if (!std::isfinite(t0) || !std::isfinite(t_end) || t_end < t0) {
    throw std::invalid_argument("ValidatedIntegrator::integrate: need finite t0 <= t_end (got " +
                                std::to_string(t0) + ", " + std::to_string(t_end) + ")");
  }
  result.status = IntegrationStatus::kSuccess;
  result.steps.clear();
  result.failure.clear();
  result.failed_at = result.failed_step = std::numeric_limits<double>::quiet_NaN();
  result.failed_box.resize(0);
  result.start_time = t0;
  result.initial_box = initial_box;
  for (int i = 0; i < n_; ++i) ws_->box[i] = initial_box(i);
  IVector nominal = param_box;
  for (int j = 0; j < m_; ++j) {
    ws_->params[j] = param_box(j);
    if (ws_->time_varying[j] && usable(param_box(j))) nominal(j) = Interval(param_box(j).mid());
    ws_->params_nominal[j] = nominal(j);
  }
  const bool all_usable = std::all_of(ws_->box.begin(), ws_->box.end(), usable) &&
                          std::all_of(ws_->params.begin(), ws_->params.end(), usable);
  if (!all_usable) {
    fail(result, IntegrationStatus::kInvalidInput, t0, 0.0,
         "initial or parameter box is empty, unbounded or NaN (parameters " +
             box_string(ws_->params) + ")");
    return;
  }
  setup_variables(initial_box, nominal);

  double t = t0;
  double h_previous = settings_.fixed_step > 0.0 ? settings_.fixed_step : settings_.max_step;
  while (t < t_end) {
    if (static_cast<int>(result.steps.size()) >= settings_.max_steps) {
      fail(result, IntegrationStatus::kTooManySteps, t, h_previous,
           "max_steps = " + std::to_string(settings_.max_steps) + " reached");
      return;
    }
    double h = choose_step(h_previous);
    double t_next = (t + h >= t_end || t_end - (t + h) < 0.01 * h) ? t_end : t + h;
    Interval hi = Interval(t_next) - Interval(t);
    while (!(t_next > t) || !a_priori_enclosure(hi.upper()) || !deviation_enclosure(hi)) {
      h = 0.5 * (t_next - t);
      if (!(h >= settings_.min_step) || !(t + h > t)) {
        fail(result, IntegrationStatus::kStepFailed, t, t_next - t,
             "no a priori enclosure (Picard-Lindeloef test on the state or on its drift under "
             "time-varying parameters failed down to min_step = " +
                 std::to_string(settings_.min_step) + ")");
        return;
      }
      t_next = t + h;
      hi = Interval(t_next) - Interval(t);
    }
    taylor_model_step(hi);
    IntegrationStep step;
    step.time = Interval(t, t_next);
    step.at_end.resize(n_);
    step.over_step.resize(n_);
    bool bounded = true;
    for (int i = 0; i < n_; ++i) {
      step.at_end(i) = intersect(ws_->next_tm[i].bound(), ws_->apriori[i]);
      bounded = bounded && usable(step.at_end(i));
    }
    if (!bounded) {
      fail(result, IntegrationStatus::kStepFailed, t, t_next - t,
           "enclosure at the step end is unbounded (overflow)");
      return;
    }
    enclose_over_step(hi, step.over_step);
    for (int i = 0; i < n_; ++i) ws_->box[i] = step.at_end(i);
    std::swap(ws_->x_tm, ws_->next_tm);
    result.steps.push_back(std::move(step));
    h_previous = t_next - t;
    t = t_next;
  }
}

}  // namespace vtt
