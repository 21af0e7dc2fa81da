// The conservative MSPH form (scheme.msph_form = "conservative", msph/msph_scheme.hpp): its
// stress forces are minus the derivative of the stress power sum_i V_i sigma_i : L_i with
// respect to the velocities, so the semi-discrete equations conserve the total energy and the
// linear momentum exactly. Checked on an elastic impact of two blocks of different sizes, one
// moving obliquely, without artificial viscosity (whose leapfrog lag is O(dt), see
// test_elastic_wave.cpp), in plane strain, in the axisymmetric mode (a cylinder on a plate:
// z momentum) and in 3D, at MSPH orders 1 and 2:
//   momentum  the change is round-off: below 1e-12 of the initial momentum (the pair forces are
//             opposite term by term; the strong form changes one component by 2.4 % here in
//             0.3 us);
//   energy    what is left is the leapfrog's O(dt^2) error: it must fall by more than 3 when
//             the CFL factor halves (the strong form gains 8 % (plane) and 22 % (axisymmetric)
//             in the same 0.3 us, whatever the step).
#define BOOST_TEST_MODULE msph_conservation
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "test_support.hpp"

using namespace msph;

namespace {

const std::string kMaterial = R"(
[simulation]
end_time = 3.0e-7
[scheme]
method = "msph"
msph_form = "conservative"
av_alpha = 0.0
av_beta = 0.0
[materials.glass]
density = 2230.0
eos = { type = "linear", bulk_modulus = 45.4e9 }
strength = { type = "elastic", shear_modulus = 27.9e9 }
[output]
series_interval = 0.0
)";

// A moving box ("striker", velocity v) and a box at rest ("target") of the glass, 50 um particles;
// corners and velocity as TOML arrays.
std::string striker_and_target(const std::string& striker_lower, const std::string& striker_upper,
                               const std::string& v, const std::string& target_lower,
                               const std::string& target_upper) {
  std::string out;
  for (const auto& [name, lower, upper, velocity] :
       {std::tuple{"striker", striker_lower, striker_upper, v},
        std::tuple{"target", target_lower, target_upper, std::string()}}) {
    out += std::string("[[bodies]]\nname = \"") + name + "\"\nmaterial = \"glass\"\nshape = \"box\"\nlower = " +
           lower + "\nupper = " + upper + "\nspacing = 5.0e-5\n";
    if (!velocity.empty()) out += "velocity = " + velocity + "\n";
  }
  return out;
}

// plane strain: a 1 mm square striker at (20, 5) m/s against a 1.5 x 1.1 mm block, offset so
// that the contact is not symmetric
const std::string kPlane =
    striker_and_target("[0.0, 0.0]", "[1.0e-3, 1.0e-3]", "[20.0, 5.0]", "[1.0e-3, -3.0e-4]", "[2.5e-3, 8.0e-4]");

// axisymmetric: a cylinder of radius 0.8 mm at -20 m/s on a plate of radius 1.5 mm
const std::string kAxisymmetric =
    striker_and_target("[0.0, 0.0]", "[8.0e-4, 1.0e-3]", "[0.0, -20.0]", "[0.0, -1.0e-3]", "[1.5e-3, 0.0]");

// 3D: a 0.5 mm cube at (20, 5, -3) m/s against a 0.6 x 0.6 x 0.7 mm block, offset in y and z
// (to 0.2 us: the contact and a wave transit of the cube)
const std::string kThreeD = striker_and_target("[0.0, 0.0, 0.0]", "[5.0e-4, 5.0e-4, 5.0e-4]", "[20.0, 5.0, -3.0]",
                                               "[5.0e-4, -2.0e-4, -1.0e-4]", "[1.1e-3, 4.0e-4, 6.0e-4]");

struct Balance {
  double energy_error = 0.0;  // max over the samples of |E / E0 - 1|
  double momentum_change[3] = {0.0, 0.0, 0.0};
  double momentum0[3] = {0.0, 0.0, 0.0};
};

