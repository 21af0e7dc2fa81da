// Checkpoint and restart: a coarse Taylor bar (Johnson-Cook plasticity: plastic_strain is
// material history) killed at a random step after a checkpoint was written, and continued with
// `msph run SCENE --restart DIR`, ends with the same bits as the uninterrupted run: series.csv,
// the snapshot index, every dataset of every snapshot, the measured values of summary.json and
// profile.csv (classic SPH killed by SIGKILL; MSPH order 2 stopped by SIGTERM, which writes a
// checkpoint at the step it arrives). A restart may change the end time and the output intervals
// (extended_and_rescheduled_restart); a run's last state is a checkpoint too. Unusable
// checkpoints are refused with exit status 2 and one line: another scene, an end time before the
// checkpoint, a truncated file, a file with flipped bytes in a dataset.
#define BOOST_TEST_MODULE restart
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <spawn.h>
#include <sstream>
#include <thread>

#include "core/output/checkpoint_file.hpp"
#include "core/scene.hpp"
#include "test_support.hpp"

extern char** environ;

using namespace msph;
namespace fs = std::filesystem;

namespace {

const std::string kScene = test::source_path("verification/taylor_bar/steel_4340_208.toml");

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string w; in >> w;) v.push_back(w);
  return v;
}

// Starts msph with the given arguments (no shell), stdout and stderr to /dev/null.
pid_t spawn_msph(const std::string& args) {
  std::vector<std::string> words = split(args);
  words.insert(words.begin(), MSPH_EXECUTABLE);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, MSPH_EXECUTABLE, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  BOOST_REQUIRE(rc == 0);
  return pid;
}

// Waits until path exists (true) or the process ends first (false).
bool wait_for_file(const fs::path& path, pid_t pid) {
  for (int k = 0; k < 60000; ++k) {
    if (fs::exists(path)) return true;
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// summary.json without what depends on the wall clock, the process (its peak memory), the restart
// itself, or the cost-only keys (threads, neighbour skin and the scene hash that changes with them).
std::string measured(const fs::path& summary) {
  std::istringstream in(test::read_text(summary));
  std::string out;
  bool in_split = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("\"time_split_s\"") != std::string::npos) in_split = true;
    const bool skip = in_split || line.find("wall_time_s") != std::string::npos ||
                      line.find("particle_steps_per_s") != std::string::npos ||
                      line.find("restarted_from_step") != std::string::npos ||
                      line.find("peak_memory") != std::string::npos || line.find("\"threads\"") != std::string::npos ||
                      line.find("neighbour_") != std::string::npos || line.find("scene_hash") != std::string::npos;
    if (in_split && line.find('}') != std::string::npos) in_split = false;
    if (!skip) out += line + "\n";
  }
  return out;
}

