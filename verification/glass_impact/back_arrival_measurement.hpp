#pragma once
// Arrival of the impact's pressure wave at the back surface on the axis (the reference paper,
// section 3.2: about 0.32 us through the 2 mm plate, 6.25 km/s against c_l = 6.21 km/s).
// Two Lagrangian probes on the axis, one at the impact point (top surface) and one a few
// smoothing lengths inside the back surface (at the free surface itself the pressure stays
// near zero: the reflected tension cancels it). The first pressure pulse at each probe is the
// samples up to where the pressure first falls 10 % below its running maximum
// (first_pulse_drop); its peak time (a parabola through the largest sample and its two
// neighbours) times the wave:
//   back_arrival_wave_speed_m_s   c = (z_top - z_probe) / (t_peak,probe - t_peak,top),
//   back_arrival_time_us     (z_top - z_back_surface) / c, the time from the impact to the
//                            back surface at the measured speed,
//   back_arrival_wave_speed_theory_m_s   c_l = sqrt((K0 + 4 G / 3) / rho0) of the plate,
//   back_arrival_half_peak_wave_speed_m_s   the same from the times each pulse first reaches
//                            half its peak (the definition before 2026-12-12, kept for comparison).
// Why the peak: the spherical pulse that reaches the back is weak (0.1 GPa of the 40 GPa at the
// impact point) and spread by the SPH dispersion over ~0.1 us at 40 um spacing, far more than the
// sharp pulse at the impact point; timing by its half-peak rise then runs up to 16 % early,
// while peak-to-peak timing of a pulse that keeps its shape gives the propagation time.
// Why a quarter (session 12; it was a half before): at the back probe the first pulse (the
// longitudinal wave, about 0.1 GPa) is followed by a second rise before the large later pulse,
// and in three of the runs the dip between them stayed above half the first peak, so the half
// rule took the second hump (0.39-0.40 us) for the first and gave 4.7-4.8 km/s. The dips measured
// 35-38 % below the first peak (distribution 1 with MSPH-1 and MSPH-2, the graded run); a drop of
// 20-30 % picks the first hump in all of them and in the classic runs (where it picks what the
// half rule picked).
// Why 10 % (session 18; a quarter before): at distribution 3 the dip after the first hump is only
// 16 % (0.117 of 0.140 GPa), so a quarter took its second hump (0.378 us, 4.93 km/s). Drops of
// 5, 10 and 15 % pick the same two peaks as the quarter did in every other history kept (quick
// classic, MSPH-1, MSPH-2; distribution 1 classic, MSPH-1, MSPH-2; distribution 2; graded) and
// the first hump at distribution 3; 10 % is the middle of that range. The rising flanks of these
// pulses are monotone, so a smaller drop does not stop on the way up.
// The history is kept (one pair of doubles per step), evaluated in report() and written to
// back_arrival.csv (t, pressure at the two probes).
#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/measurement.hpp"
#include "core/output/atomic_file.hpp"
#include "verification/common/probe_average.hpp"

namespace msph {

template <int Dim>
class BackArrivalMeasurement final : public Measurement<Dim> {
 public:
  BackArrivalMeasurement(ProbeAverage<Dim> top, ProbeAverage<Dim> back, double back_surface, double theory)
      : top_(std::move(top)), back_(std::move(back)), back_surface_(back_surface), theory_(theory) {}
  std::string name() const override { return "back_arrival"; }
  bool needs_every_step() const override { return true; }  // a history of a probe
  void sample(const ParticleState<Dim>& s, double t) override {
    t_.push_back(t);
    p_top_.push_back(top_.value(s));
    p_back_.push_back(back_.value(s));
  }
  void on_reorder(const ParticleState<Dim>& s) override {
    top_.on_reorder(s);
    back_.on_reorder(s);
  }
  void save(CheckpointData& c, const std::string& prefix) const override {
    c.put(prefix + "t", t_);
    c.put(prefix + "p_top", p_top_);
    c.put(prefix + "p_back", p_back_);
  }
  void restore(const CheckpointData& c, const std::string& prefix, const ParticleState<Dim>&) override {
    t_ = c.doubles(prefix + "t");
    p_top_ = c.doubles(prefix + "p_top", t_.size());
    p_back_ = c.doubles(prefix + "p_back", t_.size());
  }
  void report(JsonObject& j) const override {
    const Pulse a = first_pulse(p_top_), b = first_pulse(p_back_);
    j.set("back_arrival_top_peak_GPa", a.peak * 1e-9);
    j.set("back_arrival_back_peak_GPa", b.peak * 1e-9);
    j.set("back_arrival_top_time_us", a.t_peak * 1e6);
    j.set("back_arrival_back_probe_time_us", b.t_peak * 1e6);
    const double dz = std::abs(top_.position()[Dim - 1] - back_.position()[Dim - 1]);
    const double c = dz / (b.t_peak - a.t_peak);
    j.set("back_arrival_half_peak_wave_speed_m_s", dz / (b.t_half - a.t_half));
    j.set("back_arrival_time_us", std::abs(top_.position()[Dim - 1] - back_surface_) / c * 1e6);
    j.set("back_arrival_wave_speed_m_s", c);
    j.set("back_arrival_wave_speed_theory_m_s", theory_);
  }

  void write_files(const std::string& out_dir) const override {
    std::string csv = "t_s,pressure_top_Pa,pressure_back_Pa\n";
    for (std::size_t k = 0; k < t_.size(); ++k) csv += fmt::format("{:.9e},{:.6e},{:.6e}\n", t_[k], p_top_[k], p_back_[k]);
    write_file_atomically(out_dir + "/back_arrival.csv", csv);
  }

 private:
  struct Pulse {
    double peak = 0.0, t_peak = std::nan(""), t_half = std::nan("");
  };
  Pulse first_pulse(const std::vector<double>& p) const {
    Pulse out;
    std::size_t k = 0, kmax = 0;
    for (; k < p.size(); ++k) {  // the running maximum until p falls first_pulse_drop below it
      if (p[k] > out.peak) {
        out.peak = p[k];
        kmax = k;
      } else if (out.peak > 0.0 && p[k] < (1.0 - first_pulse_drop) * out.peak) {
        break;
      }
    }
    if (!(out.peak > 0.0)) return out;
    out.t_peak = t_[kmax];
    if (kmax > 0 && kmax + 1 < p.size()) {  // vertex of the parabola through three samples
      const double t0 = t_[kmax - 1], t1 = t_[kmax], t2 = t_[kmax + 1];
      const double y0 = p[kmax - 1], y1 = p[kmax], y2 = p[kmax + 1];
      const double d = (t0 - t1) * (t0 - t2) * (t1 - t2);
      const double A = (t2 * (y1 - y0) + t1 * (y0 - y2) + t0 * (y2 - y1)) / d;
      const double B = (t2 * t2 * (y0 - y1) + t1 * t1 * (y2 - y0) + t0 * t0 * (y1 - y2)) / d;
      if (A < 0.0) out.t_peak = std::clamp(-B / (2.0 * A), t0, t2);
    }
    for (std::size_t m = 1; m <= kmax; ++m)
      if (p[m] >= 0.5 * out.peak) {
        const double f = (0.5 * out.peak - p[m - 1]) / (p[m] - p[m - 1]);
        out.t_half = t_[m - 1] + f * (t_[m] - t_[m - 1]);
        break;
      }
    return out;
  }

  static constexpr double first_pulse_drop = 0.10;  // see the header
  ProbeAverage<Dim> top_, back_;
  double back_surface_, theory_;
  std::vector<double> t_, p_top_, p_back_;
};

}  // namespace msph
