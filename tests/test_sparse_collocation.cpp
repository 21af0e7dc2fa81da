// Tests of the sparse MSPH collocation (msph/collocation_weights.hpp,
// msph/sparse_collocation.hpp, msph/poisson_collocation.hpp, msph/elastostatic_collocation.hpp,
// msph/sparse_solver.hpp):
//   weights   the explicit weights reproduce TaylorSystem's D at every level of the fallback
//             chain (and its compact GradientOperator their gradient rows on the neighbours),
//             and the global sparse operators reproduce it particle by particle;
//   exactness polynomial manufactured solutions that the operators differentiate exactly
//             (quadratic for MSPH-2, linear for MSPH-1) are recovered to round-off by the
//             collocated Poisson and elastostatic problems (regular and jittered lattices);
//   orders    observed convergence orders on n = 20, 40, 80 lattices (see the bounds below);
//   solvers   UMFPACK and SPQR give the same solution.
#define BOOST_TEST_MODULE sparse_collocation
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/cell_list.hpp"
#include "core/domain.hpp"
#include "core/neighbour_list.hpp"
#include "core/types.hpp"
#include "kernels/wendland_c4.hpp"
#include "msph/collocation_solution.hpp"
#include "msph/collocation_weights.hpp"
#include "msph/elastostatic_collocation.hpp"
#include "msph/poisson_collocation.hpp"
#include "msph/rectangle_lattice.hpp"
#include "msph/sparse_collocation.hpp"
#include "msph/sparse_solver.hpp"
#include "msph/taylor_system.hpp"

using namespace msph;
using Shape = kernels::WendlandC4;

