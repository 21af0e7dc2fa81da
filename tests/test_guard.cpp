// Guarded runs (core/run_guard.hpp): each check is provoked on a small plane-strain block and
// the run must stop with exit status 3 and a one-line reason naming the check, the particle,
// its body, its position and the time; failure.json (status "failed", the check) takes the
// place of summary.json, failed_state.h5 holds the state, and series.csv is left as
// series.csv.tmp.
#define BOOST_TEST_MODULE guard
#include <boost/test/unit_test.hpp>

#include "test_support.hpp"

using namespace msph;

namespace {

const std::string kBlock = R"(
[simulation]
name = "guard block"
geometry = "plane_strain"
end_time = 2.0e-6

[scheme]
method = "classic"
cfl = 0.3

[materials.steel]
density = 7800.0
eos = { type = "linear", bulk_modulus = 160.0e9 }
strength = { type = "elastic", shear_modulus = 80.0e9 }

[[bodies]]
name = "block"
material = "steel"
shape = "box"
lower = [0.0, 0.0]
upper = [1.0e-3, 1.0e-3]
spacing = 1.0e-4
velocity = [0.0, 0.0]

[output]
snapshot_interval = 1.0e-6
)";

// The block moving at 100 m/s onto a rigid wall at x = 0: about 1.7 % compression at the wall.
const std::string kWall = R"(
[[boundaries]]
type = "wall"
axis = "0"
position = 0.0
)";

struct Outcome {
  int rc = -1;
  std::string err;
  std::filesystem::path out;
};

Outcome run(const std::string& name, const std::string& extra_scene, const std::string& args) {
  const auto dir = test::temp_dir("guard_" + name);
  test::write_text(dir / "scene.toml", kBlock + extra_scene);
  Outcome o;
  o.out = dir / "o";
  o.rc = test::run_msph("run " + (dir / "scene.toml").string() + " --quiet --out " + o.out.string() + " " + args, &o.err);
  return o;
}

