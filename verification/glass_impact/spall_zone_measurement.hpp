#pragma once
// Fracture measures of the glass target of the reference paper (section 3.1), from the spall
// marks (`failed`) of the target's particles, in the axisymmetric mode (r, z) = (x_0, x_1), the
// plate occupying z0 in [-H, 0] initially. The paper defines D_fs and D_bs as "the maximum
// diameter of the region spalled on the front (back) target surface" and shows them on the
// central 10 mm of the plate (its Figs. 3 and 8); D_c is "the diameter of the tunnel at the target
// mid-surface", defined only when the plate is perforated. Here:
//   front_spall_diameter_mm  D_fs = 2 max r0 over the spalled particles of the front layer
//                            (initial z0 within one spacing of the face z = 0) inside the paper's
//                            window, r0 < window_radius (default 5 mm; it also keeps failures at a
//                            clamped rim out). The initial radius r0 measures the region on the
//                            undeformed surface: spalled scabs and crater ejecta move far, the
//                            material at the outer edge of the region (r0 ~ 3 mm) hardly at all;
//   back_spall_diameter_mm   D_bs: the same for the back layer (z0 within one spacing of -H);
//   hole_diameter_mm, perforated   the particles of the mid-plane layers (z0 within one spacing
//                            of -H/2) still within the plate's thickness, sorted by current r and
//                            walked inward from the outside: the first gap in r wider than two
//                            spacings is the tunnel wall, D_c = 2 r at its outer side. The plate
//                            counts as perforated when the back layer, walked the same way, has
//                            such a gap too (a crater past the mid-plane is not a hole); otherwise
//                            D_c is null. Debris carried into the tunnel lies inside the gap.
//   front/back_spall_initiation_us  the first time a particle of the layer spalled.
//   front/back_failed_diameter_mm   the same as D_fs / D_bs with "spalled" widened to "spalled
//                            or fully damaged" (JH-2 damage D = 1), from the final state: the
//                            paper's figures show three classes, elastic, plastic and
//                            "spalled" (AUTODYN's material status), and do not say whether
//                            its "spalled" includes material failed by damage; both readings
//                            are reported (verification/glass_impact/README.md).
// Table 4 and section 3.3 of the paper (the spalled region and the radial spall lines on each
// surface): walking a surface layer outward in r0, the spalled particles form runs (a run ends
// where two spalled particles are more than 1.5 spacings apart in r0: one intact particle
// between them separates them):
//   front/back_spalled_radius_mm    outer r0 of the innermost run (on the back it starts at the
//                            axis; on the front at the crater, whose crushed floor is not
//                            spalled): the paper's "maximum radius of spalled region";
//   front/back_spall_lines          the number of further runs, each a radial spall line that
//                            reached the surface (D_fs / 2 is the outermost one's r0);
//   front/back_spall_line_radii_mm, _times_us   each line's inner r0 and the time its first
//                            particle spalled;
//   front/back_failed_radius_mm, _failed_lines, _failed_line_radii_mm   the same runs with
//                            "spalled" widened to "spalled or D = 1", from the final state (no
//                            times: D = 1 is not time-stamped): the second reading of the
//                            paper's "spalled" (see front/back_failed_diameter_mm);
//   spall_front_speed_m_s      the mean speed of the spalled region along the back surface:
//                            the least-squares slope of the central run's outer r0 against time
//                            over the samples where it lies between 0 and 90 % of its final value
//                            (the paper: 1.8 km/s, below the Rayleigh speed);
//   and spall_front.csv, that radius on both surfaces against time.
// "Within one spacing of the face" is the default, surface_rows = 1: the face row alone. With
// surface_rows = n a surface layer is the n rows nearest the face (z0 within n spacings). In the
// paper's distributions the radial lines often stop one row (12.5-20 um) short of a face, whose
// row then shows them only as D = 1 or not at all (measured; a likely cause, not tested: sigma_zz
// = 0 at a free face lowers the face row's hydrostatic tension), so every surface figure depends
// on that one row; surface_rows = 2 counts the row beneath the face as on the surface
// (verification/glass_impact/README.md, "The face row").
// (Session 1 walked outward from the axis and stopped at the first unspalled gap; on the
// cratered, perforated plate of distribution 1 at 3 us that gave 0.24 / 0.07 / 0 mm.)
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include <limits>

#include <fmt/format.h>

#include "core/measurement.hpp"
#include "core/output/atomic_file.hpp"

