// Scene validation: every malformed scene stops before any particle is made, with one line that
// names the file, the key and what is allowed, and exit status 2 from the executable.
#define BOOST_TEST_MODULE scene
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "apps/scene_builder.hpp"
#include "core/scene.hpp"
#include "test_support.hpp"

using namespace msph;

namespace {

const std::string kGood = R"(
[simulation]
geometry = "1d"
end_time = 1.0e-6
[scheme]
kernel = "cubic_spline"
[materials.glass]
density = 2230.0
eos = { type = "linear", bulk_modulus = 45.4e9 }
strength = { type = "elastic", shear_modulus = 27.9e9 }
[[bodies]]
name = "bar"
material = "glass"
shape = "box"
lower = [0.0]
upper = [1.0e-3]
spacing = 1.0e-5
)";

// The SceneError message of building kGood with one textual replacement.
std::string error_of(const std::string& from, const std::string& to,
                     const std::vector<std::string>& sets = {}) {
  std::string text = kGood;
  if (!from.empty()) {
    const auto pos = text.find(from);
    BOOST_REQUIRE(pos != std::string::npos);
    text.replace(pos, from.size(), to);
  }
  try {
    Scene s = Scene::from_string(text, "case.toml");
    for (const auto& o : sets) s.set(o);
    build_run<1>(s);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_CASE(good_scene_builds) {
  Scene s = Scene::from_string(kGood, "good.toml");
  auto run = build_run<1>(s);
  BOOST_TEST(run->sim.state.size() == 100u);  // 1 mm / 10 um
  // defaults are written into the resolved scene
  const std::string r = s.resolved_text();
  BOOST_TEST(contains(r, "h_over_dx"));
  BOOST_TEST(contains(r, "integrator = 'leapfrog'"));
}

BOOST_AUTO_TEST_CASE(unknown_key) {
  const std::string e = error_of("spacing = 1.0e-5", "spacing = 1.0e-5\nspacng = 2");
  BOOST_TEST(contains(e, "case.toml"));
  BOOST_TEST(contains(e, "bodies.0.spacng"));
  BOOST_TEST(contains(e, "unknown key"));
  BOOST_TEST(contains(e, "spacing"));  // the allowed keys are listed
  BOOST_TEST(!contains(e, "\n"));
}

BOOST_AUTO_TEST_CASE(unknown_key_in_nested_table) {
  const std::string e = error_of("shear_modulus = 27.9e9", "shear_modulus = 27.9e9, yield = 1e9");
  BOOST_TEST(contains(e, "materials.glass.strength.yield"));
}

BOOST_AUTO_TEST_CASE(wrong_type) {
  const std::string e = error_of("spacing = 1.0e-5", "spacing = \"fine\"");
  BOOST_TEST(contains(e, "bodies.0.spacing"));
  BOOST_TEST(contains(e, "got a string"));
}

BOOST_AUTO_TEST_CASE(missing_required) {
  const std::string e = error_of("end_time = 1.0e-6", "");
  BOOST_TEST(contains(e, "simulation.end_time"));
  BOOST_TEST(contains(e, "missing"));
}

BOOST_AUTO_TEST_CASE(out_of_range) {
  const std::string e = error_of("density = 2230.0", "density = -1.0");
  BOOST_TEST(contains(e, "materials.glass.density"));
  BOOST_TEST(contains(e, "out of range"));
  BOOST_TEST(contains(error_of("", "", {"scheme.cfl=3.5"}), "scheme.cfl"));
  BOOST_TEST(contains(error_of("", "", {"scheme.h_over_dx=0"}), "scheme.h_over_dx"));
}

BOOST_AUTO_TEST_CASE(bad_choice_lists_allowed) {
  const std::string e = error_of("kernel = \"cubic_spline\"", "kernel = \"triangle\"");
  BOOST_TEST(contains(e, "scheme.kernel"));
  BOOST_TEST(contains(e, "wendland_c4"));
  BOOST_TEST(contains(error_of("", "", {"scheme.integrator=euler"}), "rk4"));
  BOOST_TEST(contains(error_of("", "", {"simulation.geometry=4d"}), "plane_strain"));
}

BOOST_AUTO_TEST_CASE(overrides) {
  Scene s = Scene::from_string(kGood, "good.toml");
  s.set("scheme.kernel=wendland_c4");
  s.set("bodies.0.spacing=2.0e-5");
  auto run = build_run<1>(s);
  BOOST_TEST(run->kernel == "wendland_c4");
  BOOST_TEST(run->sim.state.size() == 50u);
  // an override of an unknown key is rejected like a key in the file
  BOOST_TEST(contains(error_of("", "", {"scheme.kernal=gaussian"}), "scheme.kernal"));
  // and an array index beyond the array is named
  BOOST_TEST(contains(error_of("", "", {"bodies.3.spacing=1e-5"}), "bodies.3.spacing"));
}

BOOST_AUTO_TEST_CASE(syntax_error_names_line) {
  try {
    Scene::from_string("[simulation\ngeometry = 1", "broken.toml");
    BOOST_FAIL("no error");
  } catch (const SceneError& e) {
    BOOST_TEST(contains(e.what(), "broken.toml:1"));
  }
}

BOOST_AUTO_TEST_CASE(executable_exit_status_two) {
  const auto dir = test::temp_dir("scene");
  std::string text = kGood;
  text.replace(text.find("spacing = 1.0e-5"), 16, "spacing = 0.0");
  test::write_text(dir / "bad.toml", text);
  std::string err;
  const int rc = test::run_msph("run " + (dir / "bad.toml").string() + " --out " + (dir / "o").string(), &err);
  BOOST_TEST(rc == 2);
  BOOST_TEST(contains(err, "bad.toml"));
  BOOST_TEST(contains(err, "bodies.0.spacing"));
  BOOST_TEST(std::count(err.begin(), err.end(), '\n') == 1);
  BOOST_TEST(!std::filesystem::exists(dir / "o" / "summary.json"));
  // check validates the same way
  BOOST_TEST(test::run_msph("check " + (dir / "bad.toml").string(), &err) == 2);
  // bad command-line use is also status 2
  BOOST_TEST(test::run_msph("run", &err) == 2);
  BOOST_TEST(test::run_msph("run " + (dir / "missing.toml").string(), &err) == 2);
}

BOOST_AUTO_TEST_CASE(lattice_limit_before_allocation) {
  // kGood's bar: 1 mm at 10 um is a grid of exactly 100 lattice points
  BuildLimits limits;
  limits.max_particles = 100;
  Scene ok = Scene::from_string(kGood, "good.toml");
  BOOST_TEST(build_run<1>(ok, limits)->sim.state.size() == 100u);
  limits.max_particles = 99;
  Scene s = Scene::from_string(kGood, "case.toml");
  try {
    build_run<1>(s, limits);
    BOOST_FAIL("no error");
  } catch (const SceneError& e) {
    BOOST_TEST(contains(e.what(), "bodies.0.spacing"));
    BOOST_TEST(contains(e.what(), "coarser spacing"));
  }
}

BOOST_AUTO_TEST_CASE(touching_bodies_allowed_overlapping_refused) {
  const std::string second = "spacing = 1.0e-5\n[[bodies]]\nname = \"b\"\nmaterial = \"glass\"\nshape = \"box\"\n"
                             "spacing = 1.0e-5\nupper = [2.0e-3]\n";
  // [0, 1] mm and [1, 2] mm share only the face x = 1 mm: no lattice point of one inside the other
  Scene s = Scene::from_string(
      std::string(kGood).replace(kGood.find("spacing = 1.0e-5"), 16, second + "lower = [1.0e-3]"), "touch.toml");
  BOOST_TEST(build_run<1>(s)->sim.state.size() == 200u);
  // one spacing of overlap is refused, naming the later body
  const std::string e = error_of("spacing = 1.0e-5", second + "lower = [0.99e-3]");
  BOOST_TEST(contains(e, "bodies.1.shape"));
  BOOST_TEST(contains(e, "overlaps body 'bar'"));
}

// bodies[].jitter_seed: each seed one lattice perturbation, the same one every time; the default
// is the fixed seed the jitter had before the key (12345 + the body's index); every point stays
// within jitter * dx of its lattice site.
BOOST_AUTO_TEST_CASE(jitter_seed_picks_the_perturbation) {
  const auto positions = [](const std::vector<std::string>& sets) {
    Scene s = Scene::from_string(kGood, "jitter.toml");
    s.set("bodies.0.jitter=0.3");
    for (const auto& o : sets) s.set(o);
    return build_run<1>(s)->sim.state.x;
  };
  const auto lattice = [] {
    Scene s = Scene::from_string(kGood, "lattice.toml");
    return build_run<1>(s)->sim.state.x;
  }();
  const auto def = positions({});
  const auto seed_default = positions({"bodies.0.jitter_seed=12345"});
  const auto seed_a = positions({"bodies.0.jitter_seed=7"});
  const auto seed_a_again = positions({"bodies.0.jitter_seed=7"});
  const auto seed_b = positions({"bodies.0.jitter_seed=8"});
  BOOST_REQUIRE(def.size() == lattice.size());
  BOOST_REQUIRE(seed_a.size() == lattice.size());
  BOOST_REQUIRE(seed_b.size() == lattice.size());
  std::size_t same_ab = 0;
  double max_shift = 0.0;
  for (std::size_t k = 0; k < lattice.size(); ++k) {
    BOOST_TEST(def[k][0] == seed_default[k][0]);
    BOOST_TEST(seed_a[k][0] == seed_a_again[k][0]);
    same_ab += seed_a[k][0] == seed_b[k][0];
    max_shift = std::max({max_shift, std::abs(seed_a[k][0] - lattice[k][0]), std::abs(seed_b[k][0] - lattice[k][0])});
  }
  BOOST_TEST(same_ab == 0u);
  BOOST_TEST(max_shift > 0.0);
  BOOST_TEST(max_shift <= 0.3 * 1.0e-5);
  // out of range: named key and allowed range
  const std::string e = error_of("spacing = 1.0e-5", "spacing = 1.0e-5\njitter = 0.1\njitter_seed = -1");
  BOOST_TEST(contains(e, "bodies.0.jitter_seed"));
  BOOST_TEST(contains(e, "[0, 2147483647]"));
}
