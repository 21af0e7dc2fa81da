#pragma once
// A renumbering of the particles (spatial reordering by cells, removal of eroded particles),
// applied in place to every per-particle array.
//
// New position k holds old particle order[k], for k < kept(); an order shorter than the particle
// count drops the particles it does not name. The renumbering is applied by following the cycles
// of the full permutation (the order, then the dropped particles in increasing index, which end
// up past kept() and are cut off by the resize), holding one element aside per cycle. So a
// reordering needs no second copy of any field. A gather into a scratch array per field type
// held, at each reordering, a full copy of each type at once (the 3x3 tensors 72 B per
// particle, about 100 B in all), and that transient was the run's peak memory (issue #8: under
// 1 KB per particle). The moved values are the same bits, so runs are unchanged.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace msph {

class ParticleOrder {
 public:
  // `order`: the old index of each new position (distinct indices below `count`).
  ParticleOrder(std::vector<Index> order, std::size_t count) : perm_(std::move(order)), kept_(perm_.size()) {
    if (kept_ > count) throw std::logic_error("ParticleOrder: order longer than the particle count");
    std::vector<std::uint8_t> mark(count, 0);
    for (const Index i : perm_) {
      if (i >= count || mark[i]) throw std::logic_error("ParticleOrder: order is not a list of distinct particles");
      mark[i] = 1;
    }
    for (std::size_t i = 0; i < count; ++i)
      if (!mark[i]) perm_.push_back(static_cast<Index>(i));
    // One start per cycle longer than one (mark reused: 1 = visited).
    std::fill(mark.begin(), mark.end(), 0);
    for (std::size_t i = 0; i < count; ++i) {
      if (mark[i]) continue;
      std::size_t length = 0;
      for (std::size_t k = i; !mark[k]; k = perm_[k], ++length) mark[k] = 1;
      if (length > 1) cycle_starts_.push_back(static_cast<Index>(i));
    }
  }

  std::size_t kept() const { return kept_; }
  std::size_t count() const { return perm_.size(); }

  // v_new[k] = v_old[perm[k]] for every k, in place, then v cut to kept() entries. An empty
  // (unallocated) field stays empty.
  template <class T>
  void apply(std::vector<T>& v) const {
    if (v.empty()) return;
    if (v.size() != perm_.size())
      throw std::logic_error("ParticleOrder::apply: field of " + std::to_string(v.size()) + " entries, " +
                             std::to_string(perm_.size()) + " particles");
    for (const Index start : cycle_starts_) {
      T held = std::move(v[start]);
      std::size_t k = start;
      for (std::size_t next = perm_[k]; next != start; next = perm_[k]) {
        v[k] = std::move(v[next]);
        k = next;
      }
      v[k] = std::move(held);
    }
    v.resize(kept_);
  }

 private:
  std::vector<Index> perm_;          // full permutation of 0 .. count-1 (the order first)
  std::vector<Index> cycle_starts_;  // the first index of each cycle of length > 1
  std::size_t kept_;
};

}  // namespace msph
