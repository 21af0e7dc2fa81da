#pragma once
// The outcome of a collocated boundary-value problem (msph/poisson_collocation.hpp,
// msph/elastostatic_collocation.hpp): nodal solution, sizes, timings, operator levels, and the
// error norms against a manufactured solution.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "msph/fallback_counts.hpp"
#include "msph/sparse_solver.hpp"

namespace msph {

struct CollocationSolution {
  Eigen::VectorXd u;              // nodal unknowns (layout given by the problem)
  SparseSolveResult solver;       // status, factor/solve times, residual
  double assembly_seconds = 0.0;  // neighbour search + operators + global matrix
  std::size_t unknowns = 0;
  std::size_t nonzeros = 0;     // of the global matrix
  FallbackCounts levels;        // MSPH correction level per particle
  double rcond_min_seen = 1.0;  // smallest condition estimate of the levels used
};

// Solves the assembled global system A u = b with the chosen sparse solver and records it: the
// assembly time from t0 (the start of the neighbour search) to here, the sizes, and the
// correction levels and smallest condition estimate of the operators ops (a SparseOperators).
template <class Operators>
CollocationSolution solve_collocation(const SparseColMatrix& A, const Eigen::VectorXd& b, const Operators& ops,
                                      std::chrono::steady_clock::time_point t0, SparseSolverKind solver) {
  CollocationSolution s;
  s.assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.unknowns = static_cast<std::size_t>(A.rows());
  s.nonzeros = static_cast<std::size_t>(A.nonZeros());
  s.levels = ops.levels;
  s.rcond_min_seen = ops.rcond_min_seen;
  s.solver = solve_sparse(A, b, solver);
  s.u = s.solver.x;
  return s;
}

// Discrete error norms of nodal values against exact nodal values (equal particle volumes, so
// unweighted): relative RMS |e|_2 / |u|_2 and relative maximum max|e| / max|u|.
struct ErrorNorms {
  double l2 = 0.0;
  double max = 0.0;
};

inline ErrorNorms relative_errors(const Eigen::VectorXd& computed, const Eigen::VectorXd& exact) {
  ErrorNorms e;
  const Eigen::VectorXd d = computed - exact;
  e.l2 = d.norm() / exact.norm();
  e.max = d.lpNorm<Eigen::Infinity>() / exact.lpNorm<Eigen::Infinity>();
  return e;
}

}  // namespace msph
