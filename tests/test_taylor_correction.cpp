// Tests of the MSPH Taylor-series correction (msph/taylor_basis.hpp, msph/taylor_system.hpp):
// test functions against finite differences, reproduction of linear and quadratic fields
// (regular, jittered, boundary-truncated sets, variable h, 1D/2D/3D, axisymmetric half-plane
// with axis ghosts), the failure of plain SPH at a boundary, the fallback chain, absence of heap
// allocation, and convergence rates for sin(kx) sin(ky) on periodic 2D lattices.
//
// Heap check: Eigen's run-time no-malloc switch reports through eigen_assert, which is routed
// to a counter here (defined before the first Eigen include), so it works in Release builds.
#include <cstddef>
namespace taylor_test {
inline std::size_t eigen_assert_failures = 0;
}
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) \
  ((x) ? static_cast<void>(0) : static_cast<void>(++::taylor_test::eigen_assert_failures))

#define BOOST_TEST_MODULE taylor_correction
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/cell_list.hpp"
#include "core/domain.hpp"
#include "core/neighbour_list.hpp"
#include "core/types.hpp"
#include "kernels/kernel.hpp"
#include "kernels/kernel_table.hpp"
#include "msph/fallback_counts.hpp"
#include "msph/taylor_basis.hpp"
#include "msph/taylor_system.hpp"

namespace mk = msph::kernels;
using msph::CorrectionLevel;
using msph::Domain;
using msph::Mat;
using msph::NeighbourList;
using msph::TaylorSystem;
using msph::Vec;

