#pragma once
// One run: the particle state, the packages (neighbour search, scheme, materials, boundaries,
// time-step votes), one integrator and the measurements, stepped from t = 0 to the end time.
// The run writes series.csv as it goes (as series.csv.tmp, renamed when the run completes),
// HDF5 snapshots with their XDMF index at the output cadence, and summary.json when it ends.
//
// Guarded runs: after every step the state is checked (core/run_guard.hpp: non-finite fields,
// density and smoothing length out of range, particles out of the box, the MSPH fallback
// share), and the time step against simulation.dt_floor. A violation stops the run with a
// SimulationError whose one-line message names the check, the particle, its body, position,
// time and step; before it propagates, the state is written to failed_state.h5 (+ .xdmf) and
// failure.json (status "failed", check, reason, t_s, step) takes the place of summary.json;
// series.csv stays under its temporary name series.csv.tmp, so that no failed run leaves a
// series.csv that looks like a completed result.
//
// Checkpoints: every output.checkpoint_interval of simulated time, and when SIGINT/SIGTERM set
// run_stop_signal, the run writes checkpoint.h5 (core/output/checkpoint_file.hpp: atomic,
// checksummed) holding everything the next step reads, so that a run restarted from it (run()
// with the checkpoint, after check_checkpoint) continues bit-identically with the same thread
// count. After a signal the run writes failure.json (status "interrupted") and throws
// RunInterrupted. A restarted run truncates series.csv.tmp to its length at the checkpoint and
// appends, and takes up the snapshot index of the checkpoint (later snapshot files removed).
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <omp.h>

#include "core/integrator.hpp"
#include "core/measurement.hpp"
#include "core/neighbour_search.hpp"
#include "core/output/atomic_file.hpp"
#include "core/output/checkpoint_file.hpp"
#include "core/output/json_writer.hpp"
#include "core/output/series_file.hpp"
#include "core/output/snapshot_writer.hpp"
#include "core/run_guard.hpp"

namespace msph {

// A run stopped by a guard; check() names the guard ("finite", "density", "dt_floor", ...).
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& what) : std::runtime_error(what), check_("other") {}
  SimulationError(std::string check, const std::string& what) : std::runtime_error(what), check_(std::move(check)) {}
  const std::string& check() const { return check_; }

 private:
  std::string check_;
};

// A run stopped by SIGINT or SIGTERM after writing its checkpoint.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Set by the front end's SIGINT/SIGTERM handler to the signal number; the step loop checks it
// after every step.
inline volatile std::sig_atomic_t run_stop_signal = 0;

struct RunControl {
  double end_time = 0.0;
  long max_steps = -1;             // < 0: no limit
  double dt_floor = 0.0;           // a step below this stops the run
  double snapshot_interval = 0.0;  // 0: first and last only
  double series_interval = 0.0;    // 0: every step
  // series.csv also has each body's momentum and kinetic energy (output.body_sums): the
  // projectile's momentum history gives the contact force of an impact, F = -dp/dt
  bool body_sums = false;
  double checkpoint_interval = 0.0;  // simulated seconds between checkpoints (0: none)
  int reorder_every = 50;          // steps between cell reorderings (0: never)
  double stop_kinetic_fraction = 0.0;  // > 0: stop when the kinetic energy falls below this
                                       // fraction of its initial value (a body come to rest)
  bool quiet = false;
};

// Which output intervals a restart changed (apps/restart_rules.hpp, restart_changes): the next output
// of each is then taken from the new interval, not from the checkpoint's schedule.
struct OutputReschedule {
  bool snapshot = false, series = false, checkpoint = false;
};

template <int Dim>
struct Simulation {
  ParticleState<Dim> state;
  PackageList<Dim> packages;
  NeighbourSearch<Dim>* neighbours = nullptr;  // one of packages
  std::unique_ptr<Integrator<Dim>> integrator;
  std::vector<std::unique_ptr<Measurement<Dim>>> measurements;
  RunControl control;
  JsonObject metadata;  // scene facts for summary.json (written first)

  // Results
  long steps = 0;
  double t = 0.0;
  double dt_min = 1e300, dt_max = 0.0;
  long dt_min_particle = -1;
  std::string dt_min_reason;
  double wall_s = 0.0;

