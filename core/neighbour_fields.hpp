#pragma once
// The per-particle fields a scheme's pair loop reads, extended over the mirror ghosts of the
// neighbour search (index j < n: particle j; j >= n: a ghost, with reflected velocity), and the
// planar mass mu_j: the particle mass, or in the axisymmetric mode the ring mass per radian and
// unit radius, mu_j = m_j / (2 pi r_j) = rho_j A_j (A_j the particle's area in the (r, z) plane),
// so that the planar SPH sums use rho as the 3D density. Shared by the classic and MSPH schemes.
#include <numbers>
#include <vector>

#include "core/neighbour_search.hpp"

namespace msph {

// The axisymmetric pair weight w_ij = (r_i + |r_j|) / (2 r_i) (classic_sph/classic_sph_scheme.hpp's
// header): with the ring masses m_i = 2 pi r_i mu_i, m_i w_ij mu_j is symmetric in i and j, so a
// pair term weighted by it acts on rings i and j with opposite forces. rj = |r_j| (a ghost across
// the axis is the ring of its real particle); r_i the particle's current r, the r of its mu_i.
inline double ring_pair_weight(double ri, double rj) { return 0.5 * (ri + rj) / ri; }

template <int Dim>
struct NeighbourFields {
  std::vector<double> mu, h, rho, cs, V;  // over particles and ghosts; V = mu / rho, the volume
  std::vector<Vec<Dim>> v;

  // mu and h: all that the summation density needs.
  void extend_masses(const NeighbourSearch<Dim>& nb, const ParticleState<Dim>& s, bool axisymmetric) {
    mu_.resize(s.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < s.size(); ++i)
      mu_[i] = axisymmetric ? s.m[i] / (2.0 * std::numbers::pi * s.x[i][0]) : s.m[i];
    nb.extend(mu_, mu);
    nb.extend(s.h, h);
  }
  // rho, sound speed, velocity (after the EOS has run) and volume.
  void extend_state(const NeighbourSearch<Dim>& nb, const ParticleState<Dim>& s) {
    nb.extend(s.rho, rho);
    nb.extend(s.cs, cs);
    nb.extend(s.v, v, reflect_vector<Dim>);
    V.resize(rho.size());
#pragma omp parallel for schedule(static)
    for (std::size_t j = 0; j < V.size(); ++j) V[j] = mu[j] / rho[j];
  }

 private:
  std::vector<double> mu_;  // real particles only
};

}  // namespace msph
