"""The statistics of verification/glass_impact/ensemble_table.py on constructed run folders: three
runs whose D_fs (D = 1) is 6, 7 and 8 mm have mean 7.00, sample standard deviation 1.00 (sd /
mean 14.3 %) and range / mean 29 %; a D_c that is null in one run (not perforated) is left out of
its statistics (2 runs: 2.0 and 3.0 mm, mean 2.50, sd 0.71); the two-row columns come from each
run's last snapshot; a run whose summary is not 'completed' stops the script with exit status 1.
With --at 7.5 the values come from each run's snapshot at 7.5 us (snapshot_measures.json; its
30 us snapshot, 1.5 mm larger, is not read, nor one at 7.496 us listed before it: the nearest
snapshot within 0.01 us is taken): D_fs (D = 1) mean 7.50, sd 1.00, also for a run
whose summary says 'stopped'; --at 5 (no snapshot there) stops it with exit status 2.
Usage: python3 check_ensemble_table.py SOURCE_DIR. Exit 0 pass, 1 fail."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from checks import check, finish, table_rows  # noqa: E402

src = Path(sys.argv[1])
script = src / "verification/glass_impact/ensemble_table.py"


def stats_row(out, name):
    for cells in table_rows(out):
        if cells[0] == name:
            return cells[1:]
    return None


with tempfile.TemporaryDirectory() as d:
    runs = []
    for k, (dfs, dc) in enumerate([(6.0, 2.0), (7.0, None), (8.0, 3.0)]):
        run = Path(d) / f"run{k}"
        run.mkdir()
        summary = {"status": "completed", "end_time_s": 7.5e-6, "front_spall_diameter_mm": 1.0,
                   "front_failed_diameter_mm": dfs, "back_spall_diameter_mm": 2.0,
                   "back_failed_diameter_mm": 5.0, "hole_diameter_mm": dc}
        (run / "summary.json").write_text(json.dumps(summary))
        last = dict(summary, t_s=7.5e-6, front_failed_diameter_mm=dfs + 1.0)
        first = dict(last, t_s=0.0, front_failed_diameter_mm=0.0)
        (run / "snapshot_measures_rows2.json").write_text(json.dumps([first, last]))
        at75 = dict(summary, t_s=7.5e-6, front_failed_diameter_mm=dfs + 0.5)
        (run / "snapshot_measures.json").write_text(
            json.dumps([dict(at75, t_s=0.0), dict(at75, t_s=7.496e-6, front_failed_diameter_mm=dfs + 4.0), at75,
                        dict(at75, t_s=3.0e-5, front_failed_diameter_mm=dfs + 2.0)]))
        (run / "snapshot_measures_rows2.json").write_text(json.dumps([first, last, dict(last, t_s=3.0e-5)]))
        runs.append(str(run))
    out = subprocess.run([sys.executable, str(script)] + runs, capture_output=True, text=True, check=True).stdout
    print(out)
    check(stats_row(out, "D_fs D=1") == ["3", "7.00", "1.00", "14.3 %", "6.00", "8.00", "29 %"],
          "D_fs D=1: 3 runs, mean 7.00, sd 1.00, 14.3 %, 6.00 - 8.00, 29 %")
    check(stats_row(out, "D_c") == ["2", "2.50", "0.71", "28.3 %", "2.00", "3.00", "40 %"],
          "D_c: the null run left out")
    check(stats_row(out, "D_fs D=1 (2 rows)")[:3] == ["3", "8.00", "1.00"],
          "two-row D_fs D=1 from the last snapshot: mean 8.00")
    check(stats_row(out, "D_bs D=1")[:4] == ["3", "5.00", "0.00", "0.0 %"], "a constant column has sd 0")
    (Path(runs[1]) / "summary.json").write_text(json.dumps({"status": "stopped"}))
    bad = subprocess.run([sys.executable, str(script)] + runs, capture_output=True, text=True)
    check(bad.returncode == 1 and "not 'completed'" in bad.stderr, "an unfinished run is refused")
    at = subprocess.run([sys.executable, str(script), "--at", "7.5"] + runs, capture_output=True, text=True)
    print(at.stdout, at.stderr)
    check(at.returncode == 0, "--at 7.5 reads a stopped run's snapshot")
    check(stats_row(at.stdout, "D_fs D=1")[:3] == ["3", "7.50", "1.00"], "--at 7.5: D_fs D=1 from the 7.5 us snapshot")
    check(stats_row(at.stdout, "D_fs D=1 (2 rows)")[:3] == ["3", "8.00", "1.00"], "--at 7.5: two-row values at 7.5 us")
    none = subprocess.run([sys.executable, str(script), "--at", "5"] + runs, capture_output=True, text=True)
    check(none.returncode == 2 and "no snapshot within" in none.stderr and none.stderr.count("\n") == 1,
          "--at a time with no snapshot: one line, exit status 2")
finish()
