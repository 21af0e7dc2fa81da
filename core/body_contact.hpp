#pragma once
// Frictionless penalty contact between bodies (scheme.contact = "penalty"), the alternative to
// letting the particles of different bodies interact through the SPH sums (the default,
// "sph"). With it the neighbour search keeps each body's sums to itself and hands the pairs of
// different bodies here. Written for msph; the pair-potential idea is the particle-to-particle
// contact of SPH impact codes (e.g. Campbell, Vignjevic & Libersky 2000, Comput. Methods Appl.
// Mech. Engrg. 184:49, section 4; Monaghan 1994's repulsive boundary particles):
//   for particles i, j of different bodies closer than d_ij = (dx_i + dx_j) / 2
//   (dx = h / h_over_dx, the particle spacing),
//     F_ij = k_ij (d_ij - r_ij) x_ij / r_ij,      k_ij = eps min(m_i, m_j) c_ij^2 / d_ij^2,
//   on i, and -F_ij on j: central (no tangential force, so frictionless), equal and opposite
//   (momentum conserved), conservative with the potential k_ij (d_ij - r_ij)^2 / 2 (reported as
//   the series column contact_energy; total_energy in series.csv does not include it).
//   c_ij = max(c_i, c_j) is the current sound speed, so that the contact is as stiff as the
//   material at eps = 1 (scheme.contact_stiffness) and its natural period, 2 pi d / c, is
//   resolved by the CFL step (about 0.4 d / c at h/dx = 1.3).
// m are the particle masses (ring masses in the axisymmetric mode: the forces are then those
// between rings). Ghost neighbours are never contact partners: a symmetry plane mirrors a body
// onto itself, and mirrored partners of other bodies are skipped.
#include <algorithm>
#include <cmath>

#include "core/neighbour_search.hpp"
#include "core/package.hpp"

namespace msph {

template <int Dim>
class BodyContact final : public Package<Dim> {
 public:
  BodyContact(const NeighbourSearch<Dim>& nb, double h_over_dx, double stiffness)
      : nb_(nb), h_over_dx_(h_over_dx), eps_(stiffness) {}
  std::string name() const override { return "contact"; }

  void evaluate(ParticleState<Dim>& s, double /*t*/, Rates<Dim>& r) override {
    const NeighbourList& list = nb_.contact_list();
    const Domain<Dim>& dom = nb_.domain();
    const std::size_t n = s.size();
    pair_energy_.resize(n);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      double energy = 0.0;
      Vec<Dim> f = Vec<Dim>::Zero();
      for (const Index j : list.row(i)) {
        if (j >= n) continue;  // a ghost
        const Vec<Dim> x = dom.separation(s.x[i], s.x[j]);
        const double rr = x.norm();
        const double d = 0.5 * (s.h[i] + s.h[j]) / h_over_dx_;
        if (!(rr < d) || rr == 0.0) continue;
        const double c = std::max(s.cs[i], s.cs[j]);
        const double k = eps_ * std::min(s.m[i], s.m[j]) * c * c / (d * d);
        f += (k * (d - rr) / rr) * x;
        energy += 0.25 * k * (d - rr) * (d - rr);  // each pair is visited twice
      }
      r.dv[i] += f / s.m[i];
      pair_energy_[i] = energy;
    }
    // summed in particle order, not by an OpenMP reduction: the same bits for any thread count
    energy_ = 0.0;
    for (std::size_t i = 0; i < n; ++i) energy_ += pair_energy_[i];
  }

  void series_header(std::vector<std::string>& h) const override { h.push_back("contact_energy"); }
  void series_values(std::vector<double>& v) const override { v.push_back(energy_); }

 private:
  const NeighbourSearch<Dim>& nb_;
  double h_over_dx_, eps_;
  double energy_ = 0.0;
  std::vector<double> pair_energy_;  // per particle, kept between evaluations (no allocation per step)
};

}  // namespace msph
