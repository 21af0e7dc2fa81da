#pragma once
// The state of one material point, as the pointwise models see it. The material package copies
// a particle into a MaterialPoint, lets its Material update it, and copies it back; the
// material-point driver does the same for a prescribed deformation history.
// Units SI; pressure positive in compression.
#include <cmath>

#include "core/types.hpp"

namespace msph {

struct MaterialPoint {
  double rho = 0.0;          // density [kg/m^3]
  double e = 0.0;            // specific internal energy [J/kg]
  double p = 0.0;            // pressure [Pa]
  Mat3 S = Mat3::Zero();     // deviatoric Cauchy stress [Pa]
  double strain_rate = 0.0;  // equivalent deviatoric strain rate sqrt(2/3 D':D') [1/s]
  double eps_p = 0.0;        // equivalent plastic strain
  double damage = 0.0;       // D in [0, 1]
  double temperature = 0.0;  // [K]
  double bulking_pressure = 0.0;  // JH-2 bulking Delta P [Pa] (materials/damage/johnson_holmquist2_bulking.hpp)
  bool failed = false;       // spalled: carries no tension and no shear from now on
};

// Equivalent (von Mises) stress sqrt(3/2 S:S), the paper's Eq. (7).
inline double von_mises(const Mat3& S) { return std::sqrt(1.5 * S.cwiseAbs2().sum()); }

// Equivalent deviatoric strain rate sqrt(2/3 D':D') of a velocity gradient L.
inline double equivalent_strain_rate(const Mat3& L) {
  const Mat3 D = 0.5 * (L + L.transpose());
  const Mat3 Dd = D - (D.trace() / 3.0) * Mat3::Identity();
  return std::sqrt(2.0 / 3.0 * Dd.cwiseAbs2().sum());
}

}  // namespace msph
