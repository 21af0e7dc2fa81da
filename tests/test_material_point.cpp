// The material-point driver against closed forms (uniaxial strain, objectivity under rigid
// rotation), the JH-2 elastic limit under uniaxial strain at the HEL derived from the EOS, the
// parameter library, and the factory's rejection of invalid data.
#define BOOST_TEST_MODULE material_point
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <numbers>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "materials/material.hpp"
#include "materials/material_point_driver.hpp"
#include "materials/strength/johnson_cook_strength.hpp"
#include "materials/strength/johnson_holmquist2_strength.hpp"
#include "test_support.hpp"

using namespace msph;
namespace tt = boost::test_tools;

namespace {

std::string library_text(const std::string& set) {
  return test::read_text(test::source_path("materials/library/" + set + ".toml"));
}

// A material from a TOML body pasted under [materials.NAME], with --set style overrides.
Material build(const std::string& body, const std::string& name, const std::vector<std::string>& overrides = {}) {
  Scene s = Scene::from_string("[materials." + name + "]\n" + body, "case.toml");
  for (const auto& o : overrides) s.set("materials." + name + "." + o);
  Material m = make_material(name, s.root().table("materials").table(name));
  s.reject_unknown_keys();
  return m;
}

// The SceneError message of building, "" when it builds.
std::string error_of(const std::string& body, const std::string& name, const std::vector<std::string>& overrides = {}) {
  try {
    build(body, name, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string without_lines(std::string text, const std::string& prefix) {
  std::string out, line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) != 0) out += line + "\n";
  return out;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const std::string kElastic = R"(
density = 2230.0
eos = { type = "linear", bulk_modulus = 45.4e9 }
strength = { type = "elastic", shear_modulus = 27.9e9 }
)";

// Table 1 polynomial at e = 0 (B0 = B1 = 0)
double p_silica(double mu) { return 45.4e9 * mu - 138e9 * mu * mu + 290e9 * mu * mu * mu; }
constexpr double kMuHel = 0.0807879508932616;  // root of p_silica(mu) = 2.92 GPa (by hand)

}  // namespace

// Uniaxial strain at a constant rate d: rho = rho0 e^{-d t}, S_xx = (4/3) G d t,
// S_yy = S_zz = -(2/3) G d t, F_xx = e^{d t}, and the energy
//   e = [K (X + e^{-X} - 1) + (4/3) G (1 - (1 + X) e^{-X})] / rho0,  X = ln(rho/rho0).
BOOST_AUTO_TEST_CASE(uniaxial_strain_elastic_closed_form) {
  const Material m = build(kElastic, "bar");
  MaterialPointDriver drv(m);
  const double d = -1e4, dt = 1e-8;
  const int n = 500;
  const auto h = drv.run(paths::uniaxial_strain(d), dt, n);
  const DriverRecord& r = h.back();
  const double t = n * dt, X = -d * t, G = 27.9e9, K = 45.4e9;
  BOOST_TEST(r.t == t, tt::tolerance(1e-12));
  BOOST_TEST(r.rho == 2230.0 * std::exp(X), tt::tolerance(1e-12));
  BOOST_TEST(r.p == K * (std::exp(X) - 1.0), tt::tolerance(1e-10));
  BOOST_TEST(r.S(0, 0) == 4.0 / 3.0 * G * d * t, tt::tolerance(1e-12));
  BOOST_TEST(r.S(1, 1) == -2.0 / 3.0 * G * d * t, tt::tolerance(1e-12));
  BOOST_TEST(r.S(2, 2) == -2.0 / 3.0 * G * d * t, tt::tolerance(1e-12));
  BOOST_TEST(r.sigma_eq == 2.0 * G * X, tt::tolerance(1e-12));
  BOOST_TEST(r.strain(0, 0) == d * t, tt::tolerance(1e-12));
  BOOST_TEST(r.F(0, 0) == std::exp(d * t), tt::tolerance(1e-12));
  BOOST_TEST(r.F(1, 1) == 1.0);
  BOOST_TEST(r.strain_rate == 2.0 / 3.0 * std::abs(d), tt::tolerance(1e-14));
  const double e = (K * (X + std::exp(-X) - 1.0) + 4.0 / 3.0 * G * (1.0 - (1.0 + X) * std::exp(-X))) / 2230.0;
  // explicit (start-of-step stress) energy update: first order, relative error ~ dX / X
  BOOST_TEST(r.e == e, tt::tolerance(1.5 * (-d * dt) / X));
  BOOST_TEST(r.e < e);
}

// Von Mises: first yield where 2 G X = Y, then S_xx stays at -(2/3) Y.
BOOST_AUTO_TEST_CASE(uniaxial_strain_von_mises) {
  const Material m = build(R"(
density = 7830.0
eos = { type = "linear", bulk_modulus = 160e9 }
strength = { type = "von_mises", shear_modulus = 77e9, yield_stress = 1.0e9 }
)", "steel");
  MaterialPointDriver drv(m);
  const double dx = 1e-5;
  const auto h = drv.run(paths::uniaxial_strain(-1e5), 1e-10, 2000);
  const double x_y = 1.0e9 / (2.0 * 77e9);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double x = std::log(h[i].rho / 7830.0);
    if (x < x_y - 1e-12) {
      BOOST_TEST(h[i].eps_p == 0.0);
    } else if (x > x_y + dx) {
      BOOST_TEST(h[i].S(0, 0) == -2.0 / 3.0 * 1.0e9, tt::tolerance(1e-12));
      // all of the equivalent deviatoric strain 2/3 dX is plastic once S is on the surface
      BOOST_TEST(std::abs(h[i].eps_p - 2.0 / 3.0 * (x - x_y)) <= 2.0 / 3.0 * dx + 1e-12);
    }
  }
}