namespace {

constexpr double eta = 1.5;  // h / dx, as in apps/msph_collocation.cpp

NeighbourList neighbours_of(const RectangleLattice& lat) {
  CellList<2> cells;
  cells.build(lat.x, lat.h, Shape::support, Domain<2>{});
  NeighbourList nl;
  cells.neighbours(nl);
  return nl;
}

double field(const Vec<2>& x) { return std::sin(3.0 * x[0] + 0.2) * std::exp(0.7 * x[1]) + 2.0; }

// Weights applied to f against TaylorSystem::solve_at, every particle and level.
template <int Order>
void check_weights(const RectangleLattice& lat) {
  using W = CollocationWeights<Shape, Order, 2>;
  using Sys = TaylorSystem<Shape, Order, 2, 1>;
  const NeighbourList nl = neighbours_of(lat);
  std::vector<CorrectionLevel> levels = {CorrectionLevel::order1, CorrectionLevel::normalised_sph,
                                         CorrectionLevel::sph};
  if (Order == 2) levels.insert(levels.begin(), CorrectionLevel::order2);
  double worst = 0.0, worst_operator = 0.0;
  for (std::size_t i = 0; i < lat.size(); ++i) {
    W w;
    Sys sys;
    w.reset(lat.V[i], lat.h[i]);
    sys.reset(lat.h[i]);
    typename Sys::Fields fi;
    fi[0] = field(lat.x[i]);
    sys.add(Vec<2>::Zero(), lat.V[i], lat.h[i], fi);
    Eigen::VectorXd f(static_cast<Eigen::Index>(1 + nl.row(i).size()));
    f[0] = fi[0];
    Eigen::Index k = 1;
    for (const Index j : nl.row(i)) {
      const Vec<2> d = lat.x[j] - lat.x[i];
      const double hij = 0.5 * (lat.h[i] + lat.h[j]);
      w.add(d, lat.V[j], hij);
      typename Sys::Fields fj;
      fj[0] = field(lat.x[j]);
      sys.add(d, lat.V[j], hij, fj);
      f[k++] = fj[0];
    }
    for (const CorrectionLevel lev : levels) {
      typename Sys::Result D;
      typename Sys::GradientOperator G;
      BOOST_REQUIRE(sys.solve_at(lev, fi, D, 0.0, &G));
      typename W::Weights wt;
      w.weights_at(lev, wt);
      const Eigen::VectorXd Dw = wt * f;
      for (int n = 0; n < W::N; ++n) {
        const double scale = std::pow(lat.h[i], TaylorBasis<Order, 2>::derivative_order(n));
        worst = std::max(worst, std::abs(Dw[n] - D(n, 0)) * scale);
      }
      // the compact gradient operator gives the same neighbour weights (the self weight differs
      // by design: it applies to f_j - f_i)
      k = 1;
      for (const Index j : nl.row(i)) {
        typename Sys::Basis::Vector psi;
        Sys::test_functions(lat.x[j] - lat.x[i], 0.5 * (lat.h[i] + lat.h[j]), psi);
        const Vec<2> wg = Sys::weight(G, psi, lat.V[j]);
        worst_operator = std::max(worst_operator, (wg - wt.template block<2, 1>(1, k++)).norm() * lat.h[i]);
      }
    }
    // The chain's choice.
    typename Sys::Result D;
    BOOST_TEST((w.level() == sys.solve(fi, D)));
  }
  BOOST_TEST(worst < 1e-11);
  BOOST_TEST(worst_operator < 1e-11);
}

// Sparse operators against per-particle solve().
template <int Order>
void check_operators(const RectangleLattice& lat) {
  using Sys = TaylorSystem<Shape, Order, 2, 1>;
  const NeighbourList nl = neighbours_of(lat);
  const SparseOperators<Order, 2> ops =
      build_sparse_operators<Shape, Order, 2>(lat.x, lat.V, lat.h, nl, Domain<2>{});
  Eigen::VectorXd f(static_cast<Eigen::Index>(lat.size()));
  for (std::size_t i = 0; i < lat.size(); ++i) f[static_cast<Eigen::Index>(i)] = field(lat.x[i]);
  std::vector<Eigen::VectorXd> Df;
  for (const auto& M : ops.D) Df.push_back(M * f);
  BOOST_TEST(ops.levels.total() == lat.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < lat.size(); ++i) {
    Sys sys;
    sys.reset(lat.h[i]);
    typename Sys::Fields fi;
    fi[0] = f[static_cast<Eigen::Index>(i)];
    sys.add(Vec<2>::Zero(), lat.V[i], lat.h[i], fi);
    for (const Index j : nl.row(i)) {
      typename Sys::Fields fj;
      fj[0] = f[static_cast<Eigen::Index>(j)];
      sys.add(lat.x[j] - lat.x[i], lat.V[j], 0.5 * (lat.h[i] + lat.h[j]), fj);
    }
    typename Sys::Result D;
    sys.solve(fi, D);
    for (int n = 0; n < Sys::N; ++n) {
      const double scale = std::pow(lat.h[i], TaylorBasis<Order, 2>::derivative_order(n));
      worst = std::max(
          worst, std::abs(Df[static_cast<std::size_t>(n)][static_cast<Eigen::Index>(i)] - D(n, 0)) *
                     scale);
    }
  }
  BOOST_TEST(worst < 1e-11);
}

PoissonProblem poisson_linear() {
  PoissonProblem p;
  p.u = [](const Vec<2>& x) { return 0.7 + 1.3 * x[0] - 0.6 * x[1]; };
  p.grad_u = [](const Vec<2>&) { return Vec<2>(1.3, -0.6); };
  p.source = [](const Vec<2>&) { return 0.0; };
  return p;
}

ElastostaticProblem elastostatic_linear() {
  ElastostaticProblem p = elastostatic_quadratic();
  const Mat<2> g = (Mat<2>() << 0.3, -0.1, 0.2, 0.4).finished();
  p.u = [=](const Vec<2>& x) { return Vec<2>(Vec<2>(0.1, -0.2) + g * x); };
  p.grad_u = [=](const Vec<2>&) { return g; };
  p.body = [](const Vec<2>&) { return Vec<2>::Zero(); };
  return p;
}

// Solves one problem on an n x n lattice, checks the solve (residual, no fallback below the top
// order) and returns the relative errors against the exact nodal values.
template <int Order, class Solve, class Exact>
ErrorNorms solution_error(const char* name, int n, double jitter, Solve&& solve, Exact&& exact) {
  const RectangleLattice lat = rectangle_lattice(n, n, 1.0, 1.0, eta, jitter, 7);
  const CollocationSolution s = solve(lat);
  BOOST_REQUIRE(s.solver.ok);
  BOOST_TEST(s.solver.relative_residual < 1e-10);
  BOOST_TEST(s.levels.below(Order == 2 ? CorrectionLevel::order2 : CorrectionLevel::order1) == 0u);
  const ErrorNorms e = relative_errors(s.u, exact(lat));
  BOOST_TEST_MESSAGE(name << " MSPH-" << Order << " n = " << n << " jitter " << jitter
                          << ": relative max error " << e.max);
  return e;
}

template <int Order>
ErrorNorms poisson_error(int n, double jitter, const PoissonProblem& prob,
                         SparseSolverKind kind = SparseSolverKind::umfpack) {
  return solution_error<Order>(
      "Poisson", n, jitter, [&](const RectangleLattice& lat) { return solve_poisson<Shape, Order>(lat, prob, kind); },
      [&](const RectangleLattice& lat) { return poisson_exact(lat, prob); });
}

template <int Order>
ErrorNorms elastic_error(int n, double jitter, const ElastostaticProblem& prob,
                         SparseSolverKind kind = SparseSolverKind::umfpack) {
  return solution_error<Order>(
      "elastostatics", n, jitter,
      [&](const RectangleLattice& lat) { return solve_elastostatic<Shape, Order>(lat, prob, kind); },
      [&](const RectangleLattice& lat) { return elastostatic_exact(lat, prob); });
}

// Observed orders log(e_k-1 / e_k) / log(dx_k-1 / dx_k) over the resolutions ns
// (dx = 1/(n - 1)).
template <class ErrorOf>
std::vector<double> orders(const std::vector<int>& ns, ErrorOf&& error_of) {
  std::vector<double> e, o;
  for (int n : ns) e.push_back(error_of(n).l2);
  for (std::size_t k = 1; k < ns.size(); ++k) {
    const double ratio = (ns[k] - 1.0) / (ns[k - 1] - 1.0);
    o.push_back(std::log(e[k - 1] / e[k]) / std::log(ratio));
    BOOST_TEST_MESSAGE("n = " << ns[k] << ": L2 error " << e[k] << ", order " << o.back());
  }
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(weights)

BOOST_AUTO_TEST_CASE(weights_reproduce_taylor_system_at_every_level) {
  check_weights<1>(rectangle_lattice(12, 9, 1.0, 0.7, eta, 0.2, 3));
  check_weights<2>(rectangle_lattice(12, 9, 1.0, 0.7, eta, 0.2, 3));
}

BOOST_AUTO_TEST_CASE(sparse_operators_reproduce_taylor_system) {
  check_operators<1>(rectangle_lattice(15, 11, 1.0, 0.7, eta, 0.15, 5));
  check_operators<2>(rectangle_lattice(15, 11, 1.0, 0.7, eta, 0.15, 5));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(exactness)

// MSPH-2 differentiates quadratics exactly at every particle (K D_exact = B identically), so
// the exact nodal values satisfy every collocation row and are the solution, up to round-off
// amplified by the condition of the global matrix.
BOOST_AUTO_TEST_CASE(order2_recovers_quadratic_solutions) {
  for (const double jitter : {0.0, 0.15}) {
    BOOST_TEST(poisson_error<2>(24, jitter, poisson_quadratic()).max < 1e-9);
    BOOST_TEST(elastic_error<2>(24, jitter, elastostatic_quadratic()).max < 1e-9);
  }
}

// MSPH-1 differentiates linear fields exactly, and the two-pass second derivative of a linear
// field is the MSPH-1 gradient of a constant: zero, exactly.
BOOST_AUTO_TEST_CASE(order1_recovers_linear_solutions) {
  for (const double jitter : {0.0, 0.15}) {
    BOOST_TEST(poisson_error<1>(24, jitter, poisson_linear()).max < 1e-9);
    BOOST_TEST(elastic_error<1>(24, jitter, elastostatic_linear()).max < 1e-9);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(convergence)

// Bounds from the truncation errors (msph/README.md, "Expected orders"): on a regular lattice
// the MSPH-2 second derivatives are O(h^2) at interior particles (point symmetry), O(h) only in
// the boundary layer of width ~ the support where the stencil is one-sided, and the MSPH-2
// gradient of the flux/traction rows is O(h^2). For this elliptic problem an O(h) truncation
// confined to an O(h)-wide layer next to the boundary contributes O(h^2) to the solution (its
// discrete Green's-function weight is O(h) there), so the error is O(h^2): assert > 1.5.
// MSPH-1: the flux/traction rows use the order-1 gradient, O(h) at one-sided boundary
// stencils, and the two-pass second derivatives differentiate the O(h) one-sided gradient
// error again next to the boundary, so this argument guarantees only O(h): assert > 0.8.
// (Measured on the regular lattice: about 2.0 for both problems, msph/README.md "Sparse
// collocation"; the one-sided O(h) terms stay small there. On jittered lattices MSPH-1 loses
// that, which is why the orders are asserted on regular lattices.)
BOOST_AUTO_TEST_CASE(poisson_orders) {
  const std::vector<int> ns = {20, 40, 80};
  for (const double o :
       orders(ns, [](int n) { return poisson_error<2>(n, 0.0, poisson_manufactured()); }))
    BOOST_TEST(o > 1.5);
  for (const double o :
       orders(ns, [](int n) { return poisson_error<1>(n, 0.0, poisson_manufactured()); }))
    BOOST_TEST(o > 0.8);
}

BOOST_AUTO_TEST_CASE(elastostatic_orders) {
  // MSPH-1 on smaller lattices: its two-pass matrix has about 4x the nonzeros of MSPH-2.
  for (const double o : orders({20, 40, 80}, [](int n) {
         return elastic_error<2>(n, 0.0, elastostatic_manufactured());
       }))
    BOOST_TEST(o > 1.5);
  for (const double o : orders({16, 32, 64}, [](int n) {
         return elastic_error<1>(n, 0.0, elastostatic_manufactured());
       }))
    BOOST_TEST(o > 0.8);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(solvers)

BOOST_AUTO_TEST_CASE(umfpack_and_spqr_agree) {
  const RectangleLattice lat = rectangle_lattice(20, 20, 1.0, 1.0, eta, 0.15, 11);
  const PoissonProblem p = poisson_manufactured();
  const CollocationSolution lu = solve_poisson<Shape, 2>(lat, p, SparseSolverKind::umfpack);
  const CollocationSolution qr = solve_poisson<Shape, 2>(lat, p, SparseSolverKind::spqr);
  BOOST_REQUIRE(lu.solver.ok);
  BOOST_REQUIRE(qr.solver.ok);
  BOOST_TEST((lu.u - qr.u).lpNorm<Eigen::Infinity>() < 1e-10 * lu.u.lpNorm<Eigen::Infinity>());
  const ElastostaticProblem e = elastostatic_manufactured();
  const CollocationSolution elu = solve_elastostatic<Shape, 1>(lat, e, SparseSolverKind::umfpack);
  const CollocationSolution eqr = solve_elastostatic<Shape, 1>(lat, e, SparseSolverKind::spqr);
  BOOST_REQUIRE(elu.solver.ok);
  BOOST_REQUIRE(eqr.solver.ok);
  BOOST_TEST((elu.u - eqr.u).lpNorm<Eigen::Infinity>() < 1e-10 * elu.u.lpNorm<Eigen::Infinity>());
}

BOOST_AUTO_TEST_SUITE_END()
