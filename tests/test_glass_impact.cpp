// The glass impact's quick scene (verification/glass_impact/quick.toml: 0.5 mm steel sphere at
// 3 km/s on a 2 mm fused-silica plate, coarse, 5 us) end to end. Bounds from physics:
//  - total energy (kinetic + internal + the energy booked with eroded particles) within 1 % of
//    the sphere's 2.30 J: the axisymmetric classic scheme conserves it exactly up to the time
//    integration error (artificial-viscosity heating included), and 1 % is issue #4's bound;
//  - spall starts on the back surface after the compressive wave can have reached it
//    (2 mm / c_l = 0.33 us, c_l = 6.09 km/s) and before 1 us (the paper: about 0.4 us);
//  - finite, positive front and back spall diameters.
// The quick scene's wave arrival and incident pressure are reported, not asserted: at this
// resolution they miss the 2 % and 5 % bounds (README of the case).
// MSPH (conservative form, orders 1 and 2) to 0.8 us: the same energy bound (that form conserves
// exactly up to the time integration; the strong form gains 62 % in 0.5 us here) and the same
// window for the back-surface spall.
#define BOOST_TEST_MODULE glass_impact
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "test_support.hpp"

using namespace msph;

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
