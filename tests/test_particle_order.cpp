// ParticleOrder (core/particle_order.hpp) renumbers fields in place by following the cycles of
// the permutation. Checked against the definition, new[k] = old[order[k]] for k < kept, on
// random orders with and without dropped particles, on the identity, on one long cycle, and on
// every field type the state holds; bad orders are refused.
#define BOOST_TEST_MODULE particle_order
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cstdint>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/particle_order.hpp"
#include "core/particle_state.hpp"
#include "core/types.hpp"

using msph::Index;
using msph::ParticleOrder;

namespace {

// The gather of the definition, into a new array.
template <class T>
std::vector<T> gathered(const std::vector<T>& v, const std::vector<Index>& order) {
  std::vector<T> out;
  for (const Index i : order) out.push_back(v[i]);
  return out;
}

// A random order of `kept` of the n particles.
std::vector<Index> random_order(std::size_t n, std::size_t kept, std::mt19937& rng) {
  std::vector<Index> all(n);
  std::iota(all.begin(), all.end(), Index{0});
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(kept);
  return all;
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_orders_match_the_gather) {
  std::mt19937 rng(7);
  for (const std::size_t n : {1u, 2u, 7u, 100u, 4096u})
    for (const double keep_fraction : {1.0, 0.9, 0.5, 0.0}) {
      const std::size_t kept = static_cast<std::size_t>(keep_fraction * n);
      const std::vector<Index> order = random_order(n, kept, rng);
      std::vector<double> v(n);
      for (auto& x : v) x = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
      const std::vector<double> expected = gathered(v, order);
      const ParticleOrder po(order, n);
      BOOST_TEST(po.kept() == kept);
      po.apply(v);
      BOOST_TEST(v == expected);
    }
}

BOOST_AUTO_TEST_CASE(identity_and_one_long_cycle) {
  const std::size_t n = 1000;
  std::vector<Index> identity(n), shift(n);
  std::iota(identity.begin(), identity.end(), Index{0});
  for (std::size_t k = 0; k < n; ++k) shift[k] = static_cast<Index>((k + 1) % n);  // one cycle of length n
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  const std::vector<int> original = v;
  ParticleOrder(identity, n).apply(v);
  BOOST_TEST(v == original);
  ParticleOrder(shift, n).apply(v);
  BOOST_TEST(v == gathered(original, shift));
}

// The state's reorder moves every field type alike (vectors, scalars, 3x3 tensors, the 16-bit
// body and material numbers, ids, internal variables, removal marks) and drops what the order
// leaves out.
BOOST_AUTO_TEST_CASE(state_fields_of_every_type) {
  const std::size_t n = 257;
  msph::ParticleState<2> s;
  s.resize(n, true);
  std::vector<double>& damage = s.require_internal("damage");
  s.removal.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = msph::Vec<2>(double(i), -double(i));
    s.m[i] = 1.0 + i;
    s.S[i] = msph::Mat3::Constant(double(i));
    s.body[i] = static_cast<std::uint16_t>(i % 3);
    s.id[i] = static_cast<Index>(1000 + i);
    damage[i] = 0.5 * i;
    s.removal[i] = static_cast<std::uint8_t>(i % 2);
  }
  std::mt19937 rng(11);
  const std::vector<Index> order = random_order(n, 200, rng);
  s.reorder(ParticleOrder(order, n));
  BOOST_TEST(s.size() == 200u);
  bool same = true;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    same = same && s.x[k] == msph::Vec<2>(double(i), -double(i)) && s.m[k] == 1.0 + i &&
           s.S[k] == msph::Mat3::Constant(double(i)) && s.body[k] == i % 3 && s.id[k] == 1000 + i &&
           s.internal.at("damage")[k] == 0.5 * i && s.removal[k] == i % 2;
  }
  BOOST_TEST(same);
}

BOOST_AUTO_TEST_CASE(bad_orders_are_refused) {
  BOOST_CHECK_THROW(ParticleOrder({0, 1, 1}, 3), std::logic_error);     // repeated
  BOOST_CHECK_THROW(ParticleOrder({0, 3}, 3), std::logic_error);        // out of range
  BOOST_CHECK_THROW(ParticleOrder({0, 1, 2, 0}, 3), std::logic_error);  // longer than the count
  std::vector<double> wrong_size(4, 0.0);
  BOOST_CHECK_THROW(ParticleOrder({1, 0, 2}, 3).apply(wrong_size), std::logic_error);
}
