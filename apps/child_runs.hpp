#pragma once
// A pool of child `msph run` processes (the executable runs itself), at most `jobs` at a time,
// each with its output folder and its stdout/stderr in OUT/log.txt. Used by `msph verify` and
// `msph sweep`; a crashed or failed child is a result (its exit status), never the pool's failure.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace msph {

struct ChildRun {
  std::string scene, out_dir;
  std::vector<std::string> overrides;  // key.path=value
  int threads = 1;
  bool restart = false;  // continue the run in out_dir from its checkpoint (msph run --restart)
  // Results
  int status = -1;     // exit status; 128 + n when killed by signal n; 127 when it could not start
  double wall_s = 0.0;
};

// A word quoted for a POSIX shell when it needs quoting.
std::string shell_quote(const std::string& s);

// The `msph run` command line of a child, as a user would type it (for logs and batch systems).
std::string child_command_line(const ChildRun& r);

// The children's environment: this process's, with OMP_WAIT_POLICY=passive added when more than
// one child runs at a time and some child has more than one thread (and the caller has not chosen
// a policy). Children side by side then share the cores, and OpenMP threads that spin while they
// wait (the default) take the cores the other children need: two quick-scene points of 1 us with
// --jobs 2 --threads 2 took 10-11 s with passive waiting against 33-62 s spinning, with the same
// series.csv (README.md, session 21). Scheduling only: the results are the same bits.
std::vector<std::string> child_environment(const std::vector<ChildRun>& runs, int jobs);

// Runs every child, `jobs` at a time; on_done(index) is called as each one ends.
void run_children(std::vector<ChildRun>& runs, int jobs, const std::function<void(std::size_t)>& on_done);

}  // namespace msph
