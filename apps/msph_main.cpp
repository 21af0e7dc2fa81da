// msph: the command-line front end.
#include <algorithm>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <hdf5.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "apps/commands.hpp"
#include "apps/sweep_command.hpp"
#include "apps/verify_command.hpp"

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // Arrays of 256 KiB and more come from mmap and go back to the system when freed. glibc's
  // default threshold rises (up to 32 MiB) each time such a block is freed, after which the
  // particle arrays, neighbour lists and scratch of a run are carved from the heap, whose freed
  // holes it keeps: distribution 2 of the glass impact grew from 332 to 366 MB of RSS between 7.5
  // and 15 us that way (heap 237 MB). A fixed threshold also switches that rise off. Distribution 1
  // to 1 us, 1 thread: RSS at the end 117.7 MB against 129.2 MB, peak 124.6 against 125.9 MiB,
  // the same speed (2.57e5 against 2.55e5 particle-steps/s) and the same results (allocation does
  // not enter the arithmetic). bench/README.md, memory.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
#endif
  // No HDF5 clean-up at exit: every file the program writes is closed explicitly, and HDF5 1.10's
  // clean-up crashes (SIGSEGV) on a file whose close failed on a full disk, which would turn the
  // reported write error (exit status 2) into a signal (tests/bad_input: disk_full_inside_hdf5).
  H5dont_atexit();
  CLI::App app{"msph: solid mechanics with classic SPH and modified SPH (MSPH)"};
  app.set_version_flag("--version", std::string("msph ") + MSPH_VERSION);
  app.require_subcommand(1);

  msph::RunOptions ro;
  std::string run_scene;
  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("scene", run_scene, "scene file (TOML)")->required();
  run->add_option("--out", ro.out_dir, "output folder (default out/<scene name>)");
  run->add_option("--set", ro.overrides, "override a scene key: key.path=value (repeatable)");
  run->add_option("--max-steps", ro.max_steps, "stop after N steps")
      ->check(CLI::Validator(
          [](std::string& v) {
            return !v.empty() && v.find_first_not_of("0123456789") == std::string::npos
                       ? std::string()
                       : "expected a whole number of steps >= 0, got '" + v + "'";
          },
          "N >= 0"));
  run->add_option("--threads", ro.threads, "OpenMP threads (default: all)")->check(CLI::Range(1, 1024));
  run->add_flag("--quiet", ro.quiet, "no progress line or closing line");
  run->add_option("--restart", ro.restart_dir,
                  "continue the run in output folder DIR from its checkpoint.h5 (same scene and --set options)");

  std::string check_scene;
  std::vector<std::string> check_sets;
  auto* check = app.add_subcommand("check", "validate a scene and print what it would run");
  check->add_option("scene", check_scene, "scene file (TOML)")->required();
  check->add_option("--set", check_sets, "override a scene key: key.path=value (repeatable)");

  std::string measure_run, measure_out;
  auto* measure = app.add_subcommand("measure", "evaluate a run's measurements again at each of its snapshots");
  measure->add_option("run", measure_run, "output folder of an msph run")->required();
  measure->add_option("--out", measure_out, "write here instead of RUN/snapshot_measures.json");
  std::vector<std::string> measure_sets;
  measure->add_option("--set", measure_sets,
                      "override a key of RUN/scene.toml, e.g. measurements.0.surface_rows=2 (repeatable; "
                      "the state is read from the snapshots, so only the measurements' keys change what is measured)");

  auto* kernels = app.add_subcommand("kernels", "print the kernel table");
  bool swegle = false;
  kernels->add_flag("--swegle", swegle, "print Swegle's tensile-instability criterion per kernel and h/dx instead");

  msph::VerifyOptions vo;
  auto* verify = app.add_subcommand("verify", "run verification cases and compare with their references");
  verify->add_option("cases", vo.cases, "case names (see --list)");
  verify->add_flag("--all", vo.all, "every case");
  verify->add_flag("--list", vo.list, "list the cases, their references and runs");
  verify->add_option("--level", vo.level, "quick (minutes) or full (the documented resolutions)")
      ->check(CLI::IsMember({"quick", "full"}));
  verify->add_option("--jobs", vo.jobs, "runs at a time (default 1)")->check(CLI::PositiveNumber);
  verify->add_option("--threads", vo.threads, "OpenMP threads per run (default 1)")->check(CLI::PositiveNumber);
  verify->add_option("--out", vo.out_dir, "output folder (default out/verify)");

  msph::SweepOptions so;
  auto* sweep = app.add_subcommand("sweep", "run the cross product of scene variations (resumable)");
  sweep->add_option("scene", so.scene, "scene file (TOML)")->required();
  sweep->add_option("--vary", so.vary, "key.path=v1,v2,... (repeatable; the cross product is run); k1:k2=a1:a2,b1:b2 varies keys together");
  sweep->add_option("--set", so.overrides, "override a scene key for every point (repeatable)");
  sweep->add_option("--report", so.report, "summary keys to show in sweep.md (repeatable)");
  sweep->add_option("--out", so.out_dir, "output folder (default out/sweep_<scene name>)");
  sweep->add_option("--jobs", so.jobs, "runs at a time (default 1)")->check(CLI::PositiveNumber);
  sweep->add_option("--threads", so.threads, "OpenMP threads per run (default 1)")->check(CLI::PositiveNumber);
  sweep->add_flag("--print-commands", so.print_commands, "print the msph run line of each unfinished point and exit");
  sweep->add_flag("--collect", so.collect, "only write the tables from the points that exist");

  std::string reference_out;
  auto* reference = app.add_subcommand("scene-reference", "print the reference of every scene key (Markdown)");
  reference->add_option("--out", reference_out, "write to this file instead of stdout");

  {
    const std::vector<std::string> commands = {"run", "check", "measure", "kernels", "verify", "sweep", "scene-reference"};
    if (argc > 1 && argv[1][0] != '-' && std::find(commands.begin(), commands.end(), std::string(argv[1])) == commands.end()) {
      std::cerr << "msph: command line: unknown command '" << argv[1]
                << "'; allowed: run, check, measure, kernels, verify, sweep, scene-reference (see msph --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // one line (CLI11's own exit() adds a second, "Run with --help ..."); the message names the option
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    std::cerr << "msph: command line: " << what << " (see msph --help)\n";
    return 2;
  }
  if (*run) return msph::run_command(run_scene, ro);
  if (*check) return msph::check_command(check_scene, check_sets);
  if (*measure) return msph::measure_command(measure_run, measure_out, measure_sets);
  if (*kernels) return msph::kernels_command(swegle);
  if (*verify) return msph::verify_command(vo);
  if (*reference) return msph::scene_reference_command(reference_out);
  if (*sweep) return msph::sweep_command(so);
  return 2;
}
