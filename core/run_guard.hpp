#pragma once
// Guarded runs: the checks of the state after every step (Simulation::guard_step), one fused
// pass over the particles (OpenMP-parallel above a few thousand particles, no allocation):
//   finite      position, velocity, density, internal energy, deviatoric stress, smoothing
//               length finite (and density, smoothing length positive)
//   density     rho / rho0 of the particle's body in [density_ratio_min, density_ratio_max]
//   smoothing_length  h / h0 of the body in [smoothing_length_ratio_min, _max]
//   domain      position inside the box [lower, upper] (periodic axes excluded)
// and, per step, the share of particles whose MSPH correction fell back (Package::
// correction_fallbacks) against msph_fallback_share_max, and the time step against
// simulation.dt_floor. Scene keys ([guard], read by read_guard_keys):
//   density_ratio_min = 1e-3, density_ratio_max = 1e2: a solid that reaches a thousandth of its
//       density has come apart numerically (a real spall opens voids between particles, it does
//       not expand one particle a thousandfold), and a hundredfold compression is beyond any
//       EOS fit of the materials here (Mie-Gruneisen, polynomial: a few tens of per cent);
//   smoothing_length_ratio_min = 0.1, _max = 10 (only a density-driven h changes): outside,
//       the neighbour search either loses every neighbour or bins the whole body in one cell;
//   box_factor = 10, lower, upper: the box defaults to the initial bounding box of all
//       particles enlarged on every side by box_factor times its largest extent (a particle
//       that far away has been thrown out by an instability; debris of an impact stays well
//       inside: 3 km/s for 30 us is 9 cm against the 20 cm margin of the 2 cm glass plate);
//   msph_fallback_share_max = 0.5 (MSPH only): more than half of the particles without their
//       Taylor correction means the run is no longer the MSPH it claims to be;
//   energy_change_max = 0 (off): checked at every series row, |E / E0 - 1| of the total energy
//       (kinetic + internal + what removed particles carried) must stay within it. Off by
//       default because driving boundaries (a velocity-driven piston) do work that the balance
//       does not count; a closed impact scene sets it (the glass scenes: 0.5, where classic SPH
//       conserves to 0.2 %) so that a run whose energy runs away stops instead of completing.
// A violation is described in one line: the check, the particle id, its body, its position,
// the time and the step.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/particle_state.hpp"
#include "core/scene.hpp"

namespace msph {

template <int Dim>
struct RunGuard {
  double density_ratio_min = 1e-3, density_ratio_max = 1e2;
  double h_ratio_min = 0.1, h_ratio_max = 10.0;
  double fallback_share_max = 0.5;
  double energy_change_max = 0.0;  // 0: off
  Vec<Dim> lower = Vec<Dim>::Constant(-std::numeric_limits<double>::infinity());
  Vec<Dim> upper = Vec<Dim>::Constant(std::numeric_limits<double>::infinity());
  // per body: reference density, initial smoothing length, name
  std::vector<double> body_rho0, body_h0;
  std::vector<std::string> body_names;

  std::string body_name(std::size_t b) const {
    return b < body_names.size() ? "'" + body_names[b] + "'" : std::to_string(b);
  }

  bool particle_ok(const ParticleState<Dim>& s, std::size_t i) const {
    const std::size_t b = s.body[i];
    const double rho0 = b < body_rho0.size() ? body_rho0[b] : s.rho[i];
    const double h0 = b < body_h0.size() ? body_h0[b] : s.h[i];
    const double rr = s.rho[i] / rho0, hr = s.h[i] / h0;
    bool ok = s.v[i].allFinite() & std::isfinite(s.e[i]) & (rr >= density_ratio_min) & (rr <= density_ratio_max) &
              (hr >= h_ratio_min) & (hr <= h_ratio_max);
    for (int a = 0; a < Dim; ++a) ok &= (s.x[i][a] >= lower[a]) & (s.x[i][a] <= upper[a]) & std::isfinite(s.x[i][a]);
    if (s.has_stress()) ok &= s.S[i].allFinite();
    return ok;  // NaN fails every comparison, so a non-finite rho or h fails its range
  }

  // Index of the first particle that fails a check, s.size() if none.
  std::size_t first_violation(const ParticleState<Dim>& s) const {
    const std::size_t n = s.size();
    std::size_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) if (n > 4096)
    for (std::size_t i = 0; i < n; ++i)
      if (!particle_ok(s, i)) first = std::min(first, i);
    return first;
  }