// Bit-identical outputs of two runs (series, snapshots, summary, profile).
// taylor_bar: the run is a Taylor bar (profile.csv and its plastic-strain measure must exist).
void require_identical(const fs::path& a, const fs::path& b, bool taylor_bar = true) {
  BOOST_TEST(test::read_text(a / "series.csv") == test::read_text(b / "series.csv"));
  BOOST_TEST(test::read_text(a / "snapshots.xdmf") == test::read_text(b / "snapshots.xdmf"));
  if (taylor_bar) BOOST_TEST(test::read_text(a / "profile.csv") == test::read_text(b / "profile.csv"));
  const std::string ma = measured(a / "summary.json"), mb = measured(b / "summary.json");
  BOOST_TEST(ma == mb);
  if (taylor_bar) BOOST_TEST(ma.find("\"max_plastic_strain\"") != std::string::npos);
  std::size_t files = 0, datasets = 0;
  for (const auto& e : fs::directory_iterator(a / "snapshots")) {
    ++files;
    const std::string fa = e.path().string(), fb = (b / "snapshots" / e.path().filename()).string();
    for (const char* d : {"/position", "/velocity", "/initial_position", "/mass", "/density", "/internal_energy",
                          "/pressure", "/sound_speed", "/smoothing_length", "/deviatoric_stress", "/plastic_strain",
                          "/id", "/body", "/material"}) {
      const auto va = test::read_dataset(fa, d), vb = test::read_dataset(fb, d);
      BOOST_TEST_INFO(fa << d);
      BOOST_TEST(!va.empty());
      // bitwise: memcmp, not ==, so that a NaN or a signed zero would show too
      BOOST_TEST((va.size() == vb.size() && std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0));
      ++datasets;
    }
  }
  BOOST_TEST(files >= 3u);
  BOOST_TEST(std::distance(fs::directory_iterator(b / "snapshots"), fs::directory_iterator()) == long(files));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs `sets` uninterrupted into ref, then again into cut, stopped by `sig` at a random time
// after its first checkpoint, and continues cut with --restart; both must be bit-identical.
void kill_and_restart(const std::string& name, const std::string& sets, int sig) {
  const fs::path dir = test::temp_dir("restart_" + name), ref = dir / "ref", cut = dir / "cut";
  const std::string run = "run " + kScene + " " + sets + " --threads 1 --quiet";
  std::string err;
  const auto t0 = std::chrono::steady_clock::now();
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --out " + ref.string(), &err) == 0, err);
  const double wall = seconds_since(t0);

  const pid_t pid = spawn_msph(run + " --out " + cut.string());
  BOOST_REQUIRE_MESSAGE(wait_for_file(cut / "checkpoint.h5", pid), "no checkpoint before the run ended");
  std::mt19937 rng(std::random_device{}());
  const int delay_ms = std::uniform_int_distribution<int>(0, static_cast<int>(400 * wall))(rng);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  BOOST_TEST_MESSAGE(name << ": stopped " << delay_ms << " ms after the first checkpoint (run " << wall << " s)");
  if (sig == SIGKILL) {
    BOOST_REQUIRE_MESSAGE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL, "the run ended before it was killed");
  } else {  // SIGTERM: checkpoint at the next step, failure.json "interrupted", exit 128 + 15
    BOOST_REQUIRE_MESSAGE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM, "exit status " << status);
    BOOST_TEST(test::read_text(cut / "failure.json").find("\"status\": \"interrupted\"") != std::string::npos);
  }
  BOOST_REQUIRE(!fs::exists(cut / "summary.json"));
  BOOST_TEST(!fs::exists(cut / "series.csv"));

  const auto t1 = std::chrono::steady_clock::now();
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --restart " + cut.string(), &err) == 0, err);
  BOOST_TEST_MESSAGE(name << ": restart " << seconds_since(t1) << " s");
  BOOST_TEST(!fs::exists(cut / "failure.json"));
  const std::string summary = test::read_text(cut / "summary.json");
  const double from = test::json_number(summary, "restarted_from_step"), steps = test::json_number(summary, "steps");
  BOOST_TEST(from > 0.0);
  BOOST_TEST(from < steps);  // stopped mid-run
  require_identical(ref, cut);
}

const std::string kClassic =
    "--set bodies.0.spacing=3.81e-4 --set simulation.end_time=2e-5 --set output.checkpoint_interval=1e-6 "
    "--set output.snapshot_interval=4e-6";

}  // namespace

BOOST_AUTO_TEST_CASE(classic_killed_and_restarted_is_bit_identical) {
  kill_and_restart("classic", kClassic, SIGKILL);
}

BOOST_AUTO_TEST_CASE(msph_terminated_and_restarted_is_bit_identical) {
  kill_and_restart("msph",
                   "--set scheme.method=msph --set scheme.order=2 --set bodies.0.spacing=5.08e-4 "
                   "--set simulation.end_time=2e-5 --set output.checkpoint_interval=1e-6 --set output.snapshot_interval=4e-6",
                   SIGTERM);
}

