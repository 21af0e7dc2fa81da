// Cost of the 2D axisymmetric glass with JH-2 (the glass-impact configuration): a 0.5 mm steel
// sphere (Johnson-Cook, Mie-Gruneisen) at 3 km/s on a fused-silica plate (JH-2, polynomial EOS,
// spall), both from the parameter library, at a chosen number of particles. Reports
// particle-steps per second and the split of wall time between the packages, for 1 and 2
// threads. Not a test: run by scripts/bench bench_glass_axisymmetric [n ...] [--steps S].
// --geometry 3d runs the same impact in 3D (a square plate 4 x 4 x 2 mm, the sphere on its
// centre); --skin S sets scheme.neighbour_skin (default: the code's default); --threads T runs
// T threads only (default: 1 and 2); --repeat R prints the fastest of R runs of
// each case, the runs of the thread counts interleaved (this machine's speed drifts by 10-30 %
// from minute to minute).
//
// Usage: bench_glass_axisymmetric [n1 n2 ...] [--steps S] [--method classic|msph] [--order k]
//                                 [--form strong|conservative] (MSPH: scheme.msph_form)
//                                 [--geometry axisymmetric|3d] [--skin S] [--threads T] [--repeat R]
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "apps/scene_builder.hpp"
#include "bench/bench_arguments.hpp"

