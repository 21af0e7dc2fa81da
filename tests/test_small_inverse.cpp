// Tests of the small dense inverse of the MSPH correction (msph/small_inverse.hpp) and of the
// two-at-a-time top-level inverse of the Taylor systems (TaylorSystem::top_inverses):
//   - closed forms: a 2 x 2 inverse and its 1-norm condition number; a scaled permutation, whose
//     inverse (powers of two) and condition number are exact in floating point and need
//     pivoting at every step;
//   - the residual |A X - I| of random matrices against the textbook bound for an elimination
//     with partial pivoting, of order M eps kappa (Golub & Van Loan, Matrix Computations, ch. 3);
//   - the lanes: each of two matrices inverted side by side gets the bits it gets alone, also
//     when the other lane is singular or not finite;
//   - the Taylor systems' solve with inverses taken two at a time equals the plain solve bit for bit.
#define BOOST_TEST_MODULE small_inverse
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>

#include <Eigen/Dense>

#include "kernels/kernel_table.hpp"
#include "msph/small_inverse.hpp"
#include "msph/taylor_system.hpp"

using msph::gauss_jordan_inverse;
using msph::gauss_jordan_inverse_lanes;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <int M>
using Mat = Eigen::Matrix<double, M, M>;

template <int M>
bool same_bits(const Mat<M>& a, const Mat<M>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * M * M) == 0;
}

template <int M>
Mat<M> random_matrix(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat<M> a;
  for (int r = 0; r < M; ++r)
    for (int c = 0; c < M; ++c) a(r, c) = u(rng);
  return a;
}

// Both lanes against one at a time, bit for bit, for a pair of matrices.
template <int M>
void check_lanes(const Mat<M>& a0, const Mat<M>& a1) {
  Mat<M> x0, x1, y0, y1;
  const double r0 = gauss_jordan_inverse<M>(a0, x0);
  const double r1 = gauss_jordan_inverse<M>(a1, x1);
  const Mat<M>* const m[2] = {&a0, &a1};
  Mat<M>* const inv[2] = {&y0, &y1};
  double rc[2];
  gauss_jordan_inverse_lanes<M, 2>(m, inv, rc);
  BOOST_TEST(same_bits<M>(x0, y0));
  BOOST_TEST(same_bits<M>(x1, y1));
  BOOST_TEST((std::memcmp(&r0, &rc[0], sizeof r0) == 0 || (std::isnan(r0) && std::isnan(rc[0]))));
  BOOST_TEST((std::memcmp(&r1, &rc[1], sizeof r1) == 0 || (std::isnan(r1) && std::isnan(rc[1]))));
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_by_two_closed_form) {
  Mat<2> a;
  a << 1.0, 2.0, 3.0, 4.0;
  Mat<2> x;
  const double rc = gauss_jordan_inverse<2>(a, x);
  // a^-1 = [[-2, 1], [3/2, -1/2]]; |a|_1 = 6, |a^-1|_1 = 3.5: rcond = 1/21
  Mat<2> expected;
  expected << -2.0, 1.0, 1.5, -0.5;
  BOOST_TEST((x - expected).cwiseAbs().maxCoeff() <= 4.0 * eps);
  BOOST_TEST(std::abs(rc - 1.0 / 21.0) <= 4.0 * eps / 21.0);
}

BOOST_AUTO_TEST_CASE(scaled_permutation_is_exact) {
  // a = P D, D = diag(1, 2, ..., 2^5), P a cyclic shift of the rows: column k's one nonzero is in
  // row k + 3 (mod 6), so every step pivots on another row than its own. a^-1 = D^-1 P^T holds
  // powers of two, and every operation of the elimination is exact.
  constexpr int M = 6;
  Mat<M> a = Mat<M>::Zero(), expected = Mat<M>::Zero();
  for (int c = 0; c < M; ++c) {
    const int r = (c + 3) % M;
    a(r, c) = std::ldexp(1.0, c);
    expected(c, r) = std::ldexp(1.0, -c);
  }
  Mat<M> x;
  const double rc = gauss_jordan_inverse<M>(a, x);
  BOOST_TEST(same_bits<M>(x, expected));
  BOOST_TEST(rc == 1.0 / 32.0);  // |a|_1 = 32, |a^-1|_1 = 1
}