  double kinetic_energy() const {
    double k = 0.0;
    for (std::size_t i = 0; i < state.size(); ++i) k += 0.5 * state.m[i] * state.v[i].squaredNorm();
    return k;
  }
  double internal_energy() const {
    double u = 0.0;
    for (std::size_t i = 0; i < state.size(); ++i) u += state.m[i] * state.e[i];
    return u;
  }
  Vec<Dim> momentum() const {
    Vec<Dim> p = Vec<Dim>::Zero();
    for (std::size_t i = 0; i < state.size(); ++i) p += state.m[i] * state.v[i];
    return p;
  }
  // The momentum and kinetic energy of each body's particles (eroded ones not counted: they
  // are in removed_momentum and removed_energy), in the order of guard.body_names.
  struct BodySums {
    std::vector<Vec<Dim>> momentum;
    std::vector<double> kinetic_energy;
  };
  BodySums body_sums() const {
    BodySums b;
    b.momentum.assign(guard.body_names.size(), Vec<Dim>::Zero());
    b.kinetic_energy.assign(guard.body_names.size(), 0.0);
    for (std::size_t i = 0; i < state.size(); ++i) {
      const std::size_t k = state.body[i];
      if (k >= b.momentum.size()) continue;
      b.momentum[k] += state.m[i] * state.v[i];
      b.kinetic_energy[k] += 0.5 * state.m[i] * state.v[i].squaredNorm();
    }
    return b;
  }

  // The stable step: the smallest vote of all packages.
  TimeStepVote vote() const {
    TimeStepVote best;
    for (const auto& p : packages) {
      TimeStepVote v = p->vote_dt(state);
      if (v.dt < best.dt) best = v;
    }
    return best;
  }

  void initialise() {
    for (auto& p : packages) p->prepare(state, 0.0);
    for (auto& p : packages) p->finish_stage(state, 0.0, 0.0, false);
    for (auto& p : packages) p->prepare(state, 0.0);
  }

  // Particles removed from the computation (eroded) and what they carried away, so that the
  // conservation balances of series.csv and summary.json stay closed.
  std::size_t removed_count = 0;
  double removed_mass = 0.0, removed_energy = 0.0;
  Vec<Dim> removed_momentum = Vec<Dim>::Zero();

  void remove_marked() {
    if (state.pending_removals == 0) return;
    std::vector<Index> keep;
    keep.reserve(state.size());
    for (std::size_t i = 0; i < state.size(); ++i) {
      if (state.removal[i]) {
        ++removed_count;
        removed_mass += state.m[i];
        removed_momentum += state.m[i] * state.v[i];
        removed_energy += state.m[i] * (state.e[i] + 0.5 * state.v[i].squaredNorm());
      } else {
        keep.push_back(static_cast<Index>(i));
      }
    }
    state.pending_removals = 0;
    apply_order(ParticleOrder(std::move(keep), state.size()));
  }

  void apply_order(const ParticleOrder& order) {
    state.reorder(order);
    for (auto& p : packages) p->on_reorder(order);
    integrator->on_reorder(order);
    for (auto& m : measurements) m->on_reorder(state);
  }

  // Reorders by the cells of the current positions (NeighbourSearch::cell_order).
  void reorder() {
    apply_order(ParticleOrder(neighbours->cell_order(state), state.size()));
  }

  // Guarded runs (core/run_guard.hpp), checkpoints and restart.
  RunGuard<Dim> guard;
  std::string scene_hash;  // Scene::resolved_hash of the scene that built this run
  std::string scene_text;  // Scene::resolved_text of it (kept in checkpoints, for restarts by a later version)

