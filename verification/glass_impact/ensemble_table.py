#!/usr/bin/env python3
"""The spread of the glass impact's spall-zone diameters over an ensemble of runs.

The runs differ only in what the ensemble varies (in session 20: the seed of a 1 % lattice
jitter of the plate, `bodies.1.jitter_seed`). For each RUN folder it reads the final values of
  D_fs / D_bs, tension spall    front/back_spall_diameter_mm
  D_fs / D_bs, spalled or D = 1 front/back_failed_diameter_mm
  D_c                           hole_diameter_mm (left out of the statistics while not perforated)
from RUN/summary.json (one-row surface layers, the recorded definition) and, where
RUN/snapshot_measures_rows2.json exists (`msph measure RUN --set measurements.0.surface_rows=2
--out RUN/snapshot_measures_rows2.json`), the same from its last snapshot with two-row layers.
It prints one markdown row per run and, per quantity, the mean, the sample standard deviation,
the extremes and the range as a percentage of the mean.

With --at T (microseconds) every value is read from the run's snapshot at time T instead of its
end: the one-row values from RUN/snapshot_measures.json (`msph measure RUN`), the two-row ones from
RUN/snapshot_measures_rows2.json, each the snapshot within 0.01 us of T (a run that went on past T,
or stopped there, then compares with runs that ended at T; session 25 set distribution 2's
30 us lattice run beside jittered runs that end at 7.5 us).

  verification/glass_impact/ensemble_table.py [--at T] RUN [RUN ...]
"""
import argparse
import json
import statistics
import sys
from pathlib import Path

QUANTITIES = [
    ("front_spall_diameter_mm", "D_fs tension"),
    ("front_failed_diameter_mm", "D_fs D=1"),
    ("back_spall_diameter_mm", "D_bs tension"),
    ("back_failed_diameter_mm", "D_bs D=1"),
    ("hole_diameter_mm", "D_c"),
]


def final_values(run):
    """(one-row values, two-row values or None) of a run folder."""
    summary = json.loads((run / "summary.json").read_text())
    if summary.get("status") != "completed":
        sys.exit(f"ensemble_table.py: {run}/summary.json: status {summary.get('status')!r}, not 'completed'")
    rows2 = None
    path = run / "snapshot_measures_rows2.json"
    if path.exists():
        rows2 = json.loads(path.read_text())[-1]  # a list of snapshots, as dt_table.py reads it
    return summary, rows2


def snapshot_at(run, name, t_us):
    """The measures of RUN/name's snapshot nearest t_us, within 0.01 us of it; exit status 2 when
    there is none. Nearest, not first: a run continued from a checkpoint at its old end time also
    writes the snapshot that falls due at that time one step later (session 26: 7.5 and 7.5004 us)."""
    path = run / name
    if not path.exists():
        print(f"ensemble_table.py: {path}: missing (--at needs it: msph measure {run})", file=sys.stderr)
        sys.exit(2)
    near = [snap for snap in json.loads(path.read_text()) if abs(snap["t_s"] * 1e6 - t_us) < 0.01]
    if near:
        return min(near, key=lambda snap: abs(snap["t_s"] * 1e6 - t_us))
    print(f"ensemble_table.py: {path}: no snapshot within 0.01 us of --at {t_us} us", file=sys.stderr)
    sys.exit(2)


def values_at(run, t_us):
    """(one-row values, two-row values or None) of a run folder at t_us; t_s as end_time_s."""
    one = dict(snapshot_at(run, "snapshot_measures.json", t_us))
    one["end_time_s"] = one["t_s"]
    rows2 = snapshot_at(run, "snapshot_measures_rows2.json", t_us) if (run / "snapshot_measures_rows2.json").exists() else None
    return one, rows2


def fmt(v):
    return "-" if v is None else f"{v:.2f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--at", type=float, default=None, metavar="T", help="read every run at T microseconds")
    parser.add_argument("runs", nargs="+", type=Path, metavar="RUN")
    args = parser.parse_args()
    runs = args.runs
    if args.at is None:
        data = [(run, *final_values(run)) for run in runs]
    else:
        data = [(run, *values_at(run, args.at)) for run in runs]
    with_rows2 = all(r2 is not None for _, _, r2 in data)
    head = [label for _, label in QUANTITIES]
    if with_rows2:
        head += [label + " (2 rows)" for _, label in QUANTITIES[:4]]
    print("| run | t (us) | " + " | ".join(head) + " |")
    print("|---" * (len(head) + 2) + "|")
    columns = {h: [] for h in head}
    for run, s, r2 in data:
        values = [s.get(k) for k, _ in QUANTITIES]
        if with_rows2:
            values += [r2.get(k) for k, _ in QUANTITIES[:4]]
        for h, v in zip(head, values):
            if v is not None:
                columns[h].append(v)
        print(f"| {run} | {s['end_time_s'] * 1e6:.2f} | " + " | ".join(fmt(v) for v in values) + " |")
    print()
    print("| quantity | runs | mean (mm) | sd (mm) | sd / mean | min | max | range / mean |")
    print("|---|---|---|---|---|---|---|---|")
    for h in head:
        v = columns[h]
        if len(v) < 2:
            print(f"| {h} | {len(v)} | " + " | ".join(["-"] * 6) + " |")
            continue
        m = statistics.mean(v)
        sd = statistics.stdev(v)
        print(f"| {h} | {len(v)} | {m:.2f} | {sd:.2f} | {100 * sd / m:.1f} % | {min(v):.2f} | {max(v):.2f} | "
              f"{100 * (max(v) - min(v)) / m:.0f} % |")


if __name__ == "__main__":
    main()
