// Cell-linked-list neighbour search; algorithm and criterion are described in cell_list.hpp.
#include "core/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace msph {

namespace {

[[noreturn]] void invalid(const std::string& what) {
  throw std::invalid_argument("CellList::build: " + what);
}

}  // namespace

template <int Dim>
void CellList<Dim>::build(const std::vector<Vec<Dim>>& x, const std::vector<double>& h,
                          double kappa, const Domain<Dim>& domain) {
  const std::size_t n = x.size();
  if (h.size() != n) {
    std::ostringstream msg;
    msg << "x has " << n << " entries but h has " << h.size();
    invalid(msg.str());
  }
  if (n >= std::numeric_limits<Index>::max()) invalid("too many particles for msph::Index");
  if (!(kappa > 0.0) || !std::isfinite(kappa)) invalid("kappa must be positive and finite");
  // The Domain default bounds +-1e300 stand for an unbounded axis.
  constexpr double unbounded = 1e300;
  for (int a = 0; a < Dim; ++a) {
    if (domain.periodic[a] && !(std::abs(domain.lower[a]) < unbounded &&
                                std::abs(domain.upper[a]) < unbounded && domain.length(a) > 0.0)) {
      std::ostringstream msg;
      msg << "periodic axis " << a << " needs finite bounds (|bound| < 1e300) with upper > lower";
      invalid(msg.str());
    }
  }

  domain_ = domain;
  half_kappa_ = 0.5 * kappa;

  // Bounding box (non-periodic axes), max(h), and a count of invalid entries.
  const auto sn = static_cast<std::int64_t>(n);
  double lo[Dim];
  double hi[Dim];
  for (int a = 0; a < Dim; ++a) {
    lo[a] = std::numeric_limits<double>::infinity();
    hi[a] = -std::numeric_limits<double>::infinity();
  }
  double h_max = 0.0;
  std::int64_t n_bad = 0;
  std::int64_t n_outside = 0;  // outside [lower, upper) on a periodic axis
#pragma omp parallel for schedule(static) reduction(min : lo[:Dim]) reduction(max : hi[:Dim]) \
    reduction(max : h_max) reduction(+ : n_bad, n_outside)
  for (std::int64_t i = 0; i < sn; ++i) {
    const Vec<Dim>& xi = x[static_cast<std::size_t>(i)];
    const double hi_ = h[static_cast<std::size_t>(i)];
    bool ok = hi_ > 0.0 && std::isfinite(hi_);
    bool outside = false;
    for (int a = 0; a < Dim; ++a) {
      ok = ok && std::isfinite(xi[a]);
      lo[a] = std::min(lo[a], xi[a]);
      hi[a] = std::max(hi[a], xi[a]);
      outside =
          outside || (domain.periodic[a] && !(xi[a] >= domain.lower[a] && xi[a] < domain.upper[a]));
    }
    n_outside += outside;
    if (ok) {
      h_max = std::max(h_max, hi_);
    } else {
      ++n_bad;
    }
  }
  if (n_bad > 0) {
    std::ostringstream msg;
    msg << n_bad << " particle(s) with non-finite position or non-positive / non-finite h";
    invalid(msg.str());
  }

  support_ = kappa * h_max;
  if (n > 0 && !(support_ > 0.0 && std::isfinite(support_)))
    invalid("kappa * max(h) is not a positive finite number");

  // Bin geometry. `extent` is the binned length on a non-periodic axis.
  double extent[Dim];
  const double min_width = support_ * (1.0 + width_margin);
  for (int a = 0; a < Dim; ++a) {
    if (domain.periodic[a]) {
      const double L = domain.length(a);
      if (n > 0 && !(L >= 2.0 * support_)) {
        std::ostringstream msg;
        msg << "periodic axis " << a << " has length " << L
            << " m, less than twice the cell size kappa*max(h) = " << support_
            << " m; enlarge the periodic box or reduce h";
        invalid(msg.str());
      }
      extent[a] = L;
      origin_[a] = domain.lower[a];
      const double fit = n > 0 ? std::floor(L / min_width) : 1.0;
      ncell_[a] =
          static_cast<std::size_t>(std::clamp(fit, 1.0, static_cast<double>(max_cells_per_axis)));
      width_[a] = L / static_cast<double>(ncell_[a]);
    } else {
      extent[a] = n > 0 ? hi[a] - lo[a] : 0.0;
      origin_[a] = n > 0 ? lo[a] : 0.0;
      width_[a] = n > 0 ? std::max(min_width, extent[a] * (1.0 + width_margin) /
                                                  static_cast<double>(max_cells_per_axis - 1))
                        : 1.0;
      ncell_[a] = static_cast<std::size_t>(std::floor(extent[a] / width_[a])) + 1;
    }
  }

  // Cap the dense bin array at max(4 n, 4096) entries by widening all bins together.
  const std::size_t max_cells = std::max<std::size_t>(4 * n, 4096);
  auto count_cells = [&] {
    double total = 1.0;
    for (int a = 0; a < Dim; ++a) total *= static_cast<double>(ncell_[a]);
    return total;
  };
  for (double total = count_cells(); total > static_cast<double>(max_cells);
       total = count_cells()) {
    const double grow = std::max(1.05, std::pow(total / static_cast<double>(max_cells), 1.0 / Dim));
    for (int a = 0; a < Dim; ++a) {
      if (domain.periodic[a]) {
        const double fit = std::floor(static_cast<double>(ncell_[a]) / grow);
        ncell_[a] = static_cast<std::size_t>(std::max(fit, 1.0));
        width_[a] = extent[a] / static_cast<double>(ncell_[a]);
      } else {
        width_[a] *= grow;
        ncell_[a] = static_cast<std::size_t>(std::floor(extent[a] / width_[a])) + 1;
      }
    }
  }

  // Fixed images (see candidate_ranges): with all positions in [lower, upper) and n_a >= 5 bins,
  // a pair from bins adjacent without wrapping has |d_a| <= 2 w_a <= 0.4 L_a, so
  // nearbyint(d_a / L_a) = 0, and a pair from bins adjacent across the face has
  // 0.6 L_a <= |d_a| < L_a, so nearbyint(d_a / L_a) = +-1 with the sign of the wrap.
  fixed_images_ = n_outside == 0;
  for (int a = 0; a < Dim; ++a)
    if (domain.periodic[a] && ncell_[a] < 5) fixed_images_ = false;
  for (int code = 0; code < 27; ++code) {
    int digits = code;
    for (int a = 0; a < Dim; ++a) {
      const int s = digits % 3 - 1;
      digits /= 3;
      image_shift_[code][a] = domain.periodic[a] ? s * domain.length(a) : 0.0;
    }
  }

  total_cells_ = 1;
  for (int a = 0; a < Dim; ++a) {
    stride_[a] = total_cells_;
    total_cells_ *= ncell_[a];
    inv_width_[a] = 1.0 / width_[a];
  }

  // Bin of every particle: floor((x - origin) / w) per axis, clamped into [0, n_a - 1] (the
  // clamp only acts on rounding at the upper face); on periodic axes a position outside
  // [lower, upper) is wrapped first.
  cell_of_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < sn; ++i) {
    const Vec<Dim>& xi = x[static_cast<std::size_t>(i)];
    std::size_t cell = 0;
    for (int a = 0; a < Dim; ++a) {
      double xa = xi[a];
      if (domain_.periodic[a] && !(xa >= domain_.lower[a] && xa < domain_.upper[a])) {
        const double L = domain_.length(a);
        xa -= L * std::floor((xa - domain_.lower[a]) / L);
      }
      const double q = (xa - origin_[a]) * inv_width_[a];
      std::size_t c = q > 0.0 ? static_cast<std::size_t>(q) : 0;
      c = std::min(c, ncell_[a] - 1);
      cell += c * stride_[a];
    }
    cell_of_[static_cast<std::size_t>(i)] = static_cast<Index>(cell);
  }

  // Stable counting sort by bin: cell_start_ first counts, then holds bin ends while scattering,
  // then is shifted back to bin starts.
  cell_start_.assign(total_cells_ + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < total_cells_; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[cell_start_[cell_of_[i]]++] = static_cast<Index>(i);
  for (std::size_t c = total_cells_; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;

  xs_.resize(n);
  hs_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < sn; ++k) {
    const std::size_t i = order_[static_cast<std::size_t>(k)];
    xs_[static_cast<std::size_t>(k)] = x[i];
    hs_[static_cast<std::size_t>(k)] = h[i];
  }
}

