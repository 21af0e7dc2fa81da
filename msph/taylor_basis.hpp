#pragma once
// Monomials and test functions of the MSPH Taylor-series correction, order k = 1 or 2.
//
// Expansion of f about particle i, d = x_j - x_i (G.M. Zhang, R.C. Batra, Comput. Mech. 34
// (2004) 137-146; R.C. Batra, G.M. Zhang, J. Comput. Phys. 201 (2004) 172-190; equation numbers
// not cited, the papers' text was not at hand):
//   f_j = f_i + f_,a d_a + 1/2 f_,ab d_a d_b + O(d^3)
//       = P(d) . D,
//   k = 1:  P = (1, d_a),                                 D = (f, f_,a)
//   k = 2:  P = (1, d_a, d_a^2 / 2, d_a d_b (a < b)),     D = (f, f_,a, f_,aa, f_,ab (a < b))
// so D holds the true second derivatives (the 1/2 of the symmetric pair a < b cancels against
// the two equal terms f_,ab d_a d_b + f_,ba d_b d_a).
// Test functions (the same papers: the kernel and its derivatives), with respect to x_j:
//   psi = (W, dW/dx_j,a, d2W/dx_j,a dx_j,b (a <= b)),
//   dW/dx_j,a           = W'(r) e_a,                          e = d / r
//   d2W/dx_j,a dx_j,b   = (W'' - W'/r) e_a e_b + (W'/r) delta_ab
//                       [= (W''/r^2 - W'/r^3) d_a d_b + (W'/r) delta_ab]
//   r = 0:              dW/dx_j = 0,  d2W/dx_j,a dx_j,b = W''(0) delta_ab.
// The r = 0 value is the limit r -> 0 when W'(0) = 0 and W'' is continuous at 0 (then
// W'/r -> W''(0) and W'' - W'/r -> 0); all kernels of kernels/kernel_table.hpp are of that kind
// (tests/test_taylor_correction.cpp checks W'(q)/q -> W''(0) for each). For a kernel with a cusp
// at the origin (W'(0) != 0) the Hessian has no limit, and Kernel::d2Wdr2(0, h) is then just the
// finite value taken by the test function at d = 0: the reproduction property (an algebraic
// identity, K D_exact = B for a polynomial f) still holds, only that test function is
// discontinuous at d = 0.
// Ordering of the second-derivative entries: (a, b), a <= b, lexicographic:
//   2D: (0,0) (0,1) (1,1);   3D: (0,0) (0,1) (0,2) (1,1) (1,2) (2,2).
//
// Scaling with a reference length l (the system's length scale, see taylor_system.hpp):
//   P~(d)      = P(d / l)                               (dimensionless)
//   psi~_m(d)  = l^(Dim + |m|) psi_m(d, h)              |m| = 0, 1, 2 the derivative order
// so with V~ = V / l^Dim every entry of K~ = sum V~ psi~ P~^T is dimensionless and O(1) for
// h ~ l, and D~_n = l^|n| D_n.
#include <cmath>

#include <Eigen/Core>

#include "core/types.hpp"

namespace msph {

template <int Order, int Dim>
struct TaylorBasis {
  static_assert(Order == 1 || Order == 2, "the Taylor correction is of order 1 or 2");
  static_assert(Dim >= 1 && Dim <= 3, "the Taylor correction is defined in 1, 2 and 3 dimensions");

  // Number of order-1 entries (value and gradient): the leading block of any order.
  static constexpr int first_order_size = 1 + Dim;
  // Number of second-derivative entries, Dim (Dim + 1) / 2.
  static constexpr int second_order_size = Order == 2 ? Dim * (Dim + 1) / 2 : 0;
  // 2, 3, 4 (order 1) and 3, 6, 10 (order 2) in 1D, 2D, 3D.
  static constexpr int size = first_order_size + second_order_size;

  using Vector = Eigen::Matrix<double, size, 1>;

  // Row/column of the second derivative (a, b) (symmetric in a, b).
  static constexpr int index(int a, int b) {
    if (a > b) return index(b, a);
    // entries before row a: sum_{c < a} (Dim - c) = a Dim - a (a - 1) / 2
    return first_order_size + a * Dim - a * (a - 1) / 2 + (b - a);
  }

  // Derivative order |n| of entry n: 0, 1 or 2.
  static constexpr int derivative_order(int n) {
    return n == 0 ? 0 : (n < first_order_size ? 1 : 2);
  }

  // P~ = P(xi), xi = d / l.
  static void monomials(const Vec<Dim>& xi, Vector& P) {
    P[0] = 1.0;
    for (int a = 0; a < Dim; ++a) P[1 + a] = xi[a];
    if constexpr (Order == 2) {
      for (int a = 0; a < Dim; ++a) {
        P[index(a, a)] = 0.5 * xi[a] * xi[a];
        for (int b = a + 1; b < Dim; ++b) P[index(a, b)] = xi[a] * xi[b];
      }
    }
  }

  // The kernel at r = |d|: W, W' and (order 2) W'', the values every test function is built from.
  struct Radial {
    double r = 0.0, W = 0.0, dW = 0.0, d2W = 0.0;
  };
  template <class K>
  static Radial radial(const Vec<Dim>& d, double h) {
    Radial k;
    k.r = d.norm();
    if constexpr (Order == 2) {
      K::radial(k.r, h, k.W, k.dW, k.d2W);
    } else {
      k.W = K::W(k.r, h);
      k.dW = K::dWdr(k.r, h);
    }
    return k;
  }

  // psi~(d) for the kernel K (kernels::Kernel<Shape, Dim>) with smoothing length h, scaled with
  // the reference length l: psi~_m = l^(Dim + |m|) psi_m, times the factor c (each entry written
  // once: see TaylorSystem::terms).
  template <class K>
  static void test_functions(const Vec<Dim>& d, double h, double l, Vector& psi, double c = 1.0) {
    test_functions(d, radial<K>(d, h), l, psi, c);
  }
  // The same from the kernel values k at |d| (a caller that needs them too computes them once).
  static void test_functions(const Vec<Dim>& d, const Radial& k, double l, Vector& psi, double c = 1.0) {
    const double r = k.r;
    const double s0 = c * kernels::ipow<Dim>(l);  // c l^Dim
    const double s1 = s0 * l;         // c l^(Dim+1)
    psi[0] = s0 * k.W;
    if (r > 0.0) {
      const double inv_r = 1.0 / r;
      const double w1 = k.dW;
      for (int a = 0; a < Dim; ++a) psi[1 + a] = s1 * w1 * d[a] * inv_r;
      if constexpr (Order == 2) {
        const double s2 = s1 * l;  // c l^(Dim+2)
        const double w1_r = w1 * inv_r;                       // W'/r
        const double radial = k.d2W - w1_r;                   // W'' - W'/r
        const Vec<Dim> e = d * inv_r;
        for (int a = 0; a < Dim; ++a) {
          psi[index(a, a)] = s2 * (radial * e[a] * e[a] + w1_r);
          for (int b = a + 1; b < Dim; ++b) psi[index(a, b)] = s2 * radial * e[a] * e[b];
        }
      }
    } else {
      for (int a = 0; a < Dim; ++a) psi[1 + a] = 0.0;
      if constexpr (Order == 2) {
        const double diag = s1 * l * k.d2W;  // c l^(Dim+2) W''(0)
        for (int a = 0; a < Dim; ++a) {
          psi[index(a, a)] = diag;
          for (int b = a + 1; b < Dim; ++b) psi[index(a, b)] = 0.0;
        }
      }
    }
  }
};

}  // namespace msph
