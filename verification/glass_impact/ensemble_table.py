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

  verification/glass_impact/ensemble_table.py RUN [RUN ...]
"""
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


def fmt(v):
    return "-" if v is None else f"{v:.2f}"


def main():
    runs = [Path(a) for a in sys.argv[1:]]
    if not runs:
        sys.exit(__doc__)
    data = [(run, *final_values(run)) for run in runs]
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
