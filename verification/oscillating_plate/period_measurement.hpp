#pragma once
// Period of an oscillation from the zero crossings of one velocity component at a Lagrangian
// probe (linear interpolation in time between steps): consecutive crossings are half a period
// apart, so T = 2 (t_last - t_first) / (crossings - 1). The theory is the plane-strain thin-plate
// period of the first cantilever mode (cantilever_mode.hpp) with E and nu from the material's
// bulk and shear moduli: E = 9 K G / (3 K + G), nu = (3 K - 2 G) / (2 (3 K + G)).
#include <cmath>
#include <vector>

#include "core/measurement.hpp"

namespace msph {

template <int Dim>
class PeriodMeasurement final : public Measurement<Dim> {
 public:
  PeriodMeasurement(const ParticleState<Dim>& s, const Vec<Dim>& x0, int component, double theory)
      : a_(component), theory_(theory) {
    id_ = s.id[nearest_initial(s, x0)];
    index_ = index_of_id(s, id_);
  }
  std::string name() const override { return "period"; }
  bool needs_every_step() const override { return true; }  // a history of a probe
  void sample(const ParticleState<Dim>& s, double t) override {
    const double v = s.v[index_][a_];
    if (have_last_ && ((last_v_ > 0.0 && v <= 0.0) || (last_v_ < 0.0 && v >= 0.0)) && v != last_v_)
      crossings_.push_back(last_t_ + (t - last_t_) * last_v_ / (last_v_ - v));
    last_v_ = v;
    last_t_ = t;
    have_last_ = true;
  }
  void on_reorder(const ParticleState<Dim>& s) override { index_ = index_of_id(s, id_); }
  void save(CheckpointData& c, const std::string& prefix) const override {
    c.put(prefix + "last", std::vector<double>{last_v_, last_t_, have_last_ ? 1.0 : 0.0});
    c.put(prefix + "crossings", crossings_);
  }
  void restore(const CheckpointData& c, const std::string& prefix, const ParticleState<Dim>&) override {
    const auto& d = c.doubles(prefix + "last", 3);
    last_v_ = d[0], last_t_ = d[1], have_last_ = d[2] != 0.0;
    crossings_ = c.doubles(prefix + "crossings");
  }
  double period() const {
    if (crossings_.size() < 2) return std::nan("");
    return 2.0 * (crossings_.back() - crossings_.front()) / double(crossings_.size() - 1);
  }
  void report(JsonObject& j) const override {
    j.set("period_s", period());
    j.set("period_theory_s", theory_);
    j.set("period_relative_error", period() / theory_ - 1.0);
    j.set("period_zero_crossings", crossings_.size());
  }

 private:
  int a_;
  double theory_;
  Index id_ = 0;
  std::size_t index_ = 0;
  double last_v_ = 0.0, last_t_ = 0.0;
  bool have_last_ = false;
  std::vector<double> crossings_;
};

}  // namespace msph
