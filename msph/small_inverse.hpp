#pragma once
// The inverse of the small dense systems of the MSPH correction (msph/taylor_system.hpp: 2 x 2
// to 10 x 10), with the exact reciprocal 1-norm condition number that picks the level of the
// fallback chain: Gauss-Jordan elimination with partial pivoting, and kappa_1 = |m|_1 |m^-1|_1
// (textbook material, e.g. G.H. Golub, C.F. Van Loan, Matrix Computations: pivoting in chapter 3,
// the condition number of a square system in chapter 2).
#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace msph {

// Inverses of L independent small fixed-size matrices by Gauss-Jordan elimination with partial
// pivoting, and for each the reciprocal 1-norm condition number 1 / (|m|_1 |m^-1|_1), computed
// exactly from the inverse (not estimated). Written out for fixed M so that it is inlined and
// allocation-free: Eigen's LU solve and condition estimator go through its general blocked
// triangular solvers, which cost more than the whole pair assembly of an order-2 system
// (measured with perf: 15 % + 5 % of an MSPH-2 run). rc[l] is 0 for a zero pivot (exactly
// singular), NaN for non-finite input; a failed lane's inverse is zero (never used, but defined).
//
// Gauss-Jordan in place (each row one array of M doubles, plain loops: Eigen's row-block
// expressions were not inlined, measured 5 % of an MSPH-2 run in their out-of-line calls). The
// rows are not moved: the k-th pivot row is row idx[k]. Of the augmented rows [m | I] only M
// columns can be nonzero at step k (those of m from k on, those of I that belong to earlier pivot
// rows), so column k of m, zero from step k on, stores the column of I that belongs to pivot row
// idx[k] (the in-place inverse; half the work of updating the rows of [m | I] whole). At the end
// column c holds column idx[c] of the inverse and row idx[r] its row r:
// inv(r, idx[c]) = a[idx[r]][c]. Every update writes a whole row, so that each row is stored and
// loaded in the same pieces (single-entry stores that the next whole-row loads could not be
// forwarded from cost a fifth of this function's samples before session 12: perf annotate).
// With two or more lanes the steps are unrolled (k is a constant in each, and the selections on
// c == k fold away), and every row is updated, the pivot row too (that update is overwritten by
// the scaled pivot row), so that no branch depends on which row is the pivot. One lane keeps the
// loop and skips the pivot row: unrolled, it measured slower (bench/README.md, "Session 24").
// The L lanes go step by step side by side, each with the same operations in the same order as
// alone (the same bits): one elimination is a chain of dependent steps (the pivot search, the
// pivot's division, the row updates) that leaves the processor waiting; independent chains
// interleaved fill each other's waits (MsphScheme::particle_rates inverts two particles' systems
// at a time).
template <int M, int L, class A>
void gauss_jordan_inverse_lanes(const A* const (&m)[L], Eigen::Matrix<double, M, M>* const (&inv)[L], double (&rc)[L]) {
  if constexpr (M == 1) {
    for (int l = 0; l < L; ++l) {
      const double v = (*m[l])(0, 0);
      (*inv[l])(0, 0) = 1.0 / v;
      rc[l] = v == 0.0 ? 0.0 : std::abs(v);  // as before: |K~_11| for a 1x1 level
    }
  } else {
    alignas(16) double a[L][M][M];
    int idx[L][M];
    double n[L], all[L];  // all: NaN or infinite for non-finite input (std::max drops NaN)
    bool done[L];         // failed: rc[l] set
    for (int l = 0; l < L; ++l) {
      double colsum[M] = {};  // for |m|_1
      for (int r = 0; r < M; ++r) {
        idx[l][r] = r;
        for (int c = 0; c < M; ++c) {
          a[l][r][c] = (*m[l])(r, c);
          colsum[c] += std::abs(a[l][r][c]);
        }
      }
      n[l] = 0.0;
      all[l] = 0.0;
      for (int c = 0; c < M; ++c) {
        n[l] = std::max(n[l], colsum[c]);
        all[l] += colsum[c];
      }
      done[l] = !std::isfinite(all[l]);
      if (done[l]) rc[l] = std::nan("");
    }
    const auto step = [&](int k) {
      double d[L];
      for (int l = 0; l < L; ++l) {
        d[l] = 0.0;  // a failed lane goes on with zeros; its values are not used
        if (done[l]) continue;
        int p = k;
        double best = std::abs(a[l][idx[l][k]][k]);
        for (int r = k + 1; r < M; ++r) {
          const double v = std::abs(a[l][idx[l][r]][k]);
          if (v > best) {
            best = v;
            p = r;
          }
        }
        const double piv = a[l][idx[l][p]][k];
        if (!(piv != 0.0)) {
          rc[l] = std::abs(piv) == 0.0 ? 0.0 : std::nan("");
          done[l] = true;
          continue;
        }
        std::swap(idx[l][p], idx[l][k]);
        d[l] = 1.0 / piv;
      }
      for (int l = 0; l < L; ++l) {
        const int pr = idx[l][k];
        // the scaled pivot row, a copy (no aliasing with a); its entry k is I's 1 times d
        alignas(16) double row[M];
        for (int c = 0; c < M; ++c) row[c] = (c == k ? 1.0 : a[l][pr][c]) * d[l];
        for (int r = 0; r < M; ++r) {
          if (L == 1 && r == pr) continue;
          const double f = a[l][r][k];
          for (int c = 0; c < M; ++c) a[l][r][c] = (c == k ? 0.0 : a[l][r][c]) - f * row[c];
        }
        for (int c = 0; c < M; ++c) a[l][pr][c] = row[c];
      }
    };
    if constexpr (L > 1) {
#pragma GCC unroll 16
      for (int k = 0; k < M; ++k) step(k);
    } else {
      for (int k = 0; k < M; ++k) step(k);
    }
    for (int l = 0; l < L; ++l) {
      if (done[l]) {
        inv[l]->setZero();
        continue;
      }
      double ni = 0.0;  // |m^-1|_1
      for (int c = 0; c < M; ++c) {
        double sum = 0.0;
        for (int r = 0; r < M; ++r) {
          (*inv[l])(r, idx[l][c]) = a[l][idx[l][r]][c];
          sum += std::abs(a[l][idx[l][r]][c]);
        }
        ni = std::max(ni, sum);
        all[l] += sum;
      }
      rc[l] = std::isfinite(all[l]) ? 1.0 / (n[l] * ni) : std::nan("");
    }
  }
}

// One matrix: the inverse and its reciprocal 1-norm condition number, as above.
template <int M, class A>
double gauss_jordan_inverse(const A& m, Eigen::Matrix<double, M, M>& inv) {
  const A* const ms[1] = {&m};
  Eigen::Matrix<double, M, M>* const invs[1] = {&inv};
  double rc[1];
  gauss_jordan_inverse_lanes<M, 1>(ms, invs, rc);
  return rc[0];
}

}  // namespace msph