  // Runs to the end time (or max_steps) writing into out_dir, from t = 0 or, with `restart`, from
  // a checkpoint that check_checkpoint() accepted; `reschedule` names the output intervals that
  // differ from the checkpoint's run. The checkpoint is taken over and freed once the state is
  // restored: kept for the whole run, as before, it added its own size (about 330 B per particle
  // in 2D) to a restarted run's peak memory.
  void run(const std::string& out_dir, std::optional<CheckpointData> restart = std::nullopt,
           OutputReschedule reschedule = {}) {
    namespace fs = std::filesystem;
    fs::create_directories(out_dir);
    out_dir_ = out_dir;
    SnapshotWriter snapshots(out_dir);
    SeriesFile series(out_dir);
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    const bool tty = !control.quiet && isatty(fileno(stderr));
    auto last_progress = t0;
    double dt = 0.0;
    try {
      if (!restart) {
        series.create(series_columns());
        initialise();
        E0_ = kinetic_energy() + internal_energy();
        K0_ = kinetic_energy();
        guard_state();
        write_series_row(series, 0.0);
        snapshots.write(state, t, steps);
        last_snapshot_t_ = t;
        for (auto& m : measurements) m->sample(state, t);
        next_snapshot_ = control.snapshot_interval > 0 ? control.snapshot_interval : 1e300;
        next_series_ = control.series_interval;
        next_checkpoint_ = control.checkpoint_interval > 0 ? control.checkpoint_interval : 1e300;
      } else {
        restore(*restart, snapshots);
        apply_reschedule(reschedule);
        // series.csv: the rows up to the checkpoint are kept, later rows of the stopped run dropped
        const auto bytes = static_cast<std::uintmax_t>(restart->integer("run.series_bytes"));
        restart.reset();
        series.resume(bytes);
      }

      while (t < control.end_time * (1 - 1e-12) && (control.max_steps < 0 || steps < control.max_steps)) {
        TimeStepVote v = vote();
        dt = v.dt;
        if (!std::isfinite(dt) || dt <= 0.0 || dt < control.dt_floor) {
          const std::size_t i = v.particle >= 0 ? index_of_id(state, static_cast<Index>(v.particle)) : state.size();
          throw SimulationError("dt_floor", fmt::format("guard 'dt_floor': time step dt = {:.3e} s below simulation.dt_floor = "
                                                        "{:.3e} s ({}), set by {} at t = {:.6e} s after step {}",
                                                        dt, control.dt_floor, v.reason,
                                                        i < state.size() ? guard.where(state, i) : "no particle", t, steps));
        }
        if (dt < dt_min) {
          dt_min = dt;
          dt_min_particle = v.particle;
          dt_min_reason = v.reason;
        }
        dt_max = std::max(dt_max, dt);
        dt = std::min(dt, control.end_time - t);
        try {
          integrator->step(state, packages, t, dt);
        } catch (const SimulationError&) {
          throw;
        } catch (const std::exception& e) {  // e.g. the cell list refusing non-finite positions
          guard_particles("during step", steps + 1);
          throw SimulationError("step", fmt::format("step {} failed at t = {:.6e} s: {}", steps + 1, t, e.what()));
        }
        t += dt;
        ++steps;
        remove_marked();
        guard_state();
        for (auto& m : measurements) m->sample(state, t);
        if (t >= next_series_) {
          write_series_row(series, dt);
          next_series_ = t + control.series_interval;
        }
        if (t >= next_snapshot_) {
          snapshots.write(state, t, steps);
          last_snapshot_t_ = t;
          while (next_snapshot_ <= t) next_snapshot_ += control.snapshot_interval;
        }
        if (control.reorder_every > 0 && steps % control.reorder_every == 0) reorder();
        if (control.stop_kinetic_fraction > 0.0 && kinetic_energy() < control.stop_kinetic_fraction * K0_) {
          time_to_rest_ = t;
          break;
        }
        if (t >= next_checkpoint_) {
          while (next_checkpoint_ <= t) next_checkpoint_ += control.checkpoint_interval;
          write_checkpoint(series, snapshots, elapsed());
        }
        if (const int sig = run_stop_signal) {
          write_checkpoint(series, snapshots, elapsed());
          series.close();
          const std::string msg = fmt::format("interrupted by signal {} at t = {:.6e} s after step {}; checkpoint {} "
                                              "(continue with --restart {})", sig, t, steps,
                                              (fs::path(out_dir) / "checkpoint.h5").string(), out_dir);
          JsonObject f = metadata;
          f.set("status", "interrupted");
          f.set("reason", msg);
          f.set("signal", sig);
          f.set("t_s", t);
          f.set("step", steps);
          f.set("checkpoint", "checkpoint.h5");
          f.set("series", SeriesFile::temporary_file);
          write_file_atomically((fs::path(out_dir) / "failure.json").string(), f.str() + "\n");
          throw RunInterrupted(sig, msg);
        }
        if (tty) {
          const auto now = std::chrono::steady_clock::now();
          if (now - last_progress > std::chrono::milliseconds(500)) {
            last_progress = now;
            const double el = std::chrono::duration<double>(now - t0).count();
            const double eta = el * (control.end_time - t) / std::max(t, 1e-300);
            std::fprintf(stderr, "\rt = %.4e s  step %ld  dt = %.3e s  %.3e particle-steps/s  ETA %.0f s   ",
                         t, steps, dt, state.size() * double(steps) / el, eta);
          }
        }
      }
    } catch (const SimulationError& e) {
      // The run stopped on a guard: the state as it is for inspection, failure.json instead of
      // summary.json, and series.csv left under its temporary name (rows up to the failure).
      if (tty) std::fprintf(stderr, "\n");
      series.close();
      std::string snap = "failed_state.h5";
      try {
        snapshots.write_failed_state(state, t, steps);
      } catch (const std::exception& w) {
        snap = std::string("not written: ") + w.what();
      }
      JsonObject f = metadata;
      f.set("status", "failed");
      f.set("check", e.check());
      f.set("reason", std::string(e.what()));
      f.set("t_s", t);
      f.set("step", steps);
      f.set("failed_state", snap);
      f.set("series", SeriesFile::temporary_file);
      write_file_atomically((fs::path(out_dir) / "failure.json").string(), f.str() + "\n");
      throw;
    }
    if (tty) std::fprintf(stderr, "\n");
    // The last state is a snapshot. It stands for every snapshot due by now: the loop ends within a
    // relative 1e-12 of the end time, and a due time summed from the interval can lie a rounding
    // above it (15 x 0.5 us = 7.500000000000002 us), so without this a run continued from here
    // wrote that snapshot again after its first step.
    const bool final_snapshot = last_snapshot_t_ < t;
    if (final_snapshot) {
      snapshots.write(state, t, steps);
      last_snapshot_t_ = t;
      if (control.snapshot_interval > 0)
        while (next_snapshot_ <= t + 1e-9 * control.snapshot_interval) next_snapshot_ += control.snapshot_interval;
    }
    // With checkpoints on, the run's last state is one too, so that a restart with a later
    // simulation.end_time continues from where this run ended (README, "Running on past the end
    // time"); written again when the last step wrote one before the final snapshot, which a
    // restart would otherwise drop and write again one step later.
    if (control.checkpoint_interval > 0 && (last_checkpoint_t_ < t || final_snapshot))
      write_checkpoint(series, snapshots, elapsed());
    wall_s = elapsed();
    series.commit();

    JsonObject summary = metadata;
    summary.set("status", "completed");
    summary.set("particles", state.size());
    summary.set("steps", steps);
    summary.set("evaluations", integrator->evaluations());
    summary.set("end_time_s", t);
    if (control.stop_kinetic_fraction > 0.0) summary.set("time_to_rest_s", time_to_rest_);
    summary.set("wall_time_s", wall_s);
    {  // peak resident memory of the process (the executable and libraries included, ~10-20 MiB)
      rusage ru{};
      getrusage(RUSAGE_SELF, &ru);
      const double bytes = 1024.0 * static_cast<double>(ru.ru_maxrss);
      summary.set("peak_memory_MiB", bytes / (1024.0 * 1024.0));
      summary.set("peak_memory_bytes_per_particle", state.size() ? bytes / state.size() : 0.0);
    }
    summary.set("particle_steps_per_s", wall_s > 0 ? state.size() * double(steps) / wall_s : 0.0);
    summary.set("neighbour_skin", neighbours->skin());
    summary.set("neighbour_builds", neighbours->builds());  // cell searches (cost; this process only)
    summary.set("dt_min_s", dt_min);
    summary.set("dt_max_s", dt_max);
    summary.set("dt_min_particle", dt_min_particle);
    summary.set("dt_min_reason", dt_min_reason);
    const double E1 = kinetic_energy() + internal_energy() + removed_energy;
    summary.set("total_energy_initial_J", E0_);
    summary.set("total_energy_final_J", E1);
    summary.set("snapshots", snapshots.count());
    summary.set("removed_particles", removed_count);
    summary.set("removed_mass_kg", removed_mass);
    summary.set("removed_energy_J", removed_energy);
    if (restarted_) summary.set("restarted_from_step", restarted_from_step_);
    JsonObject split;  // wall time per package (the integrator's own arithmetic is the remainder)
    double in_packages = 0.0;
    for (const auto& p : packages) {
      split.set(p->name(), p->seconds);
      in_packages += p->seconds;
    }
    split.set("integrator_and_output", wall_s - in_packages);
    summary.set("time_split_s", split);
    for (const auto& m : measurements) m->report(summary);
    for (const auto& m : measurements) m->write_files(out_dir);
    write_file_atomically((fs::path(out_dir) / "summary.json").string(), summary.str() + "\n");
  }

