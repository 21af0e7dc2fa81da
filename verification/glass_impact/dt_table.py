#!/usr/bin/env python3
"""D(t): the glass impact's spall-zone diameters at chosen times, as a markdown table.

Reads RUN/snapshot_measures.json, written by `build/apps/msph measure RUN` (the run's spall-zone
measure evaluated at each snapshot; a run still going or stopped has one too), and prints, for
each time asked for, the snapshot nearest to it:
  D_fs / D_bs, tension spall    front/back_spall_diameter_mm
  D_fs / D_bs, spalled or D = 1 front/back_failed_diameter_mm
  D_c                           hole_diameter_mm ("-" while not perforated)
With several runs, one block of rows per run (labelled NAME=RUN or by the folder's name), so
that two distributions can be read column by column.

  verification/glass_impact/dt_table.py RUN [NAME=RUN ...] [--times 0.5 1 2 ...]
"""
import argparse
import json
import sys
from pathlib import Path


def fmt(x):
    return "-" if x is None else f"{x:.2f}"


def nearest(entries, t_us):
    return min(entries, key=lambda e: abs(e["t_s"] * 1e6 - t_us))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="[NAME=]RUN")
    ap.add_argument("--times", nargs="+", type=float,
                    default=[0.5, 1, 1.5, 2, 3, 4, 5, 6, 7, 7.5, 10, 13, 20, 30])
    a = ap.parse_args()
    blocks = []
    for spec in a.runs:
        name, _, d = spec.rpartition("=")
        path = Path(d) / "snapshot_measures.json"
        if not path.is_file():
            print(f"dt_table.py: {path} not found (run `build/apps/msph measure {d}` first)", file=sys.stderr)
            sys.exit(2)
        entries = json.loads(path.read_text())
        if not entries:
            print(f"dt_table.py: {path} holds no snapshot", file=sys.stderr)
            sys.exit(2)
        last_us = entries[-1]["t_s"] * 1e6
        times = [t for t in a.times if t <= last_us + 1e-9]
        blocks.append((name or Path(d).name, entries, times))
    times = sorted({t for _, _, ts in blocks for t in ts})
    print("| run | quantity | " + " | ".join(f"{t:g} us" for t in times) + " |")
    print("|---|---|" + "---|" * len(times))
    for name, entries, ts in blocks:
        picked = [nearest(entries, t) if t in ts else None for t in times]

        def row(label, cell):
            print(f"| {name} | {label} | " + " | ".join("" if e is None else cell(e) for e in picked) + " |")

        row("D_fs / D_bs mm, tension spall",
            lambda e: f"{fmt(e['front_spall_diameter_mm'])} / {fmt(e['back_spall_diameter_mm'])}")
        row("D_fs / D_bs mm, spalled or D = 1",
            lambda e: f"{fmt(e['front_failed_diameter_mm'])} / {fmt(e['back_failed_diameter_mm'])}")
        row("D_c mm", lambda e: fmt(e["hole_diameter_mm"]) if e.get("perforated") else "-")


if __name__ == "__main__":
    main()
