// The glass impact's quick scene (verification/glass_impact/quick.toml: 0.5 mm steel sphere at
// 3 km/s on a 2 mm fused-silica plate, coarse, 5 us) end to end. Bounds from physics:
//  - total energy (kinetic + internal + the energy booked with eroded particles) within 1 % of
//    the sphere's 2.30 J: the axisymmetric classic scheme conserves it exactly up to the time
//    integration error (artificial-viscosity heating included), and 1 % is issue #4's bound;
//  - spall starts on the back surface after the compressive wave can have reached it
//    (2 mm / c_l = 0.33 us, c_l = 6.09 km/s) and before 1 us (the paper: about 0.4 us);
//  - finite, positive front and back spall diameters.
// The wave arrival (issue #7: within 2 % of theory) is asserted at distribution 1's spacings
// (10 / 20 um), on a plate cut to 2 mm radius and run to 0.45 us: a wave from the cut edge reaches
// the axis after 4 mm / c_l = 0.66 us, so the axis sees the full plate's history (measured: the
// same 6,048.5 m/s as the full 20 mm plate). The quick scene's 40 um glass misses the bound
// (+4.1 %; 30 um: +1.4 %; README of the case), so there it is only reported. The incident
// pressure is reported, not asserted: the first-contact peak does not converge with the spacing
// (README of the case: 42.3 / 27.4 / 35.8 GPa at 20 / 30 / 40 um against Eq. (8)'s 30.87 GPa).
// MSPH (conservative form, orders 1 and 2) to 0.8 us: the same energy bound (that form conserves
// exactly up to the time integration; the strong form gains 62 % in 0.5 us here) and the same
// window for the back-surface spall.
// `msph measure` on the quick run's snapshots: the final snapshot gives the summary's figures of
// the state to the digit, the first-spall times within one snapshot interval after the run's.
// The spall-zone measures (verification/glass_impact/spall_zone_measurement.hpp) on a constructed
// pair of surface layers whose spalled and D = 1 particles are placed by hand: every diameter,
// run radius, line count and line time follows from the definitions in that header; and on three
// constructed rows under the back face, with surface layers one and two rows deep.
#define BOOST_TEST_MODULE glass_impact
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>
#include <tuple>

#include "core/output/json_writer.hpp"
#include "test_support.hpp"
#include "verification/glass_impact/back_arrival_measurement.hpp"
#include "verification/glass_impact/spall_zone_measurement.hpp"

using namespace msph;

namespace {
// The JSON text of the value under "key" (first occurrence): a number, null, true / false or a
// flat array; empty when the key is absent.
std::string json_value_text(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*(\\[[^\\]]*\\]|[^,\\n}]+)");
  std::smatch m;
  return std::regex_search(json, m, re) ? m[1].str() : std::string();
}
}  // namespace

