#!/usr/bin/env python3
"""The contact pressure of a sphere's first contact, read off the sphere's momentum history.

While the contact edge of a sphere (radius R, speed v) on a flat plate runs faster than the waves
(t < R v / (2 c^2), about 10 ns for the glass impact), every point of the contact disc is in the
planar state of the reference paper's Eq. (8), at the pressure p0. The disc is bounded by the
undisturbed surfaces of the two bodies, so its radius is the geometric one, a^2 = 2 R v tau - v^2 tau^2
(tau = t - t0, t0 the moment of first contact), and the force on the sphere is
  F(t) = p0 pi (2 R v tau - v^2 tau^2).
This script takes F = -dp/dt (central differences over the recorded rows) from the sphere's
momentum along its velocity, as series.csv records it with `output.body_sums = true`, and fits
p and t0 of that form by least squares over each time window (p in closed form for each t0, t0
by a grid search refined by golden sections). It prints one markdown row per window: the fitted
pressure, its difference from Eq. (8) (RUN/summary.json, incident_pressure_theory_GPa, or
--p0), t0, and the pressure of a straight-line fit F = alpha + beta t, beta / (2 pi R v).

  verification/glass_impact/contact_force.py RUN [--body sphere] [--windows 1:10,2:8] [--p0 GPa]

Windows are in ns. Exit status 2 with one line naming the file and what is missing when the run has
no body columns (run it with --set output.body_sums=true) or the body is not a sphere.
"""
import argparse
import csv
import json
import math
import sys
import tomllib
from pathlib import Path

import numpy as np


def fail(msg):
    print(f"contact_force.py: {msg}", file=sys.stderr)
    sys.exit(2)


def read_sphere(run, name):
    """Radius, speed and the unit vector of the velocity of the body `name` in RUN/scene.toml."""
    path = run / "scene.toml"
    try:
        scene = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"{path}: cannot read ({e})")
    for b in scene.get("bodies", []):
        if b.get("name") == name:
            if b.get("shape") != "sphere":
                fail(f"{path}: body '{name}' has shape '{b.get('shape')}', this fit needs a sphere")
            vel = np.array(b.get("velocity", []), dtype=float)
            speed = float(np.linalg.norm(vel)) if vel.size else 0.0
            if not speed > 0.0:
                fail(f"{path}: body '{name}' has no initial velocity")
            return float(b["radius"]), speed, vel / speed
    fail(f"{path}: no body named '{name}'")


def read_momentum(run, name, direction):
    """t and the body's momentum along `direction` from RUN/series.csv (or series.csv.tmp)."""
    path = run / "series.csv"
    if not path.is_file():
        path = run / "series.csv.tmp"
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: cannot read ({e})")
    cols = [f"{name}_momentum_{'xyz'[a]}" for a in range(len(direction))]
    if not rows or any(c not in rows[0] for c in cols):
        fail(f"{path}: no column {cols[-1]} (run the scene with --set output.body_sums=true)")
    t = np.array([float(r["t"]) for r in rows])
    p = np.array([[float(r[c]) for c in cols] for r in rows]) @ direction
    return t, p


def model_shape(t, t0, R, v):
    """pi (2 R v tau - v^2 tau^2) for tau = t - t0 > 0, else 0: the force per unit pressure."""
    tau = np.maximum(t - t0, 0.0)
    return math.pi * (2.0 * R * v * tau - v * v * tau * tau)


def fit(t, F, R, v):
    """Least-squares p and t0 of F = p model_shape(t, t0): returns (p, t0)."""

    def best_p(t0):
        g = model_shape(t, t0, R, v)
        gg = float(g @ g)
        p = float(g @ F) / gg if gg > 0.0 else 0.0
        r = F - p * g
        return float(r @ r), p

    # the first contact lies before the window; search t0 over [t_first - span, t_first)
    span = t[-1] - t[0]
    grid = np.linspace(t[0] - 3.0 * span, t[0], 601, endpoint=False)
    k = int(np.argmin([best_p(x)[0] for x in grid]))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    golden = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(100):
        a = hi - golden * (hi - lo)
        b = lo + golden * (hi - lo)
        if best_p(a)[0] < best_p(b)[0]:
            hi = b
        else:
            lo = a
    t0 = 0.5 * (lo + hi)
    return best_p(t0)[1], t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path)
    ap.add_argument("--body", default="sphere")
    ap.add_argument("--windows", default="1:10,2:8,2:10,3:9,1:6,2:12,0:10",
                    help="time windows in ns, a:b separated by commas")
    ap.add_argument("--p0", type=float, help="Eq. (8) in GPa (default: RUN/summary.json)")
    args = ap.parse_args()
    R, v, e = read_sphere(args.run, args.body)
    t, p = read_momentum(args.run, args.body, e)
    p0 = args.p0
    if p0 is None:
        try:
            p0 = json.loads((args.run / "summary.json").read_text())["incident_pressure_theory_GPa"]
        except (OSError, KeyError, json.JSONDecodeError):
            fail(f"{args.run / 'summary.json'}: no incident_pressure_theory_GPa (pass --p0)")
    F = -np.gradient(p, t)  # the force on the sphere against its motion
    print(f"| window (ns) | samples | p, fit (GPa) | against Eq. (8), {p0:.2f} GPa | t0 (ns) | p, straight line (GPa) |")
    print("|---|---|---|---|---|---|")
    for w in args.windows.split(","):
        a, b = (float(x) * 1e-9 for x in w.split(":"))
        m = (t >= a) & (t <= b)
        if m.sum() < 3:
            fail(f"window {w} ns holds {int(m.sum())} rows of series.csv (at least 3 needed)")
        P, t0 = fit(t[m], F[m], R, v)
        beta = np.polyfit(t[m], F[m], 1)[0]
        line = beta / (2.0 * math.pi * R * v)
        print(f"| {w} | {int(m.sum())} | {P * 1e-9:.2f} | {P * 1e-9 / p0 - 1.0:+.1%} | {t0 * 1e9:.2f} | {line * 1e-9:.2f} |")


if __name__ == "__main__":
    main()
