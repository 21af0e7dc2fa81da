#pragma once
// A material: a composition of an equation of state (required) and optional strength, damage,
// failure and thermal models. Pointwise: Material::update advances one material point after
// the integrator has advanced its density, energy and deviatoric stress.
#include <cmath>
#include <memory>
#include <string>

#include "materials/damage/damage.hpp"
#include "materials/damage/johnson_holmquist2_bulking.hpp"
#include "materials/eos/eos.hpp"
#include "materials/failure/failure.hpp"
#include "materials/material_point.hpp"
#include "materials/strength/strength.hpp"

namespace msph {

class SceneNode;

// Temperature from the specific internal energy, theta = theta0 + e / c_v (a hydrocode's usual
// closure: all internal energy, plastic work included, heats the material).
struct Thermal {
  double specific_heat = 0.0;        // c_v [J/(kg K)]
  double room_temperature = 300.0;   // theta0 [K]
  double temperature(double e) const { return room_temperature + e / specific_heat; }
};

struct UpdateResult {
  double d_eps_p = 0.0;   // plastic strain increment of this update
  bool failed_now = false;
  bool eroded_now = false;
};

struct Material {
  std::string name;
  double rho0 = 0.0;                  // reference density [kg/m^3]
  double rho_min = 0.0;               // density floor [kg/m^3] (density_min_ratio rho0; 0: none)
  std::unique_ptr<Eos> eos;
  std::unique_ptr<Strength> strength; // null for a fluid
  std::unique_ptr<Damage> damage;     // optional
  std::unique_ptr<Failure> failure;   // optional (spall)
  std::unique_ptr<Thermal> thermal;   // present when a model needs temperature
  JohnsonHolmquist2Bulking bulking;   // JH-2 damage only (scene key damage.bulking; beta = 0: off)

  bool has_strength() const { return strength != nullptr; }
  bool is_plastic() const { return strength && strength->plastic(); }
  bool needs_temperature() const { return thermal != nullptr; }
  bool has_bulking() const { return bulking.beta > 0.0; }
  double shear_modulus() const { return strength ? strength->shear_modulus() : 0.0; }

  // Sound speed used for the time step and the artificial viscosity: the longitudinal speed
  // c^2 = (dp/drho)_s + 4 G / (3 rho); for a fluid G = 0 and it is the bulk sound speed.
  // A failed point (spall) carries no deviator: update() zeroes S after every stage that
  // changed it, so no force ever sees a shear stress there and the shear term is not a signal
  // speed of the discrete system; it is the bulk speed, (dp/drho)_s alone (AUTODYN's bulk
  // failure likewise leaves failed material without shear strength). With G kept, spalled
  // glass ejecta whose rings expand to the density floor (axisymmetric: rho ~ 1/r as a ring
  // moves out) had c = sqrt(4 G / (3 rho)) = 41 km/s at 0.01 rho0 and set the time step of
  // distribution 1 after 5 us to 0.18 ns instead of the 0.62 ns of the steel remnant
  // (verification/glass_impact/README.md, "The time step after spall").
  double sound_speed(double rho, double e, bool failed = false) const {
    const double c2 = eos->sound_speed_squared(rho, e) + (failed ? 0.0 : 4.0 * shear_modulus() / (3.0 * rho));
    return std::sqrt(std::max(c2, 0.0));
  }
  // Small-strain longitudinal wave speed at the reference state, sqrt((K0 + 4G/3) / rho0).
  double reference_longitudinal_speed() const {
    return std::sqrt((eos->reference_bulk_modulus() + 4.0 * shear_modulus() / 3.0) / rho0);
  }

  // Pressure of a point: the EOS plus the bulking increment, with no tension once the point has
  // failed.
  double pressure(const MaterialPoint& pt) const { return pressure(pt.rho, pt.e, pt.bulking_pressure, pt.failed); }
  double pressure(double rho, double e, double bulking_pressure, bool failed) const {
    const double p = eos->pressure(rho, e) + bulking_pressure;
    return failed ? std::max(p, 0.0) : p;
  }

  // The pointwise update after the fields were advanced (pt.rho, pt.e, pt.S hold the new
  // values, pt.S the elastic trial deviator, pt.strain_rate the current rate):
  //   1. pressure from the EOS; temperature from the energy (if tracked)
  //   2. a failed point keeps no deviator and no tension
  //   3. radial return of S to the flow stress; plastic strain increment
  //   4. damage from the plastic strain increment; erosion at D = 1 if the model erodes;
  //      JH-2 bulking from the flow stress the damage increment took away
  //   5. failure check (spall); a point failing now drops its deviator and tension
  UpdateResult update(MaterialPoint& pt) const;
};

// Builds a material from its scene table [materials.NAME].
Material make_material(const std::string& name, const SceneNode& table);

}  // namespace msph
