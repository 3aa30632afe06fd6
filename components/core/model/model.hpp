#pragma once
// Model: an ODE x' = f(x, p) with state x (dimension n) and parameters p (dimension m, constant
// over one integration: the controls and the bounded disturbances of one control period), plus
// its flat output (paper, Definition 1) when the system is differentially flat.
//
// Write f once as a template and derive from ModelBase<Derived>:
//
//   class MyModel final : public vtt::ModelBase<MyModel> {
//    public:
//     int state_dimension() const override { return 2; }
//     int parameter_dimension() const override { return 1; }
//     std::string name() const override { return "my_model"; }
//     template <class S>
//     void rhs_impl(std::span<const S> x, std::span<const S> p, std::span<S> dx) const {
//       dx[0] = x[1];
//       dx[1] = -p[0] * sin(x[0]);
//     }
//   };
//
// S is double, vtt::Interval or vtt::TapeScalar (the recording type used by the validated
// integrator). f must not branch on values (TapeScalar has no comparisons).
#include <span>
#include <string>

#include "core/interval/interval.hpp"
#include "core/ode/expression_tape.hpp"

namespace vtt {

/// An ODE right-hand side with optional flatness. Thread-compatible: const methods only.
class Model {
 public:
  virtual ~Model() = default;

  /// Dimension n of the state x (>= 1).
  virtual int state_dimension() const = 0;
  /// Dimension m of the parameter vector p (>= 0).
  virtual int parameter_dimension() const = 0;
  /// A short identifier for logs and errors.
  virtual std::string name() const = 0;

  /// dx = f(x, p). Preconditions: x.size() == n, p.size() == m, dx.size() == n.
  virtual void rhs(std::span<const double> x, std::span<const double> p,
                   std::span<double> dx) const = 0;
  /// Interval extension of f: dx encloses {f(x, p) : x in [x], p in [p]}.
  virtual void rhs(std::span<const Interval> x, std::span<const Interval> p,
                   std::span<Interval> dx) const = 0;
  /// Records f on a tape (the tape's state and parameter inputs are passed in x and p).
  virtual void rhs(std::span<const TapeScalar> x, std::span<const TapeScalar> p,
                   std::span<TapeScalar> dx) const = 0;

  /// Records f as an ExpressionTape (once; the tape is a snapshot of f).
  ExpressionTape record_tape() const;

  // ---- flatness (paper, section 1.4); defaults describe a model that is not flat ----------

  /// Dimension of the flat output z (0: not flat).
  virtual int flat_dimension() const { return 0; }
  /// Number r of time derivatives of z needed by controls_from_flat (z, z', ..., z^(r)).
  virtual int flat_derivative_order() const { return 0; }
  /// Dimension of the control vector recovered from the flat output.
  virtual int control_dimension() const { return 0; }
  /// z = h(x). Preconditions: x.size() == n, z.size() == flat_dimension().
  virtual void flat_output(std::span<const double> x, std::span<double> z) const;
  virtual void flat_output(std::span<const Interval> x, std::span<Interval> z) const;
  /// x = phi(z, z', ..., z^(r)) and u = psi(...) from the stacked derivatives
  /// z_derivatives = [z, z', ..., z^(r)] (size (r + 1) * flat_dimension()). Return false where
  /// the flat parametrisation is singular (then the outputs are unspecified); the Interval
  /// versions return false if the singularity cannot be excluded over the boxes.
  virtual bool state_from_flat(std::span<const double> z_derivatives, std::span<double> x) const;
  virtual bool state_from_flat(std::span<const Interval> z_derivatives,
                               std::span<Interval> x) const;
  virtual bool controls_from_flat(std::span<const double> z_derivatives, std::span<double> u) const;
  virtual bool controls_from_flat(std::span<const Interval> z_derivatives,
                                  std::span<Interval> u) const;
};

/// Implements the three rhs() overloads from one template `rhs_impl<S>` of Derived (CRTP).
template <class Derived>
class ModelBase : public Model {
 public:
  void rhs(std::span<const double> x, std::span<const double> p, std::span<double> dx) const final {
    self().template rhs_impl<double>(x, p, dx);
  }
  void rhs(std::span<const Interval> x, std::span<const Interval> p,
           std::span<Interval> dx) const final {
    self().template rhs_impl<Interval>(x, p, dx);
  }
  void rhs(std::span<const TapeScalar> x, std::span<const TapeScalar> p,
           std::span<TapeScalar> dx) const final {
    self().template rhs_impl<TapeScalar>(x, p, dx);
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

}  // namespace vtt
