#include "apps/scene_builder.hpp"

#include <algorithm>
#include <array>
#include <numbers>
#include <random>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "classic_sph/scheme_factory.hpp"
#include "msph/scheme_factory.hpp"
#include "core/body_contact.hpp"
#include "core/courant_time_step.hpp"
#include "core/shapes.hpp"
#include "core/smoothing_length_update.hpp"
#include "core/velocity_boundary.hpp"
#include "core/wall_constraint.hpp"
#include "kernels/kernel_table.hpp"
#include "materials/material_package.hpp"
#include "verification/measurement_factory.hpp"
#include "verification/oscillating_plate/cantilever_mode.hpp"
#include "verification/radial_vibration/breathing_mode.hpp"

namespace msph {

namespace {

const std::vector<std::string> kGeometries{"1d", "plane_strain", "axisymmetric", "3d"};

template <int Dim>
Vec<Dim> to_vec(const std::vector<double>& v) {
  Vec<Dim> x;
  for (int a = 0; a < Dim; ++a) x[a] = v[a];
  return x;
}

template <int Dim>
std::unique_ptr<Shape<Dim>> make_shape(const SceneNode& b) {
  const std::string shape = b.choice("shape", {"box", "sphere", "cylinder"});
  if (shape == "cylinder") {
    const auto z = b.vector("z_range", 2);
    if (!(z[1] > z[0])) b.fail("z_range", "expected [z0, z1] with z1 > z0");
    Vec<Dim> c = Vec<Dim>::Zero();
    if (Dim > 1) {
      const auto cv = b.vector("center", Dim - 1);
      for (int a = 0; a + 1 < Dim; ++a) c[a] = cv[a];
    }
    return std::make_unique<CylinderShape<Dim>>(c, b.number("radius", Range::positive()), z[0], z[1]);
  }
  if (shape == "box") {
    const Vec<Dim> lo = to_vec<Dim>(b.vector("lower", Dim));
    const Vec<Dim> hi = to_vec<Dim>(b.vector("upper", Dim));
    for (int a = 0; a < Dim; ++a)
      if (!(hi[a] > lo[a])) b.fail("upper", "each component must exceed the matching one of 'lower'");
    return std::make_unique<BoxShape<Dim>>(lo, hi);
  }
  return std::make_unique<SphereShape<Dim>>(to_vec<Dim>(b.vector("center", Dim)),
                                            b.number("radius", Range::positive()));
}

}  // namespace

int scene_dimension(Scene& scene) {
  const std::string g = scene.root().table("simulation").choice("geometry", kGeometries);
  if (g == "1d") return 1;
  if (g == "plane_strain" || g == "axisymmetric") return 2;
  return 3;
}

template <int Dim>
std::unique_ptr<Run<Dim>> build_run(Scene& scene, const BuildLimits& limits) {
  auto run = std::make_unique<Run<Dim>>();
  Simulation<Dim>& sim = run->sim;
  SceneNode root = scene.root();

  // [simulation]
  const SceneNode simt = root.table("simulation");
  run->geometry = simt.choice("geometry", kGeometries);
  const std::string title = simt.string("name", "unnamed");
  RunControl& ctl = sim.control;
  ctl.end_time = simt.number("end_time", Range::positive());
  ctl.dt_floor = simt.number("dt_floor", 0.0, Range::non_negative());
  ctl.reorder_every = static_cast<int>(simt.integer("reorder_every", 50, 0, 1000000));
  ctl.stop_kinetic_fraction = simt.number("stop_kinetic_fraction", 0.0, Range::closed(0.0, 1.0));

  // [scheme]
  const SceneNode sch = root.table_or_empty("scheme");
  run->method = sch.choice("method", "classic", {"classic", "msph"});
  run->order = static_cast<int>(sch.integer("order", 1, 1, 2));  // MSPH Taylor order (unused by classic)
  run->kernel = sch.choice("kernel", "cubic_spline", kernels::kernel_names());
  const double h_over_dx = sch.number("h_over_dx", 1.3, Range::closed(0.5, 4.0));
  run->integrator = sch.choice("integrator", "leapfrog", Integrator<Dim>::names());
  const double cfl = sch.number("cfl", 0.3, Range::open_closed(0.0, 2.0));
  // candidate lists kept over evaluations (core/neighbour_search.hpp); results are unchanged
  const double neighbour_skin = sch.number("neighbour_skin", 0.2, Range::closed(0.0, 1.0));
  ClassicSphOptions opt;
  opt.viscosity.alpha = sch.number("av_alpha", 1.0, Range::non_negative());
  opt.viscosity.beta = sch.number("av_beta", 2.0, Range::non_negative());
  opt.artificial_stress.enabled = sch.boolean("artificial_stress", false);
  opt.artificial_stress.epsilon = sch.number("artificial_stress_epsilon", 0.3, Range::non_negative());
  opt.artificial_stress.exponent = static_cast<int>(sch.integer("artificial_stress_exponent", 4, 1, 12));
  opt.xsph_epsilon = sch.number("xsph", 0.0, Range::closed(0.0, 1.0));
  opt.density = sch.choice("density", "continuity", {"continuity", "summation"}) == "summation"
                    ? DensityUpdate::summation
                    : DensityUpdate::continuity;
  opt.gradient_correction = sch.boolean("gradient_correction", false);
  opt.h_over_dx = h_over_dx;
  const std::string msph_form = sch.choice("msph_form", "strong", {"strong", "conservative"});
  opt.msph_form = msph_form == "conservative" ? MsphForm::conservative : MsphForm::strong;
  if (run->method != "msph" && opt.msph_form != MsphForm::strong) sch.fail("msph_form", "applies to method = \"msph\" only");
  if (run->method == "msph") {
    if (opt.gradient_correction) sch.fail("gradient_correction", "applies to method = \"classic\" only (MSPH corrects by its Taylor system)");  // classic-only devices: refuse rather than ignore
    if (opt.artificial_stress.enabled) sch.fail("artificial_stress", "applies to method = \"classic\" only");
    if (opt.xsph_epsilon > 0.0) sch.fail("xsph", "applies to method = \"classic\" only");
    if (opt.density == DensityUpdate::summation) sch.fail("density", "MSPH integrates the continuity equation; \"summation\" applies to method = \"classic\" only");
  }
  opt.axisymmetric = run->geometry == "axisymmetric";
  const std::string h_mode = sch.choice("smoothing_length", "constant", {"constant", "density"});
  // bodies meet through the SPH sums ("sph") or through the frictionless penalty contact of
  // core/body_contact.hpp ("penalty", with stiffness factor contact_stiffness)
  const bool penalty_contact = sch.choice("contact", "sph", {"sph", "penalty"}) == "penalty";
  const double contact_stiffness = sch.number("contact_stiffness", 1.0, Range::positive());

  // [materials.NAME]
  std::map<std::string, std::uint16_t> material_index;
  const SceneNode mats = root.table("materials");
  for (const std::string& name : mats.child_tables()) {
    material_index[name] = static_cast<std::uint16_t>(run->materials.size());
    run->materials.push_back(make_material(name, mats.table(name)));
  }
  if (run->materials.empty()) root.fail("materials", "at least one material table [materials.NAME] is required");
  bool any_strength = false;

  // [[bodies]]
  const auto bodies = root.array_of_tables("bodies");
  if (bodies.empty()) root.fail("bodies", "at least one [[bodies]] table is required");
  struct Made {
    std::vector<Vec<Dim>> x;
    Vec<Dim> v;
    double dx, rho0, e0, jitter = 0.0, velocity_jitter = 0.0;
    std::uint64_t jitter_seed = 0;
    std::uint16_t mat;
    bool has_mode = false;
    CantileverMode mode;
    double mode_root = 0.0, mode_tip_velocity = 0.0;
    int mode_axis = 0, mode_component = 1;
    std::unique_ptr<Shape<Dim>> shape;
    Vec<Dim> clip_lo = Vec<Dim>::Constant(-1e300), clip_hi = Vec<Dim>::Constant(1e300);
    BodyInfo info;
    bool has_breathing = false;  // initial velocity of the fundamental radial mode
    BreathingMode breathing;
    Vec<Dim> breathing_centre = Vec<Dim>::Zero();
    double breathing_velocity = 0.0;
  };
  std::vector<Made> made;
  std::map<std::string, std::uint16_t> body_index;
  double lattice_total = 0.0;  // lattice points tested so far, against limits.max_particles
  for (const SceneNode& b : bodies) {
    Made m;
    BodyInfo& info = m.info;
    info.name = b.string("name");
    if (body_index.count(info.name)) b.fail("name", "body names must be unique");
    body_index[info.name] = static_cast<std::uint16_t>(made.size());
    std::vector<std::string> mat_names;
    for (auto& [k, _] : material_index) mat_names.push_back(k);
    const std::string mat = b.choice("material", mat_names);
    m.mat = material_index[mat];
    any_strength |= run->materials[m.mat].has_strength();
    m.dx = b.number("spacing", Range::positive());
    info.spacing = m.dx;
    m.v = to_vec<Dim>(b.vector("velocity", Dim, std::vector<double>(Dim, 0.0)));
    m.rho0 = b.number("initial_density", run->materials[m.mat].rho0, Range::positive());
    m.jitter = b.number("jitter", 0.0, Range::closed(0.0, 0.49));
    // the seed of the jitter's draws: one lattice perturbation per seed, for ensembles of runs that
    // differ only in it (the default, 12345 + the body's index, is the fixed seed of before)
    m.jitter_seed = static_cast<std::uint64_t>(
        b.integer("jitter_seed", 12345 + static_cast<std::int64_t>(made.size()), 0, 2147483647));
    m.velocity_jitter = b.number("velocity_jitter", 0.0, Range::non_negative());
    m.e0 = b.number("internal_energy", 0.0, Range::non_negative());
    if (auto mode = b.optional_table("bending_mode")) {  // initial velocity of the first cantilever mode
      m.mode.length = mode->number("length", Range::positive());
      m.mode_root = mode->number("root");
      m.mode_axis = static_cast<int>(mode->integer("axis", 0, 0, Dim - 1));
      m.mode_component = static_cast<int>(mode->integer("component", Dim > 1 ? 1 : 0, 0, Dim - 1));
      m.mode_tip_velocity = mode->number("tip_velocity");
      m.has_mode = true;
    }
    if (auto mode = b.optional_table("radial_mode")) {  // fundamental breathing mode of a cylinder / disc
      if (Dim != 2) mode->fail("radial_mode", "applies to 2D plane strain (a disc) and axisymmetric (a cylinder along z) only");
      const Material& mm = run->materials[m.mat];
      if (!mm.has_strength()) mode->fail("radial_mode", "needs a material with strength (a shear modulus)");
      m.breathing = {mode->number("radius", Range::positive()),
                     BreathingMode::beta_of(mm.eos->reference_bulk_modulus(), mm.shear_modulus())};
      m.breathing_centre = to_vec<Dim>(mode->vector("center", Dim, std::vector<double>(Dim, 0.0)));
      if (opt.axisymmetric && m.breathing_centre.norm() != 0.0) mode->fail("center", "must be the axis, [0, 0], in the axisymmetric mode");
      m.breathing_velocity = mode->number("surface_velocity");
      m.has_breathing = true;
    }
    Vec<Dim> anchor = Vec<Dim>::Constant(NAN);
    if (opt.axisymmetric) anchor[0] = 0.0;  // columns at r = (k + 1/2) dx: no gap at the axis
    m.shape = make_shape<Dim>(b);
    // refuse before enumerating: a spacing far below the body's size would exhaust memory
    lattice_total += m.shape->lattice_points(m.dx, anchor);
    if (!(lattice_total <= limits.max_particles))
      b.fail("spacing", fmt::format("value {:g} m makes about {:.3g} lattice points (all bodies so far), more "
                                    "than the limit of {:.3g}; expected a coarser spacing or a smaller shape",
                                    m.dx, lattice_total, limits.max_particles));
    m.x = m.shape->lattice(m.dx, anchor);
    if (b.has("clip_lower") || b.has("clip_upper")) {  // keep the part inside the box [clip_lower, clip_upper]
      m.clip_lo = to_vec<Dim>(b.vector("clip_lower", Dim, std::vector<double>(Dim, -1e300)));
      m.clip_hi = to_vec<Dim>(b.vector("clip_upper", Dim, std::vector<double>(Dim, 1e300)));
      m.x.erase(std::remove_if(m.x.begin(), m.x.end(),
                               [&](const Vec<Dim>& x) {
                                 return !((x.array() >= m.clip_lo.array()).all() &&
                                          (x.array() <= m.clip_hi.array()).all());
                               }),
                m.x.end());
    }
    made.push_back(std::move(m));
  }

  // Bodies must not overlap: no lattice point of one body (before jitter) lies inside another
  // body's shape and clip box.
  for (std::size_t bi = 0; bi < made.size(); ++bi)
    for (std::size_t bj = 0; bj < made.size(); ++bj) {
      if (bi == bj) continue;
      const Made& o = made[bj];
      for (const auto& x : made[bi].x)
        if (o.shape->contains(x) && (x.array() >= o.clip_lo.array()).all() && (x.array() <= o.clip_hi.array()).all()) {
          const std::size_t later = std::max(bi, bj), earlier = std::min(bi, bj);
          bodies[later].fail("shape", fmt::format("body '{}' overlaps body '{}' (the lattice point [{:g}] of '{}' "
                                                  "lies inside '{}'); bodies must not overlap",
                                                  made[later].info.name, made[earlier].info.name,
                                                  fmt::join(x.data(), x.data() + Dim, ", "), made[bi].info.name,
                                                  o.info.name));
        }
    }

  for (std::size_t bi = 0; bi < made.size(); ++bi) {
    Made& m = made[bi];
    if (m.jitter > 0.0) {  // uniform random displacement of up to jitter * dx per axis
      std::mt19937_64 rng(m.jitter_seed);
      std::uniform_real_distribution<double> u(-m.jitter * m.dx, m.jitter * m.dx);
      for (auto& x : m.x)
        for (int a = 0; a < Dim; ++a) x[a] += u(rng);
    }
    if (opt.axisymmetric)  // (r, z): only the half plane r > 0 is material
      m.x.erase(std::remove_if(m.x.begin(), m.x.end(), [](const Vec<Dim>& x) { return !(x[0] > 0.0); }),
                m.x.end());
    if (m.x.empty()) bodies[bi].fail("spacing", "the shape holds no lattice point at this spacing");
    m.info.particles = m.x.size();
    run->bodies.push_back(m.info);
  }

  // particles
  std::size_t n = 0;
  for (auto& m : made) n += m.x.size();
  sim.state.resize(n, any_strength);
  std::size_t k = 0;
  for (std::size_t bi = 0; bi < made.size(); ++bi) {
    const Made& m = made[bi];
    for (const auto& x : m.x) {
      sim.state.x[k] = x;
      sim.state.x0[k] = x;
      sim.state.v[k] = m.v;
      if (m.velocity_jitter > 0.0) {  // uniform random velocity of up to velocity_jitter per axis, fixed seed
        static std::mt19937_64 vrng(54321);
        std::uniform_real_distribution<double> u(-m.velocity_jitter, m.velocity_jitter);
        for (int a = 0; a < Dim; ++a) sim.state.v[k][a] += u(vrng);
      }
      if (m.has_mode)
        sim.state.v[k][m.mode_component] += m.mode_tip_velocity * m.mode.normalised(x[m.mode_axis] - m.mode_root);
      if (m.has_breathing) {  // v = V J1(k r) / J1(k a) e_r; r = x[0] in the axisymmetric mode
        Vec<Dim> d = x - m.breathing_centre;
        if (opt.axisymmetric) d[Dim - 1] = 0.0;
        const double r = d.norm();
        if (r > 0.0) sim.state.v[k] += (m.breathing_velocity * m.breathing.normalised(r) / r) * d;
      }
      // ring mass 2 pi r rho0 dx^2 in the axisymmetric mode
      sim.state.m[k] = m.rho0 * std::pow(m.dx, Dim) * (opt.axisymmetric ? 2.0 * std::numbers::pi * x[0] : 1.0);
      sim.state.rho[k] = m.rho0;
      sim.state.e[k] = m.e0;
      sim.state.h[k] = h_over_dx * m.dx;
      sim.state.body[k] = static_cast<std::uint16_t>(bi);
      sim.state.material[k] = m.mat;
      sim.state.id[k] = static_cast<Index>(k);
      ++k;
    }
  }

  // [domain]
  Domain<Dim> domain;
  if (auto d = root.optional_table("domain")) {
    const auto per = d->bool_vector("periodic", Dim, std::vector<bool>(Dim, false));
    bool any = false;
    for (int a = 0; a < Dim; ++a) any |= (domain.periodic[a] = per[a]);
    if (any || d->has("lower") || d->has("upper")) {  // bounds are required on periodic axes only
      domain.lower = to_vec<Dim>(d->vector("lower", Dim));
      domain.upper = to_vec<Dim>(d->vector("upper", Dim));
      for (int a = 0; a < Dim; ++a)
        if (domain.periodic[a] && !(domain.upper[a] > domain.lower[a]))
          d->fail("upper", "must exceed 'lower' on every periodic axis");
      // the cell list needs a periodic length of at least two kernel supports
      double dx_max = 0.0;
      for (const auto& m : made) dx_max = std::max(dx_max, m.dx);
      const double support = kernels::kernel_support(run->kernel) * h_over_dx * dx_max;
      for (int a = 0; a < Dim; ++a)
        if (domain.periodic[a] && !(domain.upper[a] - domain.lower[a] >= 2.0 * support))
          d->fail("upper", fmt::format("periodic axis {} has length {:g} m; expected at least twice the kernel "
                                       "support, 2 kappa h = {:g} m", a, domain.upper[a] - domain.lower[a],
                                       2.0 * support));
    }
  }

  // [[boundaries]]: prescribed velocities, symmetry planes and rigid frictionless walls
  std::vector<MirrorPlane> planes;
  if (opt.axisymmetric) planes.push_back({0, 0.0, false});  // the axis r = 0
  std::vector<std::unique_ptr<Package<Dim>>> boundary_packages;
  std::vector<std::string> axes;
  for (int a = 0; a < Dim; ++a) axes.push_back(std::to_string(a));
  for (const SceneNode& bc : root.array_of_tables("boundaries")) {
    const std::string type = bc.choice("type", {"velocity", "symmetry", "wall"});
    if (type != "velocity") {
      MirrorPlane pl;
      pl.axis = std::stoi(bc.choice("axis", axes));
      pl.position = bc.number("position");
      pl.wall = type == "wall";
      if (opt.axisymmetric && pl.axis == 0 && pl.position == 0.0)
        bc.fail("position", "the axis r = 0 is already a mirror plane in the axisymmetric mode");
      planes.push_back(pl);
      if (pl.wall) {
        double side = 0.0;
        for (std::size_t i = 0; i < n; ++i) side += sim.state.x0[i][pl.axis] - pl.position;
        boundary_packages.push_back(std::make_unique<WallConstraint<Dim>>(pl, side >= 0.0 ? 1.0 : -1.0));
      }
      continue;
    }
    std::vector<std::string> body_names{"all"};
    for (auto& b : run->bodies) body_names.push_back(b.name);
    const std::string body = bc.choice("body", "all", body_names);
    const Vec<Dim> lo = to_vec<Dim>(bc.vector("lower", Dim));
    const Vec<Dim> hi = to_vec<Dim>(bc.vector("upper", Dim));
    const Vec<Dim> vel = to_vec<Dim>(bc.vector("velocity", Dim));
    const auto fixed_v = bc.bool_vector("fixed", Dim, std::vector<bool>(Dim, true));
    std::array<bool, Dim> fixed;
    for (int a = 0; a < Dim; ++a) fixed[a] = fixed_v[a];
    const double until = bc.number("until", 1e300, Range::non_negative());
    std::vector<Index> ids;
    for (std::size_t i = 0; i < n; ++i) {
      const bool in_body = body == "all" || run->bodies[sim.state.body[i]].name == body;
      const auto& x = sim.state.x0[i];
      if (in_body && (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all())
        ids.push_back(sim.state.id[i]);
    }
    if (ids.empty()) bc.fail("lower", "the region [lower, upper] holds no particle of the body");
    boundary_packages.push_back(std::make_unique<VelocityBoundary<Dim>>(bc.path(), std::move(ids), vel, fixed, until));
  }

  // packages: neighbours, scheme, materials, boundaries, time-step votes
  const double kappa = kernels::kernel_support(run->kernel);
  auto nb = std::make_unique<NeighbourSearch<Dim>>(domain, kappa, planes);
  nb->set_skin(neighbour_skin);
  sim.neighbours = nb.get();
  auto scheme = run->method == "msph" ? make_msph_scheme<Dim>(run->kernel, run->order, *nb, opt)
                                      : make_classic_scheme<Dim>(run->kernel, *nb, opt);
  nb->set_separate_bodies(penalty_contact);
  sim.packages.push_back(std::move(scheme));
  if (penalty_contact) sim.packages.push_back(std::make_unique<BodyContact<Dim>>(*nb, h_over_dx, contact_stiffness));
  sim.packages.insert(sim.packages.end() - (penalty_contact ? 2 : 1), std::move(nb));
  sim.packages.push_back(std::make_unique<MaterialPackage<Dim>>(run->materials, sim.state));
  for (auto& p : boundary_packages) sim.packages.push_back(std::move(p));
  if (h_mode == "density")
    sim.packages.push_back(std::make_unique<SmoothingLengthUpdate<Dim>>(h_over_dx, opt.axisymmetric));
  sim.packages.push_back(std::make_unique<CourantTimeStep<Dim>>(cfl));
  sim.integrator = Integrator<Dim>::make(run->integrator);

  // [output]
  const SceneNode out = root.table_or_empty("output");
  ctl.snapshot_interval = out.number("snapshot_interval", ctl.end_time / 10, Range::non_negative());
  ctl.series_interval = out.number("series_interval", ctl.end_time / 1000, Range::non_negative());
  ctl.checkpoint_interval = out.number("checkpoint_interval", ctl.end_time / 10, Range::non_negative());
  ctl.body_sums = out.boolean("body_sums", false);

  // [guard]: the checks after every step (core/run_guard.hpp), relative to each body's
  // reference density and initial smoothing length
  for (std::size_t bi = 0; bi < made.size(); ++bi) {
    sim.guard.body_rho0.push_back(made[bi].rho0);
    sim.guard.body_h0.push_back(h_over_dx * made[bi].dx);
    sim.guard.body_names.push_back(run->bodies[bi].name);
  }
  read_guard_keys<Dim>(root.table_or_empty("guard"), sim.guard, sim.state, domain.periodic);

  // [[measurements]]
  for (const SceneNode& m : root.array_of_tables("measurements"))
    sim.measurements.push_back(
        make_measurement<Dim>(m, MeasurementContext<Dim>{sim.state, domain, run->materials, material_index, body_index}));

  scene.reject_unknown_keys();

  JsonObject& md = sim.metadata;
  md.set("version", MSPH_VERSION);
  md.set("scene_file", scene.file());
  sim.scene_hash = scene.resolved_hash();
  sim.scene_text = scene.resolved_text();
  md.set("scene_hash", sim.scene_hash);
  md.set("name", title);
  md.set("geometry", run->geometry);
  md.set("method", run->method);
  md.set("order", run->order);
  if (run->method == "msph") md.set("msph_form", msph_form);
  md.set("kernel", run->kernel);
  md.set("integrator", run->integrator);
  md.set("h_over_dx", h_over_dx);
  md.set("cfl", cfl);
  JsonObject per_body;
  for (const auto& b : run->bodies) per_body.set(b.name, b.particles);
  md.set("particles_per_body", per_body);
  return run;
}

template std::unique_ptr<Run<1>> build_run<1>(Scene&, const BuildLimits&);
template std::unique_ptr<Run<2>> build_run<2>(Scene&, const BuildLimits&);
template std::unique_ptr<Run<3>> build_run<3>(Scene&, const BuildLimits&);

void validate_scene(Scene& scene) {
  switch (scene_dimension(scene)) {
    case 1: build_run<1>(scene); break;
    case 2: build_run<2>(scene); break;
    default: build_run<3>(scene); break;
  }
}

}  // namespace msph
