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