// Thread-count independence (issue #8's bit-reproducible runs): every per-particle rate is a
// gather over a neighbour list whose order does not depend on the threads, and the only
// reductions that feed the dynamics are min / max / integer counts (diagnostic sums run in
// particle order), so a run with 2 threads must end with the same bits as one with 1.
void same_bits_for_any_thread_count(const std::string& name, const std::string& sets) {
  const fs::path dir = test::temp_dir("threads_" + name);
  const std::string run = "run " + kScene + " " + sets + " --quiet";
  std::string err;
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --threads 1 --out " + (dir / "t1").string(), &err) == 0, err);
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --threads 2 --out " + (dir / "t2").string(), &err) == 0, err);
  BOOST_TEST(test::read_text(dir / "t2" / "summary.json").find("\"threads\": 2") != std::string::npos);
  require_identical(dir / "t1", dir / "t2");
}

BOOST_AUTO_TEST_CASE(classic_same_bits_on_one_and_two_threads) { same_bits_for_any_thread_count("classic", kClassic); }

BOOST_AUTO_TEST_CASE(msph_same_bits_on_one_and_two_threads) {
  same_bits_for_any_thread_count("msph", "--set scheme.method=msph --set scheme.order=2 --set bodies.0.spacing=5.08e-4 "
                                         "--set simulation.end_time=2e-5 --set output.snapshot_interval=4e-6");
}

// the conservative form's second pass over the pairs (its operators of ghosts through mirrors)
BOOST_AUTO_TEST_CASE(msph_conservative_same_bits_on_one_and_two_threads) {
  same_bits_for_any_thread_count("msph_conservative",
                                 "--set scheme.method=msph --set scheme.order=2 --set scheme.msph_form=conservative "
                                 "--set bodies.0.spacing=5.08e-4 --set simulation.end_time=2e-5 --set output.snapshot_interval=4e-6");
}

// Candidate lists with a skin (core/neighbour_search.hpp) are filtered exactly every
// evaluation, so they change the cost, never the result: the Taylor bar (a wall, the axis, a
// particle reorder every 50 steps) with skin 0.3 ends with the same bits as without; and with
// the skin fewer cell searches ran than evaluations.
void same_bits_with_a_skin(const std::string& name, const std::string& sets, const std::string& scene = kScene) {
  const fs::path dir = test::temp_dir("skin_" + name);
  const bool taylor_bar = scene == kScene;
  const std::string run = "run " + scene + " " + sets + " --threads 2 --quiet";
  std::string err;
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --set scheme.neighbour_skin=0 --out " + (dir / "exact").string(), &err) == 0, err);
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --set scheme.neighbour_skin=0.3 --out " + (dir / "skin").string(), &err) == 0, err);
  require_identical(dir / "exact", dir / "skin", taylor_bar);
  const std::string a = test::read_text(dir / "exact" / "summary.json"), b = test::read_text(dir / "skin" / "summary.json");
  BOOST_TEST(test::json_number(a, "neighbour_builds") >= test::json_number(a, "evaluations"));  // + the set-up
  BOOST_TEST(test::json_number(b, "neighbour_builds") < 0.5 * test::json_number(b, "evaluations"));
  BOOST_TEST_MESSAGE(name << ": " << test::json_number(b, "neighbour_builds") << " cell searches for "
                          << test::json_number(b, "evaluations") << " evaluations with the skin");
}

BOOST_AUTO_TEST_CASE(classic_same_bits_with_a_neighbour_skin) { same_bits_with_a_skin("classic", kClassic); }

// the glass impact: two bodies meeting through the SPH sums or the penalty contact, the axis,
// steel particles eroded (removed) during the run
BOOST_AUTO_TEST_CASE(glass_impact_same_bits_with_a_neighbour_skin) {
  const std::string glass = test::source_path("verification/glass_impact/quick.toml");
  const std::string sets = "--set simulation.end_time=3e-7 --set output.snapshot_interval=1e-7";
  same_bits_with_a_skin("glass", sets, glass);
  same_bits_with_a_skin("glass_penalty", sets + " --set scheme.contact=penalty", glass);
}

BOOST_AUTO_TEST_CASE(msph_same_bits_with_a_neighbour_skin) {
  same_bits_with_a_skin("msph", "--set scheme.method=msph --set scheme.order=2 --set bodies.0.spacing=5.08e-4 "
                                "--set simulation.end_time=2e-5 --set output.snapshot_interval=4e-6");
}

