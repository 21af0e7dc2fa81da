#pragma once
// The choices of the classic scheme a scene makes in [scheme].
#include "classic_sph/artificial_stress.hpp"
#include "classic_sph/monaghan_viscosity.hpp"

namespace msph {

enum class DensityUpdate { continuity, summation };

// The MSPH momentum equation (msph/msph_scheme.hpp): strong (Zhang & Batra's corrected divergence
// of the stress) or conservative (the transpose of the corrected velocity gradient, so that the
// stress power booked in the energy equation is exactly the work of the forces).
enum class MsphForm { strong, conservative };

struct ClassicSphOptions {
  MonaghanViscosity viscosity;
  ArtificialStress artificial_stress;
  double xsph_epsilon = 0.0;         // XSPH (Monaghan 1989): dx_i/dt = v_i + eps sum_j mu_j v_ji W_ij / rhobar_ij
  DensityUpdate density = DensityUpdate::continuity;
  // Randles & Libersky (1996, Comput. Methods Appl. Mech. Engrg. 139:375) normalisation of the
  // velocity gradient, L_i = L_i^SPH B_i^-1 with B_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, so
  // that L is exact for linear velocity fields even where the kernel is truncated (free surfaces).
  // Off by default (the textbook scheme); scheme.gradient_correction = true.
  bool gradient_correction = false;
  double h_over_dx = 1.3;            // for the artificial-stress reference spacing dp = h / h_over_dx
  bool axisymmetric = false;         // 2D (r, z) with hoop terms; r = x[0], z = x[1]
  MsphForm msph_form = MsphForm::strong;  // scheme.msph_form (method = "msph" only)
};

}  // namespace msph