// JH-2 under uniaxial strain. With the Jaumann-rate (hypoelastic) Hooke law the deviator of
// this path is sigma_eq = 2 G ln(rho/rho0), while the HEL of Johnson & Holmquist,
// HEL = P_HEL + (4/3) G mu/(1 + mu), uses the small-strain measure mu/(1 + mu). With A chosen
// so that sigma_y(P_HEL) = 2 G ln(1 + mu_HEL) (and C = 0), the elastic limit must appear at the
// derived mu_HEL, with axial stress P_HEL + (4/3) G ln(1 + mu_HEL), within one strain increment.
BOOST_AUTO_TEST_CASE(jh2_uniaxial_strain_yields_at_the_derived_hel) {
  const double G = 27.9e9, PH = 2.92e9, T = 0.15e9, N = 0.77, dx = 1e-5;
  const double A = (1.0 + kMuHel) * std::log(1.0 + kMuHel) / (kMuHel * std::pow(1.0 + T / PH, N));
  std::ostringstream a;
  a << std::setprecision(17) << A;
  const Material m = build(library_text("fused_silica_table1"), "glass", {"strength.A=" + a.str(), "strength.C=0.0"});
  const auto& jh = dynamic_cast<const JohnsonHolmquist2Strength&>(*m.strength);
  BOOST_TEST(jh.mu_hel() == kMuHel, tt::tolerance(1e-12));
  BOOST_TEST(jh.hel() == 5.7006674e9, tt::tolerance(1e-7));  // 2.92 + (4/3) 27.9 mu/(1+mu) GPa
  MaterialPointDriver drv(m);
  const auto h = drv.run(paths::uniaxial_strain(-1e5), 1e-10, 8500);
  std::size_t k = 0;
  while (k < h.size() && h[k].d_eps_p == 0.0) ++k;
  BOOST_REQUIRE(k > 0);
  BOOST_REQUIRE(k < h.size());
  const double x_hel = std::log(1.0 + kMuHel);
  BOOST_TEST(std::log(h[k - 1].rho / 2230.0) < x_hel + 1e-12);
  BOOST_TEST(std::log(h[k].rho / 2230.0) >= x_hel - 1e-12);
  const double hel_hypo = PH + 4.0 / 3.0 * G * x_hel;  // 5.8100814 GPa
  const double slope = 45.4e9 - 2 * 138e9 * kMuHel + 3 * 290e9 * kMuHel * kMuHel;  // dp/dmu at mu_HEL
  const double tol = 2.0 * (slope * (1.0 + kMuHel) + 4.0 / 3.0 * G) * dx / hel_hypo;
  BOOST_TEST(-h[k].stress(0, 0) == hel_hypo, tt::tolerance(tol));
  BOOST_TEST(hel_hypo == 5.8100814e9, tt::tolerance(1e-7));
  // beyond the elastic limit the state stays on the JH-2 surface, Eq. (2), with the damage of
  // the step's start
  const double sh = jh.sigma_hel();
  for (std::size_t i = k + 1; i < h.size(); ++i) {
    const double ps = h[i].p / PH, D = h[i - 1].damage;
    const double si = A * std::pow(ps + T / PH, N), sf = std::min(0.088 * std::pow(ps, 0.35), 0.5);
    BOOST_TEST(h[i].sigma_eq == sh * (si - D * (si - sf)), tt::tolerance(1e-10));
  }
  BOOST_TEST(h.back().damage > 0.0);
}

