#!/usr/bin/env python3
"""D(t): the glass impact's spall-zone diameters at chosen times, as a markdown table.

Reads RUN/snapshot_measures.json, written by `build/apps/msph measure RUN` (the run's spall-zone
measure evaluated at each snapshot; a run still going or stopped has one too), or RUN itself when
it is a .json file (`msph measure RUN --out FILE`, e.g. with `--set measurements.0.surface_rows=2`),
and prints, for
each time asked for, the snapshot nearest to it:
  D_fs / D_bs, tension spall    front/back_spall_diameter_mm
  D_fs / D_bs, spalled or D = 1 front/back_failed_diameter_mm
  D_c                           hole_diameter_mm ("-" while not perforated)
With several runs, one block of rows per run (labelled NAME=RUN or by the folder's name), so
that two distributions can be read column by column.

--front-speed prints instead, for each run and each surface, the central region's outer radius
r0 in both readings (front/back_spalled_radius_mm: tension spall; front/back_failed_radius_mm:
spalled or D = 1) at every snapshot, and the mean speed of that front along the surface: the
least-squares slope of r0 against time over the snapshots where 0 < r0 <= 90 % of its last
value. That is the definition of the program's spall_front_speed_m_s (spall_zone_measurement.hpp),
which it applies to the tension-spall front on the back surface at every step. From snapshots it
is also available for the "spalled or D = 1" reading, which the program does not time-stamp; its
resolution is the snapshot interval.

  verification/glass_impact/dt_table.py RUN [NAME=RUN ...] [--times 0.5 1 2 ...] [--front-speed]
"""
import argparse
import json
import sys
from pathlib import Path


def fmt(x):
    return "-" if x is None else f"{x:.2f}"


def nearest(entries, t_us):
    return min(entries, key=lambda e: abs(e["t_s"] * 1e6 - t_us))


def front_speed(ts, rs):
    """Least-squares slope (m/s) of r (mm) against t (us) where 0 < r <= 0.9 r[-1]; None with
    fewer than two such points."""
    pts = [(t, r) for t, r in zip(ts, rs) if r > 0.0 and r <= 0.9 * rs[-1]]
    if len(pts) < 2:
        return None
    n = len(pts)
    mt = sum(t for t, _ in pts) / n
    mr = sum(r for _, r in pts) / n
    stt = sum((t - mt) ** 2 for t, _ in pts)
    if stt == 0.0:
        return None
    return sum((t - mt) * (r - mr) for t, r in pts) / stt * 1e3  # mm/us = km/s -> m/s


def print_front_speeds(blocks):
    cols = [(surface, reading, key) for surface in ("front", "back")
            for reading, key in (("tension spall", "spalled"), ("spalled or D = 1", "failed"))]
    for name, entries, _ in blocks:
        ts = [e["t_s"] * 1e6 for e in entries]
        radii = [[e[f"{surface}_{key}_radius_mm"] or 0.0 for e in entries] for surface, _, key in cols]
        print(f"\n{name}: the central region's outer r0 in mm\n")
        print("| t us | " + " | ".join(f"{surface}, {reading}" for surface, reading, _ in cols) + " |")
        print("|---|" + "---|" * len(cols))
        for k, t in enumerate(ts):
            print(f"| {t:.3g} | " + " | ".join(f"{r[k]:.2f}" for r in radii) + " |")
        speeds = [front_speed(ts, r) for r in radii]
        print("| front speed m/s | " + " | ".join("-" if v is None else f"{v:.0f}" for v in speeds) + " |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="[NAME=]RUN")
    ap.add_argument("--times", nargs="+", type=float,
                    default=[0.5, 1, 1.5, 2, 3, 4, 5, 6, 7, 7.5, 10, 13, 20, 30])
    ap.add_argument("--front-speed", action="store_true",
                    help="the central regions' radii at every snapshot and their front speeds")
    a = ap.parse_args()
    blocks = []
    for spec in a.runs:
        name, _, d = spec.rpartition("=")
        path = Path(d) if d.endswith(".json") else Path(d) / "snapshot_measures.json"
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
    if a.front_speed:
        print_front_speeds(blocks)
        return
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
