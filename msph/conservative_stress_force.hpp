#pragma once
// The stress force of the conservative MSPH form (scheme.msph_form = "conservative"; the form and
// its conservation properties are derived in msph/msph_scheme.hpp's header, after Bonet & Lok
// 1999, Comput. Methods Appl. Mech. Engrg. 180:97). With every particle's gradient operator G
// known (TaylorSystem::GradientOperator, w_ij = G_i psi(x_j - x_i, h_ij) V_j), the second pass
// over the pairs adds
//   dv_i/dt += sigma_i (sum_j w_ij) / rho_i - sum_j (V_j / m_i) sigma_j w_ji
// (the first term is added by the first pass, where the operator is solved: TaylorSystem::weight_sum;
// here the second)
// with V_j / m_i = V_j / mu_i in plane geometry and 2 pi |r_j| V_j / m_i (the ring volume of j
// over the ring mass of i; V_j is its area) in the axisymmetric mode. The first pass keeps each
// particle's stress operator T_j = sigma_j G_j (Dim x N), so that a pair costs one product:
//   sigma_j w_ji = V_i T_j psi(x_i - x_j, h_ij),
// and V_i, the same for the whole row, is applied once after the sum. For a ghost j of particle p
// mirrored by the sign flips R (R = I, p = j for a real j), w_ji = R G_p psi(R (x_i - x_j)) V_i:
// its source's operator at the mirror image of i, and its stress is R sigma_p R, so
// sigma_j w_ji = R T_p psi(R (x_i - x_j)) V_i (R R = I). One psi serves both weights of a pair:
// psi_m(-R d) = s_m psi_m(d), s = +1 for the value, -R_a for the gradient entry a and R_a R_b for
// the second derivative ab. The first pass stores each operator with the pair reversed,
// T_p S (S = diag(s) for R = I: its gradient columns negated; reverse_pair_direction), so that a
// real j's weight is the plain product (T_j S) psi(x_j - x_i) and a ghost's takes the signs
// s(R) S = (1, R_a, R_a R_b); the sign flips are exact, the same bits as taking s per pair. A
// gather over each particle's row: thread-parallel, and the same bits on any number of threads.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/neighbour_fields.hpp"
#include "core/neighbour_search.hpp"
#include "core/particle_state.hpp"
#include "core/types.hpp"

namespace msph {

// T_i S, the stress operator T_i = sigma_i G_i with the pair reversed (S: the header), as the
// first pass stores it.
template <int Dim, class Operator>
void reverse_pair_direction(Operator& T) {
  T.template middleCols<Dim>(1) *= -1.0;
}

// Sys: the TaylorSystem of the operators; T: T_j S of every real particle (first pass,
// reverse_pair_direction); f: the extended masses, smoothing lengths and volumes of the
// evaluation; Vr: scratch, set here (axisymmetric mode) to the V_j of the sums over the
// extended particles.
template <class Sys, int Dim>
void add_conservative_stress_force(const NeighbourSearch<Dim>& nb, const NeighbourFields<Dim>& f,
                                   const std::vector<typename Sys::GradientOperator>& T,
                                   bool axisymmetric, const ParticleState<Dim>& s, Rates<Dim>& r,
                                   std::vector<double>& Vr) {
  using Basis = typename Sys::Basis;
  const std::size_t n = s.size();
  const NeighbourList& list = nb.list();
  const Domain<Dim>& dom = nb.domain();
  const Vec<Dim>* const X = nb.positions(s);
  const std::vector<double>& h_e = f.h;
  const std::vector<double>& V_e = f.V;
  const std::vector<MirrorPlane>& planes = nb.planes();
  const auto mirror_signs = [](const Vec<Dim>& R) {  // s(R) S for the flips R
    typename Basis::Vector sg;
    sg[0] = 1.0;
    for (int a = 0; a < Dim; ++a) sg[1 + a] = R[a];
    if constexpr (Basis::second_order_size > 0) {
      for (int a = 0; a < Dim; ++a)
        for (int b = a; b < Dim; ++b) sg[Basis::index(a, b)] = R[a] * R[b];
    }
    return sg;
  };
  // V_j as the sums take it: V_e itself in plane geometry; |r_j| V_j in the axisymmetric mode, once
  // per particle or ghost instead of once per pair (the same product)
  if (axisymmetric) {
    Vr.resize(V_e.size());
#pragma omp parallel for schedule(static)
    for (std::size_t j = 0; j < Vr.size(); ++j) Vr[j] = std::abs(X[j][0]) * V_e[j];
  }
  const std::vector<double>& V_sum = axisymmetric ? Vr : V_e;
  // Each neighbour's test functions are computed a chunk at a time and the products taken after
  // the chunk, so that the products do not read test functions still in the store buffer (as in
  // MsphScheme::particle_rates); the sum runs over the row in its order either way.
  constexpr int chunk = 32;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const double hi = h_e[i];
    Vec<Dim> force = Vec<Dim>::Zero();  // sum_j V_j T_j psi_ji
    typename Basis::Vector psi[chunk];
    Index js[chunk];
    int pending = 0;
    const auto add_pending = [&] {
      for (int k = 0; k < pending; ++k) {
        const Index j = js[k];
        const double Vj = V_sum[j];
        if (j < n) {
          force += Sys::weight(T[j], psi[k], Vj);
        } else {
          Vec<Dim> R = Vec<Dim>::Ones();
          const std::uint32_t mask = nb.ghost_planes(j - n);
          for (std::size_t q = 0; q < planes.size(); ++q)
            if (mask & (1u << q)) R[planes[q].axis] = -R[planes[q].axis];
          force += R.cwiseProduct(Sys::weight(T[nb.ghost_source(j - n)], mirror_signs(R), psi[k], Vj));
        }
      }
      pending = 0;
    };
    for (const Index j : list.row(i)) {
      const Vec<Dim> d = -dom.separation(X[i], X[j]);  // x_j - x_i
      Sys::test_functions(d, 0.5 * (hi + h_e[j]), psi[pending]);
      js[pending] = j;
      if (++pending == chunk) add_pending();
    }
    add_pending();
    const double inv_m = axisymmetric ? 2.0 * std::numbers::pi / s.m[i] : 1.0 / f.mu[i];
    r.dv[i] -= (inv_m * V_e[i]) * force;
  }
}

}  // namespace msph
