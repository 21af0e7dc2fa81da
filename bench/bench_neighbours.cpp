// Neighbour search cost: CellList::build plus CellList::neighbours on jittered lattices in 2D and
// 3D (spacing dx = 10 um, jitter +-0.2 dx per axis, h = 1.2 dx, kappa = 2), from 1e4 to 1e6
// particles, for three particle orders:
//   lattice   generation order (axis 0 fastest), already fairly local
//   shuffled  random permutation, no locality
//   cell      reordered by a prior CellList::cell_order (cell-major)
// Each configuration is run once untimed (buffers reach their steady size) and then timed with
// std::chrono; the repeat with the smallest build + query time is reported.
//
// Usage: bench_neighbours [max_n [threads ...]]   (default 1000000, threads 1 and omp max)
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_arguments.hpp"
#include "core/cell_list.hpp"
#include "core/domain.hpp"
#include "core/neighbour_list.hpp"
#include "core/types.hpp"

namespace {

using Clock = std::chrono::steady_clock;

template <int Dim>
struct Particles {
  std::vector<msph::Vec<Dim>> x;
  std::vector<double> h;
};

template <int Dim>
Particles<Dim> jittered_lattice(std::size_t target, double dx, unsigned seed) {
  const auto side = static_cast<std::size_t>(std::lround(std::pow(double(target), 1.0 / Dim)));
  std::size_t n = 1;
  for (int a = 0; a < Dim; ++a) n *= side;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Particles<Dim> p;
  p.x.resize(n);
  p.h.assign(n, 1.2 * dx);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t rest = k;
    for (int a = 0; a < Dim; ++a) {
      p.x[k][a] = dx * (double(rest % side) + jitter(rng));
      rest /= side;
    }
  }
  return p;
}

template <int Dim>
Particles<Dim> permuted(const Particles<Dim>& p, const std::vector<msph::Index>& order) {
  Particles<Dim> q;
  q.x.reserve(order.size());
  q.h.reserve(order.size());
  for (msph::Index i : order) {
    q.x.push_back(p.x[i]);
    q.h.push_back(p.h[i]);
  }
  return q;
}

struct Timing {
  double build_ms = 0.0;
  double query_ms = 0.0;
  double total_ms() const { return build_ms + query_ms; }
};

template <int Dim>
Timing best_of(const Particles<Dim>& p, double kappa, int repeats, std::size_t& pairs) {
  const msph::Domain<Dim> domain;  // non-periodic, unbounded
  msph::CellList<Dim> cells;
  msph::NeighbourList list;
  cells.build(p.x, p.h, kappa, domain);
  cells.neighbours(list);
  Timing best{1e300, 0.0};
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    cells.build(p.x, p.h, kappa, domain);
    const auto t1 = Clock::now();
    cells.neighbours(list);
    const auto t2 = Clock::now();
    const Timing t{std::chrono::duration<double, std::milli>(t1 - t0).count(),
                   std::chrono::duration<double, std::milli>(t2 - t1).count()};
    if (t.total_ms() < best.total_ms()) best = t;
  }
  pairs = list.pairs();
  return best;
}

template <int Dim>
void run(const std::vector<std::size_t>& sizes, const std::vector<int>& threads) {
  const double dx = 1e-5;
  const double kappa = 2.0;
  for (std::size_t target : sizes) {
    const Particles<Dim> lattice = jittered_lattice<Dim>(target, dx, 1234);
    const std::size_t n = lattice.x.size();

    std::vector<msph::Index> shuffle(n);
    std::iota(shuffle.begin(), shuffle.end(), msph::Index{0});
    std::mt19937_64 rng(99);
    std::shuffle(shuffle.begin(), shuffle.end(), rng);
    const Particles<Dim> shuffled = permuted(lattice, shuffle);

    msph::CellList<Dim> cells;
    cells.build(shuffled.x, shuffled.h, kappa, msph::Domain<Dim>{});
    const Particles<Dim> cell_ordered = permuted(shuffled, cells.cell_order());

    const int repeats = n <= 100000 ? 7 : 3;
    const std::pair<const char*, const Particles<Dim>*> orders[] = {
        {"lattice", &lattice}, {"shuffled", &shuffled}, {"cell", &cell_ordered}};
    for (int nt : threads) {
      omp_set_num_threads(nt);
      for (const auto& [name, particles] : orders) {
        std::size_t pairs = 0;
        const Timing t = best_of(*particles, kappa, repeats, pairs);
        std::printf("%3d  %-8s %9zu %10.2f %10.2f %10.2f %10.1f %8.2f %7d\n", Dim, name, n,
                    t.build_ms, t.query_ms, t.total_ms(), 1e6 * t.total_ms() / double(n),
                    double(pairs) / double(n), nt);
        std::fflush(stdout);
      }
    }
  }
}

constexpr msph::bench::Arguments args{"bench_neighbours", "usage: bench_neighbours [max_n [threads ...]]"};

}  // namespace

int main(int argc, char** argv) {
  std::size_t max_n = 1000000;
  if (argc > 1) max_n = std::size_t(args.whole_number("max_n", argv[1], 10000));
  std::vector<int> threads;
  for (int k = 2; k < argc; ++k) threads.push_back(int(args.whole_number("threads", argv[k])));
  if (threads.empty()) {
    threads.push_back(1);
    if (omp_get_max_threads() > 1) threads.push_back(omp_get_max_threads());
  }
  std::vector<std::size_t> sizes;
  for (std::size_t n : {10000u, 30000u, 100000u, 300000u, 1000000u})
    if (n <= max_n) sizes.push_back(n);

  std::printf(
      "CellList build + neighbours, jittered lattice, h = 1.2 dx, kappa = 2, best of "
      "7 (n <= 1e5) or 3 repeats after one untimed run\n");
  std::printf(
      "dim  order            n   build ms   query ms   total ms  ns/part  pairs/p threads\n");
  run<2>(sizes, threads);
  run<3>(sizes, threads);
  return 0;
}
