#pragma once
// `msph sweep SCENE --vary key=v1,v2 [--vary ...]`: the cross product of scene variations (an axis
// may link keys that vary together: --vary k1:k2=a1:a2,b1:b2), each
// point a child `msph run` into its own folder, `jobs` at a time; a point whose folder already
// holds a completed run of the same overrides is not rerun (resumable), and an unfinished point
// whose folder holds a checkpoint that a restart may continue (apps/restart_rules.hpp: a stopped
// sweep, or a later simulation.end_time) continues from it. Writes sweep.csv (every
// point's varied values, status, cost and numeric measurements) and sweep.md (a readable table).
// For a batch system: --print-commands prints the `msph run` line of each unfinished point (one
// per line, to hand to an array job); --collect builds the tables from what exists.
#include <string>
#include <vector>

namespace msph {

struct SweepOptions {
  std::string scene;
  std::vector<std::string> vary;       // key=v1,v2,... (commas inside [] or {} do not split);
                                       // linked keys: k1:k2=a1:a2,b1:b2 (varied together)
  std::vector<std::string> overrides;  // key=value for every point
  std::vector<std::string> report;     // summary keys shown in sweep.md (sweep.csv has all)
  std::string out_dir;                 // default out/sweep_<scene stem>
  int jobs = 1, threads = 1;
  bool print_commands = false, collect = false;
};

// Exit status: 0 every point completed, 1 some point failed or is missing, 2 bad input.
int sweep_command(const SweepOptions& opt);

// Splits "v1,v2,[a,b]" at the separators outside brackets and quotes (exposed for the tests).
std::vector<std::string> split_values(const std::string& list, char separator = ',');

}  // namespace msph