// Table 1 as published: A (1 + T*)^N = 0.9665 and the rate term make the intact surface cross
// the elastic path below the HEL. The first yield is the root x_y of
//   2 G x = sigma_HEL 0.93 ((p(e^x - 1) + T) / P_HEL)^0.77 (1 + 0.003 ln(2/3 |d|))
// (bisection on the closed forms here), with axial stress p + (2/3) sigma_y = 5.292 GPa,
// 7.2% below the HEL of 5.701 GPa.
BOOST_AUTO_TEST_CASE(jh2_uniaxial_strain_table1_first_yield) {
  const double G = 27.9e9, PH = 2.92e9, T = 0.15e9, d = -1e5, dx = 1e-5;
  const double sh = 1.5 * 4.0 / 3.0 * G * kMuHel / (1.0 + kMuHel);
  const double rf = 1.0 + 0.003 * std::log(2.0 / 3.0 * std::abs(d));
  auto sy = [&](double x) { return sh * 0.93 * std::pow((p_silica(std::exp(x) - 1.0) + T) / PH, 0.77) * rf; };
  double lo = 1e-6, hi = 0.3;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (2.0 * G * mid - sy(mid) < 0.0 ? lo : hi) = mid;
  }
  const double x_y = 0.5 * (lo + hi);
  const double axial = p_silica(std::exp(x_y) - 1.0) + 2.0 / 3.0 * sy(x_y);
  BOOST_TEST(axial == 5.2921730e9, tt::tolerance(1e-7));
  const Material m = build(library_text("fused_silica_table1"), "glass");
  MaterialPointDriver drv(m);
  const auto h = drv.run(paths::uniaxial_strain(d), 1e-10, 8000);
  std::size_t k = 0;
  while (k < h.size() && h[k].d_eps_p == 0.0) ++k;
  BOOST_REQUIRE(k > 0);
  BOOST_REQUIRE(k < h.size());
  BOOST_TEST(std::log(h[k - 1].rho / 2230.0) < x_y);
  BOOST_TEST(std::log(h[k].rho / 2230.0) >= x_y);
  BOOST_TEST(-h[k].stress(0, 0) == axial, tt::tolerance(2.0 * (45.4e9 + 4.0 / 3.0 * G) * dx / axial));
  const auto& jh = dynamic_cast<const JohnsonHolmquist2Strength&>(*m.strength);
  BOOST_TEST(axial / jh.hel() == 0.92834, tt::tolerance(1e-4));
}

// Jaumann rate under a rigid rotation L = W: S co-rotates, S(t) = R S0 R^T, and its invariants
// stay; forward Euler grows |S| by at most (1 + 4 w^2 dt^2)^(n/2) - 1 ~ 2 w dt theta (first
// order in dt). The pressure does not change (tr D = 0).
BOOST_AUTO_TEST_CASE(rigid_rotation_keeps_invariants) {
  const Material m = build(kElastic, "bar");
  const double w = 1e4, theta = std::numbers::pi / 2.0;
  Mat3 S0;
  S0 << 1.0, 0.5, 0.0, 0.5, -0.3, 0.2, 0.0, 0.2, -0.7;
  S0 *= 1e9;
  double drift[2];
  for (int pass = 0; pass < 2; ++pass) {
    const double dt = (pass == 0 ? 1e-7 : 0.5e-7);
    const int n = static_cast<int>(std::lround(theta / (w * dt)));
    MaterialPoint pt = reference_point(m);
    pt.rho = 1.01 * 2230.0;
    pt.p = m.eos->pressure(pt.rho, 0.0);
    pt.S = S0;
    MaterialPointDriver drv(m, pt);
    const auto h = drv.run(paths::rigid_rotation(w), dt, n);
    const double p0 = 45.4e9 * 0.01, vm0 = von_mises(S0);
    const double bound = 2.0 * w * dt * (n * w * dt);
    for (const auto& r : h) {
      BOOST_TEST(r.p == p0, tt::tolerance(1e-12));
      BOOST_TEST(std::abs(r.sigma_eq / vm0 - 1.0) <= 1.01 * bound);
    }
    const double a = w * h.back().t;
    Mat3 R = Mat3::Identity();
    R(0, 0) = R(1, 1) = std::cos(a);
    R(1, 0) = std::sin(a);
    R(0, 1) = -std::sin(a);
    BOOST_TEST((h.back().S - R * S0 * R.transpose()).norm() <= 2.0 * bound * S0.norm());
    BOOST_TEST(h.back().F.isApprox(R, 1e-10));
    drift[pass] = h.back().sigma_eq / vm0 - 1.0;
  }
  BOOST_TEST(drift[0] > 0.0);
  BOOST_TEST(drift[0] / drift[1] == 2.0, tt::tolerance(0.02));  // first order in dt
}

