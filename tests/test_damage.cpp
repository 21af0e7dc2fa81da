// Damage and failure: JH-2 damage (Eq. 3) reaches D = 1 at eps_p = eps_f under constant
// pressure, after which the strength follows the fracture curve and its cap; Johnson-Cook
// damage (Eq. 6) accumulates at its closed-form rate for fixed triaxiality and erodes at D = 1;
// the spall criterion fails a point below -150 MPa, which then carries no tension nor shear;
// JH-2 bulking books the shear energy that damage releases as pressure (energy balance).
#define BOOST_TEST_MODULE damage
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "materials/damage/johnson_cook_damage.hpp"
#include "materials/damage/johnson_holmquist2_bulking.hpp"
#include "materials/damage/johnson_holmquist2_damage.hpp"
#include "materials/material.hpp"
#include "materials/material_point_driver.hpp"
#include "materials/strength/johnson_holmquist2_strength.hpp"
#include "test_support.hpp"

using namespace msph;
namespace tt = boost::test_tools;

namespace {

// A material from a library parameter set pasted under [materials.NAME], with overrides
// ("strength.B=0.6"); every key must be read.
Material library_material(const std::string& set, const std::vector<std::string>& overrides = {}) {
  const std::string text = test::read_text(test::source_path("materials/library/" + set + ".toml"));
  Scene s = Scene::from_string("[materials.m]\n" + text, set + ".toml");
  for (const auto& o : overrides) s.set("materials.m." + o);
  Material m = make_material("m", s.root().table("materials").table("m"));
  s.reject_unknown_keys();
  return m;
}

constexpr double kMuHel = 0.0807879508932616;  // root of the Table 1 cubic at 2.92 GPa (by hand)

// Fused silica held at p = P_HEL (mu = mu_HEL, B0 = B1 = 0) and sheared: returns the records.
std::vector<DriverRecord> shear_at_p_hel(const Material& m, double gamma_dot, double dt, int n) {
  MaterialPoint pt = reference_point(m);
  pt.rho = m.rho0 * (1.0 + kMuHel);
  pt.p = m.eos->pressure(pt.rho, pt.e);
  MaterialPointDriver drv(m, pt);
  return drv.run(paths::pure_shear(gamma_dot), dt, n);
}

}  // namespace

BOOST_AUTO_TEST_CASE(jh2_damage_reaches_one_at_the_fracture_strain) {
  const Material m = library_material("fused_silica_table1");
  const auto& jh = dynamic_cast<const JohnsonHolmquist2Strength&>(*m.strength);
  // p* = 1, T* = 0.15/2.92: eps_f = 0.053 (1 + 0.15/2.92)^0.85 (Eq. 3b)
  const double eps_f = 0.053 * std::pow(1.0 + 0.15 / 2.92, 0.85);
  // pure shear gamma_dot = 1e3/s: equivalent rate gamma_dot / sqrt(3)
  const double rf = 1.0 + 0.003 * std::log(1e3 / std::sqrt(3.0));
  const auto h = shear_at_p_hel(m, 1e3, 2e-8, 6000);
  bool reached = false;
  double prev_eps = 0.0;
  for (const auto& r : h) {
    BOOST_TEST(r.p == 2.92e9, tt::tolerance(1e-12));  // constant pressure
    if (!reached) {
      BOOST_TEST(r.damage == std::min(1.0, r.eps_p / eps_f), tt::tolerance(1e-10));  // Eq. 3a, eps_f fixed
      if (r.damage >= 1.0) {
        reached = true;
        BOOST_TEST(prev_eps < eps_f);
        BOOST_TEST(r.eps_p >= eps_f);
        BOOST_TEST(r.eps_p - prev_eps < 1e-4);  // within one step's plastic strain
      }
      prev_eps = r.eps_p;
    } else if (r.d_eps_p > 0.0) {
      // fully damaged: the fracture curve sigma_HEL B (p*)^M (1 + C ln epsdot*), p* = 1
      BOOST_TEST(r.damage == 1.0);
      BOOST_TEST(r.sigma_eq == jh.sigma_hel() * 0.088 * rf, tt::tolerance(1e-10));
    }
  }
  BOOST_TEST(reached);
  BOOST_TEST(h.back().sigma_eq == jh.sigma_hel() * 0.088 * rf, tt::tolerance(1e-10));
  BOOST_TEST(!m.damage->erodes());  // the paper deletes no glass
}