  // series.csv's columns: the time and the time step, the energies and the momentum (total_energy
  // and momentum include what removed, eroded, particles carried away), the counts, then each
  // package's own columns and, with output.body_sums, each body's momentum and kinetic energy.
  std::vector<std::string> series_columns() const {
    std::vector<std::string> c = {"t", "dt", "kinetic_energy", "internal_energy", "total_energy", "particles", "removed", "failed"};
    for (int a = 0; a < Dim; ++a) c.push_back(std::string("momentum_") + "xyz"[a]);
    for (const auto& p : packages) p->series_header(c);
    if (control.body_sums)
      for (const std::string& name : guard.body_names) {
        for (int a = 0; a < Dim; ++a) c.push_back(name + "_momentum_" + "xyz"[a]);
        c.push_back(name + "_kinetic_energy");
      }
    return c;
  }
  // One row of series.csv at the current time (dt: the step just taken), then the energy guard.
  void write_series_row(SeriesFile& series, double dt) {
    const double K = kinetic_energy(), U = internal_energy();
    std::size_t failed = 0;
    if (auto it = state.internal.find("failed"); it != state.internal.end())
      for (double f : it->second) failed += f != 0.0;
    std::ofstream& out = series.rows();
    out << fmt::format("{:.9e},{:.6e},{:.12e},{:.12e},{:.12e},{},{},{}", t, dt, K, U, K + U + removed_energy,
                       state.size(), removed_count, failed);
    const Vec<Dim> P = momentum() + removed_momentum;
    for (int a = 0; a < Dim; ++a) out << fmt::format(",{:.12e}", P[a]);
    series_values_.clear();
    for (const auto& p : packages) p->series_values(series_values_);
    for (double v : series_values_) out << fmt::format(",{:.9g}", v);
    if (control.body_sums) {
      const BodySums b = body_sums();
      for (std::size_t k = 0; k < b.momentum.size(); ++k) {
        for (int a = 0; a < Dim; ++a) out << fmt::format(",{:.12e}", b.momentum[k][a]);
        out << fmt::format(",{:.12e}", b.kinetic_energy[k]);
      }
    }
    out << "\n";
    guard_energy(K + U + removed_energy);
  }

