#pragma once
// Strong-form MSPH collocation of 2D linear elastostatics in plane strain on a rectangle
// (msph/rectangle_lattice.hpp):
//   div sigma + b = 0,   sigma = lambda tr(eps) I + 2 mu eps,   eps = (grad u + grad u^T) / 2
// (plane strain: eps_zz = 0, so the in-plane law has the 3D Lame constants lambda, mu; the
// out-of-plane sigma_zz = lambda tr(eps) does not enter the in-plane equilibrium), with
//   u = g            at particles on a Dirichlet side (corners included)
//   sigma . n = t    at the other boundary particles (traction; corner normal diagonal).
// Unknowns: u_x at all particles, then u_y (blocked, 2 n). With sigma_ac = lambda delta_ac
// d_k u_k + mu (d_a u_c + d_c u_a), component c of div sigma = d_a sigma_ac is
//   sum_k [lambda d_c d_k + mu delta_ck d_a d_a + mu d_k d_c] u_k,
// written with the derivative operators of msph/sparse_collocation.hpp as "outer, inner":
// d_p d_q -> second_derivative(p, q), which for Order 2 is the symmetric MSPH-2 entry and for
// Order 1 the two-pass product G_p G_q, i.e. then the rows are exactly div(C : grad u) with the
// order-1 gradient applied twice (first to u, then to the collocated stress). Traction rows:
//   t_c = sigma_ca n_a = sum_k [lambda n_c G_k + mu delta_ck n_a G_a + mu n_k G_c] u_k.
// Equilibrium in this form (Navier's equations with constant moduli): e.g. M.H. Sadd,
// Elasticity: Theory, Applications, and Numerics (Elsevier, 2nd ed. 2009).
#include <array>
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

struct ElastostaticProblem {
  double lambda = 0.0, mu = 0.0;                // Lame constants (Pa)
  std::function<Vec<2>(const Vec<2>&)> u;       // exact displacement: Dirichlet data
  std::function<Mat<2>(const Vec<2>&)> grad_u;  // (grad u)_ca = d u_c / d x_a
  std::function<Vec<2>(const Vec<2>&)> body;    // b = -div sigma(u)
  unsigned dirichlet_sides = side_left | side_bottom;

  static double lame_lambda(double E, double nu) {
    return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  }
  static double lame_mu(double E, double nu) { return E / (2.0 * (1.0 + nu)); }

  Mat<2> stress(const Vec<2>& x) const {
    const Mat<2> g = grad_u(x);
    const Mat<2> eps = 0.5 * (g + g.transpose());
    return lambda * eps.trace() * Mat<2>::Identity() + 2.0 * mu * eps;
  }
};

// Body force b = -div sigma from the second derivatives H[c](a, b) = d2 u_c / dx_a dx_b.
inline Vec<2> elastostatic_body_force(double lambda, double mu, const std::array<Mat<2>, 2>& H) {
  Vec<2> b;
  for (int c = 0; c < 2; ++c) {
    double div = 0.0;
    for (int k = 0; k < 2; ++k) div += (lambda + mu) * H[k](c, k) + mu * H[c](k, k);
    b[c] = -div;
  }
  return b;
}

// E = 1, nu = 0.3; u_x = sin(2x + y + 0.3) / 10, u_y = cos(x - 1.5 y + 0.1) / 10.
inline ElastostaticProblem elastostatic_manufactured() {
  ElastostaticProblem p;
  p.lambda = ElastostaticProblem::lame_lambda(1.0, 0.3);
  p.mu = ElastostaticProblem::lame_mu(1.0, 0.3);
  const Vec<2> k1(2.0, 1.0), k2(1.0, -1.5);
  constexpr double c1 = 0.3, c2 = 0.1, a = 0.1;
  p.u = [=](const Vec<2>& x) {
    return Vec<2>(a * std::sin(k1.dot(x) + c1), a * std::cos(k2.dot(x) + c2));
  };
  p.grad_u = [=](const Vec<2>& x) {
    Mat<2> g;
    g.row(0) = a * std::cos(k1.dot(x) + c1) * k1.transpose();
    g.row(1) = -a * std::sin(k2.dot(x) + c2) * k2.transpose();
    return g;
  };
  const double lambda = p.lambda, mu = p.mu;
  p.body = [=](const Vec<2>& x) {
    const std::array<Mat<2>, 2> H = {Mat<2>(-a * std::sin(k1.dot(x) + c1) * k1 * k1.transpose()),
                                     Mat<2>(-a * std::cos(k2.dot(x) + c2) * k2 * k2.transpose())};
    return elastostatic_body_force(lambda, mu, H);
  };
  return p;
}