namespace {

struct SnapshotEntry {
  std::string time, file;
};

// Time and file of each entry of a run's snapshots.xdmf, in order.
std::vector<SnapshotEntry> snapshot_index(const fs::path& dir) {
  const std::string x = test::read_text(dir / "snapshots.xdmf");
  std::vector<SnapshotEntry> out;
  const std::string time = "<Time Value=\"";
  for (std::size_t at = x.find(time); at != std::string::npos; at = x.find(time, at + 1)) {
    const std::size_t v = at + time.size(), f = x.find("snapshots/", v);
    BOOST_REQUIRE(f != std::string::npos);
    out.push_back({x.substr(v, x.find('"', v) - v), x.substr(f, x.find(':', f) - f)});
  }
  return out;
}

// The t column of series.csv (the rows after the header).
std::vector<double> series_times(const fs::path& dir) {
  std::istringstream in(test::read_text(dir / "series.csv"));
  std::vector<double> t;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) t.push_back(std::stod(line));
  return t;
}

}  // namespace

// A run continued past its end time with another snapshot interval: the schedule keys
// (simulation.end_time and the output intervals) may change at a restart, and the continued run
// computes the same bits as one run to the later end time from the start. The reference runs to
// 8 us with a snapshot every 0.5 us. The first run, to end at 4 us with a snapshot every 1 us, is
// stopped by --max-steps between the reference's steps at 2 and 2.5 us, and writes its last state
// as a checkpoint. Continued to 8 us with a snapshot every 2.5 us, its series is byte for byte the
// reference's, its snapshots after the restart fall on the multiples of the new interval (2.5, 5
// and 7.5 us, then the end; the checkpoint's old schedule would give 3 and 5.5 us), and each is
// bit-identical to the reference's snapshot at the same time.
BOOST_AUTO_TEST_CASE(extended_and_rescheduled_restart) {
  const fs::path dir = test::temp_dir("restart_extended"), ref = dir / "ref", cut = dir / "cut";
  const std::string base = "run " + kScene + " --set bodies.0.spacing=7.62e-4 --set output.series_interval=1e-8 "
                           "--set output.checkpoint_interval=1.5e-6 --threads 1 --quiet";
  const std::string longer = " --set simulation.end_time=8e-6";
  std::string err;
  BOOST_REQUIRE_MESSAGE(test::run_msph(base + longer + " --set output.snapshot_interval=5e-7 --out " + ref.string(), &err) == 0, err);
  const auto a = snapshot_index(ref);
  BOOST_REQUIRE(a.size() == 17u);  // 0, 0.5, ..., 8 us
  // the series interval is below every step but the last (shortened to end at 8 us), so series
  // row k is step k; the stop: the first step after 2.25 us, between the reference's snapshots at
  // 2 and 2.5 us
  const std::vector<double> t = series_times(ref);
  BOOST_REQUIRE(double(t.size()) >= test::json_number(test::read_text(ref / "summary.json"), "steps"));
  long stop = 0;
  while (t[stop] < 2.25e-6) ++stop;
  BOOST_REQUIRE(t[stop] > std::stod(a[4].time));
  BOOST_REQUIRE(t[stop] < std::stod(a[5].time));
  BOOST_REQUIRE_MESSAGE(test::run_msph(base + " --set simulation.end_time=4e-6 --set output.snapshot_interval=1e-6 --max-steps " +
                                           std::to_string(stop) + " --out " + cut.string(), &err) == 0, err);
  BOOST_REQUIRE(CheckpointData::read((cut / "checkpoint.h5").string()).integer("run.steps") == stop);  // the last state
  BOOST_REQUIRE_MESSAGE(test::run_msph(base + longer + " --set output.snapshot_interval=2.5e-6 --restart " + cut.string(), &err) == 0, err);
  BOOST_TEST(err.rfind("msph: restart: schedule changed: ", 0) == 0u, err);
  BOOST_TEST(err.find("simulation.end_time: 3.9999999999999998e-06 -> 7.9999999999999996e-06") != std::string::npos, err);
  BOOST_TEST(err.find("output.snapshot_interval: 9.9999999999999995e-07 -> 2.5000000000000002e-06") != std::string::npos, err);
  const std::string summary = test::read_text(cut / "summary.json");
  BOOST_TEST(summary.find("\"restart_schedule_changed\": \"") != std::string::npos);
  BOOST_TEST(test::json_number(summary, "end_time_s") == test::json_number(test::read_text(ref / "summary.json"), "end_time_s"));
  BOOST_TEST(test::read_text(cut / "series.csv") == test::read_text(ref / "series.csv"));

  const auto b = snapshot_index(cut);
  BOOST_REQUIRE(b.size() == 8u);  // 0, 1, 2 us, the stop, then 2.5, 5, 7.5 and 8 us
  BOOST_TEST(std::abs(std::stod(b[3].time) / t[stop] - 1) < 1e-9);  // series.csv prints t to 10 digits
  const int ref_of[8] = {0, 2, 4, -1, 5, 10, 15, 16};
  for (int k = 0; k < 8; ++k) {
    if (ref_of[k] < 0) continue;
    const SnapshotEntry& r = a[ref_of[k]];
    BOOST_TEST_INFO("cut snapshot " << k << " at t = " << b[k].time);
    BOOST_TEST(b[k].time == r.time);
    for (const char* d : {"/position", "/velocity", "/density", "/internal_energy", "/deviatoric_stress", "/plastic_strain"}) {
      const auto va = test::read_dataset((ref / r.file).string(), d), vb = test::read_dataset((cut / b[k].file).string(), d);
      BOOST_TEST(!va.empty());
      BOOST_TEST((va.size() == vb.size() && std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0));
    }
  }
}

