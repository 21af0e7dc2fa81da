#include "materials/material.hpp"

#include "materials/radial_return.hpp"

namespace msph {

UpdateResult Material::update(MaterialPoint& pt) const {
  UpdateResult r;
  if (thermal) pt.temperature = thermal->temperature(pt.e);
  pt.p = pressure(pt);
  if (!strength) return r;
  if (pt.failed) {
    pt.S.setZero();
    return r;
  }
  if (strength->plastic()) r.d_eps_p = radial_return(*strength, pt);
  if (damage && r.d_eps_p > 0.0) {
    const double D_old = pt.damage;
    // JH-2 bulking: Delta U = (sigma_y(D_old)^2 - sigma_y(D_new)^2) / (6 G) at the point's pressure
    // and rate; sigma_y(D_old) read before the damage increment
    const double s0 = has_bulking() ? strength->flow_stress(pt, pt.eps_p) : 0.0;
    damage->accumulate(pt, r.d_eps_p);
    r.eroded_now = D_old < 1.0 && pt.damage >= 1.0 && damage->erodes();
    if (has_bulking() && pt.damage > D_old) {
      const double s1 = strength->flow_stress(pt, pt.eps_p);
      const double dU = (s0 * s0 - s1 * s1) / (6.0 * strength->shear_modulus());
      pt.bulking_pressure = bulking.increment(pt.bulking_pressure, pt.rho / rho0 - 1.0, dU);
      pt.p = pressure(pt);
    }
  }
  if (failure && failure->check(pt)) {
    pt.failed = true;
    r.failed_now = true;
    pt.S.setZero();
    pt.p = std::max(pt.p, 0.0);
  }
  return r;
}

}  // namespace msph