namespace msph {

template <int Dim>
class SpallZoneMeasurement final : public Measurement<Dim> {
 public:
  SpallZoneMeasurement(std::uint16_t body, double thickness, double spacing, double window_radius, int surface_rows = 1)
      : body_(body), H_(thickness), dx_(spacing), window_(window_radius), rows_(surface_rows) {}
  std::string name() const override { return "spall_zone"; }
  void sample(const ParticleState<Dim>& s, double t) override {
    last_ = &s;
    auto it = s.internal.find("failed");
    if (it == s.internal.end()) return;
    const std::vector<double>& f = it->second;
    bool changed = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.body[i] != body_ || f[i] == 0.0) continue;
      const bool fr = front(s, i), bk = back(s, i);
      if (!fr && !bk) continue;
      if (fr && front_t_ < 0) front_t_ = t;
      if (bk && back_t_ < 0) back_t_ = t;
      if (s.id[i] >= failed_at_.size()) failed_at_.resize(s.id[i] + 1, -1.0);
      if (failed_at_[s.id[i]] < 0.0) {
        failed_at_[s.id[i]] = t;
        changed = true;
      }
    }
    if (changed || history_t_.empty()) {  // the central runs only move when a surface particle spalls
      history_t_.push_back(t);
      history_front_.push_back(surface_runs(s, true).central);
      history_back_.push_back(surface_runs(s, false).central);
    }
  }
  void write_files(const std::string& out_dir) const override {
    std::string csv = "t_s,front_spalled_radius_m,back_spalled_radius_m\n";
    for (std::size_t k = 0; k < history_t_.size(); ++k)
      csv += fmt::format("{:.9e},{:.6e},{:.6e}\n", history_t_[k], history_front_[k], history_back_[k]);
    write_file_atomically(out_dir + "/spall_front.csv", csv);
  }
  void save(CheckpointData& c, const std::string& prefix) const override {
    c.put(prefix + "initiation", std::vector<double>{front_t_, back_t_, last_ ? 1.0 : 0.0});
    c.put(prefix + "failed_at", failed_at_);
    c.put(prefix + "history_t", history_t_);
    c.put(prefix + "history_front", history_front_);
    c.put(prefix + "history_back", history_back_);
  }
  void restore(const CheckpointData& c, const std::string& prefix, const ParticleState<Dim>& s) override {
    const auto& d = c.doubles(prefix + "initiation", 3);
    front_t_ = d[0], back_t_ = d[1];
    last_ = d[2] != 0.0 ? &s : nullptr;
    failed_at_ = c.doubles(prefix + "failed_at");
    history_t_ = c.doubles(prefix + "history_t");
    history_front_ = c.doubles(prefix + "history_front", history_t_.size());
    history_back_ = c.doubles(prefix + "history_back", history_t_.size());
  }
  void report(JsonObject& j) const override {
    if (!last_) return;
    const ParticleState<Dim>& s = *last_;
    auto it = s.internal.find("failed");
    auto dm = s.internal.find("damage");
    double front_r = 0.0, back_r = 0.0, front_rd = 0.0, back_rd = 0.0;
    std::vector<double> mid;   // current r of the mid-plane layers still within the thickness
    std::vector<double> rear;  // current r of the back layer
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.body[i] != body_) continue;
      const bool failed = it != s.internal.end() && it->second[i] != 0.0;
      if (failed && s.x0[i][0] < window_) {
        if (front(s, i)) front_r = std::max(front_r, s.x0[i][0]);
        if (back(s, i)) back_r = std::max(back_r, s.x0[i][0]);
      }
      const bool broken = failed || (dm != s.internal.end() && dm->second[i] >= 1.0);
      if (broken && s.x0[i][0] < window_) {
        if (front(s, i)) front_rd = std::max(front_rd, s.x0[i][0]);
        if (back(s, i)) back_rd = std::max(back_rd, s.x0[i][0]);
      }
      if (std::abs(s.x0[i][Dim - 1] + 0.5 * H_) < dx_ && s.x[i][Dim - 1] <= 0.0 && s.x[i][Dim - 1] >= -H_)
        mid.push_back(s.x[i][0]);
      if (back(s, i)) rear.push_back(s.x[i][0]);
    }
    const double hole = tunnel_radius(rear) > 0.0 ? tunnel_radius(mid) : 0.0;
    j.set("front_spall_diameter_mm", 2.0 * front_r * 1e3);
    j.set("back_spall_diameter_mm", 2.0 * back_r * 1e3);
    j.set("front_failed_diameter_mm", 2.0 * front_rd * 1e3);
    j.set("back_failed_diameter_mm", 2.0 * back_rd * 1e3);
    j.set("surface_rows", rows_);
    j.set("perforated", hole > 0.0);
    j.set("hole_diameter_mm", hole > 0.0 ? 2.0 * hole * 1e3 : std::nan(""));
    j.set("front_spall_initiation_us", front_t_ * 1e6);
    j.set("back_spall_initiation_us", back_t_ * 1e6);
    for (const bool fr : {true, false}) {
      const Runs r = surface_runs(s, fr);
      const std::string side = fr ? "front" : "back";
      j.set(side + "_spalled_radius_mm", r.central * 1e3);
      j.set(side + "_spall_lines", r.line_r.size());
      j.set(side + "_spall_line_radii_mm", scaled(r.line_r, 1e3));
      j.set(side + "_spall_line_times_us", scaled(r.line_t, 1e6));
    }
    for (const bool fr : {true, false}) {  // Table 4 with the second reading
      std::vector<std::pair<double, double>> broken;  // (r0, 0): D = 1 carries no time
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.body[i] != body_ || !(fr ? front(s, i) : back(s, i)) || !(s.x0[i][0] < window_)) continue;
        if ((it != s.internal.end() && it->second[i] != 0.0) || (dm != s.internal.end() && dm->second[i] >= 1.0))
          broken.push_back({s.x0[i][0], 0.0});
      }
      const Runs r = split_runs(std::move(broken));
      const std::string side = fr ? "front" : "back";
      j.set(side + "_failed_radius_mm", r.central * 1e3);
      j.set(side + "_failed_lines", r.line_r.size());
      j.set(side + "_failed_line_radii_mm", scaled(r.line_r, 1e3));
    }
    j.set("spall_front_speed_m_s", front_speed());
  }

 private:
  struct Runs {
    double central = 0.0;                // outer r0 of the innermost run
    std::vector<double> line_r, line_t;  // further runs: inner r0, first spall time
  };
  // The runs of spalled particles along one surface layer (see the header), from their failure
  // times; inside the paper's window only.
  Runs surface_runs(const ParticleState<Dim>& s, bool front_layer) const {
    std::vector<std::pair<double, double>> spalled;  // (r0, time)
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.body[i] != body_ || s.id[i] >= failed_at_.size() || failed_at_[s.id[i]] < 0.0) continue;
      if ((front_layer ? front(s, i) : back(s, i)) && s.x0[i][0] < window_) spalled.push_back({s.x0[i][0], failed_at_[s.id[i]]});
    }
    return split_runs(std::move(spalled));
  }
  static std::vector<double> scaled(std::vector<double> v, double factor) {
    for (double& x : v) x *= factor;
    return v;
  }
  // Splits surface particles (r0, time) into runs along r0: a run ends where two neighbours in r0
  // are more than 1.5 spacings apart. central: outer r0 of the innermost run; lines: the runs
  // outside it, each with its inner r0 and its earliest time.
  Runs split_runs(std::vector<std::pair<double, double>> p) const {
    std::sort(p.begin(), p.end());
    Runs out;
    std::size_t k = 0;
    if (!p.empty()) {
      while (k + 1 < p.size() && p[k + 1].first - p[k].first <= 1.5 * dx_) ++k;
      out.central = p[k].first;
      ++k;
    }
    while (k < p.size()) {
      out.line_r.push_back(p[k].first);
      double t = p[k].second;
      while (k + 1 < p.size() && p[k + 1].first - p[k].first <= 1.5 * dx_) t = std::min(t, p[++k].second);
      out.line_t.push_back(t);
      ++k;
    }
    return out;
  }
  double front_speed() const {
    if (history_back_.empty()) return std::nan("");
    const double final_r = history_back_.back();
    double st = 0, sr = 0, stt = 0, str = 0;
    int n = 0;
    for (std::size_t k = 0; k < history_t_.size(); ++k) {
      const double r = history_back_[k];
      if (!(r > 0.0) || r > 0.9 * final_r) continue;
      st += history_t_[k];
      sr += r;
      stt += history_t_[k] * history_t_[k];
      str += history_t_[k] * r;
      ++n;
    }
    if (n < 2) return std::nan("");
    const double d = n * stt - st * st;
    return d > 0.0 ? (n * str - st * sr) / d : std::nan("");
  }

  // Radius of the tunnel wall in the mid-plane layer (see the header); 0 when not perforated.
  double tunnel_radius(std::vector<double> r) const {
    if (r.empty()) return 0.0;
    std::sort(r.begin(), r.end());
    for (std::size_t k = r.size() - 1; k > 0; --k)
      if (r[k] - r[k - 1] > 2.0 * dx_) return r[k];
    return r.front() > dx_ ? r.front() : 0.0;  // the whole layer has moved off the axis
  }
  bool front(const ParticleState<Dim>& s, std::size_t i) const { return s.x0[i][Dim - 1] > -rows_ * dx_; }
  bool back(const ParticleState<Dim>& s, std::size_t i) const { return s.x0[i][Dim - 1] < -H_ + rows_ * dx_; }
  std::uint16_t body_;
  double H_, dx_, window_;
  int rows_;  // surface_rows: a surface layer is rows_ spacings deep
  double front_t_ = -1.0, back_t_ = -1.0;
  std::vector<double> failed_at_;  // by particle id: the time a surface particle spalled (-1 never)
  std::vector<double> history_t_, history_front_, history_back_;
  const ParticleState<Dim>* last_ = nullptr;
};

}  // namespace msph
