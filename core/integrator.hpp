#pragma once
// Time integrators. Each advances the evolved fields y = (x, v, rho, e, S) over one step dt by
// calling the packages for rates; after every stage the packages' pointwise corrections run
// (finish_stage). Buffers are sized once; no allocation in the step loop.
//
//   leapfrog            kick-drift-kick with the velocity staggered from the other fields
//                       (the central-difference scheme of hydrocodes):
//                         v^{n+1/2} = v^n + dt/2 a(x^n, y^n)
//                         x^{n+1}   = x^n + dt dx/dt(v^{n+1/2}),  y^{n+1} = y^n + dt dy/dt(x^n, v^{n+1/2}, y^n)
//                         v^{n+1}   = v^{n+1/2} + dt/2 a(x^{n+1}, y^{n+1})          (y = rho, S)
//                       and e^{n+1} = e^n + dt/2 (de/dt(x^n, v^{n+1/2}, sigma^n) + de/dt(x^{n+1},
//                       v^{n+1/2}, sigma^{n+1})), which matches the kinetic-energy change
//                       dt/2 v^{n+1/2} . (a^n + a^{n+1}) pair by pair, so that the total energy
//                       error is O(dt^2) and bounded (without it, it is O(dt) and drifts).
//                       For the linear wave system (v, sigma) this is the symplectic staggered
//                       leapfrog, v^{n+1/2} = v^{n-1/2} + dt a(sigma^n), sigma^{n+1} = sigma^n +
//                       dt E grad v^{n+1/2}: second order, non-dissipative, stable up to the
//                       Courant limit. Two evaluations per step (the acceleration is reused as the
//                       next step's first kick). Kicking every field with rates taken at the
//                       half step instead would be forward Euler for velocity-dependent rates.
//   predictor_corrector Monaghan (1989) midpoint form: y* = y^n + dt/2 r(y^n),
//                         y^{n+1} = y^n + dt r(y*)   (two evaluations)
//   rk2                 Heun: y* = y^n + dt r(y^n), y^{n+1} = y^n + dt/2 (r(y^n) + r(y*))
//   rk4                 classical fourth-order Runge-Kutta (four evaluations)
//   pec                 predict-evaluate-correct with one evaluation per step (PySPH's
//                       PECIntegrator): y* = y^n + dt/2 r^{n-1/2}, y^{n+1} = y^n + dt r(y*)
#include <memory>
#include <string>
#include <vector>

#include "core/package.hpp"

namespace msph {

template <int Dim>
using PackageList = std::vector<std::unique_ptr<Package<Dim>>>;

template <int Dim>
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  virtual int evaluations_per_step() const = 0;
  // Advances state from t to t + dt.
  virtual void step(ParticleState<Dim>& state, PackageList<Dim>& packages, double t, double dt) = 0;
  // The particle order changed: permute or forget any rates kept between steps.
  virtual void on_reorder(const ParticleOrder& /*order*/) {}
  // Checkpoints: the evaluation count and whatever rates the integrator carries from one step
  // to the next (leapfrog: the acceleration of the last evaluation).
  virtual void save(CheckpointData& c) const { c.put_integer("integrator.evaluations", static_cast<std::int64_t>(evaluations_)); }
  virtual void restore(const CheckpointData& c) { evaluations_ = static_cast<std::size_t>(c.integer("integrator.evaluations")); }
  std::size_t evaluations() const { return evaluations_; }

  static std::unique_ptr<Integrator> make(const std::string& name);
  static const std::vector<std::string>& names();

 protected:
  void evaluate(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, Rates<Dim>& r);
  void finish(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, double dt, bool kick_only = false);
  void ensure_buffers(ParticleState<Dim>& s, int nrates, bool copy_state);
  // y = y0 + sum_k c_k r_k over the evolved fields (first_field = 1 skips the positions).
  void combine(ParticleState<Dim>& s, const std::vector<double>& c, std::size_t first_field = 0);

  std::vector<Rates<Dim>> r_;
  std::vector<std::vector<double>> y0_;  // copy of the evolved fields at the start of a step
  std::size_t evaluations_ = 0;
};

}  // namespace msph
