#include "apps/child_runs.hpp"

#include <fcntl.h>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace msph {

namespace {

namespace fs = std::filesystem;

std::string self_executable() { return fs::read_symlink("/proc/self/exe").string(); }

std::vector<std::string> arguments(const ChildRun& r) {
  std::vector<std::string> a = {self_executable(), "run", r.scene, r.restart ? "--restart" : "--out", r.out_dir, "--quiet",
                                "--threads", std::to_string(r.threads)};
  for (const auto& o : r.overrides) {
    a.push_back("--set");
    a.push_back(o);
  }
  return a;
}

pid_t spawn(const ChildRun& r, char** env) {
  std::error_code ec;
  fs::create_directories(r.out_dir, ec);
  std::vector<std::string> args = arguments(r);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = r.out_dir + "/log.txt";
  // a continued run appends to the log of the run it continues
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | (r.restart ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  // /proc/self/exe is this very program even when its file has been replaced (rebuilt) since it
  // started, so a long sweep keeps running the code it began with
  if (posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), env) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

}  // namespace

std::vector<std::string> child_environment(const std::vector<ChildRun>& runs, int jobs) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  bool threaded = false;
  for (const ChildRun& r : runs) threaded |= r.threads > 1;
  if (jobs > 1 && threaded && !std::getenv("OMP_WAIT_POLICY")) env.emplace_back("OMP_WAIT_POLICY=passive");
  return env;
}

std::string shell_quote(const std::string& s) {
  if (s.find_first_of(" '\"$\\[]*?;&|<>()") == std::string::npos) return s;
  std::string q(1, '\'');
  for (char c : s) {
    if (c == '\'') q.append("'\\''");
    else q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

std::string child_command_line(const ChildRun& r) {
  std::vector<std::string> a = arguments(r);
  a[0] = "msph";
  std::string s;
  for (const auto& x : a) {
    if (!s.empty()) s.push_back(' ');
    s.append(shell_quote(x));
  }
  return s;
}

void run_children(std::vector<ChildRun>& runs, int jobs, const std::function<void(std::size_t)>& on_done) {
  struct Running {
    std::size_t index;
    std::chrono::steady_clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::vector<std::string> env_strings = child_environment(runs, jobs);
  std::vector<char*> env;
  for (auto& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  std::size_t next = 0;
  while (next < runs.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < jobs && next < runs.size()) {
      const std::size_t k = next++;
      const auto start = std::chrono::steady_clock::now();
      const pid_t pid = spawn(runs[k], env.data());
      if (pid < 0) {
        runs[k].status = 127;
        on_done(k);
        continue;
      }
      running[pid] = {k, start};
    }
    if (running.empty()) continue;
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    ChildRun& r = runs[it->second.index];
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start).count();
    const std::size_t k = it->second.index;
    running.erase(it);
    on_done(k);
  }
}

}  // namespace msph