BOOST_AUTO_TEST_CASE(jh2_fractured_strength_is_capped) {
  // B = 0.6: B (p*)^M rf > sigma_f*max = 0.5 at p* = 1, so the fractured strength is the cap
  const Material m = library_material("fused_silica_table1", {"strength.B=0.6"});
  const auto& jh = dynamic_cast<const JohnsonHolmquist2Strength&>(*m.strength);
  const auto h = shear_at_p_hel(m, 1e3, 2e-8, 20000);
  BOOST_TEST(h.back().damage == 1.0);
  BOOST_TEST(h.back().d_eps_p > 0.0);
  BOOST_TEST(h.back().sigma_eq == 0.5 * jh.sigma_hel(), tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(jh2_damage_increments_and_tension) {
  const Material m = library_material("fused_silica_table1");
  const auto& d = dynamic_cast<const JohnsonHolmquist2Damage&>(*m.damage);
  MaterialPoint pt;
  pt.p = 5.84e9;  // p* = 2
  const double eps_f = 0.053 * std::pow(2.0 + 0.15 / 2.92, 0.85);
  BOOST_TEST(d.fracture_strain(pt.p) == eps_f, tt::tolerance(1e-13));
  d.accumulate(pt, 0.01);
  BOOST_TEST(pt.damage == 0.01 / eps_f, tt::tolerance(1e-13));
  d.accumulate(pt, 0.02);
  BOOST_TEST(pt.damage == 0.03 / eps_f, tt::tolerance(1e-13));
  d.accumulate(pt, 1.0);
  BOOST_TEST(pt.damage == 1.0);
  // p* + T* <= 0: eps_f = minimum_fracture_strain (default 0): any plastic strain fractures
  MaterialPoint t;
  t.p = -0.2e9;
  BOOST_TEST(d.fracture_strain(t.p) == 0.0);
  d.accumulate(t, 1e-9);
  BOOST_TEST(t.damage == 1.0);
  const Material m2 = library_material("fused_silica_table1", {"damage.minimum_fracture_strain=0.01"});
  MaterialPoint t2;
  t2.p = -0.2e9;
  m2.damage->accumulate(t2, 1e-3);
  BOOST_TEST(t2.damage == 0.1, tt::tolerance(1e-13));
}

// JH-2 bulking (Johnson & Holmquist 1994; materials/damage/johnson_holmquist2_bulking.hpp): the
// increment is the root of the energy balance (dP1 - dP0) mu + (dP1^2 - dP0^2) / (2 K1) = beta dU,
// grows only in compression, and beta = 0 leaves the pressure alone.
BOOST_AUTO_TEST_CASE(jh2_bulking_increment_balances_the_released_energy) {
  const JohnsonHolmquist2Bulking b{1.0, 45.4e9};
  for (const double mu : {1e-4, 0.0808, 0.3})
    for (const double dP0 : {0.0, 0.2e9}) {
      const double dU = 3e6;  // J/m^3
      const double dP1 = b.increment(dP0, mu, dU);
      BOOST_TEST(dP1 > dP0);
      const double balance = (dP1 - dP0) * mu + (dP1 * dP1 - dP0 * dP0) / (2.0 * b.K1);
      BOOST_TEST(balance == dU, tt::tolerance(1e-9));
    }
  BOOST_TEST(b.increment(0.1e9, -0.003, 3e6) == 0.1e9);  // tension: kept (see the header)
  BOOST_TEST(b.increment(0.1e9, 0.05, 0.0) == 0.1e9);    // nothing released
  const JohnsonHolmquist2Bulking half{0.5, 45.4e9};
  const double dP = half.increment(0.0, 0.05, 3e6);
  BOOST_TEST(dP * 0.05 + dP * dP / (2.0 * 45.4e9) == 1.5e6, tt::tolerance(1e-9));
}

// Fused silica sheared at mu = mu_HEL with beta = 1: every step that raises D books its released
// shear energy, (sigma_y(D_old)^2 - sigma_y(D_new)^2) / (6 G) at the step's pressure, as bulking
// pressure by the balance above; with the default beta = 0 the pressure stays P_HEL.
BOOST_AUTO_TEST_CASE(jh2_bulking_under_shear_at_the_hel) {
  const Material off = library_material("fused_silica_table1");
  BOOST_TEST(!off.has_bulking());
  for (const auto& r : shear_at_p_hel(off, 1e3, 2e-8, 6000)) BOOST_TEST(r.p == 2.92e9, tt::tolerance(1e-12));
  const Material m = library_material("fused_silica_table1", {"damage.bulking=1.0"});
  const auto& jh = dynamic_cast<const JohnsonHolmquist2Strength&>(*m.strength);
  const double K1 = 45.4e9, G = 27.9e9, rate = 1e3 / std::sqrt(3.0);
  const auto h = shear_at_p_hel(m, 1e3, 2e-8, 20000);
  const double p_eos = h.front().p;  // P_HEL to rounding; B0 = B1 = 0: the same all along this path
  BOOST_TEST(p_eos == 2.92e9, tt::tolerance(1e-12));
  double dP_old = 0.0, D_old = 0.0;
  int damaging_steps = 0;
  for (const auto& r : h) {
    const double dP = r.p - p_eos;
    if (r.damage > D_old) {
      const double p_step = p_eos + dP_old;  // the pressure the step's return map and damage saw
      const double s0 = jh.strength(p_step, rate, D_old), s1 = jh.strength(p_step, rate, r.damage);
      const double dU = (s0 * s0 - s1 * s1) / (6.0 * G);
      const double balance = (dP - dP_old) * kMuHel + (dP * dP - dP_old * dP_old) / (2.0 * K1);
      BOOST_TEST(balance == dU, tt::tolerance(1e-6));
      ++damaging_steps;
    } else {
      BOOST_TEST(dP == dP_old);  // no damage, no bulking
    }
    dP_old = dP;
    D_old = r.damage;
  }
  BOOST_TEST(damaging_steps > 10);
  BOOST_TEST(h.back().damage == 1.0);
  BOOST_TEST(h.back().p > 2.92e9);  // the comminuted glass carries the bulking pressure
}

BOOST_AUTO_TEST_CASE(johnson_cook_damage_rate_at_fixed_triaxiality) {
  const Material m = library_material("steel_4340");
  const auto& d = dynamic_cast<const JohnsonCookDamage&>(*m.damage);
  BOOST_TEST(m.damage->erodes());
  BOOST_TEST(m.damage->needs_temperature());
  const double sig = 800e6;
  MaterialPoint pt;
  pt.S = Mat3::Zero();
  pt.S.diagonal() << 2.0 / 3.0 * sig, -1.0 / 3.0 * sig, -1.0 / 3.0 * sig;  // uniaxial tension deviator
  pt.p = -sig / 3.0;                                                     // mean stress +sig/3
  pt.strain_rate = 100.0;
  pt.temperature = 600.0;
  // sigma* = 1/3 (Eq. 6, mean stress over sigma_eq; positive in tension)
  BOOST_TEST(JohnsonCookDamage::triaxiality(pt.p, von_mises(pt.S)) == 1.0 / 3.0, tt::tolerance(1e-14));
  const double eps_f = (0.05 + 3.44 * std::exp(-2.12 / 3.0)) * (1.0 + 0.002 * std::log(100.0)) *
                       (1.0 + 0.61 * (300.0 / 1493.0));
  BOOST_TEST(d.fracture_strain(1.0 / 3.0, 100.0, 600.0) == eps_f, tt::tolerance(1e-13));
  for (int k = 1; k <= 5; ++k) {
    d.accumulate(pt, 0.01);
    BOOST_TEST(pt.damage == k * 0.01 / eps_f, tt::tolerance(1e-12));
  }
  // compression (sigma* = -1) is more ductile; rate below epsdot0 and cold: no rate, T* = 0
  const double eps_c = 0.05 + 3.44 * std::exp(2.12);
  BOOST_TEST(d.fracture_strain(-1.0, 0.1, 250.0) == eps_c, tt::tolerance(1e-13));
  MaterialPoint c;
  c.S = pt.S;
  c.p = sig;
  c.strain_rate = 0.1;
  c.temperature = 250.0;
  d.accumulate(c, 0.5);
  BOOST_TEST(c.damage == 0.5 / eps_c, tt::tolerance(1e-13));
  // Armco iron (d1 < 0) at sigma* = 3: eps_f = -2.20 + 5.43 e^-1.41 < 0, fractures at once
  const Material fe = library_material("iron_armco");
  const auto& dfe = dynamic_cast<const JohnsonCookDamage&>(*fe.damage);
  BOOST_TEST(dfe.fracture_strain(3.0, 1.0, 300.0) == -2.20 + 5.43 * std::exp(-1.41), tt::tolerance(1e-12));
  MaterialPoint f;
  f.S = pt.S;
  f.p = -3.0 * sig;
  f.temperature = 300.0;
  dfe.accumulate(f, 1e-6);
  BOOST_TEST(f.damage == 1.0);
}

BOOST_AUTO_TEST_CASE(johnson_cook_damage_erodes_through_update) {
  const Material m = library_material("steel_4340");
  MaterialPoint pt = reference_point(m);
  pt.S = Mat3::Zero();
  pt.S(0, 1) = pt.S(1, 0) = 2e9;  // far above the flow stress: a return with d_eps_p > 0
  pt.damage = 0.999;
  pt.strain_rate = 1.0;
  const UpdateResult r = m.update(pt);
  BOOST_TEST(r.d_eps_p > 0.0);
  BOOST_TEST(pt.damage == 1.0);
  BOOST_TEST(r.eroded_now);
  // pure shear, p = 0: sigma* = 0, eps_f = (d1 + d2)(1)(1) = 3.49; D = 0.999 + d / 3.49 capped
  BOOST_TEST(r.d_eps_p > 0.001 * 3.49);
}

BOOST_AUTO_TEST_CASE(spall_fails_below_150_mpa_and_then_carries_no_tension_nor_shear) {
  const Material m = library_material("fused_silica_table1");
  MaterialPointDriver drv(m);
  // hydrostatic tension: p = C1 mu until p < -150 MPa, i.e. mu < -150e6 / 45.4e9
  const double mu_spall = -150e6 / 45.4e9;
  const auto h = drv.run(paths::hydrostatic(1e4), 1e-9, 1000);
  std::size_t k = 0;
  while (k < h.size() && !h[k].failed) ++k;
  BOOST_REQUIRE(k < h.size());
  BOOST_TEST(h[k].mu < mu_spall);
  BOOST_TEST((k == 0 || h[k - 1].mu >= mu_spall));
  for (std::size_t i = 0; i < k; ++i) BOOST_TEST(h[i].p == 45.4e9 * h[i].mu, tt::tolerance(1e-9));
  for (std::size_t i = k; i < h.size(); ++i) {
    BOOST_TEST(h[i].p == 0.0);
    BOOST_TEST(h[i].S.norm() == 0.0);
  }
  // sheared and stretched further: still no shear, no tension
  Mat3 L = Mat3::Zero();
  L(0, 1) = 1e4;
  L(0, 0) = 1e3;
  for (const auto& r : drv.run(paths::constant(L), 1e-9, 200)) {
    BOOST_TEST(r.failed);
    BOOST_TEST(r.p == 0.0);
    BOOST_TEST(r.S.norm() == 0.0);
  }
  // recompressed past rho0: it carries compression, p = A1 mu + A2 mu^2 + A3 mu^3, still no shear
  const auto c = drv.run(paths::hydrostatic(-1e5), 1e-9, 2000);
  const DriverRecord& last = c.back();
  BOOST_TEST(last.mu > 0.0);
  const double mu = last.mu;
  BOOST_TEST(last.p == 45.4e9 * mu - 138e9 * mu * mu + 290e9 * mu * mu * mu, tt::tolerance(1e-9));
  BOOST_TEST(last.S.norm() == 0.0);
}
