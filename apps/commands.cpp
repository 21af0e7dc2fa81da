#include "apps/commands.hpp"

#include <csignal>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <omp.h>

#include "apps/data_paths.hpp"
#include "apps/restart_rules.hpp"
#include "apps/scene_builder.hpp"
#include "core/output/atomic_file.hpp"
#include "core/output/snapshot_reader.hpp"
#include "kernels/kernel_table.hpp"
#include "kernels/swegle_criterion.hpp"

namespace msph {

namespace {

Scene load(const std::string& file, const std::vector<std::string>& overrides) {
  Scene scene = Scene::from_file(file);
  for (const auto& o : overrides) scene.set(o);
  scene.resolve_presets(data_path("materials/library"));
  return scene;
}

template <class F>
int with_dimension(Scene& scene, F&& f) {
  switch (scene_dimension(scene)) {
    case 1: return f.template operator()<1>();
    case 2: return f.template operator()<2>();
    default: return f.template operator()<3>();
  }
}

// The --out folder cannot be used (not a folder, not writable, disk full): bad input, status 2.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates the output folder, removes an old summary.json and writes the resolved scene, so
// that an unusable folder is reported before the run starts.
void prepare_output(const std::string& out, const std::string& resolved_scene, bool restart) {
  namespace fs = std::filesystem;
  auto refuse = [&](const std::string& why) {
    throw OutputFolderError(fmt::format("--out '{}': {}; expected a writable folder", out, why));
  };
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) refuse("exists and is not a folder");
  fs::create_directories(out, ec);
  if (ec) refuse(fmt::format("cannot create the folder ({})", ec.message()));
  // never leave an old result beside a new run (a restart keeps its series and checkpoint)
  std::vector<std::string> stale = {"summary.json", "failure.json", "failed_state.h5", "failed_state.xdmf"};
  if (!restart) stale.insert(stale.end(), {"series.csv", "checkpoint.h5"});
  for (const auto& name : stale) {
    const fs::path old = fs::path(out) / name;
    if (!fs::exists(old, ec)) continue;
    fs::remove(old, ec);
    if (ec) refuse(fmt::format("cannot remove the old {} ({})", name, ec.message()));
  }
  try {
    write_file_atomically((fs::path(out) / "scene.toml").string(), resolved_scene);
  } catch (const OutputError& e) {
    refuse(e.what());
  }
}

std::string joined(const std::vector<std::string>& items) {
  std::string list;
  for (const auto& k : items) list += (list.empty() ? "" : ", ") + k;
  return list;
}

template <class F>
int guarded(F&& f) {
  try {
    return f();
  } catch (const SceneError& e) {
    std::cerr << "msph: " << e.what() << "\n";
    return 2;
  } catch (const CheckpointError& e) {
    std::cerr << "msph: cannot restart: " << e.what() << "\n";
    return 2;
  } catch (const OutputFolderError& e) {
    std::cerr << "msph: " << e.what() << "\n";
    return 2;
  } catch (const SimulationError& e) {
    std::cerr << "msph: run stopped: " << e.what() << "\n";
    return 3;
  } catch (const RunInterrupted& e) {
    std::cerr << "msph: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::cerr << "msph: error: " << e.what() << "\n";
    return 1;
  }
}

template <int Dim>
std::size_t state_bytes(const ParticleState<Dim>& s) {
  std::size_t b = s.size() * (3 * sizeof(Vec<Dim>) + 6 * sizeof(double) + 2 * sizeof(std::uint16_t) + sizeof(Index));
  if (s.has_stress()) b += s.size() * 2 * sizeof(Mat3);
  for (const auto& [k, v] : s.internal) b += v.size() * sizeof(double);
  return b;
}

extern "C" void stop_handler(int sig) { run_stop_signal = sig; }

// SIGINT and SIGTERM set run_stop_signal; the step loop then writes a checkpoint and stops.
void install_stop_handlers() {
  struct sigaction sa = {};
  sa.sa_handler = stop_handler;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

int run_command(const std::string& file, const RunOptions& opt) {
  return guarded([&] {
    Scene scene = load(file, opt.overrides);
    return with_dimension(scene, [&]<int Dim>() {
      auto run = build_run<Dim>(scene);
      namespace fs = std::filesystem;
      const bool restart = !opt.restart_dir.empty();
      if (restart && !opt.out_dir.empty() && fs::path(opt.out_dir).lexically_normal() != fs::path(opt.restart_dir).lexically_normal())
        throw SceneError(fmt::format("--restart {} continues the run in that folder; --out {} names another", opt.restart_dir, opt.out_dir));
      const std::string out = restart ? opt.restart_dir
                              : opt.out_dir.empty() ? (fs::path("out") / fs::path(file).stem()).string() : opt.out_dir;
      std::optional<CheckpointData> checkpoint;  // taken over by Simulation::run, which frees it once restored
      OutputReschedule reschedule;
      if (restart) {  // refused (exit 2) before anything in the folder changes
        const std::string path = (fs::path(out) / "checkpoint.h5").string();
        checkpoint = CheckpointData::read(path);
        run->sim.check_checkpoint(*checkpoint, path);
        const RestartChanges later = restart_changes(scene, *checkpoint, path, run->sim.scene_hash, run->sim.control.end_time);
        if (!later.keys.empty()) {
          const std::string list = joined(later.keys);
          std::cerr << "msph: restart: the checkpoint's scene lacks keys added since, taken at their defaults: " << list << "\n";
          run->sim.metadata.set("restart_keys_added", list);
        }
        if (!later.schedule.empty()) {
          const std::string list = joined(later.schedule);
          std::cerr << "msph: restart: schedule changed: " << list << "\n";
          run->sim.metadata.set("restart_schedule_changed", list);
        }
        reschedule = later.reschedule;
        if (later.from_folder_scene) {  // keep the scene the old-format checkpoint hashes to
          std::error_code ec;
          fs::copy_file(fs::path(out) / "scene.toml", fs::path(out) / kCheckpointSceneFile,
                        fs::copy_options::skip_existing, ec);
        }
      }
      prepare_output(out, scene.resolved_text(), restart);
      if (opt.threads > 0) omp_set_num_threads(opt.threads);
      auto& sim = run->sim;
      sim.control.max_steps = opt.max_steps;
      sim.control.quiet = opt.quiet;
      sim.metadata.set("threads", omp_get_max_threads());
      // A restart may use another thread count: every step gives the same bits on any number of
      // threads (bench/README.md, "Thread-count independence"; test_restart), so the continued
      // run is bit-identical to an uninterrupted one either way.
      install_stop_handlers();
      try {
        sim.run(out, std::move(checkpoint), reschedule);
      } catch (const OutputError& e) {  // e.g. the disk filled during the run (no summary.json)
        throw OutputFolderError(fmt::format("--out '{}': {}; the run stopped", out, e.what()));
      }
      if (!opt.quiet)
        std::cout << fmt::format("msph: {} particles, {} steps to t = {:.4e} s in {:.2f} s ({:.3e} particle-steps/s); "
                                 "results in {}\n",
                                 sim.state.size(), sim.steps, sim.t, sim.wall_s,
                                 sim.wall_s > 0 ? sim.state.size() * double(sim.steps) / sim.wall_s : 0.0, out);
      return 0;
    });
  });
}

int measure_command(const std::string& run_dir, const std::string& out_file, const std::vector<std::string>& overrides) {
  return guarded([&] {
    namespace fs = std::filesystem;
    const fs::path scene_file = fs::path(run_dir) / "scene.toml";
    std::error_code ec;
    if (!fs::is_regular_file(scene_file, ec))
      throw OutputFolderError(fmt::format("{}: no scene.toml there; expected the output folder of an msph run", run_dir));
    Scene scene = load(scene_file.string(), overrides);  // --set: the measurements' own keys
    return with_dimension(scene, [&]<int Dim>() {
      auto run = build_run<Dim>(scene);
      auto& sim = run->sim;
      std::vector<fs::path> files;  // snap_NNNNNN.h5, numbered in time order
      for (const auto& entry : fs::directory_iterator(fs::path(run_dir) / "snapshots", ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("snap_", 0) == 0 && entry.path().extension() == ".h5") files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) throw OutputFolderError(fmt::format("{}: no snapshots/snap_*.h5 to measure", run_dir));
      std::vector<Measurement<Dim>*> measured;
      std::string skipped;
      for (auto& m : sim.measurements) {
        if (m->needs_every_step()) skipped += (skipped.empty() ? "" : ", ") + m->name();
        else measured.push_back(m.get());
      }
      std::string lines;
      for (const fs::path& f : files) {
        try {
          const Snapshot snap = read_snapshot(f.string());
          load_snapshot(sim.state, snap);
          for (Measurement<Dim>* m : measured) {
            m->on_reorder(sim.state);
            m->sample(sim.state, snap.time);
          }
          JsonObject j;
          j.set("t_s", snap.time);
          j.set("step", snap.step);
          for (const Measurement<Dim>* m : measured) m->report(j);
          lines += (lines.empty() ? "[\n" : ",\n") + j.str();
        } catch (const std::runtime_error& e) {
          throw OutputFolderError(e.what());
        }
      }
      lines += "\n]\n";
      const std::string out = out_file.empty() ? (fs::path(run_dir) / "snapshot_measures.json").string() : out_file;
      try {
        write_file_atomically(out, lines);
      } catch (const OutputError& e) {
        throw OutputFolderError(fmt::format("--out '{}': {}", out, e.what()));
      }
      std::cout << fmt::format("msph: {} measurement(s) at {} snapshots of {} written to {}{}\n", measured.size(),
                               files.size(), run_dir, out,
                               skipped.empty() ? "" : "; skipped (they need every step, see summary.json): " + skipped);
      return 0;
    });
  });
}

int check_command(const std::string& file, const std::vector<std::string>& overrides) {
  return guarded([&] {
    Scene scene = load(file, overrides);
    return with_dimension(scene, [&]<int Dim>() {
      auto run = build_run<Dim>(scene);
      auto& sim = run->sim;
      sim.initialise();
      const TimeStepVote v = sim.vote();
      const std::size_t n = sim.state.size();
      // pairs seen by the real particles (ghost rows excluded)
      const std::size_t pairs = n ? sim.neighbours->list().pairs(n) : 0;
      const int copies = 1 + sim.integrator->evaluations_per_step();  // state + rates per stage
      const double bytes = double(state_bytes(sim.state)) * copies + double(sim.neighbours->list_bytes());
      std::cout << fmt::format("scene {} is valid\n", file);
      std::cout << fmt::format("  geometry {}, method {}, kernel {}, integrator {}\n", run->geometry, run->method,
                               run->kernel, run->integrator);
      for (const auto& b : run->bodies)
        std::cout << fmt::format("  body {}: {} particles at spacing {:.4g} m\n", b.name, b.particles, b.spacing);
      std::cout << fmt::format("  particles: {}, neighbours per particle: {:.1f}\n", n, n ? double(pairs) / n : 0.0);
      std::cout << fmt::format("  first time step: {:.4e} s (particle {}, {}); end time {:.4e} s, about {:.0f} steps\n",
                               v.dt, v.particle, v.reason, sim.control.end_time, sim.control.end_time / v.dt);
      std::cout << fmt::format("  estimated memory: {:.1f} MiB ({:.0f} bytes per particle)\n", bytes / (1 << 20),
                               n ? bytes / n : 0.0);
      return 0;
    });
  });
}

int kernels_command(bool swegle) {
  if (swegle) kernels::print_swegle_table(std::cout);
  else kernels::print_kernel_table(std::cout);
  return 0;
}

}  // namespace msph