BOOST_AUTO_TEST_CASE(quick_scene) {
  const auto dir = test::temp_dir("glass_quick");
  std::string err;
  BOOST_REQUIRE_MESSAGE(test::run_msph("run " + test::source_path("verification/glass_impact/quick.toml") +
                                           " --quiet --threads 1 --out " + dir.string(), &err) == 0, err);
  const std::string json = test::read_text(dir / "summary.json");
  const double E0 = test::json_number(json, "total_energy_initial_J");
  const double E1 = test::json_number(json, "total_energy_final_J");
  BOOST_TEST(std::abs(E0 - 0.5 * (4.0 / 3.0) * M_PI * std::pow(2.5e-4, 3) * 7830.0 * 9.0e6) < 0.03 * E0);  // lattice sphere vs 2.30 J
  BOOST_TEST_MESSAGE("energy " << E0 << " -> " << E1 << " J");
  BOOST_TEST(std::abs(E1 / E0 - 1.0) < 0.01);
  const double t_back = test::json_number(json, "back_spall_initiation_us");
  BOOST_TEST_MESSAGE("back spall initiation " << t_back << " us");
  BOOST_TEST(t_back > 2.0e-3 / 6086.0 * 1e6);
  BOOST_TEST(t_back < 1.0);
  const double Dfs = test::json_number(json, "front_spall_diameter_mm");
  const double Dbs = test::json_number(json, "back_spall_diameter_mm");
  BOOST_TEST_MESSAGE("D_fs " << Dfs << " mm, D_bs " << Dbs << " mm; arrival "
                             << test::json_number(json, "back_arrival_time_us") << " us, incident pressure "
                             << test::json_number(json, "incident_pressure_GPa") << " GPa");
  BOOST_TEST((std::isfinite(Dfs) && Dfs > 0.0));
  BOOST_TEST((std::isfinite(Dbs) && Dbs > 0.0));

  // msph measure: the run's measurements evaluated again on its snapshots (every 0.5 us). The
  // last snapshot is the final state, so every figure of the state must be the summary's, value
  // for value; a first-spall time is that of the first snapshot showing it, so it lies at or
  // after the run's own and less than one snapshot interval later; the probes' histories
  // (back arrival, incident pressure) cannot be rebuilt from snapshots and are left out.
  BOOST_REQUIRE_MESSAGE(test::run_msph("measure " + dir.string(), &err) == 0, err);
  const std::string all = test::read_text(dir / "snapshot_measures.json");
  const std::string last = all.substr(all.rfind("\n{"));
  BOOST_TEST(json_value_text(last, "t_s") == json_value_text(json, "end_time_s"));
  for (const char* side : {"front", "back"}) {
    for (const char* key : {"_spall_diameter_mm", "_failed_diameter_mm", "_spalled_radius_mm", "_spall_lines",
                            "_spall_line_radii_mm", "_failed_radius_mm", "_failed_lines", "_failed_line_radii_mm"}) {
      const std::string k = std::string(side) + key;
      BOOST_TEST(!json_value_text(json, k).empty(), k);
      BOOST_TEST(json_value_text(last, k) == json_value_text(json, k), k);
    }
    const std::string k = std::string(side) + "_spall_initiation_us";
    const double t_run = test::json_number(json, k), t_snap = test::json_number(last, k);
    BOOST_TEST((t_snap >= t_run && t_snap < t_run + 0.5 + 1e-3), k << ": " << t_snap << " us from snapshots, " << t_run << " us in the run");
  }
  BOOST_TEST(json_value_text(last, "perforated") == json_value_text(json, "perforated"));
  BOOST_TEST(json_value_text(last, "hole_diameter_mm") == json_value_text(json, "hole_diameter_mm"));
  BOOST_TEST(last.find("back_arrival") == std::string::npos);
  BOOST_TEST(last.find("incident_pressure") == std::string::npos);

  // measure --set: the same snapshots with two-row surface layers. Each layer then holds the
  // one-row layer and more, so no diameter or spalled radius can be smaller; the output names the
  // rows it used (the override reached the measurement) and the run's own file is untouched.
  const auto rows2 = dir / "rows2.json";
  BOOST_REQUIRE_MESSAGE(test::run_msph("measure " + dir.string() + " --set measurements.0.surface_rows=2 --out " + rows2.string(), &err) == 0, err);
  const std::string all2 = test::read_text(rows2);
  const std::string last2 = all2.substr(all2.rfind("\n{"));
  BOOST_TEST(json_value_text(last, "surface_rows") == "1");
  BOOST_TEST(json_value_text(last2, "surface_rows") == "2");
  BOOST_TEST(test::read_text(dir / "snapshot_measures.json") == all);
  for (const char* k : {"front_spall_diameter_mm", "back_spall_diameter_mm", "front_failed_diameter_mm", "back_failed_diameter_mm"})
    BOOST_TEST(test::json_number(last2, k) >= test::json_number(last, k), k);
}

