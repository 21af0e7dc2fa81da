#pragma once
// Classic SPH rates for solids (Libersky & Petschek 1991; Libersky et al. 1993, J. Comput. Phys.
// 109:67), symmetric pairwise form with the full stress sigma = -p I + S, summed over the shared
// neighbour list with h_ij = (h_i + h_j)/2 and grad_i W_ij = grad_i W(x_i - x_j, h_ij):
//   continuity  drho_i/dt = sum_j mu_j (v_i - v_j) . grad_i W_ij                    [- rho_i v_r/r]
//   momentum    dv_i/dt   = sum_j mu_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I + f_ij^n R_ij)
//                                                                      . grad_i W_ij  [+ hoop]
//   energy      de_i/dt   = -1/2 sum_j mu_j (v_i - v_j) . (same tensor) . grad_i W_ij
//   velocity gradient  (dv_a/dx_b)_i = sum_j (mu_j/rho_j) (v_j - v_i)_a (grad_i W_ij)_b
// Corrected kernel gradients (option scheme.gradient_correction; Randles & Libersky 1996,
// Comput. Methods Appl. Mech. Engrg. 139:375; Bonet & Lok 1999, 180:97, symmetric form): with
//   B_i = sum_j (mu_j/rho_j) (x_j - x_i) (x) grad_i W_ij   (the identity for a full neighbourhood)
//   C_i = B_i^-T,   G_ij = (C_i + C_j) / 2 grad_i W_ij   (G_ji = -G_ij)
// every pair term above, the velocity gradient included, uses G_ij in place of grad_i W_ij, and
// the continuity equation becomes drho_i/dt = -rho_i tr L_i. Pair forces stay antisymmetric, so
// momentum and energy are conserved exactly, and the stress power the material sees (through L)
// is the one the energy equation books. L_i is exact for a linear velocity field wherever the
// neighbours' C_j equal C_i (a regular lattice more than two supports from any free surface)
// and much closer to it than the plain sum at surfaces (tests/test_classic_gradient.cpp). Using
// C_i alone in L (linear-exact everywhere) while the momentum uses G_ij breaks that energy
// consistency: measured, the cantilever plate then gains 200 % of its energy in 0.3 s.
// B_i is computed in a first pass over the neighbours (and mirrored to the ghosts); a particle
// whose |det B_i| < 1e-2 (too few or collinear neighbours) keeps C_i = I.
//   summation density (option)  rho_i = sum_j mu_j W_ij + mu_i W(0, h_i)
//   XSPH drift (option)          dx_i/dt = v_i + eps sum_j mu_j (v_j - v_i) W_ij / rhobar_ij
// mu_j is the particle mass m_j, except in the axisymmetric mode, where it is the ring mass per
// radian of azimuth and unit radius, mu_j = m_j / (2 pi r_j) = rho_j A_j (A_j the particle's
// area in the (r, z) plane), so the sums are the planar SPH sums and rho is the 3D density.
// Axisymmetric mode (r = x_0, z = x_1, theta the out-of-plane index 2). The textbook form
// (Petschek & Libersky 1993, J. Comput. Phys. 109:76; Johnson, Stryk & Beissel 1996) adds to the
// planar sums the hoop terms dv_r += (S_rr - S_tt)/(rho r), dv_z += S_rz/(rho r) and
// de += sigma_tt v_r/(rho r); its pair forces on rings i and j are not opposite (they scale with
// r_i and r_j), so it conserves energy only to discretisation error (measured here: -12 % of the
// energy in 3 periods of verification/radial_vibration/axisymmetric.toml at 20 particles per
// radius, +22 % in the glass impact). This code uses instead (written for msph; the device of a
// pair weight with the mean radius is common to conservative axisymmetric SPH, e.g. Brookshaw
// 2003, ANZIAM J. 44E:C114):
//   pair weight    w_ij = (r_i + |r_j|) / (2 r_i)     on the momentum and energy pair terms,
//                  so that the forces on rings i and j, m_i w_ij (...) and m_j w_ji (...), are
//                  opposite: z momentum and energy are conserved exactly;
//   geometric sum  b_i = sum_j (mu_j/rho_j) (|r_j| - r_i) (grad_i W_ij)_r  (-> 1 in the interior);
//   hoop force     dv_r += -sigma_tt b_i / (rho r),   de += sigma_tt b_i v_r / (rho r).
// For a uniform stress, sum_j mu_j w_ij (...) grad W = sigma b / (rho r), so that the total is
// ((sigma_rr - sigma_tt), sigma_rz) / (rho r) to the accuracy of b, and uniform pressure is an
// exact equilibrium in the interior; the hoop force and its heating cancel in the total energy.
// |r_j|: a ghost across the axis is the ring of its real particle. Also D_tt = v_r / r (near the
// axis, r < 1e-3 h, its limit dv_r/dr) and drho/dt -= rho v_r / r.
// Pi_ij is the Monaghan viscosity; R_ij the Monaghan-Gray artificial stress (off by default).
// Cartesian modes conserve momentum exactly (antisymmetric pair forces) and energy to the time
// integration error. Each particle gathers over its own row (no scatter): thread-parallel.
#include <cmath>
#include <vector>

