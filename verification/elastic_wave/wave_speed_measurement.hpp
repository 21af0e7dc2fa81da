#pragma once
// Longitudinal wave speed from the arrival of a front at two Lagrangian probes.
// The arrival time at a probe is the first time its velocity component along the probe line
// (b - a) reaches `fraction` of the reference amplitude (linear interpolation between steps);
// the speed is the distance between the probes' initial positions over the difference of the
// arrival times, which cancels the start-up of the front at the loaded end.
// Theory (small strain, laterally confined bar): c_l = sqrt((K0 + 4 G / 3) / rho0).
#include <cmath>

#include "core/measurement.hpp"

namespace msph {

template <int Dim>
class WaveSpeedMeasurement final : public Measurement<Dim> {
 public:
  WaveSpeedMeasurement(const ParticleState<Dim>& s, const Vec<Dim>& a, const Vec<Dim>& b,
                       double amplitude, double fraction, double theory)
      : amplitude_(amplitude), fraction_(fraction), theory_(theory) {
    probe_[0].id = s.id[nearest_initial(s, a)];
    probe_[1].id = s.id[nearest_initial(s, b)];
    for (auto& p : probe_) {
      p.index = index_of_id(s, p.id);
      p.x0 = s.x0[p.index];
    }
    dir_ = (probe_[1].x0 - probe_[0].x0).normalized();
  }
  std::string name() const override { return "wave_speed"; }
  bool needs_every_step() const override { return true; }  // a history of a probe

  void sample(const ParticleState<Dim>& s, double t) override {
    const double threshold = fraction_ * amplitude_;
    for (auto& p : probe_) {
      const double u = s.v[p.index].dot(dir_) * (amplitude_ < 0 ? -1.0 : 1.0);
      if (p.arrival < 0 && u >= std::abs(threshold)) {
        const double w = (std::abs(threshold) - p.last_u) / (u - p.last_u);
        p.arrival = p.last_t + w * (t - p.last_t);
      }
      p.last_u = u;
      p.last_t = t;
    }
  }
  void on_reorder(const ParticleState<Dim>& s) override {
    for (auto& p : probe_) p.index = index_of_id(s, p.id);
  }
  void save(CheckpointData& c, const std::string& prefix) const override {
    for (int k = 0; k < 2; ++k)
      c.put(prefix + "probe" + std::to_string(k), std::vector<double>{probe_[k].arrival, probe_[k].last_u, probe_[k].last_t});
  }
  void restore(const CheckpointData& c, const std::string& prefix, const ParticleState<Dim>&) override {
    for (int k = 0; k < 2; ++k) {
      const auto& d = c.doubles(prefix + "probe" + std::to_string(k), 3);
      probe_[k].arrival = d[0], probe_[k].last_u = d[1], probe_[k].last_t = d[2];
    }
  }
  double speed() const {
    if (probe_[0].arrival < 0 || probe_[1].arrival <= probe_[0].arrival) return NAN;
    return (probe_[1].x0 - probe_[0].x0).norm() / (probe_[1].arrival - probe_[0].arrival);
  }
  void report(JsonObject& summary) const override {
    summary.set("wave_speed_m_s", speed());
    summary.set("wave_speed_theory_m_s", theory_);
    summary.set("wave_speed_relative_error", speed() / theory_ - 1.0);
    summary.set("wave_arrival_a_s", probe_[0].arrival);
    summary.set("wave_arrival_b_s", probe_[1].arrival);
    summary.set("wave_probe_distance_m", (probe_[1].x0 - probe_[0].x0).norm());
  }

 private:
  struct Probe {
    Index id = 0;
    std::size_t index = 0;
    Vec<Dim> x0;
    double arrival = -1.0, last_u = 0.0, last_t = 0.0;
  };
  Probe probe_[2];
  Vec<Dim> dir_;
  double amplitude_, fraction_, theory_;
};

}  // namespace msph
