#include "core/integrator.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

namespace msph {

namespace {
// Runs f and adds its wall time to the package's account.
template <class P, class F>
void timed(P& p, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  p.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

template <int Dim>
void Integrator<Dim>::evaluate(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, Rates<Dim>& r) {
  r.resize(s.size(), s.has_stress());
  for (auto& p : pk) timed(*p, [&] { p->prepare(s, t); });
  for (auto& p : pk) timed(*p, [&] { p->evaluate(s, t, r); });
  ++evaluations_;
}

template <int Dim>
void Integrator<Dim>::finish(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, double dt, bool kick_only) {
  for (auto& p : pk) timed(*p, [&] { p->finish_stage(s, t, dt, kick_only); });
}

template <int Dim>
void Integrator<Dim>::ensure_buffers(ParticleState<Dim>& s, int nrates, bool copy_state) {
  if (static_cast<int>(r_.size()) < nrates) r_.resize(nrates);
  if (copy_state) {
    auto f = s.evolved();
    y0_.resize(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
      y0_[k].resize(f[k].size);
      std::copy(f[k].data, f[k].data + f[k].size, y0_[k].begin());
    }
  }
}

template <int Dim>
void Integrator<Dim>::combine(ParticleState<Dim>& s, const std::vector<double>& c,
                              std::size_t first_field) {
  auto f = s.evolved();
  std::vector<std::vector<FieldSpan>> rs;
  rs.reserve(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) rs.push_back(r_[k].spans());
  for (std::size_t fi = first_field; fi < f.size(); ++fi) {
    double* y = f[fi].data;
    const double* y0 = y0_[fi].data();
    const std::size_t n = f[fi].size;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double acc = y0[i];
      for (std::size_t k = 0; k < c.size(); ++k)
        if (c[k] != 0.0) acc += c[k] * rs[k][fi].data[i];
      y[i] = acc;
    }
  }
}

namespace {

template <int Dim>
class Leapfrog final : public Integrator<Dim> {
 public:
  std::string name() const override { return "leapfrog"; }
  int evaluations_per_step() const override { return 2; }
  // Kick-drift-kick. Both evaluations of a step write the same Rates (each is used at once);
  // only the acceleration of the second is kept for the next step's first kick, in dv_. A
  // second full Rates for it held dx, drho, de and the 3x3 dS besides: 104 B per particle in
  // 2D (issue #8's memory target), for the same bits.
  void step(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, double dt) override {
    this->ensure_buffers(s, 1, false);
    Rates<Dim>& d = this->r_[0];  // each evaluation's rates in turn
    if (!valid_ || dv_.size() != s.size()) {
      this->evaluate(s, pk, t, d);
      std::swap(dv_, d.dv);
    }
    const std::size_t n = s.size();
    kick(s, dv_, 0.5 * dt);
    this->finish(s, pk, t + 0.5 * dt, 0.5 * dt, true);
    this->evaluate(s, pk, t + 0.5 * dt, d);  // deformation rates with the half-step velocity
    auto f = s.evolved();
    auto g = d.spans();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) s.x[i] += dt * d.dx[i];
    for (std::size_t fi = 2; fi < f.size(); ++fi) {
      double* y = f[fi].data;
      const double* k = g[fi].data;
      const std::size_t m = f[fi].size;
      const double w = fi == 3 ? 0.5 * dt : dt;  // e: half now, half with the final kick
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < m; ++i) y[i] += w * k[i];
    }
    this->finish(s, pk, t + dt, dt);
    Rates<Dim>& a = d;
    this->evaluate(s, pk, t + dt, a);  // accelerations at the end of the step
    kick(s, a.dv, 0.5 * dt);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) s.e[i] += 0.5 * dt * a.de[i];
    this->finish(s, pk, t + dt, 0.5 * dt, true);
    std::swap(dv_, a.dv);  // a.dv is zeroed by the next evaluation
    valid_ = true;
  }
  void on_reorder(const ParticleOrder& order) override {
    if (valid_) order.apply(dv_);
  }
  // The acceleration a^{n+1} kept for the next step's first kick (without it a restarted run
  // would evaluate it again with v^{n+1}, which the viscosity sees: not bit-identical).
  void save(CheckpointData& c) const override {
    Integrator<Dim>::save(c);
    c.put_integer("integrator.leapfrog_valid", valid_ ? 1 : 0);
    if (valid_) c.put_view("integrator.leapfrog_dv", dv_.empty() ? nullptr : dv_[0].data(), Dim * dv_.size());
  }
  void restore(const CheckpointData& c) override {
    Integrator<Dim>::restore(c);
    valid_ = c.integer("integrator.leapfrog_valid") != 0;
    if (valid_) {
      const auto& d = c.doubles("integrator.leapfrog_dv");
      if (d.size() % Dim != 0) throw CheckpointError("checkpoint entry 'integrator.leapfrog_dv' has a bad length");
      dv_.resize(d.size() / Dim);
      std::copy(d.begin(), d.end(), dv_.empty() ? nullptr : dv_[0].data());
    }
  }

