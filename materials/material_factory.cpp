// make_material: a Material from its scene table [materials.NAME]. Every key is read through
// SceneNode (type and range checked, defaults written into the resolved scene); every physical
// bound is a SceneError naming the material and the key. SI units; p positive in compression.
#include <functional>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/scene.hpp"
#include "materials/damage/johnson_cook_damage.hpp"
#include "materials/damage/johnson_holmquist2_damage.hpp"
#include "materials/eos/linear_eos.hpp"
#include "materials/eos/mie_gruneisen_eos.hpp"
#include "materials/eos/polynomial_eos.hpp"
#include "materials/failure/spall_criterion.hpp"
#include "materials/material.hpp"
#include "materials/strength/elastic_strength.hpp"
#include "materials/strength/johnson_cook_strength.hpp"
#include "materials/strength/johnson_holmquist2_strength.hpp"
#include "materials/strength/von_mises_strength.hpp"

namespace msph {

namespace {

// Gives the thermal data of the material, or fails naming the key 'thermal' when it is absent
// (the argument names the model that needs it).
using ThermalFor = std::function<const Thermal&(const std::string& model)>;

std::unique_ptr<Eos> make_eos(const SceneNode& t, double rho0) {
  const std::string type = t.choice("type", {"linear", "polynomial", "mie_gruneisen"});
  if (type == "linear") return std::make_unique<LinearEos>(rho0, t.number("bulk_modulus", Range::positive()));
  if (type == "polynomial") {
    PolynomialEos::Params c;
    c.A1 = t.number("A1", Range::positive());  // [Pa] bulk modulus in compression
    c.A2 = t.number("A2");                     // [Pa]
    c.A3 = t.number("A3");                     // [Pa]
    c.B0 = t.number("B0");                     // [-]
    c.B1 = t.number("B1");                     // [-]
    c.C1 = t.number("C1", Range::positive());  // [Pa] bulk modulus in tension
    c.C2 = t.number("C2");                     // [Pa]
    return std::make_unique<PolynomialEos>(rho0, c);
  }
  if (type == "mie_gruneisen") {
    const double c = t.number("bulk_sound_speed", Range::positive());   // [m/s]
    const double s = t.number("hugoniot_slope", Range::positive());     // [-]
    const double g = t.number("gruneisen_gamma", Range::non_negative());  // [-]
    return std::make_unique<MieGruneisenEos>(rho0, c, s, g);
  }
  t.fail("type", "unhandled EOS type");
}

double melting_temperature(const SceneNode& t, double theta0, std::optional<double> def) {
  const double tm = def ? t.number("melting_temperature", *def, Range::positive())
                        : t.number("melting_temperature", Range::positive());  // [K]
  if (!(tm > theta0))
    t.fail("melting_temperature",
           fmt::format("value {:g} K must exceed the room temperature {:g} K (thermal.room_temperature)",
                       tm, theta0));
  return tm;
}

std::unique_ptr<Strength> make_strength(const SceneNode& t, const Eos& eos, double rho0,
                                        const ThermalFor& thermal) {
  const std::string type =
      t.choice("type", {"none", "elastic", "von_mises", "johnson_cook", "johnson_holmquist2"});
  if (type == "none") return nullptr;
  const double G = t.number("shear_modulus", Range::positive());  // [Pa]
  if (type == "elastic") return std::make_unique<ElasticStrength>(G);
  if (type == "von_mises") return std::make_unique<VonMisesStrength>(G, t.number("yield_stress", Range::positive()));
  if (type == "johnson_cook") {
    const double theta0 = thermal("strength type 'johnson_cook'").room_temperature;
    JohnsonCookStrength::Params c;
    c.A = t.number("A", Range::positive());       // [Pa]
    c.B = t.number("B", Range::non_negative());   // [Pa]
    c.n = t.number("n", Range::positive());       // [-]
    c.C = t.number("C", Range::non_negative());   // [-]
    c.m = t.number("m", Range::positive());       // [-]
    c.melting_temperature = melting_temperature(t, theta0, std::nullopt);
    c.room_temperature = theta0;
    c.reference_strain_rate = t.number("reference_strain_rate", 1.0, Range::positive());  // [1/s]
    return std::make_unique<JohnsonCookStrength>(G, c);
  }
  if (type == "johnson_holmquist2") {
    JohnsonHolmquist2Strength::Params c;
    c.A = t.number("A", Range::positive());                                // [-]
    c.B = t.number("B", Range::non_negative());                            // [-]
    c.C = t.number("C", Range::non_negative());                            // [-]
    c.N = t.number("N", Range::positive());                                // [-]
    c.M = t.number("M", Range::positive());                                // [-]
    c.fracture_strength_max = t.number("fracture_strength_max", Range::non_negative());  // [-]
    // T [Pa]: default 0.15 GPa, Holmquist et al.'s float-glass value (= the reference paper's
    // 150 MPa spall pressure); the paper's Table 1 does not list it.
    c.tensile_strength = t.number("tensile_strength", 0.15e9, Range::non_negative());
    c.hel_pressure = t.number("hel_pressure", Range::positive());          // [Pa]
    c.reference_strain_rate = t.number("reference_strain_rate", 1.0, Range::positive());  // [1/s]
    try {
      return std::make_unique<JohnsonHolmquist2Strength>(G, c, eos, rho0);
    } catch (const std::domain_error& e) {
      t.fail("hel_pressure", e.what());
    }
  }
  t.fail("type", "unhandled strength type");
}

std::unique_ptr<Damage> make_damage(const SceneNode& t, const Strength* strength, const ThermalFor& thermal) {
  const std::string type = t.choice("type", {"johnson_cook", "johnson_holmquist2"});
  if (!strength || !strength->plastic())
    t.fail("type", fmt::format("damage '{}' accumulates plastic strain and needs a plastic strength "
                               "model (von_mises, johnson_cook, johnson_holmquist2)", type));
  if (type == "johnson_cook") {
    const Thermal& th = thermal("damage type 'johnson_cook'");
    // melting temperature and reference rate default to those of a Johnson-Cook strength
    const auto* jc = dynamic_cast<const JohnsonCookStrength*>(strength);
    JohnsonCookDamage::Params c;
    c.d1 = t.number("d1");
    c.d2 = t.number("d2");
    c.d3 = t.number("d3");
    c.d4 = t.number("d4");
    c.d5 = t.number("d5");
    if (!(c.d1 + c.d2 > 0.0))
      t.fail("d2", fmt::format("d1 + d2 = {:g} is the fracture strain at zero triaxiality and must be > 0",
                               c.d1 + c.d2));
    c.room_temperature = th.room_temperature;
    c.melting_temperature = melting_temperature(
        t, th.room_temperature, jc ? std::optional<double>(jc->params().melting_temperature) : std::nullopt);
    c.reference_strain_rate = t.number("reference_strain_rate", jc ? jc->params().reference_strain_rate : 1.0,
                                       Range::positive());  // [1/s]
    return std::make_unique<JohnsonCookDamage>(c);
  }
  if (type == "johnson_holmquist2") {
    const auto* jh = dynamic_cast<const JohnsonHolmquist2Strength*>(strength);
    if (!jh)
      t.fail("type", fmt::format("damage 'johnson_holmquist2' reads P_HEL and T of the JH-2 strength and "
                                 "needs strength type 'johnson_holmquist2' in the same material, not '{}'",
                                 strength->name()));
    JohnsonHolmquist2Damage::Params c;
    c.D1 = t.number("D1", Range::positive());       // [-]
    c.D2 = t.number("D2", Range::non_negative());   // [-]
    c.minimum_fracture_strain = t.number("minimum_fracture_strain", 0.0, Range::non_negative());  // [-]
    c.hel_pressure = jh->hel_pressure();
    c.tensile_strength = jh->tensile_strength();
    return std::make_unique<JohnsonHolmquist2Damage>(c);
  }
  t.fail("type", "unhandled damage type");
}

std::unique_ptr<Failure> make_failure(const SceneNode& t, const Strength* strength) {
  const std::string type = t.choice("type", {"spall"});
  if (!strength)
    t.fail("type", "a failure criterion removes tension and shear of a solid and needs a strength model");
  if (type == "spall") return std::make_unique<SpallCriterion>(t.number("pressure", Range::positive()));  // [Pa]
  t.fail("type", "unhandled failure type");
}

}  // namespace

Material make_material(const std::string& name, const SceneNode& table) {
  Material m;
  m.name = name;
  m.rho0 = table.number("density", Range::positive());  // [kg/m^3]
  // A density floor, for material that breaks up (spalled glass): its debris particles separate
  // and the additive continuity sum sum_j m_j v_ij . grad W can drive a lone particle's density
  // through zero; the floor keeps it a finite kernel volume m / rho (as Spheral's rhoMin does).
  m.rho_min = table.number("density_min_ratio", 0.0, Range::closed(0.0, 1.0)) * m.rho0;
  m.eos = make_eos(table.table("eos"), m.rho0);

  std::optional<Thermal> thermal;
  if (auto t = table.optional_table("thermal")) {
    Thermal th;
    th.specific_heat = t->number("specific_heat", Range::positive());                 // [J/(kg K)]
    th.room_temperature = t->number("room_temperature", 300.0, Range::positive());    // [K]
    thermal = th;
  }
  const ThermalFor need_thermal = [&](const std::string& model) -> const Thermal& {
    if (!thermal)
      table.fail("thermal", "missing required table: " + model +
                                " needs temperature; give thermal = { specific_heat = c_v [J/(kg K)], "
                                "room_temperature = theta0 [K] }");
    return *thermal;
  };

  if (auto s = table.optional_table("strength")) m.strength = make_strength(*s, *m.eos, m.rho0, need_thermal);
  if (auto d = table.optional_table("damage")) {
    if (d->has("type") && d->string("type") == "none") d->accept_all();  // switched off (e.g. a preset's)
    else m.damage = make_damage(*d, m.strength.get(), need_thermal);
    // JH-2 bulking (materials/damage/johnson_holmquist2_bulking.hpp): beta, 0 (off) to 1
    if (m.damage && m.damage->name() == "johnson_holmquist2") {
      m.bulking.beta = d->number("bulking", 0.0, Range::closed(0.0, 1.0));  // [-]
      m.bulking.K1 = m.eos->reference_bulk_modulus();                       // [Pa]
    }
  }
  if (auto f = table.optional_table("failure")) m.failure = make_failure(*f, m.strength.get());
  // temperature is tracked only when a model reads it
  if ((m.strength && m.strength->needs_temperature()) || (m.damage && m.damage->needs_temperature()))
    m.thermal = std::make_unique<Thermal>(need_thermal("this material"));
  return m;
}

}  // namespace msph
