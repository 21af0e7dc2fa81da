#pragma once
// Symmetric impact of two identical elastic bars (1D strain) at relative speed v: the interface
// comes to rest and the stress there is, by momentum balance across the two fronts,
//   sigma = rho0 c_l v / 2     (compressive), c_l = sqrt((K + 4 G / 3) / rho0),
// until the release from the free ends returns (t = 2 L / c_l). The probe averages -sigma_aa
// at the particle nearest the interface over a window inside the contact time.
#include "verification/common/probe_average.hpp"

namespace msph {

template <int Dim>
class InterfaceStressMeasurement final : public Measurement<Dim> {
 public:
  InterfaceStressMeasurement(ProbeAverage<Dim> probe, double theory) : probe_(std::move(probe)), theory_(theory) {}
  std::string name() const override { return "interface_stress"; }
  bool needs_every_step() const override { return true; }  // a history of a probe
  void sample(const ParticleState<Dim>& s, double t) override { probe_.sample(s, t); }
  void on_reorder(const ParticleState<Dim>& s) override { probe_.on_reorder(s); }
  void save(CheckpointData& c, const std::string& prefix) const override { probe_.save(c, prefix); }
  void restore(const CheckpointData& c, const std::string& prefix, const ParticleState<Dim>&) override {
    probe_.restore(c, prefix);
  }
  void report(JsonObject& j) const override {
    j.set("interface_stress_Pa", -probe_.mean());
    j.set("interface_stress_theory_Pa", theory_);
    j.set("interface_stress_relative_error", -probe_.mean() / theory_ - 1.0);
  }

 private:
  ProbeAverage<Dim> probe_;
  double theory_;
};

}  // namespace msph