#include "classic_sph/classic_sph_options.hpp"
#include "core/neighbour_fields.hpp"
#include "core/neighbour_search.hpp"
#include "core/package.hpp"
#include "kernels/kernel.hpp"

namespace msph {

template <int Dim, class Shape>
class ClassicSphScheme final : public Package<Dim> {
 public:
  using K = kernels::Kernel<Shape, Dim>;

  ClassicSphScheme(const NeighbourSearch<Dim>& neighbours, const ClassicSphOptions& opt)
      : nb_(neighbours), opt_(opt) {}
  std::string name() const override { return "classic_sph"; }

  void prepare(ParticleState<Dim>& s, double /*t*/) override {
    f_.extend_masses(nb_, s, opt_.axisymmetric);
    if (opt_.density == DensityUpdate::summation) sum_density(s);
  }

  void evaluate(ParticleState<Dim>& s, double /*t*/, Rates<Dim>& r) override {
    const std::size_t n = s.size();
    const NeighbourList& list = nb_.list();
    const Domain<Dim>& dom = nb_.domain();
    const bool stress = s.has_stress();
    const bool art = opt_.artificial_stress.enabled;
    const bool xsph = opt_.xsph_epsilon > 0.0;
    sig_.resize(n);
    if (art) R_.resize(n);
    f_.extend_state(nb_, s);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      Mat<Dim> sig = -s.p[i] * Mat<Dim>::Identity();
      if (stress) sig += s.S[i].template topLeftCorner<Dim, Dim>();
      if (art) R_[i] = opt_.artificial_stress.particle_term<Dim>(sig, s.rho[i]);
      sig_[i] = sig / (s.rho[i] * s.rho[i]);
    }
    nb_.extend(sig_, sige_, reflect_tensor<Mat<Dim>>);
    if (art) nb_.extend(R_, Re_, reflect_tensor<Mat<Dim>>);
    const std::vector<double>& h = f_.h;
    const std::vector<double>& rho = f_.rho;
    const std::vector<double>& mu = f_.mu;
    const std::vector<double>& cs = f_.cs;
    const std::vector<Vec<Dim>>& v = f_.v;
    const bool correct = opt_.gradient_correction;
    if (correct) correction_matrices(s);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      double drho = 0.0, de = 0.0;
      Vec<Dim> dv = Vec<Dim>::Zero(), xs = Vec<Dim>::Zero();
      Mat<Dim> L = Mat<Dim>::Zero();
      const double ri = s.x[i][0];  // axisymmetric: the r of mu_i = m_i / (2 pi r_i)
      double b_r = 0.0;
      for (const Index j : list.row(i)) {
        const Vec<Dim> dx = dom.separation(s.x[i], nb_.position(s, j));
        const double r2 = dx.squaredNorm();
        const double rr = std::sqrt(r2);
        const double hij = 0.5 * (h[i] + h[j]);
        const Vec<Dim> gW0 = K::gradW(dx, rr, hij);
        const Vec<Dim> gW = correct ? Vec<Dim>(0.5 * (Ce_[i] + Ce_[j]) * gW0) : gW0;
        const Vec<Dim> vij = v[i] - v[j];
        const double mj = mu[j];
        drho += mj * vij.dot(gW);
        const double pij =
            opt_.viscosity.pi(vij.dot(dx), r2, hij, 0.5 * (cs[i] + cs[j]), 0.5 * (rho[i] + rho[j]));
        Mat<Dim> A = sige_[i] + sige_[j];
        if (art) {
          const double f = K::W(rr, hij) / K::W(hij / opt_.h_over_dx, hij);
          A += opt_.artificial_stress.pair_factor(f) * (Re_[i] + Re_[j]);
        }
        // (A - Pi_ij I) grad W, with the viscosity applied to the vector: writing Pi_ij into the
        // diagonal of A in memory and reading A back by columns stalled store forwarding
        // (measured with perf: a quarter of this loop's time at that one load).
        Vec<Dim> AgW = A * gW - pij * gW;
        if (opt_.axisymmetric) {
          const double rj = std::abs(nb_.position(s, j)[0]);
          AgW *= ring_pair_weight(ri, rj);
          b_r += (mj / rho[j]) * (rj - ri) * gW[0];
        }
        dv += mj * AgW;
        de -= 0.5 * mj * vij.dot(AgW);
        if (stress || correct) L -= (mj / rho[j]) * vij * gW.transpose();
        if (xsph) xs -= (mj / (0.5 * (rho[i] + rho[j])) * K::W(rr, hij)) * vij;
      }
      if (correct) drho = -rho[i] * L.trace();
      if (opt_.axisymmetric) add_hoop_terms(s, i, b_r, drho, dv, de, L);
      r.drho[i] = opt_.density == DensityUpdate::summation ? 0.0 : drho;
      r.dv[i] = dv;
      r.de[i] = de;
      r.dx[i] = s.v[i] + opt_.xsph_epsilon * xs;
      if (stress) {
        s.L[i].setZero();
        s.L[i].template topLeftCorner<Dim, Dim>() = L;
        if (opt_.axisymmetric) s.L[i](2, 2) = hoop_rate(s, i, L);
      }
    }
  }

 private:
  // v_r / r, or its limit dv_r/dr on the axis.
  static double hoop_rate(const ParticleState<Dim>& s, std::size_t i, const Mat<Dim>& L) {
    const double r = s.x[i][0];
    return r > 1e-3 * s.h[i] ? s.v[i][0] / r : L(0, 0);
  }

  void add_hoop_terms(const ParticleState<Dim>& s, std::size_t i, double b_r, double& drho, Vec<Dim>& dv, double& de,
                      const Mat<Dim>& L) const {
    if constexpr (Dim == 2) {
      const double r = std::max(s.x[i][0], 1e-3 * s.h[i]);
      const double vr_over_r = hoop_rate(s, i, L);
      const double rho = s.rho[i];
      drho -= rho * vr_over_r;
      const double sig_tt = -s.p[i] + (s.has_stress() ? s.S[i](2, 2) : 0.0);
      const double f = sig_tt * b_r / (rho * r);  // see the header: weighted pairs + hoop force
      dv[0] -= f;
      de += f * s.v[i][0];
    }
  }

  // C_i = B_i^-T over the real particles, then mirrored to the ghosts (see the header).
  void correction_matrices(const ParticleState<Dim>& s) {
    const std::size_t n = s.size();
    const NeighbourList& list = nb_.list();
    const Domain<Dim>& dom = nb_.domain();
    C_.resize(n);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      Mat<Dim> B = Mat<Dim>::Zero();
      for (const Index j : list.row(i)) {
        const Vec<Dim> dx = dom.separation(s.x[i], nb_.position(s, j));
        const double hij = 0.5 * (f_.h[i] + f_.h[j]);
        B -= (f_.mu[j] / f_.rho[j]) * dx * K::gradW(dx, dx.norm(), hij).transpose();
      }
      C_[i] = std::abs(B.determinant()) > 1e-2 ? Mat<Dim>(B.inverse().transpose()) : Mat<Dim>::Identity();
    }
    nb_.extend(C_, Ce_, reflect_tensor<Mat<Dim>>);
  }

  void sum_density(ParticleState<Dim>& s) const {
    const std::size_t n = s.size();
    const NeighbourList& list = nb_.list();
    const Domain<Dim>& dom = nb_.domain();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      double rho = f_.mu[i] * K::W(0.0, f_.h[i]);
      for (const Index j : list.row(i)) {
        const double rr = dom.separation(s.x[i], nb_.position(s, j)).norm();
        rho += f_.mu[j] * K::W(rr, 0.5 * (f_.h[i] + f_.h[j]));
      }
      s.rho[i] = rho;
    }
  }

  const NeighbourSearch<Dim>& nb_;
  ClassicSphOptions opt_;
  // per-evaluation fields over real particles and ghosts (see NeighbourSearch::extend)
  NeighbourFields<Dim> f_;
  std::vector<Mat<Dim>> sig_, R_, sige_, Re_, C_, Ce_;
};

}  // namespace msph
