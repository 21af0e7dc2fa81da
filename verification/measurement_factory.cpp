#include "verification/measurement_factory.hpp"

#include <algorithm>

#include "verification/bar_impact/interface_stress_measurement.hpp"
#include "verification/elastic_wave/wave_speed_measurement.hpp"
#include "verification/glass_impact/back_arrival_measurement.hpp"
#include "verification/glass_impact/spall_zone_measurement.hpp"
#include "verification/oscillating_plate/cantilever_mode.hpp"
#include "verification/oscillating_plate/period_measurement.hpp"
#include "verification/radial_vibration/breathing_mode.hpp"
#include "verification/plate_impact/incident_pressure_measurement.hpp"
#include "verification/taylor_bar/taylor_bar_measurement.hpp"
#include "verification/tensile_instability/particle_distribution_measurement.hpp"

namespace msph {

template <int Dim>
std::unique_ptr<Measurement<Dim>> make_measurement(const SceneNode& t, const MeasurementContext<Dim>& ctx) {
  const ParticleState<Dim>& state = ctx.state;
  const Domain<Dim>& domain = ctx.domain;
  const std::vector<Material>& materials = ctx.materials;
  const std::map<std::string, std::uint16_t>& material_index = ctx.material_index;
  const std::string type = t.choice("type", {"wave_speed", "interface_stress", "cantilever_period", "breathing_period", "incident_pressure", "particle_distribution", "taylor_bar", "spall_zone", "back_arrival"});
  auto vec = [&](const std::string& key) {
    const auto v = t.vector(key, Dim);
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) x[a] = v[a];
    return x;
  };
  if (type == "spall_zone") {
    std::vector<std::string> bodies;
    for (const auto& [k, _] : ctx.body_index) bodies.push_back(k);
    const std::uint16_t body = ctx.body_index.at(t.choice("body", bodies));
    return std::make_unique<SpallZoneMeasurement<Dim>>(body, t.number("thickness", Range::positive()),
                                                       t.number("spacing", Range::positive()),
                                                       t.number("window_radius", 5.0e-3, Range::positive()),
                                                       static_cast<int>(t.integer("surface_rows", 1, 1, 10)));
  }
  if (type == "taylor_bar")
    return std::make_unique<TaylorBarMeasurement<Dim>>(t.number("wall"), t.number("length", Range::positive()),
                                                       t.number("diameter", Range::positive()),
                                                       t.number("layer", Range::positive()));
  if (type == "particle_distribution") {
    // the lattice spacing: distances are measured in it and nearest neighbours are searched within
    // 1.5 of it, so a spacing of many particle spacings would make every pair a neighbour (memory)
    double h_max = 0.0;
    for (double h : state.h) h_max = std::max(h_max, h);
    const double spacing = t.number("spacing", Range::open_closed(0.0, 2.0 * h_max));
    return std::make_unique<ParticleDistributionMeasurement<Dim>>(state, domain, spacing);
  }
  std::vector<std::string> names;
  for (const auto& [k, _] : material_index) names.push_back(k);
  if (type == "incident_pressure") {
    const Material& f = materials[material_index.at(t.choice("flyer", names))];
    const Material& g = materials[material_index.at(t.choice("target", names))];
    const double v = t.number("impact_speed", Range::positive());
    const auto w = t.vector("window", 2, Range::non_negative());
    if (!(w[1] > w[0])) t.fail("window", "expected [t0, t1] with t1 > t0");
    const double p0 = v / (1.0 / (f.rho0 * f.reference_longitudinal_speed()) + 1.0 / (g.rho0 * g.reference_longitudinal_speed()));
    const bool peak = t.choice("statistic", "mean", {"mean", "peak"}) == "peak";
    return std::make_unique<IncidentPressureMeasurement<Dim>>(ProbeAverage<Dim>(state, vec("position"), "pressure", w[0], w[1]), p0, peak);
  }
  const Material& mat = materials[material_index.at(t.choice("material", names))];
  if (type == "back_arrival") {
    const Vec<Dim> a = vec("probe_top"), b = vec("probe_back");
    if ((b - a).norm() == 0.0) t.fail("probe_back", "must differ from probe_top");
    return std::make_unique<BackArrivalMeasurement<Dim>>(ProbeAverage<Dim>(state, a, "pressure", 0.0, 0.0),
                                                         ProbeAverage<Dim>(state, b, "pressure", 0.0, 0.0),
                                                         t.number("back_surface"), mat.reference_longitudinal_speed());
  }
  if (type == "interface_stress") {
    const Vec<Dim> x = vec("position");
    const int axis = static_cast<int>(t.integer("axis", 0, Dim - 1));
    const double v = t.number("relative_speed", Range::positive());
    const auto w = t.vector("window", 2, Range::non_negative());
    if (!(w[1] > w[0])) t.fail("window", "expected [t0, t1] with t1 > t0");
    const std::string comp = "stress_" + std::to_string(axis) + std::to_string(axis);
    return std::make_unique<InterfaceStressMeasurement<Dim>>(
        ProbeAverage<Dim>(state, x, comp, w[0], w[1]), mat.rho0 * mat.reference_longitudinal_speed() * v / 2.0);
  }
  if (type == "cantilever_period") {
    const Vec<Dim> x = vec("position");
    const int axis = static_cast<int>(t.integer("axis", 0, Dim - 1));
    CantileverMode mode{t.number("length", Range::positive())};
    const double H = t.number("thickness", Range::positive());
    const double K = mat.eos->reference_bulk_modulus(), G = mat.shear_modulus();
    if (!(G > 0.0)) t.fail("material", "the cantilever period needs a material with strength (a shear modulus)");
    const double E = 9.0 * K * G / (3.0 * K + G), nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
    return std::make_unique<PeriodMeasurement<Dim>>(state, x, axis, mode.period(E, nu, mat.rho0, H));
  }
  if (type == "breathing_period") {  // radial velocity at a surface probe on the x[0] axis
    const BreathingMode mode{t.number("radius", Range::positive()),
                             BreathingMode::beta_of(mat.eos->reference_bulk_modulus(), mat.shear_modulus())};
    if (!(mat.shear_modulus() > 0.0)) t.fail("material", "the breathing period needs a material with strength (a shear modulus)");
    return std::make_unique<PeriodMeasurement<Dim>>(state, vec("position"), 0,
                                                    mode.period(mat.reference_longitudinal_speed()));
  }
  // type == "wave_speed"
  const Vec<Dim> a = vec("probe_a"), b = vec("probe_b");
  if ((b - a).norm() == 0.0) t.fail("probe_b", "must differ from probe_a");
  const double amplitude = t.number("amplitude");
  if (amplitude == 0.0) t.fail("amplitude", "must be non-zero");
  const double fraction = t.number("fraction", 0.5, Range::open_closed(0.0, 1.0));
  return std::make_unique<WaveSpeedMeasurement<Dim>>(state, a, b, amplitude, fraction,
                                                     mat.reference_longitudinal_speed());
}

template std::unique_ptr<Measurement<1>> make_measurement<1>(const SceneNode&, const MeasurementContext<1>&);
template std::unique_ptr<Measurement<2>> make_measurement<2>(const SceneNode&, const MeasurementContext<2>&);
template std::unique_ptr<Measurement<3>> make_measurement<3>(const SceneNode&, const MeasurementContext<3>&);

}  // namespace msph
