#pragma once
// The materials as a package. Reads: rho, e, S, L, material and the internal variables its
// models need; writes: p, cs, dS/dt and those internal variables.
//   prepare       pressure (EOS; no tension once failed) and sound speed of every particle (bulk
//                 only once failed: Material::sound_speed)
//   evaluate      dS/dt from the velocity gradient the scheme filled (Hooke + Jaumann)
//   finish_stage  Material::update per particle: return map, damage, failure, temperature
//                 (skipped after a leapfrog kick, which changes only v and e);
//                 points whose damage erodes them are marked for removal
// Internal variables exist only when some material of the run needs them:
//   plastic_strain (plastic strength), damage (damage model), temperature (thermal),
//   failed (failure criterion), and the state's removal marks (an eroding damage model).
#include <vector>

#include "core/package.hpp"
#include "materials/material.hpp"

namespace msph {

template <int Dim>
class MaterialPackage final : public Package<Dim> {
 public:
  MaterialPackage(const std::vector<Material>& materials, ParticleState<Dim>& s) : materials_(materials) {
    for (const auto& m : materials_) {
      plastic_ |= m.is_plastic();
      damage_ |= m.damage != nullptr;
      thermal_ |= m.needs_temperature();
      failure_ |= m.failure != nullptr;
      erodes_ |= m.damage && m.damage->erodes();
      bulking_ |= m.has_bulking();
      pointwise_ |= m.is_plastic() || m.damage || m.failure || m.needs_temperature() || m.rho_min > 0.0;
    }
    if (bulking_) s.require_internal("bulking_pressure");
    if (plastic_) s.require_internal("plastic_strain");
    if (damage_) s.require_internal("damage");
    if (failure_) s.require_internal("failed");
    if (thermal_) {
      auto& T = s.require_internal("temperature");
      for (std::size_t i = 0; i < s.size(); ++i)
        if (const Material& m = materials_[s.material[i]]; m.thermal) T[i] = m.thermal->temperature(s.e[i]);
    }
    if (erodes_) s.removal.assign(s.size(), 0);
  }
  std::string name() const override { return "materials"; }

  void prepare(ParticleState<Dim>& s, double /*t*/) override {
    const std::size_t n = s.size();
    const double* failed = failure_ ? s.internal.at("failed").data() : nullptr;
    const double* bulk = bulking_ ? s.internal.at("bulking_pressure").data() : nullptr;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Material& mat = materials_[s.material[i]];
      const bool has_failed = failed && failed[i] != 0.0;
      s.p[i] = mat.pressure(s.rho[i], s.e[i], bulk ? bulk[i] : 0.0, has_failed);
      s.cs[i] = mat.sound_speed(s.rho[i], s.e[i], has_failed);
    }
  }

  void evaluate(ParticleState<Dim>& s, double /*t*/, Rates<Dim>& r) override {
    if (!s.has_stress()) return;
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Material& mat = materials_[s.material[i]];
      r.dS[i] = mat.has_strength() ? mat.strength->deviatoric_rate(s.L[i], s.S[i]) : Mat3::Zero();
    }
  }

  void finish_stage(ParticleState<Dim>& s, double /*t*/, double /*dt*/, bool kick_only) override {
    if (!pointwise_ || kick_only) return;  // a kick changes only v and e: S, rho unchanged
    const std::size_t n = s.size();
    double* eps = plastic_ ? s.internal.at("plastic_strain").data() : nullptr;
    double* dmg = damage_ ? s.internal.at("damage").data() : nullptr;
    double* fail = failure_ ? s.internal.at("failed").data() : nullptr;
    double* temp = thermal_ ? s.internal.at("temperature").data() : nullptr;
    double* bulk = bulking_ ? s.internal.at("bulking_pressure").data() : nullptr;
    std::size_t failed_now = 0, eroded_now = 0;
#pragma omp parallel for schedule(static) reduction(+ : failed_now, eroded_now)
    for (std::size_t i = 0; i < n; ++i) {
      const Material& mat = materials_[s.material[i]];
      if (s.rho[i] < mat.rho_min) s.rho[i] = mat.rho_min;
      MaterialPoint pt;
      pt.rho = s.rho[i];
      pt.e = s.e[i];
      if (s.has_stress()) {
        pt.S = s.S[i];
        pt.strain_rate = equivalent_strain_rate(s.L[i]);
      }
      if (eps) pt.eps_p = eps[i];
      if (dmg) pt.damage = dmg[i];
      if (fail) pt.failed = fail[i] != 0.0;
      if (temp) pt.temperature = temp[i];
      if (bulk) pt.bulking_pressure = bulk[i];
      const UpdateResult u = mat.update(pt);
      s.p[i] = pt.p;
      if (s.has_stress()) s.S[i] = pt.S;
      if (eps) eps[i] = pt.eps_p;
      if (dmg) dmg[i] = pt.damage;
      if (fail) fail[i] = pt.failed ? 1.0 : 0.0;
      if (temp) temp[i] = pt.temperature;
      if (bulk) bulk[i] = pt.bulking_pressure;
      if (u.failed_now) ++failed_now;
      if (u.eroded_now) {
        s.removal[i] = 1;
        ++eroded_now;
      }
    }
    failed_total_ += failed_now;
    s.pending_removals += eroded_now;
  }

  std::size_t failed_total() const { return failed_total_; }
  void save(CheckpointData& c, const std::string& prefix) const override {
    c.put_integer(prefix + "failed_total", static_cast<std::int64_t>(failed_total_));
  }
  void restore(const CheckpointData& c, const std::string& prefix) override {
    failed_total_ = static_cast<std::size_t>(c.integer(prefix + "failed_total"));
  }

 private:
  const std::vector<Material>& materials_;
  bool plastic_ = false, damage_ = false, thermal_ = false, failure_ = false, erodes_ = false, bulking_ = false,
       pointwise_ = false;
  std::size_t failed_total_ = 0;
};

}  // namespace msph
