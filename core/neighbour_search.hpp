#pragma once
// The neighbour search as a package: at the start of every evaluation it bins the particles and
// fills the full neighbour lists that every loop of that evaluation reuses (both schemes, the
// boundary treatments, the diagnostics). Pair criterion: |x_i - x_j| < kappa (h_i + h_j) / 2.
//
// Mirror planes (Libersky et al. 1993, ghost particles): for each plane x_a = c, every particle
// (and every ghost of the planes before it, for the corners where planes meet)
// j within kappa max(h) of the plane gets a ghost at its reflection, x'_a = 2c - x_a, with the
// reflected velocity (v'_a = -v_a) and stress (T'_bc = s_b s_c T_bc, s_a = -1, else +1). Ghosts
// are indices n .. n+g-1 of the neighbour lists; the rows of the n real particles include them.
// Planes serve as the axis of the axisymmetric mode (r = 0), symmetry planes, and rigid
// frictionless walls; a wall mirrors only particles in compression (p >= 0), so that it pushes
// and never pulls.
//
// Candidate lists with a skin (scheme.neighbour_skin = s > 0; Verlet 1967, Phys. Rev. 159:98,
// the "neighbour list" with a shell): the cells are binned, and the ghosts made, for the
// enlarged smoothing lengths H_i = (1 + s) h_i at positions x0, and kept as candidate lists
// while every particle satisfies
//   |x_i - x0_i| + (kappa/2) h_i <= (kappa/2) H0_i,
// which guarantees that every pair within kappa (h_i + h_j) / 2 now was within
// kappa (H0_i + H0_j) / 2 at the build (triangle inequality, summed over i and j; ghosts move
// with their sources). Each evaluation then only refreshes the ghost positions and filters the
// candidates by the exact criterion above (and the walls' p >= 0 rule), in place: each candidate
// row holds the partners in range first, ascending, then the others, ascending, and the list's
// row is its first part (NeighbourList::length), so that no second copy of the pairs is kept.
// The filtered rows are the rows a rebuild would give, in the same ascending order, so a run
// with a skin has the same bits as one without (asserted in test_restart). The trade: a filter
// pass over (1 + s)^d times the pairs per evaluation instead of a cell sweep, and a rebuild when
// the fastest particle has moved (kappa/2) s h.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "core/cell_list.hpp"
#include "core/domain.hpp"
#include "core/neighbour_list.hpp"
#include "core/package.hpp"

namespace msph {

struct MirrorPlane {
  int axis = 0;
  double position = 0.0;
  bool wall = false;
};

template <int Dim>
class NeighbourSearch final : public Package<Dim> {
 public:
  NeighbourSearch(const Domain<Dim>& domain, double kappa, std::vector<MirrorPlane> planes = {})
      : domain_(domain), kappa_(kappa), planes_(std::move(planes)) {}
  std::string name() const override { return "neighbours"; }

  void prepare(ParticleState<Dim>& s, double /*t*/) override {
    if (domain_.any_periodic())
      for (auto& x : s.x) domain_.wrap(x);
    if (skin_ > 0.0) {
      if (!(valid_ && s.size() == n_ && candidates_valid(s))) build(s);
      refresh_ghosts(s);
      filter();
    } else {
      build(s);
    }
    if (separate_bodies_) split_by_body(s);
  }

  // Candidate lists kept while the particles stay within the skin (see the header); 0: a new
  // cell search every evaluation.
  void set_skin(double skin) {
    skin_ = skin;
    valid_ = false;
  }
  double skin() const { return skin_; }
  // Cell searches made so far (every evaluation without a skin).
  std::size_t builds() const { return builds_; }

  void on_reorder(const ParticleOrder& /*order*/) override { valid_ = false; }

  // Bodies that meet through a contact model rather than the SPH sums (scheme.contact =
  // "penalty"): list() then keeps the pairs of one body (and the ghosts of that body), and
  // contact_list() the pairs of particles of different bodies.
  void set_separate_bodies(bool on) { separate_bodies_ = on; }
  bool separate_bodies() const { return separate_bodies_; }
  const NeighbourList& contact_list() const { return contact_; }

  const NeighbourList& list() const { return separate_bodies_ ? same_ : list_; }
  // Bytes the lists hold as stored: every candidate with a skin, the row lengths, and the
  // per-body and contact lists when bodies are separated.
  std::size_t list_bytes() const {
    std::size_t bytes = 0;
    for (const NeighbourList* l : {&list_, &same_, &contact_})
      bytes += (l->index.size() + l->length.size()) * sizeof(Index) + l->offset.size() * sizeof(std::size_t);
    return bytes;
  }
  const Domain<Dim>& domain() const { return domain_; }
  double kappa() const { return kappa_; }
  const std::vector<MirrorPlane>& planes() const { return planes_; }