// output.body_sums: each body's momentum and kinetic energy in series.csv. In the first 40 ns
// nothing is eroded, so at every row the bodies' sums must add up to the whole run's columns
// (the same particles summed in another order: the print's 13 digits decide the tolerance), and
// the contact must have taken axial momentum from the sphere (it moves at -3 km/s) into the plate.
BOOST_AUTO_TEST_CASE(body_sums_close_the_balances) {
  const auto dir = test::temp_dir("glass_body_sums");
  std::string err;
  BOOST_REQUIRE_MESSAGE(test::run_msph("run " + test::source_path("verification/glass_impact/quick.toml") +
                                           " --quiet --threads 2 --set simulation.end_time=4e-8 --set output.series_interval=0"
                                           " --set output.body_sums=true --out " + dir.string(), &err) == 0, err);
  const auto cols = test::read_csv_columns(dir / "series.csv");
  const auto col = [&](const std::string& name) -> const std::vector<double>& {
    const auto it = cols.find(name);
    BOOST_REQUIRE_MESSAGE(it != cols.end(), "series.csv has no column " << name);
    return it->second;
  };
  const auto &t = col("t"), &removed = col("removed"), &p = col("momentum_y"), &k = col("kinetic_energy"),
             &ps = col("sphere_momentum_y"), &pp = col("plate_momentum_y"), &ks = col("sphere_kinetic_energy"),
             &kp = col("plate_kinetic_energy");
  BOOST_REQUIRE(t.size() > 10);
  const double p0 = std::abs(p.front()), k0 = k.front();
  double worst_p = 0.0, worst_k = 0.0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    BOOST_REQUIRE(removed[r] == 0.0);
    worst_p = std::max(worst_p, std::abs(ps[r] + pp[r] - p[r]) / p0);
    worst_k = std::max(worst_k, std::abs(ks[r] + kp[r] - k[r]) / k0);
  }
  BOOST_TEST_MESSAGE("body sums against the totals: momentum " << worst_p << ", kinetic energy " << worst_k
                                                                << " (relative), to t = " << t.back() << " s");
  BOOST_TEST(worst_p < 1e-11);
  BOOST_TEST(worst_k < 1e-11);
  BOOST_TEST(pp.front() == 0.0);      // the plate starts at rest
  BOOST_TEST(ps.back() > ps.front());  // the sphere has slowed down ...
  BOOST_TEST(pp.back() < 0.0);         // ... and pushed the plate down
}

BOOST_AUTO_TEST_CASE(wave_arrival_at_distribution_1_spacing) {
  const auto dir = test::temp_dir("glass_arrival");
  std::string err;
  BOOST_REQUIRE_MESSAGE(test::run_msph("run " + test::source_path("verification/glass_impact/distribution_1.toml") +
                                           " --quiet --threads 1 --set bodies.1.upper=[2.0e-3,0.0]"
                                           " --set boundaries.0.lower=[1.96e-3,-1.0] --set simulation.end_time=4.5e-7"
                                           " --set output.snapshot_interval=1e-6 --out " + dir.string(), &err) == 0, err);
  const std::string json = test::read_text(dir / "summary.json");
  // longitudinal wave speed of Table 1's glass: c_l = sqrt((K + 4 G / 3) / rho0), K = A1
  const double c_l = std::sqrt((45.4e9 + 4.0 / 3.0 * 27.9e9) / 2230.0);
  const double speed = test::json_number(json, "back_arrival_wave_speed_m_s");
  const double arrival = test::json_number(json, "back_arrival_time_us");
  BOOST_TEST_MESSAGE("wave speed " << speed << " m/s (c_l " << c_l << "), arrival " << arrival << " us (2 mm / c_l "
                                   << 2.0e-3 / c_l * 1e6 << " us)");
  // the arrival time is 2 mm over that speed (back_arrival_measurement.hpp), so one bound covers both
  BOOST_TEST(std::abs(speed / c_l - 1.0) < 0.02);
}