// E = 1, nu = 0.3; a quadratic displacement (constant body force, linear traction): reproduced
// exactly by Order 2.
inline ElastostaticProblem elastostatic_quadratic() {
  ElastostaticProblem p;
  p.lambda = ElastostaticProblem::lame_lambda(1.0, 0.3);
  p.mu = ElastostaticProblem::lame_mu(1.0, 0.3);
  // u_c = a_c + g_c . x + x^T A_c x / 2
  const Vec<2> a(0.1, -0.2);
  const Mat<2> g = (Mat<2>() << 0.3, -0.1, 0.2, 0.4).finished();
  const std::array<Mat<2>, 2> A = {(Mat<2>() << 0.5, -0.2, -0.2, 0.3).finished(),
                                   (Mat<2>() << -0.4, 0.6, 0.6, 0.1).finished()};
  p.u = [=](const Vec<2>& x) {
    Vec<2> u;
    for (int c = 0; c < 2; ++c) u[c] = a[c] + g.row(c).dot(x) + 0.5 * x.dot(A[c] * x);
    return u;
  };
  p.grad_u = [=](const Vec<2>& x) {
    Mat<2> G;
    for (int c = 0; c < 2; ++c) G.row(c) = g.row(c) + (A[c] * x).transpose();
    return G;
  };
  const double lambda = p.lambda, mu = p.mu;
  p.body = [=](const Vec<2>&) { return elastostatic_body_force(lambda, mu, A); };
  return p;
}

// Exact nodal values, blocked (u_x of all particles, then u_y).
inline Eigen::VectorXd elastostatic_exact(const RectangleLattice& lat,
                                          const ElastostaticProblem& prob) {
  const Eigen::Index n = static_cast<Eigen::Index>(lat.size());
  Eigen::VectorXd u(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec<2> v = prob.u(lat.x[static_cast<std::size_t>(i)]);
    u[i] = v[0];
    u[n + i] = v[1];
  }
  return u;
}

// [A00 A01; A10 A11] from four n x n row-major blocks.
inline SparseRowMatrix block_matrix_2x2(const std::array<std::array<SparseRowMatrix, 2>, 2>& B) {
  const int n = static_cast<int>(B[0][0].rows());
  SparseRowMatrix out(2 * n, 2 * n);
  Eigen::VectorXi per_row(2 * n);
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < n; ++i)
      per_row[r * n + i] = static_cast<int>(B[r][0].row(i).nonZeros() + B[r][1].row(i).nonZeros());
  out.reserve(per_row);
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 2; ++c)
        for (SparseRowMatrix::InnerIterator it(B[r][c], i); it; ++it)
          out.insert(r * n + i, c * n + static_cast<int>(it.col())) = it.value();
  out.makeCompressed();
  return out;
}

template <class Shape, int Order>
CollocationSolution solve_elastostatic(const RectangleLattice& lat, const ElastostaticProblem& prob,
                                       SparseSolverKind solver = SparseSolverKind::umfpack,
                                       double rcond_min = default_rcond_min) {
  const auto t0 = std::chrono::steady_clock::now();
  const SparseOperators<Order, 2> ops = lattice_operators<Shape, Order>(lat, rcond_min);

  const Eigen::Index n = static_cast<Eigen::Index>(lat.size());
  const double lambda = prob.lambda, mu = prob.mu;
  Eigen::VectorXd interior = Eigen::VectorXd::Zero(n), dirichlet = Eigen::VectorXd::Zero(n);
  std::array<Eigen::VectorXd, 2> normal = {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd traction_rows = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd rhs(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vec<2>& x = lat.x[k];
    Vec<2> r;
    if (!lat.on_boundary(k)) {
      interior[i] = 1.0;
      r = -prob.body(x);  // div sigma = -b
    } else if (lat.sides[k] & prob.dirichlet_sides) {
      dirichlet[i] = 1.0;
      r = prob.u(x);
    } else {
      const Vec<2> nrm = lat.normal(k);
      traction_rows[i] = 1.0;
      normal[0][i] = nrm[0];
      normal[1][i] = nrm[1];
      r = prob.stress(x) * nrm;
    }
    rhs[i] = r[0];
    rhs[n + i] = r[1];
  }

  // Interior rows: second derivatives restricted to interior rows (for Order 1 the restriction
  // goes on the outer factor of the product, so boundary rows are never multiplied out).
  auto dd = [&](int outer, int inner, double scale) {
    const Eigen::VectorXd s = scale * interior;
    if constexpr (Order == 2) {
      return row_scaled(ops.second(outer, inner), s);
    } else {
      return SparseRowMatrix(row_scaled(ops.gradient(outer), s) * ops.gradient(inner));
    }
  };
  SparseRowMatrix I(n, n);
  I.setIdentity();
  std::array<std::array<SparseRowMatrix, 2>, 2> B;
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 2; ++k) {
      // lambda d_c d_k + mu d_k d_c + mu delta_ck (d_x d_x + d_y d_y)
      SparseRowMatrix blk = dd(c, k, lambda) + dd(k, c, mu);
      if (c == k) blk = blk + dd(0, 0, mu) + dd(1, 1, mu) + row_scaled(I, dirichlet);
      // traction: lambda n_c G_k + mu n_k G_c + mu delta_ck (n_x G_x + n_y G_y)
      blk = blk + row_scaled(ops.gradient(k), lambda * normal[c]) +
            row_scaled(ops.gradient(c), mu * normal[k]);
      if (c == k)
        blk = blk + row_scaled(ops.gradient(0), mu * normal[0]) +
              row_scaled(ops.gradient(1), mu * normal[1]);
      B[c][k] = blk;
    }
  }
  const SparseColMatrix Ac(block_matrix_2x2(B));

  return solve_collocation(Ac, rhs, ops, t0, solver);
}

}  // namespace msph
