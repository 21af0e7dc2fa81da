#pragma once
// The MSPH derivative operator at one particle: the Taylor-series system K D = B, assembled pair
// by pair and solved with a fallback chain.
//
// Source: G.M. Zhang, R.C. Batra, Comput. Mech. 34 (2004) 137-146; R.C. Batra, G.M. Zhang,
// J. Comput. Phys. 201 (2004) 172-190 (the method; notation here). Multiplying the Taylor series
// f_j = P(d_j) . D (msph/taylor_basis.hpp) by the test functions psi(d_j, h_ij) and summing with
// the volumes V_j over the neighbours of i and i itself (d_i = 0, which brings W(0) and W''(0)):
//   K D = B,   K_mn = sum_j V_j psi_m(d_j) P_n(d_j),   B_mc = sum_j V_j f_jc psi_m(d_j),
// one column c per field, so one factorisation serves all F fields. D is exact (K D_exact = B
// identically) when every field is a polynomial of degree <= Order, whatever the particle
// positions, volumes and smoothing lengths, as long as K is regular.
//
// Scaling: the system is assembled in dimensionless form with the reference length l (set by
// reset(l), or the h of the first add() after reset()):
//   K~_mn = sum_j (V_j / l^Dim) psi~_m P~_n,  B~_mc = sum_j (V_j / l^Dim) f_jc psi~_m,
//   psi~_m = l^(Dim+|m|) psi_m,  P~_n = P_n(d / l),   K~ D~ = B~,   D_n = D~_n / l^|n|,
// |n| the derivative order of entry n. K~ = S K T^-1 with diagonal S, T, so the solution is the
// same, and the condition number of K~ measures the particle geometry, not the units.
//
// Solution, with fallback when a level's matrix is ill-conditioned (reciprocal 1-norm condition
// number 1 / (|K~|_1 |K~^-1|_1) below rcond_min, computed exactly from the inverse by
// Gauss-Jordan elimination with partial pivoting, or a zero pivot):
//   order2          K~ D~ = B~                                    (Order = 2 only)
//   order1          the leading (1 + Dim) block of K~ and B~ (psi and P of order 1 are the first
//                   1 + Dim entries of those of order 2)
//   normalised_sph  grad f_i = L^-1 sum_j V_j (f_j - f_i) grad_i W_ij
//                   (Randles & Libersky 1996, Comput. Methods Appl. Mech. Eng. 139:375), with
//                   L_ab = sum_j V_j d_jb grad_i,a W = -K_ab (a, b the gradient rows/columns)
//                   and sum_j V_j (f_j - f_i) grad_i,a W = -(B_a - f_i K_a0), so
//                   grad f_i = K_blk^-1 (B_a - f_i K_a0),   value f_i
//   sph             grad f_i = -(B_a - f_i K_a0)   (grad_i W = -dW/dx_j),   value f_i
// A level's matrix of size 1 (normalised_sph in 1D) has condition 1; there |K~_11| (about 1 for
// a full support, 0 without neighbours) is compared with rcond_min instead.
// The rows of D not provided by the level used are zero.
//
// add() and solve() use fixed-size Eigen objects only: no heap allocation.
// Round-off: B holds sum V f psi, so a field with a large constant part c loses about
// log10(|c| / (|grad f| l)) digits in the gradient; such a caller may pass f_j - c and add c
// to row 0 of D afterwards (exact: the column of the constant monomial is sum V psi).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "core/types.hpp"
#include "kernels/kernel.hpp"
#include "msph/fallback_counts.hpp"
#include "msph/small_inverse.hpp"
#include "msph/taylor_basis.hpp"

namespace msph {

// Default threshold on the reciprocal 1-norm condition number of the scaled matrix K~, the same for
// every level. Measured (msph_convergence, "Condition estimate and accuracy"; msph/README.md):
// regular and 30 %-jittered blocks with h >= 1.2 dx give rcond >= 3e-2 (order 1) and mostly
// >= 1e-5 (order 2; >= 1e-3 in the interior, down to 7e-6 at 3D jittered corners), degenerate
// sets 0 or ~eps^2 for a relative flatness eps. Below about 1e-5 a level stops being reliably
// more accurate than the next lower one (order 2 against order 1 at jittered boundary
// particles; order 1 against plain SPH on nearly flat layers), hence 1e-5. (Those figures were
// measured with Eigen's Higham estimate, which is never below the exact value used since
// session 2; the tests of the fallback chain pass unchanged with the exact value.)
inline constexpr double default_rcond_min = 1e-5;

template <class Shape, int Order, int Dim, int F>
class TaylorSystem {
 public:
  using Basis = TaylorBasis<Order, Dim>;
  using Kernel = kernels::Kernel<Shape, Dim>;
  static constexpr int N = Basis::size;
  static constexpr int N1 = Basis::first_order_size;
  using Fields = Eigen::Matrix<double, 1, F>;  // the F field values at one particle
  // D: value (row 0), gradient (rows 1..Dim), second derivatives (rows 1+Dim.., order 2)
  using Result = Eigen::Matrix<double, N, F>;
  using Matrix = Eigen::Matrix<double, N, N>;
  using Level = CorrectionLevel;
  static constexpr Level top_level = Order == 2 ? Level::order2 : Level::order1;