BOOST_AUTO_TEST_CASE(quick_scene_msph_conservative) {
  for (int order : {1, 2}) {
    const auto dir = test::temp_dir("glass_quick_msph");
    std::string err;
    BOOST_REQUIRE_MESSAGE(test::run_msph("run " + test::source_path("verification/glass_impact/quick.toml") +
                                             " --quiet --threads 1 --set scheme.method=msph --set scheme.msph_form=conservative"
                                             " --set scheme.order=" + std::to_string(order) +
                                             " --set simulation.end_time=8e-7 --out " + dir.string(), &err) == 0, err);
    const std::string json = test::read_text(dir / "summary.json");
    const double E0 = test::json_number(json, "total_energy_initial_J");
    const double E1 = test::json_number(json, "total_energy_final_J");
    const double t_back = test::json_number(json, "back_spall_initiation_us");
    BOOST_TEST_MESSAGE("MSPH-" << order << ": energy " << E0 << " -> " << E1 << " J, back spall initiation " << t_back
                               << " us, D_fs " << test::json_number(json, "front_spall_diameter_mm") << " mm");
    BOOST_TEST(std::abs(E1 / E0 - 1.0) < 0.01);
    BOOST_TEST(t_back > 2.0e-3 / 6086.0 * 1e6);
    BOOST_TEST(t_back < 0.8);
    BOOST_TEST(test::json_number(json, "front_spall_diameter_mm") > 0.0);
  }
}

namespace {
// The numbers of the JSON array stored under "key" (first occurrence).
std::vector<double> json_array(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*\\[([^\\]]*)\\]");
  std::smatch m;
  if (!std::regex_search(json, m, re)) throw std::runtime_error("no array " + key + " in JSON");
  std::vector<double> v;
  std::stringstream ss(m[1].str());
  for (std::string item; std::getline(ss, item, ',');)
    if (item.find_first_not_of(" \n") != std::string::npos) v.push_back(std::stod(item));
  return v;
}
}  // namespace

// The back-arrival measure on constructed probe histories: at the top probe a single Gaussian
// pulse peaking at t_a; at the back probe a first Gaussian hump peaking at t_b, then a dip and a
// larger second hump. Two dips: to 0.64 of the first hump (the shape seen at distribution 1 with
// MSPH and in the graded run; a half rule takes the second hump) and to 0.835 (distribution 3:
// 0.837; a quarter rule takes the second hump). The first hump times the wave: speed
// (z_top - z_back) / (t_b - t_a) to the parabola's accuracy, and the arrival time the 2 mm plate
// over that speed.
BOOST_AUTO_TEST_CASE(back_arrival_of_constructed_pulses) {
  const double z_top = -1.0e-5, z_back = -1.86e-3, t_a = 5.0e-9, t_b = 0.31e-6;
  auto hump = [](double t, double t0, double w, double a) { return a * std::exp(-0.5 * (t - t0) * (t - t0) / (w * w)); };
  // first hump 0.1 GPa at t_b; the second, 0.15 GPa, a sin^2 pulse of 100 ns from t_b + delay
  // (zero before, so the first peak is exactly at t_b)
  auto back = [&](double t, double delay) {
    const double t2 = t - (t_b + delay), sn = std::sin(std::numbers::pi * t2 / 100.0e-9);
    return hump(t, t_b, 30.0e-9, 0.1e9) + (t2 >= 0.0 && t2 <= 100.0e-9 ? 0.15e9 * sn * sn : 0.0);
  };
  const double dt = 1.0e-10;  // 0.1 ns samples
  for (const auto& [delay, dip_low, dip_high] : {std::tuple{25.0e-9, 0.60, 0.68}, std::tuple{15.0e-9, 0.80, 0.85}}) {
    BOOST_TEST_CONTEXT("second hump " << delay * 1e9 << " ns after the first") {
      ParticleState<2> s;
      s.resize(2, false);
      for (std::size_t i = 0; i < 2; ++i) {
        s.id[i] = i;
        s.x0[i] = s.x[i] = Vec<2>(1.0e-5, i == 0 ? z_top : z_back);
      }
      BackArrivalMeasurement<2> m(ProbeAverage<2>(s, s.x0[0], "pressure", 0.0, 1.0),
                                  ProbeAverage<2>(s, s.x0[1], "pressure", 0.0, 1.0), -2.0e-3, 6.0e3);
      double dip = 1.0;  // the history's own dip between the humps, relative to the first
      for (int k = 0; k <= 6000; ++k) {
        const double t = k * dt;
        s.p[0] = hump(t, t_a, 2.0e-9, 40.0e9);
        s.p[1] = back(t, delay);
        if (t > t_b && t < t_b + delay + 50.0e-9) dip = std::min(dip, s.p[1] / back(t_b, delay));
        m.sample(s, t);
      }
      BOOST_TEST(dip > dip_low);  // the constructed shape is the one described above
      BOOST_TEST(dip < dip_high);
      JsonObject j;
      m.report(j);
      const std::string json = j.str();
      BOOST_TEST_MESSAGE(json);
      const double c = (z_top - z_back) / (t_b - t_a);
      BOOST_TEST(std::abs(test::json_number(json, "back_arrival_back_probe_time_us") * 1e-6 - t_b) < 0.5e-9);
      BOOST_TEST(std::abs(test::json_number(json, "back_arrival_top_time_us") * 1e-6 - t_a) < 0.1e-9);
      BOOST_TEST(std::abs(test::json_number(json, "back_arrival_wave_speed_m_s") / c - 1.0) < 2e-3);
      BOOST_TEST(std::abs(test::json_number(json, "back_arrival_time_us") * 1e-6 / ((z_top + 2.0e-3) / c) - 1.0) < 2e-3);
      BOOST_TEST(test::json_number(json, "back_arrival_back_peak_GPa") < 0.11);  // the first hump's peak
    }
  }
}

