// msph sweep: the cross product, resumability (a completed point is not rerun; a point whose
// result is gone is; a later end time continues each point from its checkpoint), the table, and
// bad input. The runs are the 1D elastic wave, whose speed has a
// closed form: at h/dx = 2 every kernel propagates it at c_l within 1 %.
#define BOOST_TEST_MODULE sweep
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <fstream>
#include <set>

#include "apps/child_runs.hpp"
#include "apps/sweep_command.hpp"
#include "test_support.hpp"

using namespace msph;

namespace {

std::vector<std::string> lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> c;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      c.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  c.push_back(cur);
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(value_lists_split_outside_brackets) {
  BOOST_TEST((split_values("1,2.5,3") == std::vector<std::string>{"1", "2.5", "3"}));
  BOOST_TEST((split_values("[0.0,-200.0],[0.0,-250.0]") == std::vector<std::string>{"[0.0,-200.0]", "[0.0,-250.0]"}));
  BOOST_TEST((split_values("\"a,b\",c") == std::vector<std::string>{"\"a,b\"", "c"}));
}

BOOST_AUTO_TEST_CASE(cross_product_resumes) {
  const auto dir = test::temp_dir("sweep");
  const std::string base = "sweep " + test::source_path("verification/elastic_wave/bar_1d.toml") +
                           " --vary scheme.kernel=cubic_spline,wendland_c2 --vary scheme.h_over_dx=2.0,1.8 --jobs 2 --out " +
                           dir.string();
  std::string err, out;
  BOOST_REQUIRE_MESSAGE(test::run_msph(base, &err, &out) == 0, err);
  BOOST_TEST(out.find("4 to run") != std::string::npos);
  auto rows = lines(dir / "sweep.csv");
  BOOST_REQUIRE(rows.size() == 5u);  // header + 4 points
  const auto head = cells(rows[0]);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  BOOST_REQUIRE(col("wave_speed_m_s") < head.size());
  std::set<std::string> seen;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto c = cells(rows[r]);
    BOOST_TEST(c[col("status")] == "completed");
    seen.insert(c[0] + "/" + c[1]);
    if (c[1] == "2.0") BOOST_TEST(std::abs(std::stod(c[col("wave_speed_m_s")]) / 6086.08 - 1.0) < 0.01);
  }
  BOOST_TEST(seen.size() == 4u);  // every combination once

  // run again: nothing to do
  BOOST_REQUIRE(test::run_msph(base, &err, &out) == 0);
  BOOST_TEST(out.find("4 completed before, 0 to run") != std::string::npos);
  // one result gone: exactly that point runs again
  std::filesystem::remove(dir / "scheme.kernel=wendland_c2__scheme.h_over_dx=1.8" / "summary.json");
  BOOST_REQUIRE(test::run_msph(base, &err, &out) == 0);
  BOOST_TEST(out.find("3 completed before, 1 to run") != std::string::npos);
  // a value added to an axis runs only the new points
  const std::string more = "sweep " + test::source_path("verification/elastic_wave/bar_1d.toml") +
                           " --vary scheme.kernel=cubic_spline,wendland_c2 --vary scheme.h_over_dx=2.0,1.8,1.6 --jobs 2 --out " +
                           dir.string();
  BOOST_REQUIRE(test::run_msph(more, &err, &out) == 0);
  BOOST_TEST(out.find("4 completed before, 2 to run") != std::string::npos);
}

// A sweep run again with a later end time continues each point from the checkpoint its run
// wrote at its end (msph run --restart; apps/restart_rules.hpp) instead of running it from t = 0.
// To 0.7 us the wave has not reached the far probe; continued to 1.4 us, each point's summary says
// it went on from its first run's last step, and measures the wave speed within 1 % of c_l.
BOOST_AUTO_TEST_CASE(later_end_time_continues_points) {
  const auto dir = test::temp_dir("sweep_longer");
  const std::string base = "sweep " + test::source_path("verification/elastic_wave/bar_1d.toml") +
                           " --vary scheme.kernel=cubic_spline,wendland_c2 --set output.checkpoint_interval=1e-7 --jobs 2 --out " +
                           dir.string();
  std::string err, out;
  BOOST_REQUIRE_MESSAGE(test::run_msph(base + " --set simulation.end_time=7e-7", &err, &out) == 0, err);
  std::vector<double> first_steps;
  for (const char* k : {"cubic_spline", "wendland_c2"})
    first_steps.push_back(test::json_number(test::read_text(dir / (std::string("scheme.kernel=") + k) / "summary.json"), "steps"));
  // the command a batch system would get: a restart
  BOOST_REQUIRE(test::run_msph(base + " --set simulation.end_time=1.4e-6 --print-commands", &err, &out) == 0);
  BOOST_TEST(out.find(" --restart ") != std::string::npos, out);
  BOOST_TEST(out.find(" --out ") == std::string::npos, out);
  BOOST_REQUIRE_MESSAGE(test::run_msph(base + " --set simulation.end_time=1.4e-6", &err, &out) == 0, err);
  BOOST_TEST(out.find("2 to run (2 continued from their checkpoints)") != std::string::npos, out);
  int k = 0;
  for (const char* name : {"cubic_spline", "wendland_c2"}) {
    const std::string s = test::read_text(dir / (std::string("scheme.kernel=") + name) / "summary.json");
    BOOST_TEST_INFO(name);
    BOOST_TEST(test::json_number(s, "restarted_from_step") == first_steps[k++]);
    BOOST_TEST(std::abs(test::json_number(s, "end_time_s") / 1.4e-6 - 1.0) < 1e-12);
    BOOST_TEST(std::abs(test::json_number(s, "wave_speed_m_s") / 6086.08 - 1.0) < 0.01);
  }
}