  // Empty; the reference length is taken from the next add().
  TaylorSystem() = default;
  // Empty, with the reference length l > 0 (m): reset(l) without clearing twice (one system
  // per particle in the MSPH pair loop, where the second clearing cost 3 % of an MSPH-2 run).
  explicit TaylorSystem(double length_scale) { set_length_scale(length_scale); }

  // Clears K and B; the reference length is taken from the next add().
  void reset() {
    K_.setZero();
    B_.setZero();
    l_ = 0.0;
  }
  // Clears K and B and sets the reference length l > 0 (m), e.g. h_i.
  void reset(double length_scale) {
    reset();
    set_length_scale(length_scale);
  }

  // One neighbour's scaled terms: V~ psi~ and P~ (see the header). terms() followed by
  // accumulate() is add(); callers that assemble a whole row may compute the terms of every
  // neighbour first and sum them afterwards (MsphScheme::particle_rates), which keeps the sums
  // from reading test functions the processor has not finished storing.
  struct Terms {
    typename Basis::Vector psi;  // V~ psi~
    typename Basis::Vector P;    // P~
  };

  // Adds neighbour j (or i itself with d = 0): d = x_j - x_i (m), V its volume (m^Dim), h the
  // pair smoothing length h_ij (m), f its field values.
  void add(const Vec<Dim>& d, double V, double h, const Fields& f) {
    if (!(l_ > 0.0)) set_length_scale(h);
    Terms t;
    terms(d, V, h, t);
    accumulate(t, f);
  }
  // The terms of neighbour j (arguments as for add); the reference length must be set.
  void terms(const Vec<Dim>& d, double V, double h, Terms& t) const {
    terms(d, Basis::template radial<Kernel>(d, h), V, t);
  }
  // The same from the kernel values at |d| for h_ij (TaylorBasis::radial).
  void terms(const Vec<Dim>& d, const typename Basis::Radial& k, double V, Terms& t) const {
    Basis::monomials(d * inv_l_, t.P);
    // V~ psi~, the factor applied as each entry is written: scaling the stored vector afterwards
    // made its whole-vector loads wait on the single-entry stores (perf annotate: a sixth of the
    // MSPH-2 pair loop's samples at that load)
    Basis::test_functions(d, k, l_, t.psi, V * inv_volume_);
  }
  // K~ += V~ psi~ P~^T, B~ += V~ psi~ f^T.
  void accumulate(const Terms& t, const Fields& f) {
    // written out: Eigen's outer-product update was an out-of-line call (measured with perf:
    // 8 % of an MSPH-2 run); column by column, as K_ is stored. Column 0 adds psi itself: P~_0 = 1
    // (monomials), and the product by it is exact, so the same bits without the multiplications
    for (int m = 0; m < N; ++m) K_(m, 0) += t.psi[m];
    for (int c = 1; c < N; ++c)
      for (int m = 0; m < N; ++m) K_(m, c) += t.psi[m] * t.P[c];
    for (int c = 0; c < F; ++c)
      for (int m = 0; m < N; ++m) B_(m, c) += t.psi[m] * f[c];
  }

  // The gradient rows of a level's solution operator, unscaled (Dim x N): the gradient the level
  // returns for fields passed as f_j - f_i is, j over the neighbours,
  //   grad f_i = sum_j w_ij (f_j - f_i),   w_ij = G psi(x_j - x_i, h_ij) V_j
  // with the unscaled test functions psi (taylor_basis.hpp with l = 1; weight()). From the
  // scaled inverse, G_m = G~_m l^(|m| - 1) for column m, where G~ is
  //   order2          rows 1..Dim of K~^-1
  //   order1          rows 1..Dim of K~1^-1 on the first N1 columns, 0 beyond
  //   normalised_sph  K~g^-1 on the gradient columns 1..Dim, 0 elsewhere
  //   sph             -I on the gradient columns, 0 elsewhere
  // The self term drops out of sum_j w_ij (f_j - f_i). Used where the weights of a particle's
  // operator on its neighbours are needed after the solve (the conservative MSPH momentum
  // equation, msph/msph_scheme.hpp).
  using GradientOperator = Eigen::Matrix<double, Dim, N>;