template <int Dim>
int CellList<Dim>::candidate_ranges(std::size_t c, std::array<Range, 27>& ranges) const {
  std::array<std::size_t, Dim> m{};
  for (int a = 0; a < Dim; ++a) m[a] = (c / stride_[a]) % ncell_[a];

  // Adjacent bins with their shift code: s_a = -1 where the -1 neighbour wraps to the upper
  // face, +1 where the +1 neighbour wraps to the lower face, 0 otherwise.
  std::array<std::pair<std::size_t, int>, 27> adj{};
  int n_adj = 0;
  int combinations = 1;
  for (int a = 0; a < Dim; ++a) combinations *= 3;
  for (int t = 0; t < combinations; ++t) {
    std::size_t bin = 0;
    int code = 0;
    int digit_weight = 1;
    bool inside = true;
    int digits = t;
    for (int a = 0; a < Dim && inside; ++a) {
      const auto na = static_cast<std::int64_t>(ncell_[a]);
      const int o = digits % 3 - 1;
      digits /= 3;
      std::int64_t j = static_cast<std::int64_t>(m[a]) + o;
      int s = 0;
      if (j < 0 || j >= na) {
        if (domain_.periodic[a]) {
          s = j < 0 ? -1 : 1;
          j = (j + na) % na;
        } else {
          inside = false;
        }
      }
      bin += static_cast<std::size_t>(j) * stride_[a];
      code += (s + 1) * digit_weight;
      digit_weight *= 3;
    }
    if (inside) adj[n_adj++] = {bin, fixed_images_ ? code : pair_by_pair_image};
  }
  std::sort(adj.begin(), adj.begin() + n_adj);
  // A bin reached twice (1 or 2 bins on a periodic axis; only without fixed images) is kept once.
  n_adj = static_cast<int>(
      std::unique(adj.begin(), adj.begin() + n_adj,
                  [](const auto& p, const auto& q) { return p.first == q.first; }) -
      adj.begin());

  int n_ranges = 0;
  for (int b = 0; b < n_adj;) {
    int e = b + 1;
    while (e < n_adj && adj[e].first == adj[e - 1].first + 1 && adj[e].second == adj[b].second) ++e;
    const Index first = cell_start_[adj[b].first];
    const Index last = cell_start_[adj[e - 1].first + 1];
    if (first < last) ranges[n_ranges++] = Range{first, last, adj[b].second};
    b = e;
  }
  return n_ranges;
}

