#pragma once
// Strong-form MSPH collocation of the Poisson problem on a rectangle (msph/rectangle_lattice.hpp)
//   -lap u = f              at interior particles
//   u = g                   at particles on a Dirichlet side (corners included)
//   grad u . n = q          at the other boundary particles (flux; corner normal diagonal)
// with the global operators of msph/sparse_collocation.hpp: one equation per particle, one
// unknown u_i per particle,
//   interior   -(D_xx + D_yy) u = f_i
//   Dirichlet  u_i = g_i                   (identity row)
//   Neumann    (n_x G_x + n_y G_y) u = q_i  (collocated gradient)
// D_aa is the Order-2 second derivative; for Order 1, which has no second derivatives, it is
// the two-pass G_a G_a (divergence of the order-1 gradient). The matrix is unsymmetric and
// indefinite in general (and its Dirichlet rows are identity rows), so it is factorised with
// UMFPACK (or SPQR); see msph/sparse_solver.hpp.
// Strong-form collocation with MLS/RKPM-type consistent derivatives as in e.g. N.R. Aluru, Int.
// J. Numer. Meth. Eng. 47 (2000) 1083-1121 (point collocation); here the MSPH operator of
// Zhang & Batra (2004) supplies the derivatives.
#include <chrono>
#include <cmath>
#include <functional>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/types.hpp"
#include "msph/collocation_solution.hpp"
#include "msph/lattice_operators.hpp"
#include "msph/sparse_solver.hpp"

namespace msph {

struct PoissonProblem {
  std::function<double(const Vec<2>&)> u;       // exact solution: Dirichlet data
  std::function<Vec<2>(const Vec<2>&)> grad_u;  // its gradient: flux data q = grad u . n
  std::function<double(const Vec<2>&)> source;  // f = -lap u
  unsigned dirichlet_sides = side_left | side_bottom;
};

// u = sin(2x + 1/2) e^y, -lap u = 3 sin(2x + 1/2) e^y: smooth, not polynomial.
inline PoissonProblem poisson_manufactured() {
  PoissonProblem p;
  p.u = [](const Vec<2>& x) { return std::sin(2.0 * x[0] + 0.5) * std::exp(x[1]); };
  p.grad_u = [](const Vec<2>& x) {
    const double e = std::exp(x[1]);
    return Vec<2>(2.0 * std::cos(2.0 * x[0] + 0.5) * e, std::sin(2.0 * x[0] + 0.5) * e);
  };
  p.source = [](const Vec<2>& x) { return 3.0 * std::sin(2.0 * x[0] + 0.5) * std::exp(x[1]); };
  return p;
}

// u = 1 + x/2 - 3y/10 + 7x^2/10 - 2xy/5 + y^2/5, -lap u = -9/5: reproduced exactly by Order 2.
inline PoissonProblem poisson_quadratic() {
  PoissonProblem p;
  p.u = [](const Vec<2>& x) {
    return 1.0 + 0.5 * x[0] - 0.3 * x[1] + 0.7 * x[0] * x[0] - 0.4 * x[0] * x[1] +
           0.2 * x[1] * x[1];
  };
  p.grad_u = [](const Vec<2>& x) {
    return Vec<2>(0.5 + 1.4 * x[0] - 0.4 * x[1], -0.3 - 0.4 * x[0] + 0.4 * x[1]);
  };
  p.source = [](const Vec<2>&) { return -(1.4 + 0.4); };
  return p;
}

// Exact nodal values of the problem's u.
inline Eigen::VectorXd poisson_exact(const RectangleLattice& lat, const PoissonProblem& prob) {
  Eigen::VectorXd u(static_cast<Eigen::Index>(lat.size()));
  for (std::size_t i = 0; i < lat.size(); ++i) u[static_cast<Eigen::Index>(i)] = prob.u(lat.x[i]);
  return u;
}

template <class Shape, int Order>
CollocationSolution solve_poisson(const RectangleLattice& lat, const PoissonProblem& prob,
                                  SparseSolverKind solver = SparseSolverKind::umfpack,
                                  double rcond_min = default_rcond_min) {
  const auto t0 = std::chrono::steady_clock::now();
  const SparseOperators<Order, 2> ops = lattice_operators<Shape, Order>(lat, rcond_min);

  const Eigen::Index n = static_cast<Eigen::Index>(lat.size());
  Eigen::VectorXd interior = Eigen::VectorXd::Zero(n), dirichlet = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd nx = Eigen::VectorXd::Zero(n), ny = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vec<2>& x = lat.x[k];
    if (!lat.on_boundary(k)) {
      interior[i] = -1.0;
      b[i] = prob.source(x);
    } else if (lat.sides[k] & prob.dirichlet_sides) {
      dirichlet[i] = 1.0;
      b[i] = prob.u(x);
    } else {
      const Vec<2> nrm = lat.normal(k);
      nx[i] = nrm[0];
      ny[i] = nrm[1];
      b[i] = prob.grad_u(x).dot(nrm);
    }
  }
  // Interior rows only: restrict the first factor of the two-pass products to those rows.
  SparseRowMatrix A;
  if constexpr (Order == 2) {
    A = row_scaled(ops.second(0, 0), interior) + row_scaled(ops.second(1, 1), interior);
  } else {
    A = SparseRowMatrix(row_scaled(ops.gradient(0), interior) * ops.gradient(0)) +
        SparseRowMatrix(row_scaled(ops.gradient(1), interior) * ops.gradient(1));
  }
  SparseRowMatrix I(n, n);
  I.setIdentity();
  A = A + row_scaled(I, dirichlet) + row_scaled(ops.gradient(0), nx) +
      row_scaled(ops.gradient(1), ny);
  const SparseColMatrix Ac(A);

  return solve_collocation(Ac, b, ops, t0, solver);
}

}  // namespace msph