  // psi(d, h) unscaled, for weight() and the callers that reuse it.
  static void test_functions(const Vec<Dim>& d, double h, typename Basis::Vector& psi) {
    Basis::template test_functions<Kernel>(d, h, 1.0, psi);
  }
  // w_ij = G psi V.
  static Vec<Dim> weight(const GradientOperator& G, const typename Basis::Vector& psi, double V) {
    return weight(G, Basis::Vector::Ones(), psi, V);
  }
  // w = V G (sg o psi): with the signs sg of a mirror (conservative_stress_force.hpp), the weight
  // of G at the mirror image of psi's pair. Written out: Eigen's product of the two small
  // matrices was an out-of-line call in the conservative force pass (perf: 3 % of an MSPH-2 run).
  static Vec<Dim> weight(const GradientOperator& G, const typename Basis::Vector& sg,
                         const typename Basis::Vector& psi, double V) {
    Vec<Dim> w = Vec<Dim>::Zero();
    for (int m = 0; m < N; ++m) {
      const double pm = sg[m] * psi[m];
      for (int a = 0; a < Dim; ++a) w[a] += G(a, m) * pm;
    }
    return V * w;
  }
  // sum_j w_ij = G sum_j V_j psi_j (G any Dim x N map: with sigma_i G it gives sigma_i sum_j w_ij)
  // over the neighbours whose Terms::psi (V~ psi~ = V l^|m| psi_m)
  // summed to psi_sum (the particle's own term left out): one product per particle instead of
  // one weight per pair.
  Vec<Dim> weight_sum(const GradientOperator& G, typename Basis::Vector psi_sum) const {
    psi_sum.template segment<Dim>(1) *= inv_l_;
    if constexpr (Order == 2) psi_sum.template tail<N - N1>() *= inv_l_ * inv_l_;
    return G * psi_sum;
  }

  // The inverse of the order-2 matrix K~ and its reciprocal condition number, as solve_at
  // computes them (Order = 2; MSPH-1 solves one particle at a time: bench/README.md, "Session 24").
  struct TopInverse {
    Matrix inv;
    double rcond = 0.0;
  };
  // The top-level inverses of L systems, the L eliminations side by side
  // (gauss_jordan_inverse_lanes: the same bits as one at a time, in less time).
  template <int L>
  static void top_inverses(const TaylorSystem* const (&sys)[L], TopInverse (&top)[L]) {
    static_assert(Order == 2, "the top-level inverses are taken beforehand at order 2 only");
    const Matrix* m[L];
    Matrix* inv[L];
    for (int l = 0; l < L; ++l) {
      m[l] = &sys[l]->K_;
      inv[l] = &top[l].inv;
    }
    double rc[L];
    gauss_jordan_inverse_lanes<N, L>(m, inv, rc);
    for (int l = 0; l < L; ++l) top[l].rcond = rc[l];
  }

  // Solves K D = B at the highest level whose matrix passes the condition test; f_i are the
  // particle's own values (used by the two SPH levels). Returns the level used; never fails
  // (the sph level always succeeds) and gives finite D for finite input. With G, also that
  // level's gradient operator (see GradientOperator).
  // With top (order 2), K~'s inverse computed beforehand (top_inverses).
  Level solve(const Fields& f_i, Result& D, double rcond_min = default_rcond_min,
              GradientOperator* G = nullptr, const TopInverse* top = nullptr) const {
    if constexpr (Order == 2) {
      if (solve_level(Level::order2, f_i, D, rcond_min, G, top)) return Level::order2;
    }
    if (solve_at(Level::order1, f_i, D, rcond_min, G)) return Level::order1;
    if (solve_at(Level::normalised_sph, f_i, D, rcond_min, G)) return Level::normalised_sph;
    solve_at(Level::sph, f_i, D, rcond_min, G);
    return Level::sph;
  }

  // Solves at one level; false (D and G unspecified) when that level's matrix fails the
  // condition test or the level is above Order.
  bool solve_at(Level level, const Fields& f_i, Result& D, double rcond_min = default_rcond_min,
                GradientOperator* G = nullptr) const {
    return solve_level(level, f_i, D, rcond_min, G, nullptr);
  }

