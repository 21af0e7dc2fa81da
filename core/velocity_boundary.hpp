#pragma once
// Prescribed velocity on a set of particles (a piston, a clamped mantle, a symmetry roller):
// the chosen components of v are held at the given value and their accelerations are zeroed,
// from t = 0 until the release time. The set is chosen once, from the initial positions.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "core/package.hpp"

namespace msph {

template <int Dim>
class VelocityBoundary final : public Package<Dim> {
 public:
  VelocityBoundary(std::string label, std::vector<Index> ids, Vec<Dim> velocity,
                   std::array<bool, Dim> fixed, double release_time)
      : label_(std::move(label)), ids_(std::move(ids)), v_(velocity), fixed_(fixed),
        release_(release_time) {}
  std::string name() const override { return "velocity boundary " + label_; }

  void prepare(ParticleState<Dim>& s, double /*t*/) override {
    if (index_.empty()) locate(s);
  }
  void evaluate(ParticleState<Dim>& /*s*/, double t, Rates<Dim>& r) override {
    if (t > release_) return;
    for (std::size_t i : index_)
      for (int a = 0; a < Dim; ++a)
        if (fixed_[a]) r.dv[i][a] = 0.0;
  }
  void finish_stage(ParticleState<Dim>& s, double t, double /*dt*/, bool /*kick_only*/) override {
    if (index_.empty()) locate(s);
    if (t > release_) return;
    for (std::size_t i : index_)
      for (int a = 0; a < Dim; ++a)
        if (fixed_[a]) s.v[i][a] = v_[a];
  }
  void on_reorder(const ParticleOrder& /*order*/) override { index_.clear(); }
  std::size_t count() const { return ids_.size(); }

 private:
  void locate(const ParticleState<Dim>& s) {
    Index max_id = 0;
    for (Index id : s.id) max_id = std::max(max_id, id);
    std::vector<std::size_t> where(max_id + 1, s.size());
    for (std::size_t i = 0; i < s.size(); ++i) where[s.id[i]] = i;
    index_.clear();
    for (Index id : ids_)
      if (id <= max_id && where[id] < s.size()) index_.push_back(where[id]);  // removed ones drop out
  }
  std::string label_;
  std::vector<Index> ids_;
  std::vector<std::size_t> index_;
  Vec<Dim> v_;
  std::array<bool, Dim> fixed_;
  double release_;
};

}  // namespace msph
