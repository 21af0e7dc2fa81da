#pragma once
// The msph commands. Each returns the process exit status:
//   0 success, 1 internal error, 2 bad input (scene or command line, an unusable checkpoint),
//   3 run stopped by a guard, 128 + N stopped by signal N (SIGINT, SIGTERM) after a checkpoint.
#include <string>
#include <vector>

namespace msph {

struct RunOptions {
  std::string out_dir;                 // default: out/<scene file stem>
  std::vector<std::string> overrides;  // key.path=value
  long max_steps = -1;
  int threads = 0;                     // 0: OpenMP default
  bool quiet = false;
  std::string restart_dir;             // continue the run of this output folder from its checkpoint.h5
};

int run_command(const std::string& scene_file, const RunOptions& opt);
// Evaluates the measurements of a finished (or stopped) run again on each of its snapshots, with
// this program's measurement code: the run's resolved scene (RUN/scene.toml) is built, each
// snapshot is loaded into its state in time order and every measurement is sampled on it and
// reported. Writes a JSON array with one object per snapshot (t_s, step, then the summary.json keys
// of the measurements) to out_file (default RUN/snapshot_measures.json). Measurements of a
// probe's history (Measurement::needs_every_step) are skipped; times a state measurement records
// (the spall zone's first-spall times) are those of the first snapshot that shows the event. The
// figures of the final snapshot equal the run's own summary.json (test_glass_impact).
int measure_command(const std::string& run_dir, const std::string& out_file, const std::vector<std::string>& overrides);
int check_command(const std::string& scene_file, const std::vector<std::string>& overrides);
int kernels_command(bool swegle = false);
// Writes the scene-key reference (Markdown) to out_file ("-" or empty: stdout).
int scene_reference_command(const std::string& out_file);

}  // namespace msph
