#pragma once
// JH-2 bulking (Johnson & Holmquist 1994, AIP Conf. Proc. 309:981, "bulking"): as damage lowers
// the flow stress of a brittle solid, a fraction beta of the elastic shear energy it releases,
//   Delta U = U(D_old) - U(D_new),   U = sigma_y^2 / (6 G)   (per unit volume),
// becomes potential energy of a pressure increment Delta P that the EOS pressure carries from then
// on (p = p_EOS + Delta P). Energy balance over the increment at the compression mu = rho/rho0 - 1,
//   (Delta P_new - Delta P_old) mu + (Delta P_new^2 - Delta P_old^2) / (2 K1) = beta Delta U,
// whose non-negative root is
//   Delta P_new = -K1 mu + sqrt((K1 mu + Delta P_old)^2 + 2 beta K1 Delta U).
// K1 is the EOS's bulk modulus at rho0 (the polynomial EOS's A1).
// Choice made here (the paper's Eq. 1-3 have no bulking; beta = 0 is the default everywhere):
// bulking grows only in compression (mu > 0). In tension, the root above with Delta P_old = 0 is
// at least 2 K1 |mu| for any Delta U > 0, a jump that no energy argument supports, so there
// Delta P is kept as it is. The work of Delta P on the flow is booked by the energy equation like
// any pressure (p dV with the total pressure), so the scheme's energy balance is unchanged.
#include <cmath>

namespace msph {

struct JohnsonHolmquist2Bulking {
  double beta = 0.0;  // [-], 0 <= beta <= 1
  double K1 = 0.0;    // [Pa]

  // Delta P after a damage increment that released dU [J/m^3] at compression mu.
  double increment(double dP_old, double mu, double dU) const {
    if (!(mu > 0.0) || !(dU > 0.0) || beta == 0.0) return dP_old;
    const double a = K1 * mu + dP_old;
    return -K1 * mu + std::sqrt(a * a + 2.0 * beta * K1 * dU);
  }
};

}  // namespace msph