  // The per-step guard over the particles, then the MSPH fallback share: throws a SimulationError
  // naming the check, the particle, its body, its position, the time and the step.
  void guard_state() const {
    guard_particles("after step", steps);  // no allocation unless a check fails
    const std::size_t n = state.size();
    for (const auto& p : packages) {
      std::size_t example = n;
      const long fell = p->correction_fallbacks(example);
      if (fell < 0 || n == 0 || !(double(fell) > guard.fallback_share_max * double(n))) continue;
      throw SimulationError(
          "msph_fallback", fmt::format("guard 'msph_fallback': the MSPH correction fell back at {} of {} particles "
                                       "({:.3f} > guard.msph_fallback_share_max = {:g}), e.g. {} at t = {:.6e} s after step {}",
                                       fell, n, double(fell) / n, guard.fallback_share_max,
                                       example < n ? guard.where(state, example) : "?", t, steps));
    }
  }
  // guard.energy_change_max: the total energy E (with what removed particles carried) against
  // the initial E0; the particle named is the one of largest specific energy e + v^2/2.
  void guard_energy(double E) const {
    if (!(guard.energy_change_max > 0.0) || !(E0_ > 0.0) || std::abs(E / E0_ - 1.0) <= guard.energy_change_max) return;
    std::size_t worst = 0;
    for (std::size_t i = 1; i < state.size(); ++i)
      if (state.e[i] + 0.5 * state.v[i].squaredNorm() > state.e[worst] + 0.5 * state.v[worst].squaredNorm()) worst = i;
    throw SimulationError("energy", fmt::format("guard 'energy': total energy {:.6g} J against {:.6g} J at the start ({:+.1f} %, "
                                                "beyond guard.energy_change_max = {:g}); largest specific energy at {} "
                                                "at t = {:.6e} s after step {}",
                                                E, E0_, 100.0 * (E / E0_ - 1.0), guard.energy_change_max,
                                                state.size() ? guard.where(state, worst) : "no particle", t, steps));
  }
  void guard_particles(const char* when, long step) const {
    const std::size_t i = guard.first_violation(state);
    if (i >= state.size()) return;
    const auto [check, what] = guard.describe(state, i);
    throw SimulationError(check, fmt::format("guard '{}': {}: {} at t = {:.6e} s {} {}", check, guard.where(state, i),
                                             what, t, when, step));
  }
  // Refuses (CheckpointError) a checkpoint of another program version or dimension, or one whose
  // series rows are gone. Whether it is this run's scene is decided by the front end, key by key
  // (apps/commands.cpp, later_keys_accepted). Defined in core/simulation_checkpoint.hpp, with
  // the rest of the checkpoint.
  void check_checkpoint(const CheckpointData& c, const std::string& path) const;

