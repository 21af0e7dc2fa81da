#pragma once
// The particle state shared by every scheme: structure of arrays, one std::vector per field.
// The basic state (position, velocity, mass, density, specific internal energy, smoothing
// length, body, material) always exists; the deviatoric stress and the velocity gradient exist
// only when some material of the scene carries strength (a fluid has none), and material
// internal variables (plastic strain, damage, temperature, ...) are added by the materials that
// need them, by name.
#include <algorithm>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/particle_order.hpp"
#include "core/types.hpp"

namespace msph {

// A field seen by the integrator as a flat array of doubles.
struct FieldSpan {
  double* data = nullptr;
  std::size_t size = 0;
};

template <class T>
std::size_t doubles_per(const std::vector<T>&) {
  return sizeof(T) / sizeof(double);
}

template <class T>
FieldSpan span_of(std::vector<T>& v) {
  return {reinterpret_cast<double*>(v.data()), v.size() * doubles_per(v)};
}

template <int Dim>
struct ParticleState {
  static constexpr int dim = Dim;

  // basic state
  std::vector<Vec<Dim>> x;        // position [m] ((r, z) in the axisymmetric mode)
  std::vector<Vec<Dim>> v;        // velocity [m/s]
  std::vector<double> m;          // mass [kg] (per unit area in 1D, per unit thickness in plane
                                  // strain, ring mass in the axisymmetric mode)
  std::vector<double> rho;        // density [kg/m^3]
  std::vector<double> e;          // specific internal energy [J/kg]
  std::vector<double> h;          // smoothing length [m]
  std::vector<std::uint16_t> body, material;
  std::vector<Index> id;          // particle number at creation (stable across reordering)
  std::vector<Vec<Dim>> x0;       // position at creation (reference configuration)

  // derived each evaluation
  std::vector<double> p;          // pressure [Pa], positive in compression
  std::vector<double> cs;         // sound speed for time step and viscosity [m/s]

  // present only with strength
  std::vector<Mat3> S;            // deviatoric Cauchy stress [Pa]
  std::vector<Mat3> L;            // velocity gradient dv_a/dx_b (3x3 with the hoop/out-of-plane row)

  // material internal variables, allocated by name on request
  std::map<std::string, std::vector<double>> internal;

  // removal marks (present only when some model erodes particles): a marked particle leaves the
  // computation at the end of the step (see Simulation::remove_marked)
  std::vector<std::uint8_t> removal;
  std::size_t pending_removals = 0;

  std::size_t size() const { return x.size(); }
  bool has_stress() const { return !S.empty(); }

  void resize(std::size_t n, bool with_stress) {
    x.resize(n, Vec<Dim>::Zero());
    v.resize(n, Vec<Dim>::Zero());
    x0.resize(n, Vec<Dim>::Zero());
    m.resize(n, 0.0);
    rho.resize(n, 0.0);
    e.resize(n, 0.0);
    h.resize(n, 0.0);
    body.resize(n, 0);
    material.resize(n, 0);
    id.resize(n, 0);
    p.resize(n, 0.0);
    cs.resize(n, 0.0);
    if (with_stress) {
      S.resize(n, Mat3::Zero());
      L.resize(n, Mat3::Zero());
    }
    for (auto& [name, f] : internal) f.resize(n, 0.0);
    if (!removal.empty()) removal.resize(n, 0);
  }

  std::vector<double>& require_internal(const std::string& name) {
    auto& f = internal[name];
    f.resize(size(), 0.0);
    return f;
  }

  // Fields advanced by the time integrator, in a fixed order matched by Rates::spans().
  std::vector<FieldSpan> evolved() {
    std::vector<FieldSpan> s{span_of(x), span_of(v), span_of(rho), span_of(e)};
    if (has_stress()) s.push_back(span_of(S));
    return s;
  }

  // Renumbers every allocated field in place (core/particle_order.hpp): new position k holds
  // old particle order[k]; particles the order leaves out are dropped.
  void reorder(const ParticleOrder& order) {
    order.apply(x);
    order.apply(v);
    order.apply(x0);
    order.apply(m);
    order.apply(rho);
    order.apply(e);
    order.apply(h);
    order.apply(p);
    order.apply(cs);
    order.apply(body);
    order.apply(material);
    order.apply(id);
    order.apply(S);
    order.apply(L);
    for (auto& [name, f] : internal) order.apply(f);
    order.apply(removal);
  }
};

// Time derivatives of the evolved fields.
template <int Dim>
struct Rates {
  std::vector<Vec<Dim>> dx;   // dx/dt (the velocity, or its XSPH-smoothed value)
  std::vector<Vec<Dim>> dv;   // dv/dt
  std::vector<double> drho;   // drho/dt
  std::vector<double> de;     // de/dt
  std::vector<Mat3> dS;       // dS/dt (objective rate already applied)

  // Sized for n particles and zeroed (thread-parallel; no allocation once sized).
  void resize(std::size_t n, bool with_stress) {
    dx.resize(n);
    dv.resize(n);
    drho.resize(n);
    de.resize(n);
    dS.resize(with_stress ? n : 0);
    zero();
  }
  std::vector<FieldSpan> spans() {
    std::vector<FieldSpan> s{span_of(dx), span_of(dv), span_of(drho), span_of(de)};
    if (!dS.empty()) s.push_back(span_of(dS));
    return s;
  }
  void zero() {
    const std::size_t n = dx.size();
    const bool stress = !dS.empty();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      dx[i].setZero();
      dv[i].setZero();
      drho[i] = 0.0;
      de[i] = 0.0;
      if (stress) dS[i].setZero();
    }
  }
};

}  // namespace msph