 private:
  static void kick(ParticleState<Dim>& s, const std::vector<Vec<Dim>>& dv, double h) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) s.v[i] += h * dv[i];
  }
  bool valid_ = false;
  std::vector<Vec<Dim>> dv_;  // a^{n+1} of the last step (the next step's first kick)
};

template <int Dim>
class PredictorCorrector final : public Integrator<Dim> {
 public:
  std::string name() const override { return "predictor_corrector"; }
  int evaluations_per_step() const override { return 2; }
  void step(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, double dt) override {
    this->ensure_buffers(s, 2, true);
    this->evaluate(s, pk, t, this->r_[0]);
    this->combine(s, {0.5 * dt});
    this->finish(s, pk, t + 0.5 * dt, 0.5 * dt);
    this->evaluate(s, pk, t + 0.5 * dt, this->r_[1]);
    this->combine(s, {0.0, dt});
    this->finish(s, pk, t + dt, dt);
  }
};

template <int Dim>
class RungeKutta2 final : public Integrator<Dim> {
 public:
  std::string name() const override { return "rk2"; }
  int evaluations_per_step() const override { return 2; }
  void step(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, double dt) override {
    this->ensure_buffers(s, 2, true);
    this->evaluate(s, pk, t, this->r_[0]);
    this->combine(s, {dt});
    this->finish(s, pk, t + dt, dt);
    this->evaluate(s, pk, t + dt, this->r_[1]);
    this->combine(s, {0.5 * dt, 0.5 * dt});
    this->finish(s, pk, t + dt, dt);
  }
};

template <int Dim>
class RungeKutta4 final : public Integrator<Dim> {
 public:
  std::string name() const override { return "rk4"; }
  int evaluations_per_step() const override { return 4; }
  void step(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, double dt) override {
    this->ensure_buffers(s, 4, true);
    const double h = 0.5 * dt;
    this->evaluate(s, pk, t, this->r_[0]);
    this->combine(s, {h});
    this->finish(s, pk, t + h, h);
    this->evaluate(s, pk, t + h, this->r_[1]);
    this->combine(s, {0.0, h});
    this->finish(s, pk, t + h, h);
    this->evaluate(s, pk, t + h, this->r_[2]);
    this->combine(s, {0.0, 0.0, dt});
    this->finish(s, pk, t + dt, h);
    this->evaluate(s, pk, t + dt, this->r_[3]);
    this->combine(s, {dt / 6, dt / 3, dt / 3, dt / 6});
    this->finish(s, pk, t + dt, dt);
  }
};

