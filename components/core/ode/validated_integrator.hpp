#pragma once
// ValidatedIntegrator: guaranteed enclosures of the solutions of x' = f(x, p), x(t0) in [x0],
// p in [p] constant, over a whole time interval (paper, section 1.2).
//
// Usage:
//
//   vtt::DubinsCar car;
//   vtt::IntegratorSettings settings;            // defaults: adaptive steps, order 12, TM order 3
//   // A plant that redraws its disturbances within the horizon needs them time-varying:
//   settings.time_varying_parameters = {vtt::DubinsCar::kSpeedDisturbance,
//                                       vtt::DubinsCar::kTurnDisturbance};
//   vtt::ValidatedIntegrator integrator(car, settings);   // records f once
//   vtt::IVector x0(3), p(4);
//   x0 << vtt::Interval(-0.1, 0.1), vtt::Interval(-0.1, 0.1), vtt::Interval(-0.05, 0.05);
//   p = vtt::DubinsCar::parameter_box(1.0, 0.1, /*dv=*/0.01, /*du=*/0.005);
//   vtt::IntegrationResult r = integrator.integrate(x0, p, 0.0, 10.0);
//   if (!r.ok()) { /* r.failure says where: r.failed_at, r.failed_step, r.failed_box */ }
//   for (const vtt::IntegrationStep& s : r.steps) { /* s.time, s.over_step, s.at_end */ }
//
// Method, per step [t_k, t_k + h] (two-step scheme, paper Figure 1):
//  1. a priori enclosure B by the Picard-Lindeloef operator: B' = [x_k] + [0, h] f(B, [p]) with
//     inflation until B' is inside B (then the solution exists, is unique and stays in B' on the
//     step); h is halved when the test fails (down to min_step, then the step fails);
//  2. the solution at t_k + h as a Taylor model in the normalised initial-state and parameter
//     variables (Berz-Makino): the time Taylor series x_k + sum_j x_j h^j is computed by automatic
//     differentiation with Taylor-model coefficients (so the dependence on the initial state is
//     carried through the steps and the wrapping effect only acts on the small remainder), and
//     the Lagrange remainder x_{K+1}(B) h^{K+1} is enclosed with interval coefficients over B.
// The step size is chosen from `tolerance` on the last Taylor term (or fixed, see settings).
//
// Not thread-safe: an integrator owns its workspace (no allocation in the step loop beyond the
// result vectors). Use one integrator per thread; construction is cheap (microseconds) once the
// monomial tables have been built (per integrator, on first use of a variable count).
#include <memory>
#include <vector>

#include "core/interval/box.hpp"
#include "core/model/model.hpp"
#include "core/ode/expression_tape.hpp"
#include "core/ode/integration_result.hpp"
#include "core/ode/monomial_basis.hpp"
#include "core/ode/tape_jacobian.hpp"
#include "core/ode/taylor_model.hpp"
#include "core/ode/taylor_sweep.hpp"

