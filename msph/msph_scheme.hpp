#pragma once
// MSPH rates for solids: the same state, neighbour lists, ghosts, materials and integrator as
// the classic scheme, with the derivatives taken by the Taylor-series corrected operator
// (msph/taylor_system.hpp; Zhang & Batra 2004, Comput. Mech. 34:137; Batra & Zhang 2004,
// J. Comput. Phys. 201:172). At particle i one system K D = B is assembled over its neighbours
// and itself, with volumes V_j = mu_j / rho_j, and solved once for all fields
//   f = (v_a, sigma_ab (a <= b)),   passed as f_j - f_i (exact for the constant part),
// giving grad v and div sigma, from which (strong form, not the symmetric pairwise form):
//   continuity  drho_i/dt = -rho_i tr(grad v)_i                              [- rho v_r / r]
//   momentum    dv_i/dt   = (div sigma)_i / rho_i + viscous force           [+ hoop terms]
//   energy      de_i/dt   = sigma_i : D_i / rho_i + viscous heating
//   velocity gradient L_i = (grad v)_i (its hoop entry v_r / r in the axisymmetric mode)
// The artificial viscosity is the classic pairwise Monaghan term (classic_sph/monaghan_viscosity.hpp):
//   dv_i/dt -= sum_j mu_j Pi_ij grad_i W_ij,   de_i/dt += 1/2 sum_j mu_j Pi_ij v_ij . grad_i W_ij.
// Axisymmetric hoop terms as in the classic scheme: (div sigma)_r += (sigma_rr - sigma_tt)/r,
// (div sigma)_z += sigma_rz / r, D_tt = v_r / r. Momentum is not conserved exactly (the
// corrected operator is not antisymmetric), which is the price of first/second-order consistency.
// Ill-conditioned systems fall back order 2 -> order 1 -> normalised SPH -> SPH gradient; the
// levels used are counted per evaluation and written to series.csv. Free-surface particles
// (see free_surface_tractions) start the chain at order 1.
//
// Conservative form (scheme.msph_form = "conservative"; written for msph, the construction of
// Bonet & Lok 1999, Comput. Methods Appl. Mech. Engrg. 180:97, applied to the MSPH operator).
// The strong form has no discrete work balance: where the stress jumps by tens of GPa (a shock,
// the contact of two bodies) the corrected divergence and sigma : D do not book the same work,
// and the glass impact gains 62 % of its energy in 0.5 us. The MSPH gradient at particle i is
// linear in its neighbours' values, grad f_i = sum_j w_ij (f_j - f_i) (taylor_system.hpp,
// GradientOperator), so the stress power of the whole body,
//   P = sum_i V_i sigma_i : L_i = sum_i V_i sum_j (v_j - v_i) . sigma_i w_ij,
// (V_i the particle's volume, the ring volume 2 pi r_i A_i in the axisymmetric mode, with the
// hoop term V_i sigma_tt,i v_r,i / r_i) fixes the forces that do exactly that work,
// m_i dv_i/dt = -dP/dv_i:
//   dv_i/dt = sum_j [ sigma_i w_ij / rho_i - (V_j / m_i) sigma_j w_ji ]     [- sigma_tt e_r / (rho r)]
// j over the neighbours of i, w_ji the weight of j's own operator on i (a ghost's operator is
// its source's seen through the mirror). The pair forces are opposite (m_i times the bracket is
// antisymmetric in i, j), so linear momentum (z momentum in the axisymmetric mode) and the total
// energy are conserved exactly by the semi-discrete equations, as in the classic scheme; the
// price is consistency of the force: it is the adjoint of a first- or second-order gradient, not
// itself a consistent divergence at irregular particles, and at a free surface it carries the
// traction-free condition weakly (no surface projection of the stress). The surface order rule
// stays: MSPH-2's free-surface particles use order 1 (measured on the quick glass scene: with
// order 2 there the back surface of the plate first spalls at 3.0 us instead of 0.49 us; classic
// SPH 0.47 us, the paper about 0.4 us). The velocity gradient, continuity and energy equations
// are those of the strong form; the Taylor systems carry the velocity only (F = Dim).
// The viscosity's pair terms take the classic scheme's ring weight (r_i + |r_j|) / (2 r_i) in
// the axisymmetric mode, so that they conserve as well. Cost: a second pass over the pairs.
#include <algorithm>
#include <cmath>
#include <vector>