namespace {
// Rows of a plate seen by the spall-zone measure: row m at z0 = row_z[m], its particle k at
// r0 = (k + 1/2) dx for k = 0..n-1; particle m n + k, with "failed" and "damage" all zero.
ParticleState<2> constructed_rows(const std::vector<double>& row_z, int n, double dx) {
  ParticleState<2> s;
  s.internal["failed"];
  s.internal["damage"];
  s.resize(row_z.size() * n, false);
  for (std::size_t m = 0; m < row_z.size(); ++m)
    for (int k = 0; k < n; ++k) {
      const std::size_t i = m * n + k;
      s.id[i] = i;
      s.x0[i] = s.x[i] = Vec<2>((k + 0.5) * dx, row_z[m]);
    }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(spall_zone_measures_of_constructed_layers) {
  // A plate of thickness H seen through its two surface layers: particle k of a layer at
  // r0 = (k + 1/2) dx, k = 0..249 (to 5 mm), front z0 = -dx/2, back z0 = -H + dx/2.
  const double dx = 2.0e-5, H = 2.0e-3;
  const int n = 250;
  ParticleState<2> s = constructed_rows({-0.5 * dx, -H + 0.5 * dx}, n, dx);
  auto r0 = [&](int k) { return (k + 0.5) * dx; };
  auto spall = [&](int layer, int k0, int k1) { for (int k = k0; k <= k1; ++k) s.internal["failed"][layer * n + k] = 1.0; };
  auto crush = [&](int layer, int k0, int k1) { for (int k = k0; k <= k1; ++k) s.internal["damage"][layer * n + k] = 1.0; };
  SpallZoneMeasurement<2> zone(0, H, dx, 5.0e-3);
  // front: crushed crater floor k 0-9 (D = 1), spalled ring k 10-20 from 1 us, a spall line
  // k 100-102 at 2 us, and D = 1 only at k 150-151 (and at k 153: one intact particle between,
  // a gap of 2 spacings, so a further run); back: spalled k 0-30 from 0.5 us, D = 1 at k 31-40.
  spall(1, 0, 30);
  zone.sample(s, 0.5e-6);
  crush(0, 0, 9);
  spall(0, 10, 20);
  crush(1, 31, 40);
  zone.sample(s, 1.0e-6);
  spall(0, 100, 102);
  crush(0, 150, 151);
  crush(0, 153, 153);
  zone.sample(s, 2.0e-6);
  JsonObject j;
  zone.report(j);
  const std::string json = j.str();
  BOOST_TEST_MESSAGE(json);
  const double mm = 1e3, tol = 1e-9;
  // hydrostatic-tension spall only
  BOOST_TEST(std::abs(test::json_number(json, "front_spall_diameter_mm") - 2 * r0(102) * mm) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "back_spall_diameter_mm") - 2 * r0(30) * mm) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "front_spall_initiation_us") - 1.0) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "back_spall_initiation_us") - 0.5) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "front_spalled_radius_mm") - r0(20) * mm) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "back_spalled_radius_mm") - r0(30) * mm) < tol);
  BOOST_TEST(test::json_number(json, "front_spall_lines") == 1.0);
  BOOST_TEST(test::json_number(json, "back_spall_lines") == 0.0);
  const auto fl = json_array(json, "front_spall_line_radii_mm"), ft = json_array(json, "front_spall_line_times_us");
  BOOST_REQUIRE(fl.size() == 1u);
  BOOST_REQUIRE(ft.size() == 1u);
  BOOST_TEST(std::abs(fl[0] - r0(100) * mm) < tol);
  BOOST_TEST(std::abs(ft[0] - 2.0) < tol);
  // spalled or D = 1
  BOOST_TEST(std::abs(test::json_number(json, "front_failed_diameter_mm") - 2 * r0(153) * mm) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "back_failed_diameter_mm") - 2 * r0(40) * mm) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "front_failed_radius_mm") - r0(20) * mm) < tol);
  BOOST_TEST(std::abs(test::json_number(json, "back_failed_radius_mm") - r0(40) * mm) < tol);
  BOOST_TEST(test::json_number(json, "front_failed_lines") == 3.0);
  BOOST_TEST(test::json_number(json, "back_failed_lines") == 0.0);
  const auto fd = json_array(json, "front_failed_line_radii_mm");
  BOOST_REQUIRE(fd.size() == 3u);
  BOOST_TEST(std::abs(fd[0] - r0(100) * mm) < tol);
  BOOST_TEST(std::abs(fd[1] - r0(150) * mm) < tol);
  BOOST_TEST(std::abs(fd[2] - r0(153) * mm) < tol);
  // the back layer is unbroken in current r: not perforated
  BOOST_TEST(json.find("\"perforated\": false") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(spall_zone_surface_rows) {
  // The back of a plate in three rows, z0 = -H + (m + 1/2) dx for m = 0 (the face row), 1, 2;
  // particle k of a row at r0 = (k + 1/2) dx. The face row is spalled at k 0-30; a radial line
  // stops one row short of the face (row 1 spalled at k 100-102) and another two rows short (row 2,
  // k 200). One row counts the face row alone; two rows take in the first line, not the second.
  const double dx = 2.0e-5, H = 2.0e-3;
  const int n = 250;
  ParticleState<2> s = constructed_rows({-H + 0.5 * dx, -H + 1.5 * dx, -H + 2.5 * dx}, n, dx);
  auto r0 = [&](int k) { return (k + 0.5) * dx; };
  auto spall = [&](int m, int k0, int k1) { for (int k = k0; k <= k1; ++k) s.internal["failed"][m * n + k] = 1.0; };
  spall(0, 0, 30);
  spall(1, 100, 102);
  spall(2, 200, 200);
  const double mm = 1e3, tol = 1e-9;
  for (const int rows : {1, 2}) {
    SpallZoneMeasurement<2> zone(0, H, dx, 5.0e-3, rows);
    zone.sample(s, 1.0e-6);
    JsonObject j;
    zone.report(j);
    const std::string json = j.str();
    BOOST_TEST_MESSAGE(rows << " row(s): " << json);
    const int outer = rows == 1 ? 30 : 102;
    BOOST_TEST(std::abs(test::json_number(json, "back_spall_diameter_mm") - 2 * r0(outer) * mm) < tol);
    BOOST_TEST(std::abs(test::json_number(json, "back_spalled_radius_mm") - r0(30) * mm) < tol);
    BOOST_TEST(test::json_number(json, "back_spall_lines") == (rows == 1 ? 0.0 : 1.0));
    BOOST_TEST(test::json_number(json, "front_spall_diameter_mm") == 0.0);  // no row within 2 dx of z = 0
  }
}