namespace vtt {

/// Tuning of the integrator. Defaults suit the Dubins car over control periods and horizons of
/// seconds; validated by the constructor (std::invalid_argument naming the bad value).
struct IntegratorSettings {
  /// Order K of the Taylor series in time (1..40).
  int taylor_order = 12;
  /// Total degree of the Taylor models in the uncertain initial-state/parameter variables (1..8).
  /// 3 is within 0.01 % of the exact hull on the Dubins benchmarks (BENCHMARKS.md); wide
  /// parameter boxes with a strongly nonlinear dependence (e.g. e^(p t) with p t spread over
  /// +-1) want 4 or 5, at a cost per step that grows with the order and the number of uncertain
  /// components (BENCHMARKS.md, "Why Taylor models").
  int tm_order = 3;
  /// Adaptive mode: step h chosen so that the interval bound of the order-K Taylor term over the
  /// current box, |x_K| h^K, is about `tolerance` (absolute, state units). > 0.
  double tolerance = 1e-12;
  /// Step bounds [s]: 0 < min_step <= max_step. max_step also bounds the time span of each
  /// over_step box: a tube checked against obstacles wants it short (e.g. the control period).
  double min_step = 1e-6;
  double max_step = 2.0;
  /// > 0: fixed-step mode (cheap, no step estimation): every step is fixed_step [s] (the last
  /// one is shortened to land on t_end); halved on a Picard failure like adaptive steps.
  double fixed_step = 0.0;
  /// Iterations of the Picard-Lindeloef operator per attempted step size (>= 1).
  int picard_iterations = 6;
  /// Inflation of the a priori candidate between iterations: width * relative + absolute.
  double inflation_relative = 0.1;
  double inflation_absolute = 1e-9;
  /// Maximum number of steps per integration.
  int max_steps = 100000;
  /// Uncertain components (initial state and parameters with non-zero width) that become Taylor
  /// model variables, widest first; the others are carried as interval remainders (sound, less
  /// tight). Also capped so that the monomial basis fits MonomialBasis::kMaxSize.
  int max_tm_variables = 8;
  /// Indices of parameters that may vary in time within their intervals (any measurable
  /// function, e.g. actuation disturbances the plant redraws every few milliseconds) instead of
  /// being constant over the integration. The Taylor model then follows the nominal solution
  /// (these parameters at their midpoints) and every step adds a bound on the deviation of any
  /// solution of the differential inclusion from it: delta' = J_x delta + J_w (w - w_mid), with
  /// J over the a priori enclosure and the full parameter box, enclosed by a Picard iteration.
  /// Empty: every parameter is constant (the default).
  std::vector<int> time_varying_parameters;
};

class ValidatedIntegrator {
 public:
  /// Records the model's f (a snapshot: the model may be destroyed afterwards).
  explicit ValidatedIntegrator(const Model& model, IntegratorSettings settings = {});
  ValidatedIntegrator(const ValidatedIntegrator&) = delete;
  ValidatedIntegrator& operator=(const ValidatedIntegrator&) = delete;
  ValidatedIntegrator(ValidatedIntegrator&&) noexcept = default;
  ValidatedIntegrator& operator=(ValidatedIntegrator&&) noexcept = default;
  ~ValidatedIntegrator();

  const IntegratorSettings& settings() const { return settings_; }
  int state_dimension() const { return n_; }
  int parameter_dimension() const { return m_; }

  /// Encloses the solutions from every x(t0) in initial_box, for every constant p in param_box,
  /// over [t0, t_end]. Preconditions (std::invalid_argument otherwise): initial_box.size() == n,
  /// param_box.size() == m, finite t0 <= t_end. Empty, unbounded or NaN boxes give
  /// kInvalidInput; unvalidated steps give kStepFailed with the failing time, step and box.
  IntegrationResult integrate(const IVector& initial_box, const IVector& param_box, double t0,
                              double t_end);
  /// Same, reusing the storage of `result` (cleared first).
  void integrate(const IVector& initial_box, const IVector& param_box, double t0, double t_end,
                 IntegrationResult& result);

  /// The state at the last validated time of the last integrate() as Taylor models in the
  /// normalised uncertain components (valid until the next call). For tighter set checks than
  /// the boxes allow; their basis is owned by the integrator.
  const std::vector<TaylorModel>& last_taylor_models() const;

 private:
  struct Workspace;

  void setup_variables(const IVector& initial_box, const IVector& param_box);
  double choose_step(double h_previous);
  bool a_priori_enclosure(double h);
  bool deviation_enclosure(const Interval& h);
  void taylor_model_step(const Interval& h);
  void enclose_over_step(const Interval& h, IVector& over_step) const;
  void fail(IntegrationResult& result, IntegrationStatus status, double t, double h,
            const std::string& what) const;

  IntegratorSettings settings_;
  int n_ = 0;
  int m_ = 0;
  std::unique_ptr<ExpressionTape> tape_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace vtt