std::string json_text(const std::filesystem::path& p, const std::string& key) {
  const std::string j = test::read_text(p);
  const std::regex re("\"" + key + "\"\\s*:\\s*\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(j, m, re) ? m[1].str() : std::string("<missing>");
}

// Everything a guard stop must leave behind.
void require_stopped_by(const Outcome& o, const std::string& check) {
  BOOST_TEST_INFO("stderr: " << o.err);
  BOOST_TEST(o.rc == 3);
  // one line: the check, the particle, its body and position, the time
  BOOST_TEST(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  BOOST_TEST(o.err.find("msph: run stopped: guard '" + check + "'") == 0u);
  BOOST_TEST(std::regex_search(o.err, std::regex(R"(particle [0-9]+ \(body 'block'\) at x = \[[-+0-9.e]+, [-+0-9.e]+\])")));
  BOOST_TEST(std::regex_search(o.err, std::regex(R"(at t = [0-9.e+-]+ s (after|during) step [0-9]+)")));
  // failure.json instead of summary.json
  BOOST_TEST(!std::filesystem::exists(o.out / "summary.json"));
  BOOST_REQUIRE(std::filesystem::exists(o.out / "failure.json"));
  BOOST_TEST(json_text(o.out / "failure.json", "status") == "failed");
  BOOST_TEST(json_text(o.out / "failure.json", "check") == check);
  BOOST_TEST(o.err.find(json_text(o.out / "failure.json", "reason")) != std::string::npos);
  // the state for inspection: 100 particles, with its own XDMF index
  BOOST_TEST(test::dataset_dims((o.out / "failed_state.h5").string(), "/position") == (std::vector<hsize_t>{100, 3}));
  BOOST_TEST(test::read_text(o.out / "failed_state.xdmf").find("failed_state.h5:/position") != std::string::npos);
  // no series.csv that looks like a completed result; the rows so far stay in series.csv.tmp
  BOOST_TEST(!std::filesystem::exists(o.out / "series.csv"));
  BOOST_TEST(test::read_text(o.out / "series.csv.tmp").rfind("t,dt,kinetic_energy", 0) == 0u);
}

}  // namespace

BOOST_AUTO_TEST_CASE(healthy_run_passes_every_guard) {
  const Outcome o = run("healthy", kWall, "--set bodies.0.velocity=[-100.0,0.0]");
  BOOST_TEST_INFO("stderr: " << o.err);
  BOOST_TEST(o.rc == 0);
  BOOST_TEST(std::filesystem::exists(o.out / "summary.json"));
  BOOST_TEST(std::filesystem::exists(o.out / "series.csv"));
  BOOST_TEST(!std::filesystem::exists(o.out / "failure.json"));
  BOOST_TEST(!std::filesystem::exists(o.out / "failed_state.h5"));
}

BOOST_AUTO_TEST_CASE(particle_leaving_the_default_box) {
  // 1e7 m/s: the block crosses the default margin (10 x its extent) in a few hundred steps
  const Outcome o = run("domain", "", "--set bodies.0.velocity=[1.0e7,0.0]");
  require_stopped_by(o, "domain");
  BOOST_TEST(o.err.find("left the box guard.lower") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(blow_up_to_non_finite_values) {
  // CFL 2 is far beyond the leapfrog limit: a velocity jitter grows without bound until the
  // density of some particle turns negative and its density-driven h = eta (m / rho)^(1/2) NaN;
  // the range guards are opened wide so that the finite check is the one that trips
  const Outcome o = run("finite", "",
                        "--set scheme.cfl=2.0 --set scheme.smoothing_length=density --set bodies.0.velocity_jitter=1.0 "
                        "--set guard.density_ratio_min=1e-300 "
                        "--set guard.density_ratio_max=1e300 --set guard.smoothing_length_ratio_min=1e-300 "
                        "--set guard.smoothing_length_ratio_max=1e300 --set guard.box_factor=1e250 --set simulation.end_time=1.0");
  require_stopped_by(o, "finite");
  BOOST_TEST(o.err.find("smoothing length is not finite") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(density_bound_violated_by_compression) {
  const Outcome o = run("density", kWall, "--set bodies.0.velocity=[-100.0,0.0] --set guard.density_ratio_max=1.01");
  require_stopped_by(o, "density");
  BOOST_TEST(o.err.find("outside [guard.density_ratio_min, _max] = [0.001, 1.01]") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(smoothing_length_bound_violated_by_compression) {
  const Outcome o = run("h", kWall,
                        "--set bodies.0.velocity=[-100.0,0.0] --set scheme.smoothing_length=density "
                        "--set guard.smoothing_length_ratio_min=0.995");
  require_stopped_by(o, "smoothing_length");
}

BOOST_AUTO_TEST_CASE(time_step_below_the_floor) {
  const Outcome o = run("dt", "", "--set simulation.dt_floor=1e-6");
  require_stopped_by(o, "dt_floor");
  BOOST_TEST(o.err.find("below simulation.dt_floor = 1.000e-06 s") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(msph_fallback_share) {
  // h/dx = 0.8: too few neighbours for the order-2 system at a third of the particles
  const Outcome o = run("fallback", "",
                        "--set scheme.method=msph --set scheme.order=2 --set scheme.h_over_dx=0.8 "
                        "--set guard.msph_fallback_share_max=0.1");
  require_stopped_by(o, "msph_fallback");
  BOOST_TEST(o.err.find("> guard.msph_fallback_share_max = 0.1") != std::string::npos);
  // the default bound (0.5) lets the regular block at h/dx = 1.3 run
  const Outcome ok = run("fallback_ok", "", "--set scheme.method=msph --set scheme.order=2");
  BOOST_TEST_INFO("stderr: " << ok.err);
  BOOST_TEST(ok.rc == 0);
}

BOOST_AUTO_TEST_CASE(energy_running_away) {
  // the elastic block on the rigid wall is a closed system: at CFL 0.3 its total energy stays
  // within 2 %; at CFL 1.2 (beyond the leapfrog limit, verification/stability) it does not
  const Outcome ok = run("energy_ok", kWall, "--set bodies.0.velocity=[-100.0,0.0] --set guard.energy_change_max=0.02");
  BOOST_TEST_INFO("stderr: " << ok.err);
  BOOST_TEST(ok.rc == 0);
  const Outcome o = run("energy", kWall,
                        "--set bodies.0.velocity=[-100.0,0.0] --set scheme.cfl=1.2 --set guard.energy_change_max=0.02");
  require_stopped_by(o, "energy");
  BOOST_TEST(o.err.find("beyond guard.energy_change_max = 0.02") != std::string::npos);
}