Balance run(const std::string& geometry, const std::string& bodies, int order, double cfl) {
  const auto dir = test::temp_dir("msph_conservation");
  std::string scene = kMaterial + bodies;
  scene.insert(scene.find("end_time"), "geometry = \"" + geometry + "\"\n");
  test::write_text(dir / "scene.toml", scene);
  std::string err;
  BOOST_REQUIRE_MESSAGE(test::run_msph("run " + (dir / "scene.toml").string() + " --quiet --out " + (dir / "o").string() +
                                           " --set scheme.order=" + std::to_string(order) +
                                           " --set scheme.cfl=" + std::to_string(cfl) +
                                           (geometry == "3d" ? " --set simulation.end_time=2e-7" : ""), &err) == 0, err);
  const auto cols = test::read_csv_columns(dir / "o" / "series.csv");
  const int dims = geometry == "3d" ? 3 : 2;
  BOOST_REQUIRE(cols.count("total_energy"));
  const std::vector<double>& E = cols.at("total_energy");
  const std::vector<double>* pk[3] = {nullptr, nullptr, nullptr};
  for (int a = 0; a < dims; ++a) {
    const std::string name = std::string("momentum_") + "xyz"[a];
    BOOST_REQUIRE(cols.count(name));
    pk[a] = &cols.at(name);
  }
  BOOST_REQUIRE(!E.empty());
  Balance b;
  for (int a = 0; a < dims; ++a) b.momentum0[a] = (*pk[a])[0];
  for (std::size_t r = 0; r < E.size(); ++r) {
    b.energy_error = std::max(b.energy_error, std::abs(E[r] / E[0] - 1.0));
    for (int a = 0; a < dims; ++a) b.momentum_change[a] = (*pk[a])[r] - b.momentum0[a];
  }
  return b;
}

}  // namespace

BOOST_AUTO_TEST_CASE(plane_strain_impact) {
  for (int order : {1, 2}) {
    const Balance coarse = run("plane_strain", kPlane, order, 0.4), fine = run("plane_strain", kPlane, order, 0.2);
    BOOST_TEST_MESSAGE("plane strain MSPH-" << order << ": energy error " << coarse.energy_error << " (cfl 0.4), "
                                            << fine.energy_error << " (cfl 0.2); momentum change "
                                            << fine.momentum_change[0] << ", " << fine.momentum_change[1]);
    const double p0 = std::hypot(fine.momentum0[0], fine.momentum0[1]);
    for (const Balance* b : {&coarse, &fine})
      for (int a = 0; a < 2; ++a) BOOST_TEST(std::abs(b->momentum_change[a]) < 1e-12 * p0);
    BOOST_TEST(coarse.energy_error / fine.energy_error > 3.0);
  }
}

BOOST_AUTO_TEST_CASE(axisymmetric_impact) {
  for (int order : {1, 2}) {
    const Balance coarse = run("axisymmetric", kAxisymmetric, order, 0.4),
                  fine = run("axisymmetric", kAxisymmetric, order, 0.2);
    BOOST_TEST_MESSAGE("axisymmetric MSPH-" << order << ": energy error " << coarse.energy_error << " (cfl 0.4), "
                                            << fine.energy_error << " (cfl 0.2); z momentum change "
                                            << fine.momentum_change[1]);
    const double pz0 = std::abs(fine.momentum0[1]);
    for (const Balance* b : {&coarse, &fine}) BOOST_TEST(std::abs(b->momentum_change[1]) < 1e-12 * pz0);
    BOOST_TEST(coarse.energy_error / fine.energy_error > 3.0);
  }
}

BOOST_AUTO_TEST_CASE(three_d_impact) {
  for (int order : {1, 2}) {
    const Balance coarse = run("3d", kThreeD, order, 0.4), fine = run("3d", kThreeD, order, 0.2);
    BOOST_TEST_MESSAGE("3D MSPH-" << order << ": energy error " << coarse.energy_error << " (cfl 0.4), "
                                  << fine.energy_error << " (cfl 0.2)");
    const double p0 = std::sqrt(fine.momentum0[0] * fine.momentum0[0] + fine.momentum0[1] * fine.momentum0[1] +
                                fine.momentum0[2] * fine.momentum0[2]);
    for (const Balance* b : {&coarse, &fine})
      for (int a = 0; a < 3; ++a) BOOST_TEST(std::abs(b->momentum_change[a]) < 1e-12 * p0);
    BOOST_TEST(coarse.energy_error / fine.energy_error > 3.0);
  }
}