namespace {

constexpr double pi = std::numbers::pi;

template <class... S>
struct type_list {};
using all_kernels = type_list<mk::CubicSpline, mk::QuinticSpline, mk::WendlandC2, mk::WendlandC4,
                              mk::WendlandC6, mk::Gaussian, mk::SuperGaussian,
                              mk::RevisedSuperGaussian>;
using convergence_kernels =
    type_list<mk::CubicSpline, mk::WendlandC4, mk::QuinticSpline, mk::Gaussian>;

template <class... S, class Fn>
void for_each_kernel(type_list<S...>, Fn&& fn) {
  (fn.template operator()<S>(), ...);
}

// ---------------------------------------------------------------------------------------------
// Particle sets

template <int Dim>
struct Particles {
  std::vector<Vec<Dim>> x;
  std::vector<double> V, h;
  std::vector<int> boundary;  // 1 for particles of the outer lattice layer
  std::size_t size() const { return x.size(); }
  void add(const Vec<Dim>& xi, double Vi, double hi, int b = 0) {
    x.push_back(xi);
    V.push_back(Vi);
    h.push_back(hi);
    boundary.push_back(b);
  }
};

// n^Dim lattice block from `origin` with spacing dx; positions jittered by up to jitter*dx per
// coordinate, volumes dx^Dim (1 +- dV), smoothing lengths eta dx (1 + dh sin(2 pi k.x / (n dx))),
// a smooth variation over the block.
template <int Dim>
Particles<Dim> block(int n, double dx, const Vec<Dim>& origin, double jitter, double dV,
                     double eta, double dh, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles<Dim> p;
  int total = 1;
  for (int a = 0; a < Dim; ++a) total *= n;
  const Vec<Dim> wave = Vec<Dim>::LinSpaced(1.0, 0.4) * (2.0 * pi / (n * dx));
  for (int k = 0; k < total; ++k) {
    Vec<Dim> x;
    int rest = k, on_edge = 0;
    for (int a = 0; a < Dim; ++a) {
      const int ia = rest % n;
      rest /= n;
      if (ia == 0 || ia == n - 1) on_edge = 1;
      x[a] = origin[a] + ia * dx + jitter * dx * u(rng);
    }
    const double hi = eta * dx * (1.0 + dh * std::sin(wave.dot(x - origin)));
    p.add(x, std::pow(dx, Dim) * (1.0 + dV * u(rng)), hi, on_edge);
  }
  return p;
}

template <int Dim>
NeighbourList neighbours(const Particles<Dim>& p, double kappa, const Domain<Dim>& domain) {
  msph::CellList<Dim> cells;
  cells.build(p.x, p.h, kappa, domain);
  NeighbourList nl;
  cells.neighbours(nl);
  return nl;
}

// Assembles the system of particle i: itself (d = 0, h_i), then its neighbours
// (d = x_j - x_i, minimum image, h_ij = (h_i + h_j)/2), fields fn(j), length scale h_i.
template <class Sys, int Dim, class FieldOf>
void assemble(Sys& sys, const Particles<Dim>& p, const NeighbourList& nl,
              const Domain<Dim>& domain, std::size_t i, FieldOf&& fn) {
  sys.reset(p.h[i]);
  sys.add(Vec<Dim>::Zero(), p.V[i], p.h[i], fn(i));
  for (const auto j : nl.row(i))
    sys.add(domain.separation(p.x[j], p.x[i]), p.V[j], 0.5 * (p.h[i] + p.h[j]), fn(j));
}

// Assembles and solves with the fallback chain; returns the level used.
template <class Sys, int Dim, class FieldOf>
CorrectionLevel evaluate(Sys& sys, const Particles<Dim>& p, const NeighbourList& nl,
                         const Domain<Dim>& domain, std::size_t i, FieldOf&& fn,
                         typename Sys::Result& D) {
  assemble(sys, p, nl, domain, i, fn);
  return sys.solve(fn(i), D);
}

// ---------------------------------------------------------------------------------------------
// Polynomial fields f = c + g.xi + 1/2 xi^T A xi, xi = (x - x0) / L.

template <int Dim>
struct Poly {
  double c = 0.0;
  Vec<Dim> g = Vec<Dim>::Zero();
  Mat<Dim> A = Mat<Dim>::Zero();
  Vec<Dim> x0 = Vec<Dim>::Zero();
  double L = 1.0;
  double value(const Vec<Dim>& x) const {
    const Vec<Dim> xi = (x - x0) / L;
    return c + g.dot(xi) + 0.5 * xi.dot(A * xi);
  }
  Vec<Dim> grad(const Vec<Dim>& x) const { return (g + A * ((x - x0) / L)) / L; }
  Mat<Dim> hess() const { return A / (L * L); }
};

template <int Dim>
Poly<Dim> random_poly(int degree, const Vec<Dim>& x0, double L, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Poly<Dim> f;
  f.c = 2.0 + u(rng);
  for (int a = 0; a < Dim; ++a) f.g[a] = 1.0 + 0.5 * u(rng);
  if (degree == 2) {
    for (int a = 0; a < Dim; ++a)
      for (int b = a; b < Dim; ++b) f.A(a, b) = f.A(b, a) = (a == b ? 2.0 : 0.0) + u(rng);
  }
  f.x0 = x0;
  f.L = L;
  return f;
}

// Worst relative errors of D over a particle set: value / max|f|, |grad| / max|grad f|,
// |H|_F / |A|_F L^-2, over the fields.
struct Errors {
  double value = 0.0, grad = 0.0, hess = 0.0;
  void max_with(const Errors& o) {
    value = std::max(value, o.value);
    grad = std::max(grad, o.grad);
    hess = std::max(hess, o.hess);
  }
};

// Reproduction on one particle set: every particle must be solved at the system's top level.
// Returns the worst relative errors; `bad_level` counts particles that fell back.
template <class Shape, int Order, int Dim, int F>
Errors reproduction(const Particles<Dim>& p, const std::vector<Poly<Dim>>& fields,
                    const std::vector<std::size_t>& targets, const Domain<Dim>& domain,
                    std::size_t& bad_level) {
  using Sys = TaylorSystem<Shape, Order, Dim, F>;
  const NeighbourList nl = neighbours(p, Shape::support, domain);
  auto fn = [&](std::size_t j) {
    typename Sys::Fields f;
    for (int c = 0; c < F; ++c) f[c] = fields[c].value(p.x[j]);
    return f;
  };
  double smax[F], gmax[F];
  for (int c = 0; c < F; ++c) {
    smax[c] = gmax[c] = 0.0;
    for (std::size_t i : targets) {
      smax[c] = std::max(smax[c], std::abs(fields[c].value(p.x[i])));
      gmax[c] = std::max(gmax[c], fields[c].grad(p.x[i]).norm());
    }
  }
  Sys sys;
  typename Sys::Result D;
  Errors e;
  for (std::size_t i : targets) {
    if (evaluate(sys, p, nl, domain, i, fn, D) != Sys::top_level) ++bad_level;
    for (int c = 0; c < F; ++c) {
      const Poly<Dim>& f = fields[c];
      e.value = std::max(e.value, std::abs(Sys::value(D, c) - f.value(p.x[i])) / smax[c]);
      e.grad = std::max(e.grad, (Sys::gradient(D, c) - f.grad(p.x[i])).norm() / gmax[c]);
      if constexpr (Order == 2)
        e.hess = std::max(e.hess, (Sys::hessian(D, c) - f.hess()).norm() / f.hess().norm());
    }
  }
  return e;
}

template <int Dim>
std::vector<std::size_t> all_of(const Particles<Dim>& p) {
  std::vector<std::size_t> t(p.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = i;
  return t;
}

// Block sizes per dimension: 1D 16, 2D 10, 3D 6 particles per side.
template <int Dim>
constexpr int block_side = Dim == 1 ? 16 : Dim == 2 ? 10 : 6;

// Reproduction in one dimension, order and kernel, on the regular block and on a jittered one
// (30 % of the spacing, volumes +-20 %), both with h varying by +-10 % over the block, at every
// particle (interior, faces, edges, corners). Origin away from 0 and spacing 1 mm: SI-sized
// coordinates. eta = 1.5: the smallest pair support kappa h_ij >= 2 * 1.35 dx keeps at least
// three particle layers in reach of a corner, which the quadratic fit needs along each axis.
template <class Shape, int Order, int Dim>
Errors reproduction_case(double jitter, std::mt19937& rng, std::size_t& bad_level,
                         std::size_t& particles) {
  constexpr int F = 3;
  const int n = block_side<Dim>;
  const double dx = 1e-3;
  const Vec<Dim> origin = Vec<Dim>::LinSpaced(0.31, -0.17);
  Particles<Dim> p = block<Dim>(n, dx, origin, jitter, jitter > 0 ? 0.2 : 0.0, 1.5, 0.1, rng);
  std::vector<Poly<Dim>> fields;
  const Vec<Dim> centre = origin + Vec<Dim>::Constant(0.5 * (n - 1) * dx);
  for (int c = 0; c < F; ++c) fields.push_back(random_poly<Dim>(Order, centre, n * dx, rng));
  particles += p.size();
  return reproduction<Shape, Order, Dim, F>(p, fields, all_of(p), Domain<Dim>{}, bad_level);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(taylor_basis)

BOOST_AUTO_TEST_CASE(sizes_and_indices) {
  BOOST_TEST((msph::TaylorBasis<1, 1>::size) == 2);
  BOOST_TEST((msph::TaylorBasis<1, 2>::size) == 3);
  BOOST_TEST((msph::TaylorBasis<1, 3>::size) == 4);
  BOOST_TEST((msph::TaylorBasis<2, 1>::size) == 3);
  BOOST_TEST((msph::TaylorBasis<2, 2>::size) == 6);
  BOOST_TEST((msph::TaylorBasis<2, 3>::size) == 10);
  // every (a <= b) maps to a distinct entry after the gradient
  using B3 = msph::TaylorBasis<2, 3>;
  std::vector<int> seen;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      seen.push_back(B3::index(a, b));
      BOOST_TEST(B3::index(a, b) == B3::index(b, a));
    }
  std::sort(seen.begin(), seen.end());
  BOOST_TEST(seen == (std::vector<int>{4, 5, 6, 7, 8, 9}));
}

// W'(q)/q -> W''(0) for every kernel and dimension: the d = 0 value W''(0) delta_ab of the
// Hessian test function is then its limit. For a kernel smooth at the origin,
// f'(q)/q - f''(0) = O(q) (cubic spline: 2.25 q; the Wendland forms likewise), so at q = 1e-6
// the relative gap is ~1e-6; 1e-4 would only be exceeded by a cusp (f'(0) != 0: gap ~ 1/q).
BOOST_AUTO_TEST_CASE(hessian_limit_at_origin) {
  for_each_kernel(all_kernels{}, []<class S>() {
    auto check = []<class Form>() {
      const double q = 1e-6;
      const double lim = Form::d2f(0.0);
      BOOST_TEST(std::abs(Form::df(q) / q - lim) <= 1e-4 * std::abs(lim),
                 S::name << ": f'(q)/q = " << Form::df(q) / q << ", f''(0) = " << lim);
    };
    check.template operator()<mk::dimension_form_t<S, 1>>();
    check.template operator()<mk::dimension_form_t<S, 2>>();
    check.template operator()<mk::dimension_form_t<S, 3>>();
  });
}

// The test functions are W, its gradient and its Hessian in d: psi_a against central
// differences of psi_0, psi_ab against central differences of psi_a (scaled with l = h:
// d psi~_a / d xi_b = psi~_ab), relative to sigma f(0) and sigma |f''(0)|. Step 1e-5 h:
// truncation ~1e-11 f''', round-off ~1e-11; the points avoid the spline knots (q = 1, 2), where
// the third derivative jumps, and the support edge.
BOOST_AUTO_TEST_CASE(test_functions_are_kernel_derivatives) {
  for_each_kernel(all_kernels{}, []<class S>() {
    constexpr int Dim = 3;
    using B = msph::TaylorBasis<2, Dim>;
    using K = mk::Kernel<S, Dim>;
    const double h = 2e-3, step = 1e-5 * h;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    int points = 0;
    while (points < 20) {
      Vec<Dim> d(u(rng), u(rng), u(rng));
      d *= S::support * h / std::sqrt(3.0);
      const double q = d.norm() / h;
      if (q < 0.1 || std::abs(q - 1.0) < 0.05 || std::abs(q - 2.0) < 0.05 ||
          q > S::support - 0.05)
        continue;
      ++points;
      typename B::Vector psi, plus, minus;
      B::test_functions<K>(d, h, h, psi);
      const double ref1 = std::pow(h, Dim) * K::W(0.0, h);                     // sigma f(0)
      const double ref2 = std::abs(std::pow(h, Dim + 2) * K::d2Wdr2(0.0, h));  // sigma |f''(0)|
      for (int b = 0; b < Dim; ++b) {
        Vec<Dim> e = Vec<Dim>::Zero();
        e[b] = step;
        B::test_functions<K>(d + e, h, h, plus);
        B::test_functions<K>(d - e, h, h, minus);
        const double scale = h / (2.0 * step);  // d/d xi_b = h d/d d_b
        worst = std::max(worst, std::abs((plus[0] - minus[0]) * scale - psi[1 + b]) / ref1);
        for (int a = 0; a < Dim; ++a) {
          const double fd = (plus[1 + a] - minus[1 + a]) * scale;
          worst = std::max(worst, std::abs(fd - psi[B::index(a, b)]) / ref2);
        }
      }
    }
    BOOST_TEST(worst < 1e-6, S::name << ": worst relative finite-difference mismatch " << worst);
  });
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(reproduction)

// Order 1 reproduces linear fields (value and gradient), order 2 quadratic fields (value,
// gradient, second derivatives), to 1e-10 relative at every particle of regular and jittered
// blocks with variable h, in 1D, 2D and 3D, for every kernel. The identity K D_exact = B holds
// for any test functions, so this covers the kernels with a discontinuous d2W (gaussian,
// super_gaussian, revised_super_gaussian: value or slope jump at the support edge) too; their
// W'' discontinuity affects accuracy for general fields, not reproduction. Round-off: the
// scaled K~ has entries O(1) and condition ~1e2-1e5 at a corner (see the printed rcond), so
// the error is ~1e-16 * 1e5 * (|f| / (|grad f| h) ~ 10): ~1e-11 at worst; 1e-10 leaves margin
// and still fails for any inconsistency of the assembly (errors then are O(1)).
template <int Order>
void reproduction_all() {
  std::mt19937 rng(2024 + Order);
  Errors worst;
  std::size_t bad_level = 0, particles = 0;
  for_each_kernel(all_kernels{}, [&]<class S>() {
    for (const double jitter : {0.0, 0.3}) {
      Errors e;
      e.max_with(reproduction_case<S, Order, 1>(jitter, rng, bad_level, particles));
      e.max_with(reproduction_case<S, Order, 2>(jitter, rng, bad_level, particles));
      e.max_with(reproduction_case<S, Order, 3>(jitter, rng, bad_level, particles));
      BOOST_TEST(e.value <= 1e-10, S::name << " order " << Order << " jitter " << jitter
                                            << ": value error " << e.value);
      BOOST_TEST(e.grad <= 1e-10, S::name << " order " << Order << " jitter " << jitter
                                           << ": gradient error " << e.grad);
      BOOST_TEST(e.hess <= 1e-10, S::name << " order " << Order << " jitter " << jitter
                                           << ": second-derivative error " << e.hess);
      worst.max_with(e);
    }
  });
  BOOST_TEST(bad_level == 0u, bad_level << " particles fell back below order " << Order);
  std::printf("reproduction order %d: %zu particle evaluations, worst relative errors value %.2e, "
              "gradient %.2e, second derivatives %.2e\n",
              Order, particles, worst.value, worst.grad, worst.hess);
}

BOOST_AUTO_TEST_CASE(order1_reproduces_linear_fields) { reproduction_all<1>(); }
BOOST_AUTO_TEST_CASE(order2_reproduces_quadratic_fields) { reproduction_all<2>(); }

// Axisymmetric (r, z) half-plane: particles at r > 0 (r = (i + 1/2) dr, jittered by up to 30 %),
// planar volumes, plus axis ghosts: mirror copies (-r, z) of every particle within the largest
// support of the axis. Fields with the axial symmetry of a regular solution:
//   odd in r (u_r):     order 1: a r;           order 2: a r + b r z
//   even in r (u_z, p): order 1: c + e z;       order 2: c + e z + g z^2 + k r^2
// The ghosts carry -f for odd fields and f for even ones, which here is the same polynomial at
// the mirrored point, so the extended field is polynomial across the axis and the 2D operator
// must reproduce it at every real particle, including those within one support of the axis.
template <class Shape, int Order>
void axisymmetric_case(double jitter, std::mt19937& rng, Errors& worst, std::size_t& bad_level) {
  constexpr int F = 3;
  using Sys = TaylorSystem<Shape, Order, 2, F>;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dr = 1e-3, eta = 1.5;
  const int nr = 8, nz = 12;
  Particles<2> p;
  for (int i = 0; i < nr; ++i)
    for (int k = 0; k < nz; ++k) {
      const Vec<2> x((i + 0.5 + jitter * u(rng)) * dr, 0.05 + (k + jitter * u(rng)) * dr);
      p.add(x, dr * dr, eta * dr * (1.0 + 0.1 * std::sin(2.0 * pi * x[1] / (nz * dr))));
    }
  const std::size_t n_real = p.size();
  const double reach = Shape::support * eta * dr * 1.1;
  for (std::size_t i = 0; i < n_real; ++i)
    if (p.x[i][0] < reach) p.add(Vec<2>(-p.x[i][0], p.x[i][1]), p.V[i], p.h[i]);
  const double L = nz * dr, z0 = 0.05 + 0.5 * nz * dr;
  const double a = 1.3 + 0.2 * u(rng), b = 0.7 * u(rng), c = 2.0 + u(rng), e = 1.0 + u(rng),
               g = Order == 2 ? 1.5 + u(rng) : 0.0, k = Order == 2 ? 0.8 + u(rng) : 0.0;
  // f0 = u_r (odd), f1 = u_z (even), f2 = p (even), as functions of (r, z) incl. the ghosts' r < 0
  auto exact = [&](const Vec<2>& x, Vec<F>& f, Eigen::Matrix<double, 2, F>& grad,
                   std::array<Mat<2>, F>& H) {
    const double r = x[0] / L, z = (x[1] - z0) / L;
    const double bb = Order == 2 ? b : 0.0;
    f[0] = a * r + bb * r * z;
    f[1] = c + e * z + g * z * z + k * r * r;
    f[2] = 0.5 * c - 2.0 * e * z + k * z * z - g * r * r;
    grad.col(0) = Vec<2>(a + bb * z, bb * r) / L;
    grad.col(1) = Vec<2>(2.0 * k * r, e + 2.0 * g * z) / L;
    grad.col(2) = Vec<2>(-2.0 * g * r, -2.0 * e + 2.0 * k * z) / L;
    H[0] << 0.0, bb, bb, 0.0;
    H[1] << 2.0 * k, 0.0, 0.0, 2.0 * g;
    H[2] << -2.0 * g, 0.0, 0.0, 2.0 * k;
    for (auto& m : H) m /= L * L;
  };
  auto fn = [&](std::size_t j) {
    Vec<F> f;
    Eigen::Matrix<double, 2, F> gr;
    std::array<Mat<2>, F> H;
    if (j < n_real) {
      exact(p.x[j], f, gr, H);
    } else {  // ghost: the mirrored real particle's values, odd field negated
      exact(Vec<2>(-p.x[j][0], p.x[j][1]), f, gr, H);
      f[0] = -f[0];
    }
    return typename Sys::Fields(f.transpose());
  };
  const NeighbourList nl = neighbours(p, Shape::support, Domain<2>{});
  Sys sys;
  typename Sys::Result D;
  Errors err;
  for (std::size_t i = 0; i < n_real; ++i) {
    if (evaluate(sys, p, nl, Domain<2>{}, i, fn, D) != Sys::top_level) ++bad_level;
    Vec<F> f;
    Eigen::Matrix<double, 2, F> gr;
    std::array<Mat<2>, F> H;
    exact(p.x[i], f, gr, H);
    for (int col = 0; col < F; ++col) {
      err.value = std::max(err.value, std::abs(Sys::value(D, col) - f[col]) / c);
      err.grad = std::max(err.grad, (Sys::gradient(D, col) - gr.col(col)).norm() * L / a);
      if constexpr (Order == 2)
        err.hess = std::max(err.hess, (Sys::hessian(D, col) - H[col]).norm() * L * L);
    }
  }
  worst.max_with(err);
}

BOOST_AUTO_TEST_CASE(axisymmetric_half_plane_with_axis_ghosts) {
  std::mt19937 rng(99);
  Errors worst;
  std::size_t bad_level = 0;
  for_each_kernel(all_kernels{}, [&]<class S>() {
    for (const double jitter : {0.0, 0.3}) {
      axisymmetric_case<S, 1>(jitter, rng, worst, bad_level);
      axisymmetric_case<S, 2>(jitter, rng, worst, bad_level);
    }
  });
  BOOST_TEST(worst.value <= 1e-10, "value error " << worst.value);
  BOOST_TEST(worst.grad <= 1e-10, "gradient error " << worst.grad);
  BOOST_TEST(worst.hess <= 1e-10, "second-derivative error " << worst.hess);
  BOOST_TEST(bad_level == 0u);
  std::printf("axisymmetric half-plane with axis ghosts: worst relative errors value %.2e, "
              "gradient %.2e, second derivatives %.2e\n",
              worst.value, worst.grad, worst.hess);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(classic_sph_at_boundaries)

// Plain SPH, grad f_i = sum_j V_j (f_j - f_i) grad_i W, of a linear field on a regular 2D block
// (cubic spline, h = 1.3 dx): at an edge the support is cut in half, so the normal moment
// sum_j V_j d_n dW/dd_n is about 1/2 instead of 1 and the normal component is ~50 % low; at a
// corner both components are. More than 10 % must show at both. In the interior only the
// lattice aliasing remains: by Poisson summation, the discrete first moment differs from the
// integral one by terms of the kernel transform at the reciprocal lattice vector k = 2 pi/dx,
// for the cubic (M4) spline ~ (sin(k h/2) / (k h/2))^4 times O(1) moment factors: ~1e-3-1e-2 at
// h = 1.3 dx, so below 5 % there. Normalised SPH and MSPH-1 reproduce the gradient (1e-10),
// both being exact for linear fields.
BOOST_AUTO_TEST_CASE(plain_sph_gradient_fails_at_boundary) {
  using S = mk::CubicSpline;
  using Sys = TaylorSystem<S, 1, 2, 1>;
  std::mt19937 rng(5);
  const int n = 12;
  const double dx = 1e-3;
  const Particles<2> p = block<2>(n, dx, Vec<2>(0.2, 0.4), 0.0, 0.0, 1.3, 0.0, rng);
  const NeighbourList nl = neighbours(p, S::support, Domain<2>{});
  const Vec<2> g(3.0e3, -1.0e3);  // 1/m
  auto fn = [&](std::size_t j) { return Sys::Fields(1.0 + g.dot(p.x[j])); };
  const std::size_t corner = 0, edge = n / 2, interior = (n / 2) * n + n / 2;
  Sys sys;
  Sys::Result D;
  for (const auto& [name, i] : {std::pair{"corner", corner}, std::pair{"edge", edge},
                                std::pair{"interior", interior}}) {
    evaluate(sys, p, nl, Domain<2>{}, i, fn, D);
    const Sys::Fields fi = fn(i);
    double err[3];
    const CorrectionLevel levels[3] = {CorrectionLevel::sph, CorrectionLevel::normalised_sph,
                                       CorrectionLevel::order1};
    for (int l = 0; l < 3; ++l) {
      BOOST_TEST(sys.solve_at(levels[l], fi, D));
      err[l] = (Sys::gradient(D, 0) - g).norm() / g.norm();
    }
    std::printf("linear field, %-8s particle: relative gradient error plain SPH %.3f, "
                "normalised SPH %.1e, MSPH-1 %.1e\n",
                name, err[0], err[1], err[2]);
    if (i != interior) {
      BOOST_TEST(err[0] > 0.1, name << ": plain SPH error " << err[0]);
    } else {
      BOOST_TEST(err[0] < 0.05, name << ": plain SPH error " << err[0]);
    }
    BOOST_TEST(err[1] <= 1e-10);
    BOOST_TEST(err[2] <= 1e-10);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(fallback)

// Particles that span fewer dimensions than the space, or too few layers for a quadratic fit:
//  - two rows in 2D (y in {0, dx}): y^2 = dx y on every particle, so the columns y and y^2/2 of
//    K are dependent: order 2 is singular, order 1 is regular and reproduces linear fields;
//  - one row in 2D, one plane in 3D: no particle off the line/plane, so the y (z) row and
//    column of the order-1 matrix and of the gradient block vanish: plain SPH, finite;
//  - an isolated particle (only itself): plain SPH with zero gradient.
// The tally counts each level.
BOOST_AUTO_TEST_CASE(degenerate_neighbourhoods_fall_back) {
  using S = mk::WendlandC4;
  std::mt19937 rng(3);
  const double dx = 1e-3;
  msph::FallbackCounts counts;
  {  // two rows in 2D
    using Sys = TaylorSystem<S, 2, 2, 1>;
    Particles<2> p;
    for (int k = 0; k < 20; ++k)
      for (int r = 0; r < 2; ++r) p.add(Vec<2>(k * dx, r * dx), dx * dx, 1.3 * dx);
    const NeighbourList nl = neighbours(p, S::support, Domain<2>{});
    const Vec<2> g(2.0e3, 5.0e2);
    auto fn = [&](std::size_t j) { return Sys::Fields(0.5 + g.dot(p.x[j])); };
    Sys sys;
    Sys::Result D;
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const CorrectionLevel level = evaluate(sys, p, nl, Domain<2>{}, i, fn, D);
      counts.add(level);
      BOOST_TEST((level == CorrectionLevel::order1));
      BOOST_TEST(sys.rcond(CorrectionLevel::order2) < msph::default_rcond_min);
      BOOST_TEST(D.allFinite());
      worst = std::max(worst, (Sys::gradient(D, 0) - g).norm() / g.norm());
      BOOST_TEST(Sys::hessian(D, 0).norm() == 0.0);
    }
    BOOST_TEST(worst <= 1e-10, "two rows, order-1 fallback, gradient error " << worst);
  }
  {  // one row in 2D
    using Sys = TaylorSystem<S, 2, 2, 2>;
    Particles<2> p;
    for (int k = 0; k < 20; ++k) p.add(Vec<2>(k * dx, 0.0), dx * dx, 1.3 * dx);
    const NeighbourList nl = neighbours(p, S::support, Domain<2>{});
    auto fn = [&](std::size_t j) { return Sys::Fields(1.0 + 1e3 * p.x[j][0], 2.0); };
    Sys sys;
    Sys::Result D;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const CorrectionLevel level = evaluate(sys, p, nl, Domain<2>{}, i, fn, D);
      counts.add(level);
      BOOST_TEST((level == CorrectionLevel::sph));
      BOOST_TEST(D.allFinite());
      BOOST_TEST(D(0, 0) == fn(i)[0]);
      BOOST_TEST(Sys::gradient(D, 1).norm() == 0.0);  // constant field: f_j - f_i = 0
    }
  }
  {  // one plane in 3D, order 1 system
    using Sys = TaylorSystem<S, 1, 3, 1>;
    Particles<3> p;
    for (int k = 0; k < 8; ++k)
      for (int l = 0; l < 8; ++l) p.add(Vec<3>(k * dx, l * dx, 0.0), dx * dx * dx, 1.3 * dx);
    const NeighbourList nl = neighbours(p, S::support, Domain<3>{});
    auto fn = [&](std::size_t j) { return Sys::Fields(p.x[j].sum() * 1e3); };
    Sys sys;
    Sys::Result D;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const CorrectionLevel level = evaluate(sys, p, nl, Domain<3>{}, i, fn, D);
      counts.add(level);
      BOOST_TEST((level == CorrectionLevel::sph));
      BOOST_TEST(D.allFinite());
    }
  }
  {  // isolated particle
    using Sys = TaylorSystem<S, 2, 3, 1>;
    Sys sys;
    sys.reset(dx);
    sys.add(Vec<3>::Zero(), dx * dx * dx, dx, Sys::Fields(4.0));
    Sys::Result D;
    const CorrectionLevel level = sys.solve(Sys::Fields(4.0), D);
    counts.add(level);
    BOOST_TEST((level == CorrectionLevel::sph));
    BOOST_TEST(D.allFinite());
    BOOST_TEST(D(0, 0) == 4.0);
    BOOST_TEST(Sys::gradient(D, 0).norm() == 0.0);
  }
  std::printf("fallback tally: order2 %zu, order1 %zu, normalised_sph %zu, sph %zu\n",
              counts[CorrectionLevel::order2], counts[CorrectionLevel::order1],
              counts[CorrectionLevel::normalised_sph], counts[CorrectionLevel::sph]);
  BOOST_TEST(counts.total() == 40u + 20u + 64u + 1u);
  BOOST_TEST(counts[CorrectionLevel::order1] == 40u);
  BOOST_TEST(counts.below(CorrectionLevel::order1) == 85u);
}

// A nearly collinear set: a row whose y positions deviate by eps dx from a line. The y block of
// K~ scales as eps^2 (psi_y and P_y both ~ eps), so rcond ~ eps^2: eps = 1e-6 (rcond ~1e-12)
// must be rejected by the default threshold (1e-5), eps = 0.3 (a real second layer, rcond
// ~eps^2 / 2 ~ 5e-2) accepted at order 1.
BOOST_AUTO_TEST_CASE(nearly_collinear_set_is_rejected) {
  using S = mk::CubicSpline;
  using Sys = TaylorSystem<S, 1, 2, 1>;
  const double dx = 1e-3;
  for (const double eps : {1e-6, 0.3}) {
    Particles<2> p;
    for (int k = 0; k < 20; ++k)
      p.add(Vec<2>(k * dx, (k % 2 == 0 ? eps : -eps) * dx * (1.0 + 0.1 * (k % 3))), dx * dx,
            1.3 * dx);
    const NeighbourList nl = neighbours(p, S::support, Domain<2>{});
    auto fn = [&](std::size_t j) { return Sys::Fields(p.x[j][0] * 1e3); };
    Sys sys;
    Sys::Result D;
    const CorrectionLevel level = evaluate(sys, p, nl, Domain<2>{}, 10, fn, D);
    std::printf("nearly collinear row, eps = %g: order-1 rcond %.2e, level %s\n", eps,
                sys.rcond(CorrectionLevel::order1),
                std::string(msph::correction_level_name(level)).c_str());
    if (eps < 1e-3) {
      BOOST_TEST((level != CorrectionLevel::order1));
    } else {
      BOOST_TEST((level == CorrectionLevel::order1));
    }
    BOOST_TEST(D.allFinite());
  }
}


// The operator strength (TaylorSystem::strength) and the order-2 strength test
// (TaylorSystem::order2_too_strong, used by MsphScheme against unstable order-2 operators).
// Exact weights of a level's gradient operator: w_ij = G psi(x_j - x_i, h_ij) V_j.
template <class Sys>
Vec<2> weight_sums(const Sys& sys, const typename Sys::GradientOperator& G, const Particles<2>& p,
                   const NeighbourList& nl, std::size_t i, typename Sys::Basis::Vector* c = nullptr) {
  Vec<2> sum = Vec<2>::Zero();
  if (c) c->setZero();
  const double l = sys.length_scale();
  for (const auto j : nl.row(i)) {
    const Vec<2> d = p.x[j] - p.x[i];
    typename Sys::Basis::Vector psi;
    Sys::test_functions(d, 0.5 * (p.h[i] + p.h[j]), psi);
    sum += Sys::weight(G, psi, p.V[j]).cwiseAbs();
    if (c) {  // c_m = sum_j V~_j |psi~_m(d_j)|, psi~_m = l^(Dim + |m|) psi_m, V~ = V / l^Dim
      for (int m = 0; m < Sys::N; ++m) {
        (*c)[m] += p.V[j] * std::abs(psi[m]) * std::pow(l, Sys::Basis::derivative_order(m));
      }
    }
  }
  return sum;
}

// On a regular lattice the support of an interior particle is symmetric about it, so the odd
// and even moments of K decouple and the gradient rows of the order-2 and order-1 inverses are
// the same: equal strengths, and order 2 is kept. On jittered blocks (30 %, boundaries
// included) the strength bounds the exact weights: l sum_j |w_ij,a| <= sum_m |G~_am| c_m <=
// strength(G) max_m c_m (the triangle inequality), at both levels; and order 1's strength is at
// least 1 / max_m |K~_m,1+a| (from the inverse's identity; order2_too_strong's shortcut).
BOOST_AUTO_TEST_CASE(operator_strength_bounds_the_weights) {
  using S = mk::CubicSpline;
  using Sys = TaylorSystem<S, 2, 2, 1>;
  const double dx = 1e-3;
  auto fn = [](std::size_t) { return Sys::Fields::Zero(); };
  {
    std::mt19937 rng(1);
    const Particles<2> p = block<2>(11, dx, Vec<2>::Zero(), 0.0, 0.0, 1.3, 0.0, rng);
    const NeighbourList nl = neighbours(p, S::support, Domain<2>{});
    const std::size_t i = 5 * 11 + 5;  // the centre
    Sys sys;
    assemble(sys, p, nl, Domain<2>{}, i, fn);
    Sys::GradientOperator G2, G1;
    Sys::Result D;
    BOOST_TEST(sys.solve_at(CorrectionLevel::order2, Sys::Fields::Zero(), D, msph::default_rcond_min, &G2));
    BOOST_TEST(sys.solve_at(CorrectionLevel::order1, Sys::Fields::Zero(), D, msph::default_rcond_min, &G1));
    BOOST_TEST(std::abs(sys.strength(G2) / sys.strength(G1) - 1.0) <= 1e-12);
    BOOST_TEST(!sys.order2_too_strong(2.0, G2, D));
  }
  std::mt19937 rng(7);
  const Particles<2> p = block<2>(10, dx, Vec<2>::Zero(), 0.3, 0.2, 1.3, 0.1, rng);
  const NeighbourList nl = neighbours(p, S::support, Domain<2>{});
  std::size_t checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Sys sys;
    assemble(sys, p, nl, Domain<2>{}, i, fn);
    for (const CorrectionLevel level : {CorrectionLevel::order2, CorrectionLevel::order1}) {
      Sys::GradientOperator G;
      Sys::Result D;
      if (!sys.solve_at(level, Sys::Fields::Zero(), D, msph::default_rcond_min, &G)) continue;
      Sys::Basis::Vector c;
      const Vec<2> w = weight_sums(sys, G, p, nl, i, &c) * sys.length_scale();
      BOOST_TEST(w.maxCoeff() <= sys.strength(G) * c.maxCoeff() * (1.0 + 1e-12));
      if (level == CorrectionLevel::order1) {  // the lower bound order2_too_strong uses
        const auto& Km = sys.scaled_matrix();
        for (int a = 0; a < 2; ++a) {
          double kmax = 0.0;
          for (int m = 0; m < Sys::N1; ++m) kmax = std::max(kmax, std::abs(Km(m, 1 + a)));
          BOOST_TEST(sys.strength(G) >= (1.0 / kmax) * (1.0 - 1e-12));
        }
      }
      ++checked;
    }
  }
  BOOST_TEST(checked > p.size());
}

// Two full rows and a third-row particle of volume fraction vf: the third row alone breaks the
// dependence of y and y^2 / 2 (see degenerate_neighbourhoods_fall_back), so the order-2 matrix
// passes the condition test ever more narrowly as vf shrinks, while its gradient weights grow
// against order 1's (about as 1 / vf). At vf = 0.01 the order-2 system has rcond about 3e-5
// (above 1e-5) and exact weights tens of times order 1's: the condition test lets it through,
// the strength test refuses it and hands back order 1's operator and gradient. (vf = 1 is
// printed for comparison: exact ratio 3.1, strength ratio 26; the strength overestimates.)
BOOST_AUTO_TEST_CASE(strength_test_refuses_a_weak_third_row) {
  using S = mk::CubicSpline;
  using Sys = TaylorSystem<S, 2, 2, 1>;
  const double dx = 1e-3;
  for (const double vf : {1.0, 0.01}) {
    Particles<2> p;
    for (int k = -4; k <= 4; ++k)
      for (int r = 0; r < 2; ++r) p.add(Vec<2>(k * dx, r * dx), dx * dx, 1.3 * dx);
    p.add(Vec<2>(0.3 * dx, 1.5 * dx), vf * dx * dx, 1.3 * dx);
    const NeighbourList nl = neighbours(p, S::support, Domain<2>{});
    const std::size_t i = 8;  // (0, 0)
    const Vec<2> g(2.0e3, 5.0e2);
    auto fn = [&](std::size_t j) { return Sys::Fields(g.dot(p.x[j] - p.x[i])); };
    Sys sys;
    assemble(sys, p, nl, Domain<2>{}, i, fn);
    Sys::GradientOperator G2, G1;
    Sys::Result D2, D1;
    BOOST_TEST(sys.solve_at(CorrectionLevel::order2, fn(i), D2, msph::default_rcond_min, &G2));
    BOOST_TEST(sys.solve_at(CorrectionLevel::order1, fn(i), D1, msph::default_rcond_min, &G1));
    const double exact = weight_sums(sys, G2, p, nl, i).sum() / weight_sums(sys, G1, p, nl, i).sum();
    std::printf("third-row volume %g: order-2 rcond %.2e, exact weight ratio %.2f, strength ratio %.2f\n", vf,
                sys.rcond(CorrectionLevel::order2), exact, sys.strength(G2) / sys.strength(G1));
    Sys::GradientOperator G = G2;
    Sys::Result D = D2;
    const bool refused = sys.order2_too_strong(2.0, G, D);
    if (vf < 0.1) {
      BOOST_TEST(sys.rcond(CorrectionLevel::order2) >= msph::default_rcond_min);
      BOOST_TEST(exact > 10.0);
      BOOST_TEST(refused);
      BOOST_TEST((G - G1).norm() == 0.0);
      BOOST_TEST((D - D1).norm() == 0.0);
      BOOST_TEST((Sys::gradient(D, 0) - g).norm() <= 1e-10 * g.norm());  // order 1 is exact for linear fields
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(hot_loop)

// add() and solve() allocate nothing: Eigen's no-malloc switch counts any Eigen heap allocation
// (through eigen_assert, see the top of this file). The control allocation checks the counter.
BOOST_AUTO_TEST_CASE(no_heap_allocation) {
  using Sys = TaylorSystem<mk::WendlandC4, 2, 3, 9>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec<3>> d(60);
  for (auto& v : d) v = Vec<3>(u(rng), u(rng), u(rng)) * 2e-3;
  d[0].setZero();
  Sys sys;
  Sys::Result D;
  Sys::Fields f = Sys::Fields::Random();
  const std::size_t before = taylor_test::eigen_assert_failures;
  Eigen::internal::set_is_malloc_allowed(false);
  CorrectionLevel level = CorrectionLevel::sph;
  for (int rep = 0; rep < 3; ++rep) {
    sys.reset();
    for (const auto& v : d) sys.add(v, 1e-9, 1.2e-3, f);
    level = sys.solve(f, D);
    (void)sys.rcond(CorrectionLevel::order1);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  BOOST_TEST(taylor_test::eigen_assert_failures == before);
  BOOST_TEST((level == CorrectionLevel::order2));
  // control: a dynamic-size matrix under the switch is detected
  Eigen::internal::set_is_malloc_allowed(false);
  {
    Eigen::MatrixXd m(4, 4);
    m.setZero();
    BOOST_TEST(m.sum() == 0.0);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  BOOST_TEST(taylor_test::eigen_assert_failures > before);
  taylor_test::eigen_assert_failures = before;
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(convergence)

// Periodic unit square (every particle interior), regular and jittered (30 %) lattices with
// n = 20, 40, 80 per side, h = 1.3 dx, V = dx^2; RMS errors over all particles, relative to
// the RMS of the exact quantity. Fields:
//   s  = sin(k x) sin(k y), k = 2 pi
//   q2 = k^2/2 (x^2 + 0.6 x y - 0.8 y^2),  q3 = k^3 (x^3/6 - 0.3 x^2 y + 0.2 y^3),
// q2, q3 evaluated at x_i + d_j (d_j the minimum-image separation), so each particle's system
// sees the polynomial although the square is periodic.
//
// Expected orders. The residual of the Taylor series in the system is
// R = sum_j V_j psi (f_j - P(d_j) . D_exact); scaled, R~ ~ (h/L)^(k+1) for order k, and the
// error of D~ is K~^-1 R~, so the error of entry n is ~ R~ / h^|n|:
//  - no symmetry (jittered): MSPH-1 value 2, gradient 1; MSPH-2 value 3, gradient 2,
//    Laplacian 1. For q2 (MSPH-1) and q3 (MSPH-2) the residual is exactly h^(k+1) times a
//    function of the particle geometry in units of dx, whose distribution is the same at every
//    n: these errors scale exactly with those powers of h (up to the sampling scatter of the
//    RMS), which isolates the leading terms; for s the next terms still show at k h ~ 0.2.
//  - point-symmetric neighbourhoods (regular lattice): K~ couples only entries of equal parity
//    and the odd (gradient) rows see only the odd residual terms, i.e. the cubic term for both
//    orders: MSPH-1 and MSPH-2 gradients are identical and O(h^2); the even rows see the
//    quadratic (MSPH-1) or quartic (MSPH-2) term: values O(h^2) and O(h^4), MSPH-2 Laplacian
//    O(h^2); MSPH-1 Laplacian as the divergence of the MSPH-1 gradient (two passes) O(h^2),
//    since the first-pass error is a smooth O(h^2) field.
// Bounds on the order of the last refinement (n = 40 -> 80):
//  - s, regular lattice: 90 % of the expected order (1.8 for 2, 3.6 for 4); k h = 2 pi 1.3 / 40
//    ~ 0.2 is asymptotic, the next term being relative (k h)^2 ~ 4 %;
//  - s, jittered: 80 % (1.6 for 2, 2.4 for 3, 0.8 for 1), lower bounds only: there the next
//    (higher-order) term is still comparable, so the measured order lies above the asymptotic
//    one for the lower-order quantities (e.g. the MSPH-1 gradient: the O(h) jitter term is
//    small next to the O(h^2) symmetric one for wide supports);
//  - q2, q3, jittered: expected +- 0.2 (two-sided): the RMS over >= 1600 particles of an
//    n-independent distribution scatters by a few %, i.e. < 0.1 in the order;
//  - MSPH-1 Laplacian on jittered sets is not convergent (random O(h) first-pass error,
//    derivative O(1)) and is not asserted.
struct ConvergenceErrors {
  // s: MSPH-1 value, gradient, two-pass Laplacian; MSPH-2 value, gradient, Laplacian
  double v1 = 0, g1 = 0, l1 = 0, v2 = 0, g2 = 0, l2 = 0;
  double g12 = 0;                       // max |grad_1 s - grad_2 s| / k
  double q2v1 = 0, q2g1 = 0;            // q2 with MSPH-1: value, gradient
  double q3v2 = 0, q3g2 = 0, q3l2 = 0;  // q3 with MSPH-2: value, gradient, Laplacian
};

template <class Shape>
ConvergenceErrors convergence_level(int n, double jitter, std::mt19937& rng) {
  using Sys2 = TaylorSystem<Shape, 2, 2, 3>;
  using Sys1 = TaylorSystem<Shape, 1, 2, 2>;
  const double dx = 1.0 / n, k = 2.0 * pi;
  Domain<2> domain;
  domain.lower = Vec<2>::Zero();
  domain.upper = Vec<2>::Ones();
  domain.periodic = {true, true};
  Particles<2> p = block<2>(n, dx, Vec<2>::Constant(0.5 * dx), jitter, 0.0, 1.3, 0.0, rng);
  const NeighbourList nl = neighbours(p, Shape::support, domain);
  auto s_of = [&](const Vec<2>& x) { return std::sin(k * x[0]) * std::sin(k * x[1]); };
  auto q2_of = [&](const Vec<2>& x) {
    return 0.5 * k * k * (x[0] * x[0] + 0.6 * x[0] * x[1] - 0.8 * x[1] * x[1]);
  };
  auto q3_of = [&](const Vec<2>& x) {
    const double a = k * x[0], b = k * x[1];
    return a * a * a / 6.0 - 0.3 * a * a * b + 0.2 * b * b * b;
  };
  std::vector<Vec<2>> grad1(p.size());
  Sys2 sys2;
  typename Sys2::Result D1, D2;
  ConvergenceErrors e;
  ConvergenceErrors ref;  // sums of squares of the exact quantities
  std::size_t failed = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2> xi = p.x[i];
    auto fn = [&](std::size_t j) {
      const Vec<2> x = xi + domain.separation(p.x[j], xi);
      return typename Sys2::Fields(s_of(p.x[j]), q2_of(x), q3_of(x));
    };
    const double x = xi[0], y = xi[1], a = k * x, b = k * y;
    const double s = s_of(xi), lap = -2.0 * k * k * s;
    const Vec<2> g(k * std::cos(a) * std::sin(b), k * std::sin(a) * std::cos(b));
    const Vec<2> gq2 = 0.5 * k * k * Vec<2>(2.0 * x + 0.6 * y, 0.6 * x - 1.6 * y);
    const Vec<2> gq3 = k * Vec<2>(0.5 * a * a - 0.6 * a * b, -0.3 * a * a + 0.6 * b * b);
    const double lq3 = k * k * (a - 0.6 * b + 1.2 * b);
    assemble(sys2, p, nl, domain, i, fn);
    if (!sys2.solve_at(CorrectionLevel::order2, fn(i), D2)) ++failed;
    if (!sys2.solve_at(CorrectionLevel::order1, fn(i), D1)) ++failed;
    grad1[i] = Sys2::gradient(D1, 0);
    e.v1 += std::pow(D1(0, 0) - s, 2);
    e.v2 += std::pow(D2(0, 0) - s, 2);
    e.g1 += (grad1[i] - g).squaredNorm();
    e.g2 += (Sys2::gradient(D2, 0) - g).squaredNorm();
    e.l2 += std::pow(Sys2::laplacian(D2, 0) - lap, 2);
    e.g12 = std::max(e.g12, (grad1[i] - Sys2::gradient(D2, 0)).norm() / k);
    e.q2v1 += std::pow(D1(0, 1) - q2_of(xi), 2);
    e.q2g1 += (Sys2::gradient(D1, 1) - gq2).squaredNorm();
    e.q3v2 += std::pow(D2(0, 2) - q3_of(xi), 2);
    e.q3g2 += (Sys2::gradient(D2, 2) - gq3).squaredNorm();
    e.q3l2 += std::pow(Sys2::laplacian(D2, 2) - lq3, 2);
    ref.v1 += s * s;
    ref.g1 += g.squaredNorm();
    ref.l1 += lap * lap;
    ref.q2v1 += std::pow(q2_of(xi), 2);
    ref.q2g1 += gq2.squaredNorm();
    ref.q3v2 += std::pow(q3_of(xi), 2);
    ref.q3g2 += gq3.squaredNorm();
    ref.q3l2 += lq3 * lq3;
  }
  Sys1 sys1;
  typename Sys1::Result G;
  auto gn = [&](std::size_t j) { return typename Sys1::Fields(grad1[j].transpose()); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double lap = -2.0 * k * k * s_of(p.x[i]);
    if (evaluate(sys1, p, nl, domain, i, gn, G) != CorrectionLevel::order1) ++failed;
    e.l1 += std::pow(Sys1::gradient(G, 0)[0] + Sys1::gradient(G, 1)[1] - lap, 2);
  }
  BOOST_TEST(failed == 0u, Shape::name << ", n = " << n << ": " << failed << " failed solves");
  auto rel = [](double err, double exact) { return std::sqrt(err / exact); };
  e.v1 = rel(e.v1, ref.v1);
  e.v2 = rel(e.v2, ref.v1);
  e.g1 = rel(e.g1, ref.g1);
  e.g2 = rel(e.g2, ref.g1);
  e.l1 = rel(e.l1, ref.l1);
  e.l2 = rel(e.l2, ref.l1);
  e.q2v1 = rel(e.q2v1, ref.q2v1);
  e.q2g1 = rel(e.q2g1, ref.q2g1);
  e.q3v2 = rel(e.q3v2, ref.q3v2);
  e.q3g2 = rel(e.q3g2, ref.q3g2);
  e.q3l2 = rel(e.q3l2, ref.q3l2);
  return e;
}

template <class Shape>
void convergence_case(double jitter) {
  using E = ConvergenceErrors;
  std::mt19937 rng(17);
  const E c = convergence_level<Shape>(20, jitter, rng);
  const E m = convergence_level<Shape>(40, jitter, rng);
  const E f = convergence_level<Shape>(80, jitter, rng);
  // measured order of the last refinement (n = 40 -> 80)
  auto order = [&](double E::*q) { return std::log2(m.*q / f.*q); };
  std::printf("%-15s %s  sin: MSPH-1 value %.2f grad %.2f lap %.2f | MSPH-2 value %.2f grad "
              "%.2f lap %.2f  (errors at n = 80: %.1e %.1e %.1e | %.1e %.1e %.1e)\n",
              Shape::name, jitter > 0 ? "jittered" : "regular ", order(&E::v1), order(&E::g1),
              order(&E::l1), order(&E::v2), order(&E::g2), order(&E::l2), f.v1, f.g1, f.l1,
              f.v2, f.g2, f.l2);
  if (jitter == 0.0) {
    BOOST_TEST(order(&E::v1) >= 1.8, Shape::name);
    BOOST_TEST(order(&E::g1) >= 1.8, Shape::name);
    BOOST_TEST(order(&E::l1) >= 1.8, Shape::name);
    BOOST_TEST(order(&E::v2) >= 3.6, Shape::name);
    BOOST_TEST(order(&E::g2) >= 1.8, Shape::name);
    BOOST_TEST(order(&E::l2) >= 1.8, Shape::name);
    // symmetry: identical gradients of both orders (round-off only)
    BOOST_TEST(std::max({c.g12, m.g12, f.g12}) <= 1e-10, Shape::name);
  } else {
    std::printf("%-15s jittered  q2: MSPH-1 value %.2f grad %.2f | q3: MSPH-2 value %.2f grad "
                "%.2f lap %.2f\n",
                Shape::name, order(&E::q2v1), order(&E::q2g1), order(&E::q3v2), order(&E::q3g2),
                order(&E::q3l2));
    BOOST_TEST(order(&E::v1) >= 1.6, Shape::name);
    BOOST_TEST(order(&E::g1) >= 0.8, Shape::name);
    BOOST_TEST(order(&E::v2) >= 2.4, Shape::name);
    BOOST_TEST(order(&E::g2) >= 1.6, Shape::name);
    BOOST_TEST(order(&E::l2) >= 0.8, Shape::name);
    BOOST_TEST(f.g2 < f.g1, Shape::name << ": MSPH-2 gradient not more accurate than MSPH-1");
    BOOST_TEST(std::abs(order(&E::q2v1) - 2.0) <= 0.2, Shape::name);
    BOOST_TEST(std::abs(order(&E::q2g1) - 1.0) <= 0.2, Shape::name);
    BOOST_TEST(std::abs(order(&E::q3v2) - 3.0) <= 0.2, Shape::name);
    BOOST_TEST(std::abs(order(&E::q3g2) - 2.0) <= 0.2, Shape::name);
    BOOST_TEST(std::abs(order(&E::q3l2) - 1.0) <= 0.2, Shape::name);
  }
}

BOOST_AUTO_TEST_CASE(regular_lattice_rates) {
  for_each_kernel(convergence_kernels{}, []<class S>() { convergence_case<S>(0.0); });
}

BOOST_AUTO_TEST_CASE(jittered_lattice_rates) {
  for_each_kernel(convergence_kernels{}, []<class S>() { convergence_case<S>(0.3); });
}

BOOST_AUTO_TEST_SUITE_END()