// A run continued from the checkpoint of its end time writes each due snapshot once, and keeps
// the snapshot of that end time. 15 snapshot intervals of 0.5 us add up to 7.500000000000002e-6 s,
// one rounding above the end time 7.5e-6 s, so the last step does not find that snapshot due and
// the run writes its last state as the snapshot after the loop. Before session 27 a continued run
// then wrote the 7.5 us snapshot again after its first step (7.55 us here): beside the end-time one
// when the end-time checkpoint followed it (checkpoints every 0.5 us: snapshots at 7.5 and 7.5004
// us in the glass-impact runs continued from 7.5 us), and in its place when the last step had
// already written a checkpoint (every 1.5 us: 5 x 1.5 us is not above 7.5 us).
BOOST_AUTO_TEST_CASE(restart_from_the_end_time_writes_each_snapshot_once) {
  for (const char* checkpoint_interval : {"5e-7", "1.5e-6"}) {
    BOOST_TEST_CONTEXT("output.checkpoint_interval = " << checkpoint_interval) {
      const fs::path run = test::temp_dir(std::string("restart_end_snapshot_") + checkpoint_interval);
      const std::string base = "run " + kScene + " --set bodies.0.spacing=7.62e-4 --set output.snapshot_interval=5e-7 " +
                               "--set output.checkpoint_interval=" + checkpoint_interval + " --threads 1 --quiet --out " +
                               run.string();
      std::string err;
      BOOST_REQUIRE_MESSAGE(test::run_msph(base + " --set simulation.end_time=7.5e-6", &err) == 0, err);
      const auto a = snapshot_index(run);
      BOOST_REQUIRE(a.size() == 16u);  // 0, 0.5, ..., 7.5 us
      BOOST_REQUIRE(std::stod(a[15].time) == 7.5e-6);
      BOOST_REQUIRE_MESSAGE(test::run_msph(base + " --set simulation.end_time=8e-6 --restart " + run.string(), &err) == 0, err);
      const auto b = snapshot_index(run);
      BOOST_TEST(b.size() == 17u);  // 0, 0.5, ..., 7.5, 8 us
      for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) BOOST_TEST(b[k].time == a[k].time);
      if (b.size() == 17u) BOOST_TEST(std::stod(b[16].time) == 8e-6);
    }
  }
}