BOOST_AUTO_TEST_CASE(random_residual_within_the_elimination_bound) {
  std::mt19937 rng(5);
  const auto run = [&](auto size) {
    constexpr int M = decltype(size)::value;
    double worst = 0.0;  // |a x - I|_1 / (M eps kappa_1)
    for (int t = 0; t < 200; ++t) {
      const Mat<M> a = random_matrix<M>(rng);
      Mat<M> x;
      const double rc = gauss_jordan_inverse<M>(a, x);
      BOOST_REQUIRE(rc > 0.0);
      const Mat<M> res = a * x - Mat<M>::Identity();
      const double r1 = res.cwiseAbs().colwise().sum().maxCoeff();
      worst = std::max(worst, r1 * rc / (M * eps));
      // rcond against its definition, from Eigen's LU inverse
      const Mat<M> xi = a.partialPivLu().inverse();
      const double kappa = a.cwiseAbs().colwise().sum().maxCoeff() * xi.cwiseAbs().colwise().sum().maxCoeff();
      BOOST_TEST(std::abs(rc * kappa - 1.0) <= 1e-8);
    }
    std::printf("M = %d: worst residual |a x - I|_1 = %.3f M eps kappa_1\n", M, worst);
    BOOST_TEST(worst <= 1.0);
  };
  run(std::integral_constant<int, 3>{});
  run(std::integral_constant<int, 6>{});
  run(std::integral_constant<int, 10>{});
}

BOOST_AUTO_TEST_CASE(failures_are_reported) {
  Mat<6> a = Mat<6>::Identity(), x;
  a(4, 4) = 0.0;
  BOOST_TEST(gauss_jordan_inverse<6>(a, x) == 0.0);
  BOOST_TEST(x.isZero(0.0));
  a(4, 4) = std::nan("");
  BOOST_TEST(std::isnan(gauss_jordan_inverse<6>(a, x)));
  BOOST_TEST(x.isZero(0.0));
}

BOOST_AUTO_TEST_CASE(lanes_give_the_bits_of_one_at_a_time) {
  std::mt19937 rng(17);
  for (int t = 0; t < 100; ++t) {
    check_lanes<3>(random_matrix<3>(rng), random_matrix<3>(rng));
    check_lanes<6>(random_matrix<6>(rng), random_matrix<6>(rng));
    check_lanes<10>(random_matrix<10>(rng), random_matrix<10>(rng));
  }
  // one lane fails (a zero row, so a zero pivot; a NaN), the other is unaffected
  Mat<6> singular = random_matrix<6>(rng);
  singular.row(3).setZero();
  Mat<6> nan = random_matrix<6>(rng);
  nan(2, 5) = std::nan("");
  const Mat<6> good = random_matrix<6>(rng);
  check_lanes<6>(singular, good);
  check_lanes<6>(good, nan);
  check_lanes<6>(nan, singular);
  Mat<6> y0, y1;
  const Mat<6>* const m[2] = {&singular, &nan};
  Mat<6>* const inv[2] = {&y0, &y1};
  double rc[2];
  gauss_jordan_inverse_lanes<6, 2>(m, inv, rc);
  BOOST_TEST(rc[0] == 0.0);
  BOOST_TEST(std::isnan(rc[1]));
  BOOST_TEST(y0.isZero(0.0));
  BOOST_TEST(y1.isZero(0.0));
}

BOOST_AUTO_TEST_CASE(taylor_systems_two_at_a_time) {
  // Two order-2 systems over jittered neighbourhoods: solve with the inverses of top_inverses
  // gives the plain solve's D and G bit for bit.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const double dx = 1e-3, h = 1.3e-3;
  const auto check = [&](auto order) {
    constexpr int Order = decltype(order)::value;
    using Sys = msph::TaylorSystem<msph::kernels::CubicSpline, Order, 2, 2>;
    Sys sys[2];
    for (int s = 0; s < 2; ++s) {
      for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j) {
          msph::Vec<2> d((i + (i || j ? u(rng) : 0.0)) * dx, (j + (i || j ? u(rng) : 0.0)) * dx);
          if (s == 1 && d[1] > 0.5 * dx) continue;  // the second: a free surface above it
          typename Sys::Fields f(std::sin(d[0] / dx), d[1] * d[1] / (dx * dx));
          sys[s].add(d, dx * dx, h, f);
        }
    }
    typename Sys::TopInverse top[2];
    const Sys* const both[2] = {&sys[0], &sys[1]};
    Sys::template top_inverses<2>(both, top);
    for (int s = 0; s < 2; ++s) {
      typename Sys::Result D, Dt;
      typename Sys::GradientOperator G, Gt;
      const auto level = sys[s].solve(Sys::Fields::Zero(), D, msph::default_rcond_min, &G);
      const auto level_t = sys[s].solve(Sys::Fields::Zero(), Dt, msph::default_rcond_min, &Gt, &top[s]);
      BOOST_TEST((level == level_t));
      BOOST_TEST((level == Sys::top_level));
      BOOST_TEST(std::memcmp(D.data(), Dt.data(), sizeof(double) * D.size()) == 0);
      BOOST_TEST(std::memcmp(G.data(), Gt.data(), sizeof(double) * G.size()) == 0);
    }
  };
  check(std::integral_constant<int, 2>{});
}