 private:
  std::string out_dir_;
  double E0_ = 0.0, K0_ = 0.0, time_to_rest_ = -1.0;
  double next_snapshot_ = 1e300, next_series_ = 0.0, next_checkpoint_ = 1e300, last_snapshot_t_ = 0.0;
  double last_checkpoint_t_ = -1.0;  // t of the last checkpoint written or restored (not stored)
  double wall_before_ = 0.0;  // wall time of the runs before a restart
  bool restarted_ = false;
  long restarted_from_step_ = 0;
  std::vector<double> series_values_;  // the packages' columns of one row (kept: no allocation per row)

  // A changed interval restarts its schedule at the first multiple of the new interval after t
  // (the series: one interval after t), as an uninterrupted run with that interval would have it.
  void apply_reschedule(const OutputReschedule& r) {
    auto next_multiple = [&](double interval) {
      if (!(interval > 0.0)) return 1e300;
      return (std::floor(t / interval * (1.0 + 1e-9)) + 1.0) * interval;  // t on a multiple: the next one
    };
    if (r.snapshot) next_snapshot_ = next_multiple(control.snapshot_interval);
    if (r.checkpoint) next_checkpoint_ = next_multiple(control.checkpoint_interval);
    if (r.series) next_series_ = t + control.series_interval;
  }

  template <class T>
  static const double* doubles_of(const std::vector<T>& v) {
    return v.empty() ? nullptr : reinterpret_cast<const double*>(v.data());
  }
  template <class T>
  static double* doubles_of(std::vector<T>& v) {
    return v.empty() ? nullptr : reinterpret_cast<double*>(v.data());
  }

  // The checkpoint (core/simulation_checkpoint.hpp): the names of the material history fields,
  // one per line (a checkpoint's must match the scene's); the list of fields and counters, one
  // for writing and restoring; everything the next step reads, written; and read back.
  std::string internal_names() const;
  template <class Io>
  void checkpoint_entries(Io& io);
  void write_checkpoint(SeriesFile& series, const SnapshotWriter& snapshots, double wall);
  void restore(const CheckpointData& c, SnapshotWriter& snapshots);
};

}  // namespace msph

#include "core/simulation_checkpoint.hpp"