  // Strength of a gradient operator G of this system (as solve_at returns it): the largest
  // absolute row sum of its scaled form G~ (G~_m = G_m l^(1 - |m|), the inverse of unscale_operator),
  // a dimensionless number. It bounds the weights: l sum_j |w_ij,a| <= sum_m |G~_am| c_m with
  // c_m = sum_j V~_j |psi~_m(d_j)|, constants of order one for any support that is not empty, so a
  // strength far above another level's means weights far above that level's. The weights set the
  // stiffness of the discrete momentum equation, and so the stable explicit time step (which the
  // Courant condition takes as h / c, i.e. weights of order 1 / h): see MsphScheme's
  // order2_strength_ratio_max. On a lattice symmetric about i the order-2 and order-1 gradient
  // rows are the same (odd and even moments decouple), so the two strengths are equal there.
  double strength(const GradientOperator& G) const {
    double s = 0.0;
    for (int a = 0; a < Dim; ++a) {
      double row = std::abs(G(a, 0)) * l_;
      for (int m = 1; m < N1; ++m) row += std::abs(G(a, m));
      if constexpr (Order == 2)
        for (int m = N1; m < N; ++m) row += std::abs(G(a, m)) * inv_l_;
      s = std::max(s, row);
    }
    return s;
  }

  // With G and D the order-2 operator and solution (fields passed as f_j - f_i): true, and G and D
  // replaced by order 1's, when order 1 passes its condition test (rcond_min, as for solve) and
  // strength(G) exceeds ratio_max times order 1's strength; false (G, D untouched) otherwise.
  // Most particles are decided without the order-1 solve: the gradient rows G~1_a of the order-1
  // inverse satisfy sum_m G~1_am K~_m,1+a = 1, so strength(G1) >= 1 / max_m |K~_m,1+a| for each a
  // (m < N1), and an order-2 strength within ratio_max times that lower bound cannot be refused.
  bool order2_too_strong(double ratio_max, GradientOperator& G, Result& D,
                         double rcond_min = default_rcond_min) const {
    double lower = 0.0;  // lower bound of strength(G1)
    for (int a = 0; a < Dim; ++a) {
      double kmax = 0.0;
      for (int m = 0; m < N1; ++m) kmax = std::max(kmax, std::abs(K_(m, 1 + a)));
      lower = std::max(lower, kmax > 0.0 ? 1.0 / kmax : std::numeric_limits<double>::infinity());
    }
    const double s2 = strength(G);
    if (s2 <= ratio_max * lower) return false;
    GradientOperator G1;
    Result D1;
    if (!solve_at(Level::order1, Fields::Zero(), D1, rcond_min, &G1)) return false;
    if (!(s2 > ratio_max * strength(G1))) return false;
    G = G1;
    D = D1;
    return true;
  }

  // Reciprocal 1-norm condition number of the scaled matrix of a level (the quantity compared with
  // rcond_min; 0 when the elimination meets a zero pivot, 1 for the sph level).
  double rcond(Level level) const {
    switch (level) {
      case Level::order2:
        if constexpr (Order == 2) return rcond_of<N>(K_);
        return 0.0;
      case Level::order1: return rcond_of<N1>(K_.template topLeftCorner<N1, N1>());
      case Level::normalised_sph: return rcond_of<Dim>(K_.template block<Dim, Dim>(1, 1));
      case Level::sph: return 1.0;
    }
    return 0.0;
  }

  // The dimensionless matrix K~ and right-hand side B~, and the reference length l.
  const Matrix& scaled_matrix() const { return K_; }
  const Result& scaled_rhs() const { return B_; }
  double length_scale() const { return l_; }

  // Entries of D for field c.
  static double value(const Result& D, int c) { return D(0, c); }
  static Vec<Dim> gradient(const Result& D, int c) { return D.template block<Dim, 1>(1, c); }
  // f_,ab (order 2; zero otherwise, and zero where the solution fell back below order 2).
  static Mat<Dim> hessian(const Result& D, int c) {
    Mat<Dim> H = Mat<Dim>::Zero();
    if constexpr (Order == 2) {
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b) H(a, b) = D(Basis::index(a, b), c);
    }
    return H;
  }
  static double laplacian(const Result& D, int c) {
    double s = 0.0;
    if constexpr (Order == 2) {
      for (int a = 0; a < Dim; ++a) s += D(Basis::index(a, a), c);
    }
    return s;
  }

 private:
  void set_length_scale(double l) {
    l_ = l;
    inv_l_ = 1.0 / l;
    inv_volume_ = 1.0;
    for (int a = 0; a < Dim; ++a) inv_volume_ *= inv_l_;
  }