template <int Dim>
template <bool Periodic, bool Fill>
void CellList<Dim>::sweep(NeighbourList& out) const {
  const auto n_cells = static_cast<std::int64_t>(total_cells_);
  const Index* const start = cell_start_.data();
  const Index* const order = order_.data();
  const Vec<Dim>* const xs = xs_.data();
  const double* const hs = hs_.data();
  const double half_kappa = half_kappa_;
  std::size_t* const offset = out.offset.data();
  Index* const index = out.index.data();

  enum class Image { none, fixed, pair_by_pair };

#pragma omp parallel
  {
    // Fill: partners are written unconditionally at the running count, which only advances on
    // acceptance (no data-dependent branch); this needs one spare slot, hence a scratch row, on
    // the stack for the usual candidate counts (about 50 in 2D, 400 in 3D).
    std::array<Index, 2048> scratch_local;
    std::vector<Index> scratch_large;

#pragma omp for schedule(dynamic, 16)
    for (std::int64_t cs = 0; cs < n_cells; ++cs) {
      const auto c = static_cast<std::size_t>(cs);
      const Index first = start[c];
      const Index last = start[c + 1];
      if (first == last) continue;
      std::array<Range, 27> ranges;
      const int n_ranges = candidate_ranges(c, ranges);
      Index* buffer = scratch_local.data();
      if constexpr (Fill) {
        std::size_t candidates = 0;
        for (int b = 0; b < n_ranges; ++b) candidates += ranges[b].last - ranges[b].first;
        if (candidates > scratch_local.size()) {
          if (scratch_large.size() < candidates) scratch_large.resize(candidates);
          buffer = scratch_large.data();
        }
      }

      for (Index p = first; p < last; ++p) {
        const Vec<Dim> xp = xs[p];
        const double hp = hs[p];
        std::size_t count = 0;
        // Tests the candidates of one range. The separation is Domain::separation(xp, x_k):
        // with a fixed image it is evaluated as (xp - x_k) - s L, the same operations that
        // separation performs once nearbyint(d / L) = s is known.
        auto scan = [&](const Range& range, auto image_kind) {
          constexpr Image kind = decltype(image_kind)::value;
          const Vec<Dim> shift =
              kind == Image::fixed ? image_shift_[range.image] : Vec<Dim>::Zero().eval();
          for (Index k = range.first; k < range.last; ++k) {
            Vec<Dim> d;
            if constexpr (kind == Image::none) {
              d = xp - xs[k];
            } else if constexpr (kind == Image::fixed) {
              d = (xp - xs[k]) - shift;
            } else {
              d = domain_.separation(xp, xs[k]);
            }
            const double r = half_kappa * (hp + hs[k]);
            const bool accept = (d.squaredNorm() < r * r) & (k != p);
            if constexpr (Fill) buffer[count] = order[k];
            count += accept;
          }
        };
        for (int b = 0; b < n_ranges; ++b) {
          const Range& range = ranges[b];
          if (!Periodic || range.image == unshifted) {
            scan(range, std::integral_constant<Image, Image::none>{});
          } else if (range.image == pair_by_pair_image) {
            scan(range, std::integral_constant<Image, Image::pair_by_pair>{});
          } else {
            scan(range, std::integral_constant<Image, Image::fixed>{});
          }
        }
        const Index i = order[p];
        if constexpr (Fill) {
          // Ranges ascend, so for cell-ordered particles the row is already sorted.
          Index* const row = index + offset[i];
          std::copy(buffer, buffer + count, row);
          if (!std::is_sorted(row, row + count)) std::sort(row, row + count);
        } else {
          offset[i + 1] = count;
        }
      }
    }
  }
}

template <int Dim>
void CellList<Dim>::neighbours(NeighbourList& out) const {
  const std::size_t n = order_.size();
  out.offset.resize(n + 1);
  out.offset[0] = 0;
  out.length.clear();  // full rows
  const bool periodic = domain_.any_periodic();

  if (periodic) {
    sweep<true, false>(out);
  } else {
    sweep<false, false>(out);
  }
  for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];

  resize_for_overwrite(out.index, out.offset[n]);
  if (periodic) {
    sweep<true, true>(out);
  } else {
    sweep<false, true>(out);
  }
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace msph