namespace {

// Plate [0, R] x [-H, 0] in (r, z) (3D: [-R, R]^2 x [-H, 0]), sphere of radius a above it;
// spacing dx chosen so that the plate holds about n particles (the sphere adds a few per cent).
std::string scene_text(double n, const std::string& method, int order, const std::string& form, bool three_d,
                       const std::string& skin) {
  const double R = 2.0e-3, H = 2.0e-3, a = 0.25e-3;
  const double dx = three_d ? std::cbrt(4.0 * R * R * H / n) : std::sqrt(R * H / n);
  const std::string skin_line = skin.empty() ? std::string() : "neighbour_skin = " + skin;
  const std::string form_line = method == "msph" ? "msph_form = \"" + form + "\"" : std::string();
  const std::string centre = three_d ? fmt::format("[0.0, 0.0, {}]", a + dx) : fmt::format("[0.0, {}]", a + dx);
  const std::string lower = three_d ? fmt::format("[{}, {}, {}]", -R, -R, -H) : fmt::format("[0.0, {}]", -H);
  const std::string upper = three_d ? fmt::format("[{}, {}, 0.0]", R, R) : fmt::format("[{}, 0.0]", R);
  const std::string velocity = three_d ? "[0.0, 0.0, -3000.0]" : "[0.0, -3000.0]";
  return fmt::format(R"(
[simulation]
geometry = "{}"
end_time = 1.0
[scheme]
method = "{}"
order = {}
kernel = "cubic_spline"
h_over_dx = 1.3
{}
{}
[materials.steel]
preset = "steel_4340"
[materials.glass]
preset = "fused_silica_table1"
[[bodies]]
name = "sphere"
material = "steel"
shape = "sphere"
center = {}
radius = {}
spacing = {}
velocity = {}
[[bodies]]
name = "plate"
material = "glass"
shape = "box"
lower = {}
upper = {}
spacing = {}
[output]
snapshot_interval = 0.0
)", three_d ? "3d" : "axisymmetric", method, order, skin_line, form_line, centre, a, dx, velocity, lower, upper, dx);
}

// The result of the fastest run of one case.
struct Best {
  double wall = 1e300, nb = 0, sch = 0, mat = 0;
  std::size_t n = 0;
  long steps = 0;
};

// One run of `steps` steps on `threads` threads, kept in best if it is the fastest so far.
template <int Dim>
void bench(const std::string& text, long steps, int threads, Best& best) {
  omp_set_num_threads(threads);
  msph::Scene scene = msph::Scene::from_string(text, "bench");
  scene.resolve_presets(MSPH_LIBRARY_DIR);
  auto run = msph::build_run<Dim>(scene);
  auto& sim = run->sim;
  sim.control.max_steps = steps;
  sim.control.quiet = true;
  sim.run("/tmp/msph_bench_glass");
  if (sim.wall_s >= best.wall) return;
  best.wall = sim.wall_s;
  best.n = sim.state.size();
  best.steps = sim.steps;
  for (const auto& p : sim.packages) {
    if (p->name() == "neighbours") best.nb = p->seconds;
    else if (p->name() == "materials") best.mat = p->seconds;
    else if (p->name() == "classic_sph" || p->name().rfind("msph", 0) == 0) best.sch = p->seconds;
  }
}

void print(const Best& b, int threads) {
  const double w = b.wall;
  std::printf("| %zu | %d | %ld | %.2f | %.3e | %.0f | %.0f | %.0f | %.0f |\n", b.n, threads, b.steps, w,
              b.n * double(b.steps) / w, 100 * b.nb / w, 100 * b.sch / w, 100 * b.mat / w,
              100 * (w - b.nb - b.sch - b.mat) / w);
  std::fflush(stdout);
}

constexpr msph::bench::Arguments args{
    "bench_glass_axisymmetric",
    "usage: bench_glass_axisymmetric [n ...] [--steps S] [--method classic|msph] [--order 1|2] "
    "[--form strong|conservative] [--geometry axisymmetric|3d] [--skin S] [--threads T] [--repeat R]"};

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> sizes;
  long steps = 20;
  std::string method = "classic", geometry = "axisymmetric", skin, form = "strong";
  int order = 1, repeat = 1;
  std::vector<int> thread_counts = {1, 2};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const bool has_value = k + 1 < argc;
    if (a == "--help") {
      std::printf("%s\n", args.usage);
      return 0;
    }
    if (a.rfind("--", 0) == 0 && !has_value) args.fail(a + " needs a value");
    if (a == "--steps") steps = args.whole_number(a, argv[++k]);
    else if (a == "--method") method = argv[++k];
    else if (a == "--order") order = int(args.whole_number(a, argv[++k]));
    else if (a == "--form") form = argv[++k];
    else if (a == "--geometry") geometry = argv[++k];
    else if (a == "--skin") skin = argv[++k];
    else if (a == "--threads") thread_counts = {int(args.whole_number(a, argv[++k]))};
    else if (a == "--repeat") repeat = int(args.whole_number(a, argv[++k]));
    else if (a.rfind("--", 0) == 0) args.fail("unknown option " + a);
    else sizes.push_back(args.positive_number("particle count", argv[k]));
  }
  if (method != "classic" && method != "msph") args.fail("--method " + method + ": expected classic or msph");
  if (order != 1 && order != 2) args.fail(fmt::format("--order {}: expected 1 or 2", order));
  if (form != "strong" && form != "conservative") args.fail("--form " + form + ": expected strong or conservative");
  if (geometry != "axisymmetric" && geometry != "3d") args.fail("--geometry " + geometry + ": expected axisymmetric or 3d");
  const bool three_d = geometry == "3d";
  if (sizes.empty()) sizes = {1e4, 1e5};
  std::printf("| particles | threads | steps | wall s | particle-steps/s | neighbours %% | scheme %% | materials %% | other %% |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  // Repeats interleave the thread counts (1, 2, 1, 2, ...) so that each sees the same drift of
  // this machine's speed; the fastest run of each is printed.
  try {
    for (double n : sizes) {
      const std::string text = scene_text(n, method, order, form, three_d, skin);
      std::vector<Best> best(thread_counts.size());
      for (int k = 0; k < repeat; ++k)
        for (std::size_t t = 0; t < thread_counts.size(); ++t) {
          if (three_d) bench<3>(text, steps, thread_counts[t], best[t]);
          else bench<2>(text, steps, thread_counts[t], best[t]);
        }
      for (std::size_t t = 0; t < thread_counts.size(); ++t) print(best[t], thread_counts[t]);
    }
  } catch (const msph::SceneError& e) {  // e.g. --skin out of range: the scene's own message
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
