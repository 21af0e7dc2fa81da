#!/usr/bin/python3
"""Least-squares fit D_fs = a E_k^b over the completed points of a speed sweep (section 3.4 of
the reference paper, Eq. 9: a = 6.4012, b = 0.0895, D in mm, E in J).

Usage: fit_energy.py SWEEP_DIR   (reads SWEEP_DIR/sweep.csv written by msph sweep; writes
SWEEP_DIR/energy_fit.md and SWEEP_DIR/energy_fit.png)

The fit is linear least squares of ln D against ln E (each point weighted equally in relative
error), the usual way to fit a power law; E_k is the run's initial total energy (the sphere's
kinetic energy; the plate starts at rest and unstressed).
"""
import csv
import math
import sys
from pathlib import Path

PAPER_A, PAPER_B = 6.4012, 0.0895


def speed(cell):
    return abs(float(cell.strip("[]").split(",")[-1]))


def power_fit(points):
    """(a, b, n) of ln D = ln a + b ln E by least squares over the points (E, D) with D > 0;
    None for fewer than two."""
    xy = [(math.log(E), math.log(float(D))) for E, D in points if D and float(D) > 0]
    if len(xy) < 2:
        return None
    n = len(xy)
    mx = sum(x for x, _ in xy) / n
    my = sum(y for _, y in xy) / n
    b = sum((x - mx) * (y - my) for x, y in xy) / sum((x - mx) ** 2 for x, _ in xy)
    return math.exp(my - b * mx), b, n


def main():
    out = Path(sys.argv[1])
    rows = [r for r in csv.DictReader(open(out / "sweep.csv")) if r["status"] == "completed"]
    pts = []
    for r in rows:
        v = speed(r["bodies.0.velocity"])
        E = float(r["total_energy_initial_J"])
        pts.append((v, E, r.get("front_spall_diameter_mm", ""), r.get("back_spall_diameter_mm", ""),
                    r.get("hole_diameter_mm", ""), r.get("perforated", ""),
                    r.get("front_failed_diameter_mm", ""), r.get("back_failed_diameter_mm", "")))
    pts.sort()
    ends = sorted({float(r["end_time_s"]) for r in rows if r.get("end_time_s")})
    at = f"{ends[0] * 1e6:g} us" if len(ends) == 1 else "mixed end times"
    lines = [f"# D_fs, D_bs, D_c against impact speed, at {at}", "",
             f"From `{out}/sweep.csv` ({len(pts)} completed points; the paper's values are at 30 us).", "",
             "D_fs, D_bs: spalled by the 150 MPa hydrostatic tension; \"with D = 1\": spalled or fully damaged "
             "(verification/glass_impact/README.md, \"Which spalled?\").", "",
             "| speed km/s | E_k J | D_fs mm | D_bs mm | D_c mm | perforated | D_fs / D_bs with D = 1 mm | paper Eq. (9) D_fs mm |",
             "|---|---|---|---|---|---|---|---|"]
    for v, E, dfs, dbs, dc, perf, ffs, fbs in pts:
        lines.append(f"| {v / 1e3:.2f} | {E:.3f} | {dfs or '-'} | {dbs or '-'} | {dc or '-'} | "
                     f"{'yes' if perf == '1' else 'no'} | {ffs or '-'} / {fbs or '-'} | {PAPER_A * E ** PAPER_B:.2f} |")
    a = b = None
    for key, name in ((2, "D_fs"), (6, "D_fs with D = 1")):
        ab = power_fit([(p[1], p[key]) for p in pts])
        if ab:
            lines += ["", f"Fit of {name} over {ab[2]} points: {ab[0]:.4f} E^{ab[1]:.4f} (paper: {PAPER_A} E^{PAPER_B})."]
            if key == 2:
                a, b = ab[0], ab[1]
        else:
            lines += ["", f"Fewer than two completed points with {name} > 0: no fit."]
    (out / "energy_fit.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot")
        return
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for key, lab, col, style in ((2, "D_fs", "C0", "o-"), (3, "D_bs", "C1", "o-"), (4, "D_c", "C2", "o-"),
                                 (6, "D_fs with D = 1", "C0", "s--"), (7, "D_bs with D = 1", "C1", "s--")):
        xs = [p[0] / 1e3 for p in pts if p[key]]
        ys = [float(p[key]) for p in pts if p[key]]
        if xs:
            ax[0].plot(xs, ys, style, color=col, label=lab)
    ax[0].set_xlabel("impact speed (km/s)")
    ax[0].set_ylabel("diameter (mm)")
    ax[0].set_title(f"spall and hole diameters at {at}")
    ax[0].legend()
    Es = [p[1] for p in pts if p[2]]
    ax[1].loglog(Es, [float(p[2]) for p in pts if p[2]], "o", label="msph D_fs")
    if Es:
        grid = [min(Es) * (max(Es) / min(Es)) ** (k / 50) for k in range(51)]
        ax[1].loglog(grid, [PAPER_A * E ** PAPER_B for E in grid], "--", label="paper Eq. (9)")
        if a is not None:
            ax[1].loglog(grid, [a * E ** b for E in grid], "-", label=f"fit {a:.2f} E^{b:.3f}")
    ax[1].set_xlabel("kinetic energy E_k (J)")
    ax[1].set_ylabel("D_fs (mm)")
    ax[1].set_title(f"front spall diameter against energy, at {at}")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(out / "energy_fit.png", dpi=120)


if __name__ == "__main__":
    main()