BOOST_AUTO_TEST_CASE(library_sets_build) {
  for (const std::string set :
       {"fused_silica_table1", "float_glass_holmquist", "steel_4340", "copper_ofhc", "iron_armco"}) {
    BOOST_TEST_CONTEXT(set) {
      // pasted as the body of [materials.NAME]
      const Material m = build(library_text(set), "x");
      BOOST_TEST(m.is_plastic());
      BOOST_TEST((m.damage != nullptr));
      const bool glass = set.find("glass") != std::string::npos || set.find("silica") != std::string::npos;
      BOOST_TEST(m.needs_temperature() == !glass);
      BOOST_TEST((m.failure != nullptr) == glass);
      // and as a preset
      Scene s = Scene::from_string("[materials.x]\npreset = \"" + set + "\"\n", "preset.toml");
      s.resolve_presets(MSPH_LIBRARY_DIR);
      const Material p = make_material("x", s.root().table("materials").table("x"));
      s.reject_unknown_keys();
      BOOST_TEST(p.rho0 == m.rho0);
      BOOST_TEST(p.shear_modulus() == m.shear_modulus());
    }
  }
  const Material steel = build(library_text("steel_4340"), "steel");
  const auto& jc = dynamic_cast<const JohnsonCookStrength&>(*steel.strength);
  BOOST_TEST(jc.params().C == 0.014);  // Table 2's 0.14 corrected
  BOOST_TEST(steel.thermal->specific_heat == 477.0);
  BOOST_TEST(steel.thermal->room_temperature == 300.0);
  BOOST_TEST(steel.eos->reference_bulk_modulus() == 7830.0 * 4050.0 * 4050.0, tt::tolerance(1e-14));
  // paper Sec. 3.2: longitudinal speed 5.43 km/s for the steel. (Its 6.21 km/s for the glass
  // does not follow from Table 1: sqrt((45.4 + (4/3) 27.9) GPa / 2230 kg/m^3) = 6.086 km/s.)
  BOOST_TEST(steel.reference_longitudinal_speed() == 5430.0, tt::tolerance(2e-3));
  const Material glass = build(library_text("fused_silica_table1"), "glass");
  BOOST_TEST(glass.reference_longitudinal_speed() == std::sqrt((45.4e9 + 4.0 / 3.0 * 27.9e9) / 2230.0),
             tt::tolerance(1e-14));
}