#include "classic_sph/classic_sph_options.hpp"
#include "core/neighbour_fields.hpp"
#include "core/neighbour_search.hpp"
#include "core/package.hpp"
#include "kernels/kernel.hpp"
#include "msph/conservative_stress_force.hpp"
#include "msph/fallback_counts.hpp"
#include "msph/taylor_system.hpp"

namespace msph {

template <int Dim, class Shape, int Order>
class MsphScheme final : public Package<Dim> {
 public:
  using K = kernels::Kernel<Shape, Dim>;
  static constexpr int S = Dim * (Dim + 1) / 2;  // symmetric stress components
  static constexpr int F = Dim + S;
  using System = TaylorSystem<Shape, Order, Dim, F>;
  using Fields = typename System::Fields;

  MsphScheme(const NeighbourSearch<Dim>& neighbours, const ClassicSphOptions& opt) : nb_(neighbours), opt_(opt) {}
  std::string name() const override { return "msph" + std::to_string(Order); }

  void evaluate(ParticleState<Dim>& s, double /*t*/, Rates<Dim>& r) override {
    const std::size_t n = s.size();
    const bool stress = s.has_stress();
    // per-evaluation fields over particles and ghosts
    sig_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      Mat<Dim> sig = -s.p[i] * Mat<Dim>::Identity();
      if (stress) sig += s.S[i].template topLeftCorner<Dim, Dim>();
      sig_[i] = sig;
    }
    f_.extend_masses(nb_, s, opt_.axisymmetric);
    f_.extend_state(nb_, s);
    const bool conservative = opt_.msph_form == MsphForm::conservative;
    if (traction_free_ && !conservative) free_surface_tractions(s);
    if (conservative) {
      // the Taylor systems only need the velocity (the stress enters through the operators)
      T_.resize(n);
      particle_rates<Dim>(s, r, [this](std::size_t j) { return Eigen::Matrix<double, 1, Dim>(f_.v[j].transpose()); });
      add_conservative_stress_force<System>(nb_, f_, T_, opt_.axisymmetric, s, r, Vr_);
    } else {
      // the fields of every particle and ghost packed once (each is read by all its neighbours)
      nb_.extend(sig_, sige_, reflect_tensor<Mat<Dim>>);
      fe_.resize(sige_.size());
#pragma omp parallel for schedule(static)
      for (std::size_t j = 0; j < fe_.size(); ++j) fe_[j] = pack(f_.v[j], sige_[j]);
      particle_rates<F>(s, r, [this](std::size_t j) -> const Fields& { return fe_[j]; });
    }
  }

  long correction_fallbacks(std::size_t& example) const override {
    example = fell_example_;
    return static_cast<long>(fell_);
  }

  void series_header(std::vector<std::string>& h) const override {
    for (int k = 0; k < correction_level_count; ++k)
      h.push_back("msph_" + std::string(correction_level_name(static_cast<CorrectionLevel>(k))));
    h.push_back("msph_surface");
    if constexpr (Order == 2) h.push_back("msph_order2_too_strong");  // counted under msph_order1 too
  }
  void series_values(std::vector<double>& v) const override {
    for (int k = 0; k < correction_level_count; ++k) v.push_back(double(last_counts_.n[k]));
    v.push_back(double(surface_));
    if constexpr (Order == 2) v.push_back(double(strong_));
  }