  // Real particles, ghosts, and the position of neighbour index j (real or ghost).
  std::size_t real_count() const { return n_; }
  std::size_t ghost_count() const { return src_.size(); }
  const Vec<Dim>& position(const ParticleState<Dim>& s, std::size_t j) const {
    return j < n_ ? s.x[j] : xe_[j];
  }
  // The same for every j at once, for the pair loops of the evaluation that follows prepare():
  // xe_ holds the current positions of particles and ghosts whenever there are ghosts or a skin.
  const Vec<Dim>* positions(const ParticleState<Dim>& s) const { return xe_.empty() ? s.x.data() : xe_.data(); }
  // Source particle of ghost g (g = j - n) and the planes it is mirrored across (bit k: plane k).
  Index ghost_source(std::size_t g) const { return src_[g]; }
  std::uint32_t ghost_planes(std::size_t g) const { return mask_[g]; }

  // Extends a per-particle field to the ghosts: out[0..n) = in, out[n+g] = in[src] reflected
  // across each plane of the ghost in turn (reflect(value, plane)).
  template <class T, class Reflect>
  void extend(const std::vector<T>& in, std::vector<T>& out, Reflect&& reflect) const {
    out.resize(n_ + src_.size());
    const T* const from = in.data();
    T* const to = out.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n_; ++i) to[i] = from[i];
    for (std::size_t g = 0; g < src_.size(); ++g) {
      T v = in[src_[g]];
      for (std::size_t k = 0; k < planes_.size(); ++k)
        if (mask_[g] & (1u << k)) v = reflect(v, planes_[k]);
      out[n_ + g] = v;
    }
  }
  template <class T>
  void extend(const std::vector<T>& in, std::vector<T>& out) const {
    extend(in, out, [](const T& v, const MirrorPlane&) { return v; });
  }

 private:
  // Cell search into list_: ghosts of every plane, then the lists for h (no skin) or the
  // candidates for H = (1 + skin) h, whose positions and h are kept as x0_, h0_ (each real
  // particle's row then starts as all of its candidates, for filter() to split).
  void build(const ParticleState<Dim>& s) {
    ++builds_;
    n_ = s.size();
    src_.clear();
    mask_.clear();
    const double grow = 1.0 + skin_;
    const bool candidates = skin_ > 0.0;
    if (candidates) {
      x0_.assign(s.x.begin(), s.x.end());
      h0_.assign(s.h.begin(), s.h.end());
      valid_ = true;
    }
    if (planes_.empty() && !candidates) {
      xe_.clear();  // positions() then reads s.x
      cells_.build(s.x, s.h, kappa_, domain_);
    } else {
      const double hmax = n_ ? *std::max_element(s.h.begin(), s.h.end()) : 0.0;
      const double reach = kappa_ * (candidates ? grow * hmax : hmax);
      xe_.assign(s.x.begin(), s.x.end());
      he_.assign(s.h.begin(), s.h.end());
      // Plane by plane, mirror the real particles and the ghosts made so far, so that the
      // corners of several planes get their composite images (e.g. the (-x, -y) copy of a
      // quarter cylinder). With a skin the walls' p >= 0 rule is applied by the filter.
      for (std::size_t k = 0; k < planes_.size(); ++k) {
        const MirrorPlane& pl = planes_[k];
        const std::size_t count = xe_.size();
        for (std::size_t j = 0; j < count; ++j) {
          const Index source = j < n_ ? static_cast<Index>(j) : src_[j - n_];
          if (std::abs(xe_[j][pl.axis] - pl.position) >= reach || (pl.wall && !candidates && s.p[source] < 0.0)) continue;
          Vec<Dim> g = xe_[j];
          mirror(g, pl);
          xe_.push_back(g);
          he_.push_back(s.h[source]);
          src_.push_back(source);
          mask_.push_back(static_cast<std::uint32_t>((j < n_ ? 0u : mask_[j - n_]) | (1u << k)));
        }
      }
      if (candidates)
        for (double& h : he_) h *= grow;
      cells_.build(xe_, he_, kappa_, domain_);
    }
    cells_.neighbours(list_);
    if (candidates) {
      list_.length.resize(n_);
      for (std::size_t i = 0; i < n_; ++i) list_.length[i] = static_cast<Index>(list_.offset[i + 1] - list_.offset[i]);
    }
  }

