#pragma once
// Strength model: the deviatoric stress response. The scheme supplies the velocity gradient L;
// the elastic predictor is Hooke's law in Jaumann-rate form (Libersky & Petschek 1991):
//   dS/dt = 2 G (D - tr(D)/3 I) + W S - S W,   D = (L + L^T)/2,  W = (L - L^T)/2,
// and a plastic model then returns S radially to its flow stress (materials/radial_return.hpp).
#include <limits>
#include <string>

#include "materials/material_point.hpp"

namespace msph {

class Strength {
 public:
  virtual ~Strength() = default;
  virtual std::string name() const = 0;
  virtual double shear_modulus() const = 0;
  // false for the elastic model (no return map)
  virtual bool plastic() const = 0;
  // The flow stress sigma_y [Pa] at the point's state with plastic strain eps_p (the return map
  // evaluates it at trial values of eps_p; everything else is read from pt).
  virtual double flow_stress(const MaterialPoint& /*pt*/, double /*eps_p*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // d sigma_y / d eps_p at the same arguments (for the Newton return; 0 if independent).
  virtual double hardening(const MaterialPoint& /*pt*/, double /*eps_p*/) const { return 0.0; }
  // Whether flow_stress reads pt.temperature (then the material tracks temperature).
  virtual bool needs_temperature() const { return false; }

  // dS/dt from the velocity gradient (3x3) and the current (symmetric) deviator. With S
  // symmetric and W antisymmetric, S W = -(W S)^T, so W S - S W = W S + (W S)^T: one product,
  // and the rate is exactly symmetric.
  Mat3 deviatoric_rate(const Mat3& L, const Mat3& S) const {
    const Mat3 D = 0.5 * (L + L.transpose());
    const Mat3 W = 0.5 * (L - L.transpose());
    const Mat3 Ddev = D - (D.trace() / 3.0) * Mat3::Identity();
    const Mat3 WS = W * S;
    return 2.0 * shear_modulus() * Ddev + WS + WS.transpose();
  }
};

}  // namespace msph