 private:
  // Index of sigma_ab among the S symmetric components (a <= b, row-major upper triangle).
  static constexpr int sym_index(int a, int b) {
    if (a > b) return sym_index(b, a);
    return a * Dim - a * (a - 1) / 2 + (b - a);
  }
  // Traction-free free surfaces (the strong form). A particle whose kernel sum sum_j V_j W_ij (itself included) is
  // below 0.9 lies at a free surface (an interior particle of a lattice has 1 to within a few
  // per cent; a plane surface particle about 1/2); its outward normal is n = -g / |g|,
  // g = sum_j V_j grad_i W_ij. The stress that enters the corrected divergence is replaced there
  // by its projection with no traction on the surface, sigma' = sigma - t n^T - n t^T +
  // (n . t) n n^T, t = sigma n (so sigma' n = 0): the strong form then sees the boundary
  // condition sigma . n = 0, without which collocation of div sigma at a free surface is
  // unstable. Mirror ghosts count as neighbours, so symmetry planes are not surfaces.
  void free_surface_tractions(const ParticleState<Dim>& s) {
    const std::size_t n = s.size();
    const NeighbourList& list = nb_.list();
    const Domain<Dim>& dom = nb_.domain();
    surface_ = 0;
    surface_flag_.assign(n, 0);
    std::size_t count = 0;
    const Vec<Dim>* const X = nb_.positions(s);
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : count)
    for (std::size_t i = 0; i < n; ++i) {
      double w = f_.V[i] * K::W(0.0, f_.h[i]);
      Vec<Dim> g = Vec<Dim>::Zero();
      for (const Index j : list.row(i)) {
        const Vec<Dim> dx = dom.separation(X[i], X[j]);
        const double rr = dx.norm();
        const double hij = 0.5 * (f_.h[i] + f_.h[j]);
        const double V = f_.V[j];
        w += V * K::W(rr, hij);
        g += V * K::gradW(dx, rr, hij);
      }
      if (w < surface_kernel_sum && g.norm() > 0.0) {
        const Vec<Dim> nrm = -g.normalized();
        const Vec<Dim> t = sig_[i] * nrm;
        sig_[i] += -t * nrm.transpose() - nrm * t.transpose() + nrm.dot(t) * nrm * nrm.transpose();
        surface_flag_[i] = 1;
        ++count;
      }
    }
    surface_ = count;
  }

  // The Taylor systems of every particle, solved for the NF fields fe(j) of particle or ghost j
  // (F: velocity and stress packed, the strong form; Dim: velocity only, the conservative form,
  // which keeps each particle's stress operator sigma_i G_i in T_), and the rates that follow from them;
  // the artificial viscosity on the same pass over the pairs.
  template <int NF, class FieldsOf>
  void particle_rates(ParticleState<Dim>& s, Rates<Dim>& r, FieldsOf fe) {
    using Sys = TaylorSystem<Shape, Order, Dim, NF>;
    using PackedFields = typename Sys::Fields;
    const std::size_t n = s.size();
    const NeighbourList& list = nb_.list();
    const Domain<Dim>& dom = nb_.domain();
    const bool stress = s.has_stress();
    const std::vector<double>& mu_e = f_.mu;  // over particles and ghosts
    const std::vector<double>& h_e = f_.h;
    const std::vector<double>& rho_e = f_.rho;
    const std::vector<double>& cs_e = f_.cs;
    const std::vector<Vec<Dim>>& v_e = f_.v;
    const std::vector<double>& V_e = f_.V;
    const Vec<Dim>* const X = nb_.positions(s);
    constexpr bool conservative = NF == Dim;
    const bool ring_weight = conservative && opt_.axisymmetric;  // see the header
    FallbackCounts counts;
    std::size_t fell = 0, fell_example = n;  // fell below the level asked for (guarded runs)
    std::size_t surface = 0;                 // the conservative form's surface count
    std::size_t strong = 0;                  // order 2 refused by the strength test
#pragma omp parallel
    {
      FallbackCounts local;
      std::size_t local_fell = 0, local_example = n, local_surface = 0, local_strong = 0;
      // Whether particle i is a free-surface particle (order 2 only: its chain starts at order 1).
      const auto surface_particle = [&](std::size_t i, const Sys& sys) {
        if constexpr (Order == 2) {
          if (conservative) {
            // free_surface_tractions' test, read off the assembled system: K~_00 = sum_j V_j W_ij
            // and K~_a0 = -l sum_j V_j grad_i,a W_ij (taylor_system.hpp)
            const typename Sys::Matrix& Km = sys.scaled_matrix();
            const bool at = Km(0, 0) < surface_kernel_sum && Km.col(0).template segment<Dim>(1).squaredNorm() > 0.0;
            local_surface += at;
            return at;
          }
          return !surface_flag_.empty() && surface_flag_[i] != 0;
        } else {
          (void)i;
          (void)sys;
          return false;
        }
      };
      // One particle's Taylor system, its own term, the viscosity's pair sums and its surface flag.
      struct Assembled {
        explicit Assembled(double h) : sys(h) {}
        Sys sys;
        typename Sys::Terms self;
        Vec<Dim> dv_visc = Vec<Dim>::Zero();
        double de_visc = 0.0;
        bool surface = false;
      };
      // Particle i's Taylor system over its neighbours and itself, and the viscosity's pair sums.
      // Inlined by force: GCC kept it out of line in every instantiation (since f4878af split the loop body), and
      // the call cost 1-3 % more instructions per MSPH run (callgrind, bench/README.md, "Session 25").
      const auto assemble = [&](std::size_t i, Assembled& p) __attribute__((always_inline)) {
        Sys& sys = p.sys;
        typename Sys::Terms& self = p.self;
        Vec<Dim>& dv_visc = p.dv_visc;
        double& de_visc = p.de_visc;
        const PackedFields fi = fe(i);
        sys.terms(Vec<Dim>::Zero(), V_e[i], h_e[i], self);  // i itself (d = 0)
        sys.accumulate(self, PackedFields::Zero());
        // The neighbours' terms are computed a chunk at a time and summed after the chunk (in the
        // order of the row, the same sums as one add() per neighbour): summed at once, each sum
        // read test functions still in the store buffer, which the processor cannot forward to
        // the wider loads of the sums (perf annotate: a sixth of this loop's samples).
        constexpr int chunk = 32;
        typename Sys::Terms terms[chunk];
        PackedFields dfe[chunk];
        int pending = 0;
        const auto sum_pending = [&] {
          for (int k = 0; k < pending; ++k) sys.accumulate(terms[k], dfe[k]);
          pending = 0;
        };
        for (const Index j : list.row(i)) {
          const Vec<Dim> dx = dom.separation(X[i], X[j]);  // x_i - x_j
          const double hij = 0.5 * (h_e[i] + h_e[j]);
          const auto kr = Sys::Basis::template radial<K>(dx, hij);  // |dx| = |x_j - x_i|
          sys.terms(-dx, kr, V_e[j], terms[pending]);
          dfe[pending] = fe(j) - fi;
          if (++pending == chunk) sum_pending();
          const Vec<Dim> vij = v_e[i] - v_e[j];
          const double vx = vij.dot(dx);
          if (vx < 0.0) {
            const double r2 = dx.squaredNorm();
            const double pij = opt_.viscosity.pi(vx, r2, hij, 0.5 * (cs_e[i] + cs_e[j]), 0.5 * (rho_e[i] + rho_e[j]));
            const Vec<Dim> gW = K::gradient(dx, kr.r, kr.dW);  // K::gradW from the values taken
            const double mw = ring_weight ? mu_e[j] * ring_pair_weight(X[i][0], std::abs(X[j][0])) : mu_e[j];
            dv_visc -= mw * pij * gW;
            de_visc += 0.5 * mw * pij * vij.dot(gW);
          }
        }
        sum_pending();
        p.surface = surface_particle(i, sys);
      };
      // The solve at particle i (with top, its top-level inverse taken beforehand) and its rates.
      const auto finish = [&](std::size_t i, const Assembled& p, const typename Sys::TopInverse* top) {
        const Sys& sys = p.sys;
        const bool at_surface = p.surface;
        typename Sys::GradientOperator G_local;  // the strong form's operator, for the strength test
        typename Sys::GradientOperator* const Gi = conservative ? &T_[i] : (Order == 2 ? &G_local : nullptr);
        typename Sys::Result D;
        if (at_surface) {
          // free-surface particles: order 1 (the one-sided order-2 system is accurate only
          // near its condition limit there and destabilises the strong form); lower levels as usual
          if (sys.solve_at(CorrectionLevel::order1, PackedFields::Zero(), D, default_rcond_min, Gi)) {
            local.add(CorrectionLevel::order1);
          } else {
            local.add(sys.solve(PackedFields::Zero(), D, default_rcond_min, Gi));
            ++local_fell;
            local_example = std::min(local_example, i);
          }
        } else {
          CorrectionLevel got = sys.solve(PackedFields::Zero(), D, default_rcond_min, Gi, top);
          if (got == CorrectionLevel::order2 && sys.order2_too_strong(order2_strength_ratio_max, *Gi, D, default_rcond_min)) {
            got = CorrectionLevel::order1;
            ++local_strong;
          }
          local.add(got);
          if (got != (Order == 2 ? CorrectionLevel::order2 : CorrectionLevel::order1)) {
            ++local_fell;
            local_example = std::min(local_example, i);
          }
        }
        // grad v: L_ab = d v_a / d x_b = D(1 + b, a); div sigma from the stress columns
        Mat<Dim> L;
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) L(a, b) = D(1 + b, a);
        Vec<Dim> div = Vec<Dim>::Zero();
        if constexpr (conservative) {
          // the conservative form keeps T_i = sigma_i G_i for the second pass
          // (conservative_stress_force.hpp) and adds sigma_i sum_j w_ij = T_i sum_j V_j psi_ij here;
          // the neighbours' sum_j V~ psi~ is the constant column of K~ (P~_0 = 1) less i's own term
          *Gi = sig_[i] * *Gi;
          div = sys.weight_sum(*Gi, sys.scaled_matrix().col(0) - p.self.psi);
          reverse_pair_direction<Dim>(*Gi);  // as the second pass reads it
        }
        if constexpr (NF == F)
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) div[a] += D(1 + b, Dim + sym_index(a, b));
        const double rho = s.rho[i];
        Mat3 L3 = Mat3::Zero();
        L3.template topLeftCorner<Dim, Dim>() = L;
        double drho = -rho * L.trace();
        if (opt_.axisymmetric) {
          if constexpr (Dim == 2) {
            const double rr = std::max(s.x[i][0], 1e-3 * s.h[i]);
            const double vr_r = s.x[i][0] > 1e-3 * s.h[i] ? s.v[i][0] / s.x[i][0] : L(0, 0);
            L3(2, 2) = vr_r;
            drho -= rho * vr_r;
            const double Stt = stress ? s.S[i](2, 2) : 0.0;
            if (conservative) {
              div[0] -= (-s.p[i] + Stt) / rr;  // hoop force; the pair pass adds the rest
            } else {
              div[0] += (sig_[i](0, 0) - (-s.p[i] + Stt)) / rr;
              div[1] += sig_[i](0, 1) / rr;
            }
          }
        }
        Mat3 sigma3 = -s.p[i] * Mat3::Identity();
        if (stress) sigma3 += s.S[i];
        const Mat3 D3 = 0.5 * (L3 + L3.transpose());
        r.drho[i] = drho;
        r.dv[i] = div / rho + p.dv_visc;
        r.de[i] = (sigma3.cwiseProduct(D3)).sum() / rho + p.de_visc;
        r.dx[i] = s.v[i];
        if (stress) s.L[i] = L3;
      };
      // Order 2: two particles at a time, their top-level eliminations side by side
      // (TaylorSystem::top_inverses; the same bits as one at a time). Free-surface particles
      // start their chain at order 1 and are solved alone. Order 1 (3 x 3 systems in 2D): one at
      // a time; the pairs were not faster there (bench/README.md, "Session 24").
      if constexpr (Order == 1) {
#pragma omp for schedule(dynamic, 256)
        for (std::size_t i = 0; i < n; ++i) {
          Assembled p(h_e[i]);
          assemble(i, p);
          finish(i, p, nullptr);
        }
      } else {
#pragma omp for schedule(dynamic, 128)
        for (std::size_t q = 0; q < (n + 1) / 2; ++q) {
          const std::size_t i0 = 2 * q, i1 = 2 * q + 1;
          Assembled p0(h_e[i0]);
          assemble(i0, p0);
          if (i1 < n) {
            Assembled p1(h_e[i1]);
            assemble(i1, p1);
            if (!p0.surface && !p1.surface) {
              const Sys* const pair[2] = {&p0.sys, &p1.sys};
              typename Sys::TopInverse top[2];
              Sys::template top_inverses<2>(pair, top);
              finish(i0, p0, &top[0]);
              finish(i1, p1, &top[1]);
            } else {
              finish(i0, p0, nullptr);
              finish(i1, p1, nullptr);
            }
          } else {
            finish(i0, p0, nullptr);
          }
        }
      }
