// NeighbourSearch with a skin (candidate rows filtered every evaluation) against a fresh cell
// search every evaluation (skin 0): after every small move of the particles the two lists must
// be the same, row by row and entry by entry. The configuration is chosen to reach the corners
// of the filter (core/neighbour_search.hpp: filter_rows, copy_kept): a symmetry plane and a wall
// with their corner ghosts (the wall's ghosts switch on and off with the sign of p), rows of
// every length, runs of empty rows (isolated particles) that end at and straddle the boundaries
// of the copy's chunks of 1024 rows and the last row, rebuilds of the candidates, and 1 and 2
// threads.
#define BOOST_TEST_MODULE neighbour_skin
#include <omp.h>

#include <boost/test/unit_test.hpp>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "core/domain.hpp"
#include "core/neighbour_search.hpp"
#include "core/particle_state.hpp"

using msph::Index;
using msph::MirrorPlane;
using msph::NeighbourSearch;
using msph::ParticleState;
using msph::Vec;

namespace {

constexpr double dx = 1.0e-3;

// A jittered 60 x 60 block in the quadrant x, y > 0 (next to both planes), with isolated
// particles (no neighbour at all) at the index ranges [1000, 1024), [2040, 2060) and the last 37.
ParticleState<2> configuration(std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx);
  const std::size_t n = 3600 + 24 + 20 + 37;
  ParticleState<2> s;
  s.resize(n, false);
  std::size_t lattice = 0, isolated = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool alone = (i >= 1000 && i < 1024) || (i >= 2040 && i < 2060) || i >= n - 37;
    if (alone) {
      s.x[i] = Vec<2>(200 * dx + 10 * dx * static_cast<double>(isolated++), 30 * dx);
    } else {
      const std::size_t a = lattice % 60, b = lattice / 60;
      ++lattice;
      s.x[i] = Vec<2>((0.5 + static_cast<double>(a)) * dx + jitter(rng), (0.5 + static_cast<double>(b)) * dx + jitter(rng));
    }
    s.h[i] = 1.3 * dx;
    s.p[i] = 1.0;
  }
  return s;
}

// Row entry j as the test compares it: a real particle by index, a ghost by its source and
// planes (the two searches number their ghosts differently: the skin makes more of them).
std::int64_t key(const NeighbourSearch<2>& nb, Index j) {
  if (j < nb.real_count()) return static_cast<std::int64_t>(j);
  const std::size_t g = j - nb.real_count();
  return -1 - static_cast<std::int64_t>(nb.ghost_source(g)) * 8 - static_cast<std::int64_t>(nb.ghost_planes(g));
}

void require_same_lists(const NeighbourSearch<2>& exact, const NeighbourSearch<2>& skin, int move) {
  const auto& a = exact.list();
  const auto& b = skin.list();
  const std::size_t n = exact.real_count();  // (the exact search also has rows for its ghosts)
  BOOST_REQUIRE_EQUAL(skin.real_count(), n);
  BOOST_REQUIRE(a.size() >= n && b.size() >= n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ra = a.row(i), rb = b.row(i);
    BOOST_REQUIRE_MESSAGE(ra.size() == rb.size(), "move " << move << ", row " << i << ": " << ra.size()
                                                          << " neighbours exactly, " << rb.size() << " with the skin");
    for (std::size_t k = 0; k < ra.size(); ++k)
      BOOST_REQUIRE_MESSAGE(key(exact, ra[k]) == key(skin, rb[k]), "move " << move << ", row " << i << ", entry " << k);
  }
}

void run(int threads) {
  omp_set_num_threads(threads);
  std::mt19937 rng(7);
  ParticleState<2> s = configuration(rng);
  const std::vector<MirrorPlane> planes{{0, 0.0, false}, {1, 0.0, true}};
  msph::Domain<2> domain;
  NeighbourSearch<2> exact(domain, 2.0, planes), skin(domain, 2.0, planes);
  skin.set_skin(0.3);
  std::uniform_real_distribution<double> step(-0.04 * dx, 0.04 * dx), grow(0.998, 1.002), sign(-1.0, 1.0);
  std::size_t empty = 0;
  for (int move = 0; move < 40; ++move) {
    exact.prepare(s, 0.0);
    skin.prepare(s, 0.0);
    require_same_lists(exact, skin, move);
    for (std::size_t i = 0; i < s.size(); ++i) empty += exact.list().row(i).empty();
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.x[i] += Vec<2>(step(rng), step(rng));
      s.h[i] *= grow(rng);
      s.p[i] = sign(rng);  // the wall mirrors only particles in compression
    }
  }
  BOOST_TEST(empty >= 40u * 81u);  // the isolated particles' rows stayed empty
  BOOST_TEST(skin.builds() > 1u);   // the candidates were rebuilt on the way
  BOOST_TEST(skin.builds() < 40u);  // and reused in between
  BOOST_TEST(skin.ghost_count() > 0u);
}

}  // namespace

BOOST_AUTO_TEST_CASE(skin_lists_equal_exact_lists_one_thread) { run(1); }
BOOST_AUTO_TEST_CASE(skin_lists_equal_exact_lists_two_threads) { run(2); }