BOOST_AUTO_TEST_CASE(unusable_checkpoints_are_refused) {
  const fs::path dir = test::temp_dir("restart_refused"), good = dir / "good", full = dir / "full";
  const std::string sets = "--set bodies.0.spacing=7.62e-4 --set simulation.end_time=4e-6 "
                           "--set output.checkpoint_interval=1.5e-6 --threads 1 --quiet";
  const std::string run = "run " + kScene + " " + sets;
  std::string err;
  // full: the run to 4 us, whose last state is a checkpoint too; good: the same run stopped by
  // --max-steps at three quarters of its steps (about 3 us), with its checkpoint there
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --out " + full.string(), &err) == 0, err);
  const std::string full_summary = test::read_text(full / "summary.json");
  BOOST_TEST(CheckpointData::read((full / "checkpoint.h5").string()).number("run.t") == test::json_number(full_summary, "end_time_s"));
  const long stop = 3 * static_cast<long>(test::json_number(full_summary, "steps")) / 4;
  BOOST_REQUIRE_MESSAGE(test::run_msph(run + " --max-steps " + std::to_string(stop) + " --out " + good.string(), &err) == 0, err);
  BOOST_REQUIRE(CheckpointData::read((good / "checkpoint.h5").string()).integer("run.steps") == stop);
  const std::string full_series = test::read_text(full / "series.csv");
  // a copy of the run's folder per case, each refused with exit status 2 and one line
  auto copy = [&](const std::string& name) {
    const fs::path d = dir / name;
    fs::copy(good, d, fs::copy_options::recursive);
    return d;
  };
  auto refused = [&](const fs::path& d, const std::string& extra, const std::string& why) {
    const std::string before = test::read_text(d / "series.csv");
    BOOST_TEST(test::run_msph(run + " " + extra + " --restart " + d.string(), &err) == 2);
    BOOST_TEST_INFO("stderr: " << err);
    BOOST_TEST(err.rfind("msph: cannot restart: ", 0) == 0u);
    BOOST_TEST(err.find(why) != std::string::npos);
    BOOST_TEST(std::count(err.begin(), err.end(), '\n') == 1);
    BOOST_TEST(test::read_text(d / "series.csv") == before);  // nothing in the folder touched
    BOOST_TEST(fs::exists(d / "summary.json"));  // the completed run's result stays
  };

  // another scene: one --set more (the refusal names the key and both values)
  refused(copy("scene"), "--set scheme.cfl=0.25", "is from a different scene");
  refused(copy("scene_named"), "--set scheme.cfl=0.25", "scheme.cfl: 0.29999999999999999 there, 0.25 here");

  // A checkpoint of a program version that lacked a key: its stored scene without that line (and
  // so another hash). A key this scene does not set, filled in by its default (the behaviour of
  // the version that lacked it), is accepted; a key the scene sets is not.
  // rehash: store the hash of the edited scene (as the version without the key would have);
  // false: a hash of another scene (the stored scene edited after its run wrote the checkpoint).
  auto without_line = [&](const std::string& name, const std::string& line, bool rehash = true) {
    const fs::path d = copy(name);
    const std::string f = (d / "checkpoint.h5").string();
    CheckpointData c = CheckpointData::read(f);
    std::string text = c.text("meta.scene");
    const std::size_t at = text.find("\n" + line + "\n");
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, line);
    text.erase(at + 1, line.size() + 1);
    c.put_text("meta.scene", text);
    c.put_text("meta.scene_hash", rehash ? Scene::resolved_hash_of(text, "edited") : std::string("0123456789abcdef"));
    c.write(f);
    return d;
  };
  refused(without_line("lacks_set_key", "cfl = 0.29999999999999999"), "", "scheme.cfl: absent there, 0.29999999999999999 here");
  refused(without_line("scene_not_its_hash", "artificial_stress = false", false), "",
          "does not hash to the checkpoint's scene");
  const fs::path later = without_line("lacks_default_key", "artificial_stress = false");
  BOOST_TEST(test::run_msph(run + " --restart " + later.string(), &err) == 0, err);
  BOOST_TEST(err.find("taken at their defaults: scheme.artificial_stress = false") != std::string::npos, err);
  const std::string resumed = test::read_text(later / "summary.json");
  BOOST_TEST(resumed.find("\"restart_keys_added\": \"scheme.artificial_stress = false\"") != std::string::npos);
  BOOST_TEST(test::read_text(later / "series.csv") == full_series);  // the same run, continued to 4 us

  // A checkpoint from before checkpoints kept their scene: matched with the folder's scene.toml
  // (here without the defaulted key), which the accepted restart replaces after keeping it as
  // scene_of_checkpoint.toml, so that a second restart from the same checkpoint (put back: the
  // first restart's run wrote its own at its end) is accepted too.
  {
    const fs::path d = copy("old_format");
    const std::string f = (d / "checkpoint.h5").string();
    CheckpointData c = CheckpointData::read(f);
    std::string text = test::read_text(d / "scene.toml");
    const std::string line = "artificial_stress = false\n";
    const std::size_t at = text.find("\n" + line);
    BOOST_REQUIRE(at != std::string::npos);
    text.erase(at + 1, line.size());
    std::ofstream(d / "scene.toml", std::ios::binary) << text;
    c.erase("meta.scene");
    c.put_text("meta.scene_hash", Scene::resolved_hash_of(text, "edited"));
    c.write(f);
    const fs::path kept = dir / "old_format_checkpoint.h5";
    fs::copy_file(f, kept);
    for (int k = 0; k < 2; ++k) {
      fs::copy_file(kept, f, fs::copy_options::overwrite_existing);
      BOOST_TEST(test::run_msph(run + " --restart " + d.string(), &err) == 0, err);
      BOOST_TEST(err.find("taken at their defaults: scheme.artificial_stress = false") != std::string::npos, err);
      BOOST_TEST(test::read_text(d / "series.csv") == full_series);
    }
    BOOST_TEST(test::read_text(d / "scene_of_checkpoint.toml") == text);
  }

  // an end time before the checkpoint's t (about 3 us)
  refused(copy("ends_before"), "--set simulation.end_time=1e-6", "simulation.end_time = 1.000000e-06 s is before it");
  // a schedule key changed together with another key: refused, naming only the other
  refused(copy("schedule_and_scene"), "--set simulation.end_time=6e-6 --set scheme.cfl=0.25",
          "scheme.cfl: 0.29999999999999999 there, 0.25 here)");

  // truncated: the first half of the file
  const fs::path trunc = copy("truncated");
  fs::resize_file(trunc / "checkpoint.h5", fs::file_size(trunc / "checkpoint.h5") / 2);
  refused(trunc, "", "is unreadable (truncated or corrupted)");

  // corrupted: bytes flipped inside the data of the positions (HDF5 itself still reads it)
  const fs::path bad = copy("corrupted");
  {
    const std::string f = (bad / "checkpoint.h5").string();
    hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t ds = H5Dopen2(file, "state.x", H5P_DEFAULT);
    const haddr_t offset = H5Dget_offset(ds);
    H5Dclose(ds);
    H5Fclose(file);
    BOOST_REQUIRE(offset != HADDR_UNDEF);
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    io.seekg(static_cast<std::streamoff>(offset + 13));
    char b[3];
    io.read(b, 3);
    for (char& c : b) c = static_cast<char>(~c);
    io.seekp(static_cast<std::streamoff>(offset + 13));
    io.write(b, 3);
  }
  refused(bad, "", "is corrupted: its data do not match the stored checksum");

  // no checkpoint at all
  const fs::path none = copy("none");
  fs::remove(none / "checkpoint.h5");
  refused(none, "", "no checkpoint");

  // the series rows up to the checkpoint are gone
  const fs::path ns = copy("no_series");
  fs::remove(ns / "series.csv");
  BOOST_TEST(test::run_msph(run + " --restart " + ns.string(), &err) == 2);
  BOOST_TEST(err.find("is missing or shorter than when checkpoint") != std::string::npos, err);

  // the intact checkpoint of the same scene is taken up (the run goes on from the stop to 4 us)
  BOOST_TEST(test::run_msph(run + " --restart " + good.string(), &err) == 0, err);
  BOOST_TEST(test::json_number(test::read_text(good / "summary.json"), "restarted_from_step") == double(stop));
  BOOST_TEST(test::read_text(good / "series.csv") == full_series);
}