#pragma omp critical
      {
        counts.merge(local);
        fell += local_fell;
        fell_example = std::min(fell_example, local_example);
        surface += local_surface;
        strong += local_strong;
      }
    }
    last_counts_ = counts;
    fell_ = fell;
    fell_example_ = fell_example;
    if (conservative) surface_ = surface;
    strong_ = strong;
  }

  static Fields pack(const Vec<Dim>& v, const Mat<Dim>& sig) {
    Fields f;
    for (int a = 0; a < Dim; ++a) f[a] = v[a];
    for (int a = 0; a < Dim; ++a)
      for (int b = a; b < Dim; ++b) f[Dim + sym_index(a, b)] = sig(a, b);
    return f;
  }

  const NeighbourSearch<Dim>& nb_;
  ClassicSphOptions opt_;
  NeighbourFields<Dim> f_;
  std::vector<Mat<Dim>> sig_, sige_;
  std::vector<Fields> fe_;  // pack(v, sigma) over particles and ghosts
  // conservative form: each particle's stress operator T_i = sigma_i G_i (G_i its gradient
  // operator, TaylorSystem::GradientOperator) with the pair reversed, as the second pass uses it
  std::vector<typename System::GradientOperator> T_;
  std::vector<double> Vr_;  // the second pass's volumes (add_conservative_stress_force)
  FallbackCounts last_counts_;
  std::size_t fell_ = 0, fell_example_ = 0;
  bool traction_free_ = true;
  std::size_t surface_ = 0;
  static constexpr double surface_kernel_sum = 0.9;  // below it a particle is at a free surface
  // The order-2 strength test (stability of the explicit time step). An order-2 system can pass
  // the condition test (rcond >= 1e-5) with a gradient operator whose weights are tens of times
  // those of order 1: measured at distribution 1 of the glass impact (MSPH-2, conservative form),
  // steel particles at the penetrating tip, next to the axis, reached h sum_j |w_ij| = 139 at
  // rcond 3e-5, where no order-1 operator exceeded 3.2 over 0.50-0.57 us (a regular lattice:
  // 2.0 at both orders, h = 1.3 dx, cubic spline). Such weights stiffen the discrete momentum
  // equation far beyond what the Courant step h / c allows (its natural
  // frequencies scale with c sum_j |w_ij|), and that run went non-finite within three steps at
  // 0.569 us (verification/glass_impact/README.md, "MSPH at distribution 1"). So order 2 is
  // refused, and order 1 used, where its operator is more than order2_strength_ratio_max times as
  // strong as order 1's (TaylorSystem::strength, a cheap bound of the weights' sum). The ratio is
  // 1 on any lattice symmetric about the particle; at distribution 1 (0.50-0.53 us) about 45 of
  // 98,500 order-2 particles exceed 2, and every particle whose exact weight sums differ by more
  // than 2x is among them. D and G are replaced by order 1's when refused.
  static constexpr double order2_strength_ratio_max = 2.0;
  std::size_t strong_ = 0;
  std::vector<std::uint8_t> surface_flag_;
};

}  // namespace msph