  // True while |x_i - x0_i| + (kappa/2) h_i <= (kappa/2) (1 + skin) h0_i for every particle
  // (with a relative allowance of 1e-9 for the rounding of the sums).
  bool candidates_valid(const ParticleState<Dim>& s) const {
    const double half_kappa = 0.5 * kappa_, grow = 1.0 + skin_;
    const std::size_t n = s.size();
    std::size_t bad = 0;
#pragma omp parallel for schedule(static) reduction(+ : bad)
    for (std::size_t i = 0; i < n; ++i)
      bad += domain_.separation(s.x[i], x0_[i]).norm() + half_kappa * s.h[i] > (1.0 - 1e-9) * half_kappa * grow * h0_[i];
    return bad == 0;
  }

  // The position of a ghost across plane pl: x_a -> c - (x_a - c) (build and refresh_ghosts
  // both use it, so that a refreshed ghost has the bits of a newly made one).
  static void mirror(Vec<Dim>& x, const MirrorPlane& pl) {
    const double d = x[pl.axis] - pl.position;
    x[pl.axis] = pl.position - d;
  }

  // Current positions, smoothing lengths (into xe_, he_, which build() left at the candidate
  // search's values) and activity of particles and ghosts: ghosts from their sources, mirrored
  // across their planes in the order they were made; a ghost across a wall is inactive while
  // its source is in tension.
  void refresh_ghosts(const ParticleState<Dim>& s) {
    const std::size_t ne = n_ + src_.size();
    xe_.resize(ne);
    he_.resize(ne);
    active_.resize(ne);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n_; ++i) {
      xe_[i] = s.x[i];
      he_[i] = s.h[i];
      active_[i] = 1;
    }
    std::uint32_t walls = 0;
    for (std::size_t k = 0; k < planes_.size(); ++k)
      if (planes_[k].wall) walls |= 1u << k;
    for (std::size_t g = 0; g < src_.size(); ++g) {
      Vec<Dim> v = s.x[src_[g]];
      for (std::size_t k = 0; k < planes_.size(); ++k)
        if (mask_[g] & (1u << k)) mirror(v, planes_[k]);
      xe_[n_ + g] = v;
      he_[n_ + g] = s.h[src_[g]];
      active_[n_ + g] = !((mask_[g] & walls) && s.p[src_[g]] < 0.0);
    }
  }

  // The exact lists from the candidates: |x_i - x_j|^2 < (kappa (h_i + h_j) / 2)^2 with the
  // operations of the cell list (CellList::sweep), active partners only, in one parallel pass
  // over the rows. A row whose kept set is unchanged is only counted; one that changed is
  // rewritten as the merge of its two ascending parts (kept before, not kept before), each
  // candidate routed by its new mark, which keeps both new parts ascending. (After a rebuild
  // every candidate counts as kept before, so the first filter splits each row.)
  void filter() {
    if (domain_.any_periodic()) filter_rows<true>();
    else filter_rows<false>();
  }
  template <bool Periodic>
  void filter_rows() {
    const double half_kappa = 0.5 * kappa_;
    const std::size_t* const co = list_.offset.data();
    Index* const cand = list_.index.data();
    Index* const length = list_.length.data();
    const Vec<Dim>* const x = xe_.data();
    const double* const h = he_.data();
    const std::uint8_t* const active = active_.data();
    if (scratch_.size() < static_cast<std::size_t>(omp_get_max_threads())) scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
    {
      RowScratch& sc = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, filter_chunk)
      for (std::size_t i = 0; i < n_; ++i) {
        Index* const row = cand + co[i];
        const std::size_t size = co[i + 1] - co[i], before = length[i];
        const Vec<Dim> xi = x[i];
        const double hi = h[i];
        auto in_range = [&](Index j) -> std::size_t {
          Vec<Dim> d;
          if constexpr (Periodic) d = domain_.separation(xi, x[j]);
          else d = xi - x[j];
          const double r = half_kappa * (hi + h[j]);
          return (d.squaredNorm() < r * r) & (active[j] != 0);
        };
        if (sc.mark.size() < size) {
          sc.mark.resize(size);
          sc.merged.resize(size);
        }
        std::uint8_t* const mark = sc.mark.data();
        std::size_t left = 0, entered = 0;  // kept before and not now, and the reverse
        for (std::size_t k = 0; k < before; ++k) {
          mark[k] = static_cast<std::uint8_t>(in_range(row[k]));
          left += 1u - mark[k];
        }
        for (std::size_t k = before; k < size; ++k) {
          mark[k] = static_cast<std::uint8_t>(in_range(row[k]));
          entered += mark[k];
        }
        const std::size_t kept = before - left + entered;
        length[i] = static_cast<Index>(kept);
        if (left + entered != 0) merge_row(row, size, before, kept, mark, sc.merged.data());
      }
    }
  }

  // row[0 .. before) and row[before .. size) ascend; out gets every entry in ascending order,
  // those with mark 1 at out[0 .. kept), the others at out[kept .. size); then row = out.
  static void merge_row(Index* row, std::size_t size, std::size_t before, std::size_t kept, const std::uint8_t* mark,
                        Index* out) {
    // Branch-free: which part's head is smaller, and whether it is kept, are unpredictable.
    std::size_t p = 0, q = before, in = 0, off = kept;
    auto put = [&](std::size_t k) {
      const std::size_t m = mark[k];
      out[m ? in : off] = row[k];
      in += m;
      off += 1 - m;
    };
    while (p < before && q < size) {
      const std::size_t first = row[p] < row[q];
      put(first ? p : q);
      p += first;
      q += 1 - first;
    }
    while (p < before) put(p++);
    while (q < size) put(q++);
    std::copy(out, out + size, row);
  }

  // same_ (what list() then gives) and contact_ from list_; kept between steps: no allocation
  // once sized.
  void split_by_body(const ParticleState<Dim>& s) {
    auto body_of = [&](Index j) { return s.body[j < n_ ? j : src_[j - n_]]; };
    same_.offset.assign(n_ + 1, 0);
    contact_.offset.assign(n_ + 1, 0);
    same_.index.clear();
    contact_.index.clear();
    same_.length.clear();
    contact_.length.clear();
    for (std::size_t i = 0; i < n_; ++i) {
      for (const Index j : list_.row(i)) (body_of(j) == s.body[i] ? same_ : contact_).index.push_back(j);
      same_.offset[i + 1] = same_.index.size();
      contact_.offset[i + 1] = contact_.index.size();
    }
  }

 public:
  // Particle order by cell of the current positions and smoothing lengths, real particles only
  // (for ParticleState::reorder): a function of the state alone, so that runs with and without
  // a skin, and restarted runs, reorder alike. Its cell list is built for the occasion and
  // freed (kept as a member it held about 32 B per particle between the reorderings).
  std::vector<Index> cell_order(const ParticleState<Dim>& s) const {
    CellList<Dim> cells;
    cells.build(s.x, s.h, kappa_, domain_);
    return cells.cell_order();
  }

 private:
  Domain<Dim> domain_;
  double kappa_;
  std::vector<MirrorPlane> planes_;
  CellList<Dim> cells_;
  NeighbourList list_, contact_, same_;  // list_: the exact rows, or (skin) the candidates filtered in place
  bool separate_bodies_ = false;
  std::size_t n_ = 0;
  double skin_ = 0.0;
  bool valid_ = false;  // the candidate rows usable (skin > 0; reset on reorder and removal)
  std::size_t builds_ = 0;
  std::vector<Vec<Dim>> x0_;  // positions and h at the last candidate build
  std::vector<double> h0_;
  std::vector<std::uint8_t> active_;  // 0: a ghost across a wall of a source in tension
  struct RowScratch {  // per thread, for filter(): a row's marks and its merged order
    std::vector<std::uint8_t> mark;
    std::vector<Index> merged;
  };
  std::vector<RowScratch> scratch_;
  static constexpr std::size_t filter_chunk = 1024;  // rows per dynamically scheduled chunk of the filter
  std::vector<Vec<Dim>> xe_;  // particles then ghosts: positions and h (skin mode: current, after refresh_ghosts)
  std::vector<double> he_;
  std::vector<Index> src_;
  std::vector<std::uint32_t> mask_;
};

// Reflections across a plane normal to axis a.
template <int Dim>
Vec<Dim> reflect_vector(Vec<Dim> v, const MirrorPlane& p) {
  v[p.axis] = -v[p.axis];
  return v;
}
template <class M>
M reflect_tensor(M T, const MirrorPlane& p) {
  T.row(p.axis) *= -1.0;
  T.col(p.axis) *= -1.0;  // the diagonal entry keeps its sign
  return T;
}

}  // namespace msph
