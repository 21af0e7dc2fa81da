#pragma once
// Full neighbour lists in compressed-row form: row i holds every j != i that interacts with i,
// so each pair appears twice (i->j and j->i). Within a row the indices ascend.
#include <cstddef>
#include <numeric>
#include <vector>

#include "core/types.hpp"

namespace msph {

// Resizes v to n elements that the caller overwrites. Growing past the capacity frees the old
// block before the new one (with 1/32 headroom) is taken: std::vector::resize keeps both while it
// copies and takes up to twice the size, and at a neighbour rebuild that transient was the run's
// peak memory (distribution 1: 33.6 MB for a 22.4 MB candidate list, about 110 bytes per particle).
template <class T>
void resize_for_overwrite(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) {
    std::vector<T>().swap(v);
    v.reserve(n + n / 32);
  }
  v.resize(n);
}

struct NeighbourList {
  std::vector<std::size_t> offset;  // size rows+1; row i is stored in index[offset[i] .. offset[i+1])
  std::vector<Index> index;         // concatenated rows
  // Rows that fill only the start of their storage: row i is index[offset[i] .. offset[i] +
  // length[i]) for the length.size() rows that have one (a candidate list filtered in place by
  // NeighbourSearch with a skin; the storage past a row's end holds its candidates out of range).
  // Empty: every row fills its storage.
  std::vector<Index> length;

  // Contiguous view of one row.
  struct Row {
    const Index* b;
    const Index* e;
    const Index* begin() const { return b; }
    const Index* end() const { return e; }
    std::size_t size() const { return static_cast<std::size_t>(e - b); }
    bool empty() const { return b == e; }
    Index operator[](std::size_t k) const { return b[k]; }
  };

  // Number of rows n.
  std::size_t size() const {
    if (!length.empty()) return length.size();
    return offset.empty() ? 0 : offset.size() - 1;
  }
  // Entries of the first `rows` rows.
  std::size_t pairs(std::size_t rows) const {
    if (length.empty()) return offset.empty() ? 0 : offset[rows];
    return std::accumulate(length.begin(), length.begin() + static_cast<std::ptrdiff_t>(rows), std::size_t{0});
  }
  // Total entries (twice the number of distinct pairs).
  std::size_t pairs() const { return pairs(size()); }

  Row row(std::size_t i) const {
    const Index* b = index.data() + offset[i];
    return Row{b, length.empty() ? index.data() + offset[i + 1] : b + length[i]};
  }
};

}  // namespace msph