BOOST_AUTO_TEST_CASE(linked_keys_vary_together) {
  BOOST_TEST((split_values("a:b", ':') == std::vector<std::string>{"a", "b"}));
  const auto dir = test::temp_dir("sweep_linked");
  const std::string base = "sweep " + test::source_path("verification/elastic_wave/bar_1d.toml") +
                           " --vary scheme.kernel:scheme.h_over_dx=cubic_spline:2.0,wendland_c2:1.6 --jobs 2 --out " + dir.string();
  std::string err, out;
  BOOST_REQUIRE_MESSAGE(test::run_msph(base, &err, &out) == 0, err);
  BOOST_TEST(out.find("2 points") != std::string::npos);  // a zip, not a 2 x 2 product
  auto rows = lines(dir / "sweep.csv");
  BOOST_REQUIRE(rows.size() == 3u);
  const auto head = cells(rows[0]);
  BOOST_TEST(head[0] == "scheme.kernel:scheme.h_over_dx");
  const auto h = static_cast<std::size_t>(std::find(head.begin(), head.end(), "h_over_dx") - head.begin());
  BOOST_REQUIRE(h < head.size());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto c = cells(rows[r]);
    // each run received both parts of its tuple: the summary's h_over_dx is the tuple's second part
    BOOST_TEST(std::stod(c[h]) == std::stod(c[0].substr(c[0].find(':') + 1)));
  }
  // a tuple with the wrong number of parts is refused before anything runs
  BOOST_TEST(test::run_msph("sweep " + test::source_path("verification/elastic_wave/bar_1d.toml") +
                                " --vary scheme.kernel:scheme.h_over_dx=cubic_spline --out " + dir.string() + "/bad",
                            &err) == 2);
  BOOST_TEST(err.find("linked keys") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_variation_is_refused_before_running) {
  const auto dir = test::temp_dir("sweep_bad");
  std::string err;
  BOOST_TEST(test::run_msph("sweep " + test::source_path("verification/elastic_wave/bar_1d.toml") +
                                " --vary scheme.kernel=cubic_spline,no_such_kernel --out " + dir.string(),
                            &err) == 2);
  BOOST_TEST(err.find("scheme.kernel") != std::string::npos);
  BOOST_TEST(!std::filesystem::exists(dir / "scheme.kernel=cubic_spline" / "summary.json"));  // nothing ran
  BOOST_TEST(test::run_msph("sweep " + test::source_path("verification/elastic_wave/bar_1d.toml") + " --vary scheme.kernel",
                            &err) == 2);
}

// Children side by side with more than one thread each get OMP_WAIT_POLICY=passive (spinning
// waits took the cores the other child needed: 33-62 s against 10-11 s for two quick-scene points,
// apps/child_runs.hpp); one child at a time, single-threaded children, or a policy the caller
// chose leave the environment as it is.
BOOST_AUTO_TEST_CASE(children_side_by_side_wait_passively) {
  const auto count = [](const std::vector<std::string>& env, const std::string& entry) {
    return std::count(env.begin(), env.end(), entry);
  };
  const auto policies = [](const std::vector<std::string>& env) {
    return std::count_if(env.begin(), env.end(), [](const std::string& e) { return e.rfind("OMP_WAIT_POLICY=", 0) == 0; });
  };
  std::vector<msph::ChildRun> two(2), one(2);
  for (auto& r : two) r.threads = 2;
  const char* before = std::getenv("OMP_WAIT_POLICY");  // scripts/test sets one: restored below
  const std::string saved = before ? before : "";
  ::unsetenv("OMP_WAIT_POLICY");
  BOOST_TEST(count(msph::child_environment(two, 2), "OMP_WAIT_POLICY=passive") == 1);
  BOOST_TEST(policies(msph::child_environment(two, 1)) == 0);  // one at a time
  BOOST_TEST(policies(msph::child_environment(one, 2)) == 0);  // one thread each
  ::setenv("OMP_WAIT_POLICY", "active", 1);
  const std::vector<std::string> chosen = msph::child_environment(two, 2);
  BOOST_TEST(policies(chosen) == 1);
  BOOST_TEST(count(chosen, "OMP_WAIT_POLICY=active") == 1);
  ::unsetenv("OMP_WAIT_POLICY");
  // everything else is passed on
  ::setenv("MSPH_TEST_MARK", "1", 1);
  BOOST_TEST(count(msph::child_environment(two, 2), "MSPH_TEST_MARK=1") == 1);
  ::unsetenv("MSPH_TEST_MARK");
  if (before) ::setenv("OMP_WAIT_POLICY", saved.c_str(), 1);
}