// The sound speed of the time step and the viscosity: longitudinal, c^2 = (dp/drho)_s + 4 G /
// (3 rho), for an intact point; bulk only, (dp/drho)_s, for a failed (spalled) one, which carries
// no deviator. Table 1's glass at rho0 and e = 0: (A1 + 4 G / 3) / rho0 against A1 / rho0; in
// expansion at the 1 % density floor of the glass scenes the polynomial's tension branch gives
// C1 / rho0 (Table 1: C1 = A1 = 45.4 GPa; C2 = 0), where the shear term alone would be
// 4 G / (3 * 0.01 rho0) (41 km/s).
BOOST_AUTO_TEST_CASE(failed_points_have_the_bulk_sound_speed) {
  const Material glass = build(library_text("fused_silica_table1"), "glass");
  const double rho0 = 2230.0, K = 45.4e9, G = 27.9e9;
  BOOST_TEST(glass.sound_speed(rho0, 0.0) == std::sqrt((K + 4.0 * G / 3.0) / rho0), tt::tolerance(1e-14));
  BOOST_TEST(glass.sound_speed(rho0, 0.0, true) == std::sqrt(K / rho0), tt::tolerance(1e-14));
  BOOST_TEST(glass.sound_speed(0.01 * rho0, 0.0, true) == std::sqrt(K / rho0), tt::tolerance(1e-12));
  BOOST_TEST(glass.sound_speed(0.01 * rho0, 0.0) == std::sqrt(K / rho0 + 4.0 * G / (3.0 * 0.01 * rho0)),
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(invalid_data_is_rejected_naming_material_and_key) {
  const std::string glass = library_text("fused_silica_table1"), steel = library_text("steel_4340");
  struct Case {
    std::string body, name;
    std::vector<std::string> sets;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {glass, "glass", {"strength.shear_modulus=-27.9e9"}, {"materials.glass.strength.shear_modulus", "out of range"}},
      {steel, "steel", {"eos.bulk_sound_speed=-1.0"}, {"materials.steel.eos.bulk_sound_speed"}},
      {steel, "steel", {"strength.melting_temperature=250.0"},
       {"materials.steel.strength.melting_temperature", "room temperature"}},
      {steel, "steel", {"thermal.room_temperature=1800.0"}, {"materials.steel.strength.melting_temperature"}},
      {steel, "steel", {"damage.melting_temperature=290.0"}, {"materials.steel.damage.melting_temperature"}},
      {steel, "steel", {"strength.type=johnson_cock"}, {"materials.steel.strength.type", "unknown value 'johnson_cock'"}},
      {glass, "glass", {"eos.type=tillotson"}, {"materials.glass.eos.type", "unknown value"}},
      {glass, "glass", {"damage.type=lemaitre"}, {"materials.glass.damage.type", "unknown value"}},
      {glass, "glass", {"failure.type=cracking"}, {"materials.glass.failure.type", "unknown value"}},
      {without_lines(glass, "eos.A2"), "glass", {}, {"materials.glass.eos.A2", "missing"}},
      {without_lines(glass, "strength.hel_pressure"), "glass", {}, {"materials.glass.strength.hel_pressure", "missing"}},
      {without_lines(steel, "damage.d3"), "steel", {}, {"materials.steel.damage.d3", "missing"}},
      {steel, "steel", {"damage.type=johnson_holmquist2"}, {"materials.steel.damage.type", "johnson_holmquist2"}},
      {without_lines(steel, "thermal."), "steel", {}, {"materials.steel.thermal", "missing required table"}},
      {steel, "steel", {"strength.n=0.0"}, {"materials.steel.strength.n"}},
      {steel, "steel", {"thermal.specific_heat=0.0"}, {"materials.steel.thermal.specific_heat"}},
      {glass, "glass", {"strength.fracture_strength_max=-0.5"}, {"materials.glass.strength.fracture_strength_max"}},
      {glass, "glass", {"strength.tensile_strength=-1e6"}, {"materials.glass.strength.tensile_strength"}},
      {glass, "glass", {"strength.hel_pressure=1e15"}, {"materials.glass.strength.hel_pressure", "HEL"}},
      {glass, "glass", {"damage.D1=0.0"}, {"materials.glass.damage.D1"}},
      {glass, "glass", {"failure.pressure=-150e6"}, {"materials.glass.failure.pressure"}},
      {glass, "glass", {"eos.C1=0.0"}, {"materials.glass.eos.C1"}},
      {glass, "glass", {"strength.yield_stress=1e9"}, {"materials.glass.strength.yield_stress", "unknown key"}},
      {glass, "glass", {"strength.type=none"}, {"materials.glass.damage.type", "plastic strength"}},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.body, c.name, c.sets);
    BOOST_TEST_CONTEXT((c.sets.empty() ? std::string("(removed key)") : c.sets[0]) << " -> " << e) {
      BOOST_TEST(contains(e, "case.toml"));
      for (const auto& part : c.expect) BOOST_TEST(contains(e, part));
      BOOST_TEST(!contains(e, "\n"));
    }
  }
}