  // solve_at, with the order-2 inverse taken from top where given (solve).
  bool solve_level(Level level, const Fields& f_i, Result& D, double rcond_min, GradientOperator* G,
                   const TopInverse* top) const {
    switch (level) {
      case Level::order2:
        if constexpr (Order == 2) {
          Result Ds;
          Matrix own;
          const Matrix& inv = top ? top->inv : own;
          const double rc = top ? top->rcond : gauss_jordan_inverse<N>(K_, own);
          if (!solve_with(inv, rc, B_, Ds, rcond_min)) return false;
          unscale(Ds, D);
          if (G) {
            *G = inv.template middleRows<Dim>(1);
            unscale_operator(*G);
          }
          return true;
        } else {
          return false;
        }
      case Level::order1: {
        Eigen::Matrix<double, N1, F> Ds;
        Eigen::Matrix<double, N1, N1> inv;
        const double rc = gauss_jordan_inverse<N1>(K_.template topLeftCorner<N1, N1>(), inv);
        if (!solve_with(inv, rc, B_.template topRows<N1>(), Ds, rcond_min)) return false;
        D.setZero();
        D.template topRows<N1>() = Ds;
        unscale(D, D);
        if (G) {
          G->setZero();
          G->template leftCols<N1>() = inv.template middleRows<Dim>(1);
          unscale_operator(*G);
        }
        return true;
      }
      case Level::normalised_sph: {
        if (!(l_ > 0.0)) return false;
        const Eigen::Matrix<double, Dim, F> rhs = sph_sum(f_i);  // -(sum V (f_j - f_i) grad_i W) l
        Eigen::Matrix<double, Dim, F> g;
        Eigen::Matrix<double, Dim, Dim> inv;
        if (!solve_with(inv, gauss_jordan_inverse<Dim>(K_.template block<Dim, Dim>(1, 1), inv), rhs, g, rcond_min))
          return false;
        D.setZero();
        D.row(0) = f_i;
        D.template middleRows<Dim>(1) = g * inv_l_;
        if (G) {
          G->setZero();
          G->template middleCols<Dim>(1) = inv;  // gradient columns: l^0
        }
        return true;
      }
      case Level::sph: {
        D.setZero();
        D.row(0) = f_i;
        if (l_ > 0.0) D.template middleRows<Dim>(1) = -sph_sum(f_i) * inv_l_;
        if (G) {
          G->setZero();
          G->template middleCols<Dim>(1) = -Eigen::Matrix<double, Dim, Dim>::Identity();
        }
        return true;
      }
    }
    return false;
  }

  // B~_a - f_i K~_a0 = l sum_j V_j (f_j - f_i) dW/dx_j,a = -l sum_j V_j (f_j - f_i) grad_i,a W.
  Eigen::Matrix<double, Dim, F> sph_sum(const Fields& f_i) const {
    return B_.template middleRows<Dim>(1) - K_.template block<Dim, 1>(1, 0) * f_i;
  }

  // G_m = G~_m l^(|m| - 1) (see GradientOperator).
  void unscale_operator(GradientOperator& G) const {
    G.col(0) *= inv_l_;
    if constexpr (Order == 2) G.template rightCols<N - N1>() *= l_;
  }

  // D_n = D~_n / l^|n|.
  template <class In, class Out>
  void unscale(const In& Ds, Out& D) const {
    const double inv_l2 = inv_l_ * inv_l_;
    D.row(0) = Ds.row(0);
    D.template middleRows<Dim>(1) = Ds.template middleRows<Dim>(1) * inv_l_;
    if constexpr (Order == 2) {
      D.template bottomRows<N - N1>() = Ds.template bottomRows<N - N1>() * inv_l2;
    }
  }

  template <int M, class A>
  static double rcond_of(const A& a) {
    Eigen::Matrix<double, M, M> inv;
    return gauss_jordan_inverse<M>(a, inv);
  }

  // x = a^-1 b from the inverse of a and its reciprocal condition number rc, if a passes the
  // condition test and x is finite.
  template <class Inv, class Bm, class X>
  static bool solve_with(const Inv& inv, double rc, const Bm& b, X& x, double rcond_min) {
    if (!(rc >= rcond_min)) return false;  // also rejects NaN
    x.noalias() = inv * b;
    return x.allFinite();
  }

  Matrix K_ = Matrix::Zero();
  Result B_ = Result::Zero();
  double l_ = 0.0;
  double inv_l_ = 0.0;
  double inv_volume_ = 0.0;
};

}  // namespace msph