// Predict-evaluate-correct with one evaluation per step (the scheme of PySPH's PECIntegrator):
//   y* = y^n + dt/2 r^{n-1/2},  r^{n+1/2} = r(y*),  y^{n+1} = y^n + dt r^{n+1/2},
// the predictor taking the rates of the previous step's midpoint (an O(dt) estimate of r(y^n),
// so y* is O(dt^2) and the step second order). The first step, and the first after particles
// were removed, evaluates r(y^n) instead. Half the evaluations of the others, at a price: for an
// undamped oscillation y' = i omega y the amplification per step is mu with
// mu^2 - (1 + 3z/2) mu + z/2 = 0, z = i omega dt, so |mu| = 1 + (omega dt)^4 / 4 + ...: weakly
// unstable unless dissipation (artificial viscosity) removes the fastest modes or the step is
// small (PySPH's Taylor bar runs at a Courant number of about 0.007). The leapfrog stays the
// default.
template <int Dim>
class PredictEvaluateCorrect final : public Integrator<Dim> {
 public:
  std::string name() const override { return "pec"; }
  int evaluations_per_step() const override { return 1; }
  void step(ParticleState<Dim>& s, PackageList<Dim>& pk, double t, double dt) override {
    this->ensure_buffers(s, 1, true);  // y0 = y^n (the first evaluation below leaves y unchanged)
    Rates<Dim>& r = this->r_[0];
    if (!valid_ || r.dv.size() != s.size()) this->evaluate(s, pk, t, r);
    this->combine(s, {0.5 * dt});
    this->finish(s, pk, t + 0.5 * dt, 0.5 * dt);
    this->evaluate(s, pk, t + 0.5 * dt, r);
    this->combine(s, {dt});
    this->finish(s, pk, t + dt, dt);
    valid_ = true;
  }
  void on_reorder(const ParticleOrder& order) override {
    if (!valid_) return;
    Rates<Dim>& r = this->r_[0];
    order.apply(r.dx);
    order.apply(r.dv);
    order.apply(r.drho);
    order.apply(r.de);
    order.apply(r.dS);
  }
  // The midpoint rates kept for the next predictor (a restart without them would not be
  // bit-identical).
  void save(CheckpointData& c) const override {
    Integrator<Dim>::save(c);
    c.put_integer("integrator.pec_valid", valid_ ? 1 : 0);
    if (!valid_) return;
    auto spans = const_cast<Rates<Dim>&>(this->r_[0]).spans();
    for (std::size_t k = 0; k < spans.size(); ++k)
      c.put_view("integrator.pec_rate_" + std::to_string(k), spans[k].data, spans[k].size);
  }
  void restore(const CheckpointData& c) override {
    Integrator<Dim>::restore(c);
    valid_ = c.integer("integrator.pec_valid") != 0;
    if (this->r_.empty()) this->r_.resize(1);
    if (!valid_) return;
    Rates<Dim>& r = this->r_[0];
    const std::size_t n = c.doubles("integrator.pec_rate_2").size();  // drho: one per particle
    r.resize(n, c.has("integrator.pec_rate_4"));
    auto spans = r.spans();
    for (std::size_t k = 0; k < spans.size(); ++k) {
      const auto& d = c.doubles("integrator.pec_rate_" + std::to_string(k), spans[k].size);
      std::copy(d.begin(), d.end(), spans[k].data);
    }
  }

 private:
  bool valid_ = false;
};

}  // namespace

template <int Dim>
const std::vector<std::string>& Integrator<Dim>::names() {
  static const std::vector<std::string> n{"leapfrog", "predictor_corrector", "rk2", "rk4", "pec"};
  return n;
}

template <int Dim>
std::unique_ptr<Integrator<Dim>> Integrator<Dim>::make(const std::string& name) {
  if (name == "leapfrog") return std::make_unique<Leapfrog<Dim>>();
  if (name == "predictor_corrector") return std::make_unique<PredictorCorrector<Dim>>();
  if (name == "rk2") return std::make_unique<RungeKutta2<Dim>>();
  if (name == "rk4") return std::make_unique<RungeKutta4<Dim>>();
  if (name == "pec") return std::make_unique<PredictEvaluateCorrect<Dim>>();
  throw std::invalid_argument("unknown integrator '" + name + "'");
}

template class Integrator<1>;
template class Integrator<2>;
template class Integrator<3>;

}  // namespace msph