  // The check particle i fails (name) and a one-line description of it, without time and step.
  std::pair<std::string, std::string> describe(const ParticleState<Dim>& s, std::size_t i) const {
    const std::size_t b = s.body[i];
    const double rho0 = b < body_rho0.size() ? body_rho0[b] : s.rho[i];
    const double h0 = b < body_h0.size() ? body_h0[b] : s.h[i];
    std::string check = "finite", what;
    if (!s.x[i].allFinite()) what = "position is not finite";
    else if (!s.v[i].allFinite()) what = "velocity is not finite";
    else if (!std::isfinite(s.rho[i])) what = "density is not finite";
    else if (!std::isfinite(s.e[i])) what = "internal energy is not finite";
    else if (s.has_stress() && !s.S[i].allFinite()) what = "deviatoric stress is not finite";
    else if (!std::isfinite(s.h[i])) what = "smoothing length is not finite";
    else if (!(s.rho[i] / rho0 >= density_ratio_min && s.rho[i] / rho0 <= density_ratio_max)) {
      check = "density";
      what = fmt::format("density {:.4e} kg/m^3 is {:.3e} times the body's reference {:.4e}, outside "
                         "[guard.density_ratio_min, _max] = [{:g}, {:g}]",
                         s.rho[i], s.rho[i] / rho0, rho0, density_ratio_min, density_ratio_max);
    } else if (!(s.h[i] / h0 >= h_ratio_min && s.h[i] / h0 <= h_ratio_max)) {
      check = "smoothing_length";
      what = fmt::format("smoothing length {:.4e} m is {:.3e} times the initial {:.4e}, outside "
                         "[guard.smoothing_length_ratio_min, _max] = [{:g}, {:g}]",
                         s.h[i], s.h[i] / h0, h0, h_ratio_min, h_ratio_max);
    } else {
      check = "domain";
      what = fmt::format("left the box guard.lower = [{:.4e}], guard.upper = [{:.4e}]",
                         fmt::join(lower.data(), lower.data() + Dim, ", "),
                         fmt::join(upper.data(), upper.data() + Dim, ", "));
    }
    return {check, what};
  }

  // "particle 12 (body 'bar') at x = [...]"
  std::string where(const ParticleState<Dim>& s, std::size_t i) const {
    return fmt::format("particle {} (body {}) at x = [{:.6e}]", s.id[i], body_name(s.body[i]),
                       fmt::join(s.x[i].data(), s.x[i].data() + Dim, ", "));
  }
};

// Reads the [guard] keys (see the header comment). The default box is computed from the
// particles' initial positions and written into the resolved scene; axes flagged periodic are
// not bounded.
template <int Dim>
void read_guard_keys(const SceneNode& g, RunGuard<Dim>& guard, const ParticleState<Dim>& s,
                     const std::array<bool, Dim>& periodic) {
  guard.density_ratio_min = g.number("density_ratio_min", 1e-3, Range::positive());
  guard.density_ratio_max = g.number("density_ratio_max", 1e2, Range::positive());
  if (!(guard.density_ratio_max > guard.density_ratio_min)) g.fail("density_ratio_max", "must exceed density_ratio_min");
  guard.h_ratio_min = g.number("smoothing_length_ratio_min", 0.1, Range::positive());
  guard.h_ratio_max = g.number("smoothing_length_ratio_max", 10.0, Range::positive());
  if (!(guard.h_ratio_max > guard.h_ratio_min))
    g.fail("smoothing_length_ratio_max", "must exceed smoothing_length_ratio_min");
  guard.fallback_share_max = g.number("msph_fallback_share_max", 0.5, Range::closed(0.0, 1.0));
  guard.energy_change_max = g.number("energy_change_max", 0.0, Range::non_negative());
  const double factor = g.number("box_factor", 10.0, Range::non_negative());
  Vec<Dim> lo = Vec<Dim>::Constant(1e300), hi = Vec<Dim>::Constant(-1e300);
  for (const auto& x : s.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  double extent = s.size() ? (hi - lo).maxCoeff() : 0.0;
  for (double h : s.h) extent = std::max(extent, h);  // a single particle or a line of them
  std::vector<double> dlo(Dim), dhi(Dim);
  for (int a = 0; a < Dim; ++a) {
    dlo[a] = lo[a] - factor * extent;
    dhi[a] = hi[a] + factor * extent;
  }
  const auto vl = g.vector("lower", Dim, dlo), vu = g.vector("upper", Dim, dhi);
  for (int a = 0; a < Dim; ++a) {
    if (!(vu[a] > vl[a])) g.fail("upper", "each component must exceed the matching one of 'lower'");
    guard.lower[a] = periodic[a] ? -std::numeric_limits<double>::infinity() : vl[a];
    guard.upper[a] = periodic[a] ? std::numeric_limits<double>::infinity() : vu[a];
  }
}

}  // namespace msph
