#!/usr/bin/python3
"""Regenerates this project's versions of the reference paper's tables and figures from msph run
folders (the paper: hypervelocity impact of a 0.5 mm steel sphere on a 2 mm fused-silica plate,
../../../shared/seeds/hypervelocity_impact_steel_microsphere_glass.txt).

Usage (from the repository root, /usr/bin/python3 for h5py and matplotlib):
  papers/hypervelocity_glass_impact/regenerate.py [--runs NAME=RUN_DIR ...] [--sweep SWEEP_DIR]
      [--fig8 RUN_DIR] [--out DIR]
Defaults: --runs quick=out/glass_quick d1=out/glass_d1 d2=out/glass_d2 d3=out/glass_d3 (those that
exist), --sweep out/glass_speed_sweep, --fig8 the finest run given, --out
papers/hypervelocity_glass_impact/generated. Writes tables.md (Tables 3 and 4, section 3.2 and 3.3
figures, paper beside ours), fig4_7_speed_energy.png (Figs. 4-7 from the speed sweep) and
fig8_damage.png (snapshots at 0.5, 1.5, 3 and 5 us). A run shorter than the paper's 30 us is
reported with its end time: its spall measures are not the paper's 30 us values. A run that has
not finished (no summary.json) is read from `msph measure RUN_DIR`'s snapshot_measures.json.
"""
import argparse
import json
import math
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(ROOT / "verification" / "common"))
import msph_results  # noqa: E402

# The paper's numbers (Tables 3 and 4, sections 3.2-3.4).
TABLE3 = {"d1": (100958, 0.65, 6.88, 8.3, 2.8), "d2": (207035, 0.36, 6.74, 7.9, 2.6),
          "d3": (259090, 0.28, 6.72, 8.2, 2.6)}  # particles, dt_min ns, D_fs, D_bs, D_c (mm)
TABLE3["graded"] = TABLE3["d2"]  # graded.toml keeps distribution 2's spacings where it fractures: its target
TABLE4 = {"d1": (2, 1.1, 2.04, 4, 0.4, 2.75), "d2": (2, 1.1, 2.07, 4, 0.4, 2.65),
          "d3": (2, 1.1, 2.06, 4, 0.4, 2.8)}  # front: lines, t_init us, radius mm; back: same
PAPER_ARRIVAL_US, PAPER_SPEED_KMS, PAPER_CL_KMS = 0.32, 6.25, 6.21
PAPER_P0_ANALYTIC, PAPER_P0_CODE = 31.34, 32.83
PAPER_FRONT_SPEED_KMS, PAPER_RAYLEIGH_KMS = 1.8, 2.18

# Table 1 of the paper: fused silica K = A1 = 45.4 GPa, mu = 27.9 GPa, rho0 = 2230 kg/m^3.
K_GLASS, G_GLASS, RHO_GLASS = 45.4e9, 27.9e9, 2230.0


def rayleigh_speed(K, G, rho):
    """The Rayleigh wave speed from the Rayleigh equation (2 - x)^2 = 4 sqrt(1 - x k) sqrt(1 - x),
    x = (c_R / c_s)^2, k = (c_s / c_l)^2, solved by bisection on (0, 1)."""
    cs = math.sqrt(G / rho)
    cl = math.sqrt((K + 4.0 * G / 3.0) / rho)
    k = (cs / cl) ** 2

    def f(x):
        return (2.0 - x) ** 2 - 4.0 * math.sqrt(1.0 - x * k) * math.sqrt(1.0 - x)

    lo, hi = 1e-6, 1.0 - 1e-12  # f(lo) < 0 < f(hi) for 0 < nu < 0.5
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (f(mid) > 0.0) == (f(hi) > 0.0):
            hi = mid
        else:
            lo = mid
    nu = (3 * K - 2 * G) / (2 * (3 * K + G))
    return math.sqrt(lo) * cs, cs, cl, nu


def method_label(run_dir):
    """classic, or MSPH-k with its form (strong: Zhang & Batra's; conservative: msph/msph_scheme.hpp),
    from the run's resolved scene."""
    sch = msph_results.read_scene(run_dir).get("scheme", {})
    if sch.get("method") != "msph":
        return "classic"
    return f"MSPH-{sch.get('order')} {sch.get('msph_form', 'strong')}"


def fmt(v, spec=".3g"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return format(v, spec)


def pct(ours, paper):
    if ours is None or paper in (None, 0) or not math.isfinite(ours):
        return "-"
    return f"{100.0 * (ours / paper - 1.0):+.1f} %"


def line_radii(summary, reading):
    """"front radii / back radii" of a run's radial lines (reading: spall or failed), "-" for none."""
    return " / ".join(", ".join(fmt(x) for x in summary.get(f"{side}_{reading}_line_radii_mm") or []) or "-"
                      for side in ("front", "back"))


def run_summary(run_dir):
    """summary.json of a completed run. A run still going or stopped has none: then the last entry
    of `msph measure RUN_DIR`'s snapshot_measures.json (the state measures at its latest snapshot),
    with end_time_s that snapshot's time, dt_min_s the smallest step in series.csv.tmp, the
    particles of that snapshot (where the folder has them), and unfinished = True; None when
    neither exists."""
    d = Path(run_dir)
    if (d / "summary.json").is_file():
        return msph_results.read_summary(d)
    if not (d / "snapshot_measures.json").is_file():
        return None
    s = dict(json.loads((d / "snapshot_measures.json").read_text())[-1])
    s["end_time_s"], s["unfinished"] = s["t_s"], True
    if (d / "series.csv.tmp").is_file():
        with open(d / "series.csv.tmp") as f:
            next(f)
            steps = [float(row.split(",")[1]) for row in f if row.strip()]
        s["dt_min_s"] = min(x for x in steps if x > 0.0)
    if (d / "snapshots").is_dir():  # absent in the results kept in the repo (verification/glass_impact/results)
        last = msph_results.nearest_snapshot(d, s["t_s"])[2]
        s["particles"] = len(msph_results.read_snapshot(last, ["id"])["id"])
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", nargs="*", default=None, metavar="NAME=RUN_DIR")
    ap.add_argument("--sweep", default="out/glass_speed_sweep")
    ap.add_argument("--fig8", default=None)
    ap.add_argument("--out", default=str(HERE / "generated"))
    a = ap.parse_args()
    runs = {}
    specs = a.runs if a.runs is not None else [f"{n}=out/glass_{n}" for n in ("quick", "d1", "d2", "d3")]
    for s in specs:
        name, _, d = s.partition("=")
        if (Path(d) / "summary.json").is_file() or (Path(d) / "snapshot_measures.json").is_file():
            runs[name] = Path(d)
        else:
            print(f"regenerate: {d} has no summary.json (nor snapshot_measures.json from msph measure): skipped")
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    L = ["# Our versions of the paper's tables", "",
         "Generated by `papers/hypervelocity_glass_impact/regenerate.py` from the run folders "
         + ", ".join(f"`{n}` = `{d}`" for n, d in runs.items()) + ".", ""]
    S = {n: run_summary(d) for n, d in runs.items()}
    for n, s in S.items():
        if s.get("unfinished"):
            L += [f"`{n}` has not finished: its figures are `msph measure`'s at its latest snapshot, "
                  f"t = {s['end_time_s'] * 1e6:.2f} us (state measures only; first-spall times to the snapshot interval).", ""]

    L += ["## Table 3 (paper at 30 us)", "",
          "D_fs, D_bs: the surface layers' particles spalled by the 150 MPa hydrostatic tension; \"with D = 1\": "
          "spalled or fully damaged (JH-2), the other reading of the paper's \"spalled\" (AUTODYN's material "
          "status; verification/glass_impact/README.md). Runs without the second measure show \"-\".", "",
          "| run | method | end time us | particles | dt_min ns | D_fs mm | D_bs mm | D_c mm | perforated | paper D_fs / D_bs / D_c | errors | D_fs / D_bs with D = 1 mm | errors |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for n, s in S.items():
        p = TABLE3.get(n)
        dfs, dbs, dc = s.get("front_spall_diameter_mm"), s.get("back_spall_diameter_mm"), s.get("hole_diameter_mm")
        errs = " / ".join(pct(x, y) for x, y in zip((dfs, dbs, dc), p[2:])) if p else "-"
        ffs, fbs = s.get("front_failed_diameter_mm"), s.get("back_failed_diameter_mm")
        ferrs = " / ".join(pct(x, y) for x, y in zip((ffs, fbs), p[2:4])) if p else "-"
        L.append(f"| {n} | {method_label(runs[n])} | {fmt(s.get('end_time_s', 0) * 1e6)} | {s['particles'] if s.get('particles') is not None else '-'} | {fmt(s['dt_min_s'] * 1e9 if s.get('dt_min_s') else None)} | "
                 f"{fmt(dfs)} | {fmt(dbs)} | {fmt(dc)} | {s.get('perforated')} | "
                 f"{'%s / %s / %s' % p[2:] if p else '-'} | {errs} | {fmt(ffs)} / {fmt(fbs)} | {ferrs} |")
    L += ["", "## Table 4 (paper: front 2 lines, initiation 1.1 us, spalled radius ~2.06 mm; back 4 lines, 0.4 us, ~2.7 mm)", "",
          "| run | front lines | front initiation us | front spalled radius mm | back lines | back initiation us | back spalled radius mm | line radii front / back mm |",
          "|---|---|---|---|---|---|---|---|"]
    for n, s in S.items():
        L.append(f"| {n} | {fmt(s.get('front_spall_lines'))} | {fmt(s.get('front_spall_initiation_us'))} | "
                 f"{fmt(s.get('front_spalled_radius_mm'))} | {fmt(s.get('back_spall_lines'))} | "
                 f"{fmt(s.get('back_spall_initiation_us'))} | {fmt(s.get('back_spalled_radius_mm'))} | {line_radii(s, 'spall')} |")
    L += ["", "The same with \"spalled\" widened to \"spalled or D = 1\" (from the final state; no times). The paper "
          "(section 3.3, distribution not named): front lines reach the surface at r = 1.89 and 3.44 mm, back lines at 2.08, 3.28, 3.58 and 4 mm "
          "(its distribution 1's D_fs = 6.88 mm is twice 3.44).", "",
          "| run | front lines | front radius mm | back lines | back radius mm | line radii front / back mm |",
          "|---|---|---|---|---|---|"]
    for n, s in S.items():
        L.append(f"| {n} | {fmt(s.get('front_failed_lines'))} | {fmt(s.get('front_failed_radius_mm'))} | "
                 f"{fmt(s.get('back_failed_lines'))} | {fmt(s.get('back_failed_radius_mm'))} | {line_radii(s, 'failed')} |")
    cR, cs, cl, nu = rayleigh_speed(K_GLASS, G_GLASS, RHO_GLASS)
    L += ["", "## Sections 3.2 and 3.3", "",
          f"Table 1's K and mu give nu = {nu:.3f}, c_s = {cs / 1e3:.3f} km/s, c_l = {cl / 1e3:.3f} km/s and, from the "
          f"Rayleigh equation, c_R = {cR / 1e3:.3f} km/s (the paper quotes c_l = {PAPER_CL_KMS} and c_R = {PAPER_RAYLEIGH_KMS} km/s). "
          f"Eq. (8) with Tables 1-2: p0 = 30.87 GPa (the paper: {PAPER_P0_ANALYTIC} analytic, {PAPER_P0_CODE} AUTODYN).", "",
          "| run | back arrival us (paper 0.32; 2 mm / c_l = %.4f) | wave speed km/s (paper 6.25) | incident peak GPa | vs Eq. (8) | spall-front speed km/s (paper 1.8) | vs c_R |" % (2e-3 / cl * 1e6),
          "|---|---|---|---|---|---|---|"]
    for n, s in S.items():
        c = s.get("back_arrival_wave_speed_m_s")
        p0 = s.get("incident_pressure_GPa")
        vf = s.get("spall_front_speed_m_s")
        L.append(f"| {n} | {fmt(s.get('back_arrival_time_us'), '.4f')} | {fmt(c / 1e3 if c else None, '.3f')} | {fmt(p0)} | "
                 f"{pct(p0, 30.867)} | {fmt(vf / 1e3 if vf else None)} | {fmt(vf / cR if vf else None, '.2f')} |")
    (out / "tables.md").write_text("\n".join(L) + "\n")
    print("\n".join(L))

    # Figs. 4-7 from the speed sweep
    sweep = Path(a.sweep)
    if (sweep / "sweep.csv").is_file():
        subprocess.run([sys.executable, str(ROOT / "verification" / "glass_impact" / "fit_energy.py"), str(sweep)], check=False)
        if (sweep / "energy_fit.png").is_file():
            (out / "fig4_7_speed_energy.png").write_bytes((sweep / "energy_fit.png").read_bytes())
            (out / "speed_sweep.md").write_text((sweep / "energy_fit.md").read_text())
    else:
        print(f"regenerate: no {sweep}/sweep.csv: Figs. 4-7 skipped (run verification/glass_impact/speed_sweep.sh)")

    # Fig. 8: ParaView where it renders, else the matplotlib plot
    # (default: the last run given that has snapshots; the folders kept in results/ have none)
    with_snapshots = [Path(r) for r in runs.values() if (Path(r) / "snapshots.xdmf").exists()]
    fig8 = Path(a.fig8) if a.fig8 else (with_snapshots[-1] if with_snapshots else None)
    if fig8 is None:
        print("regenerate: no run with snapshots given: Fig. 8 skipped")
    else:
        png = out / "fig8_damage.png"
        render = ROOT / "verification" / "common" / "render_damage.sh"
        ok = False
        if subprocess.run(["which", "pvbatch"], capture_output=True).returncode == 0:
            ok = subprocess.run([str(render), str(fig8), str(png), "--times", "0.5", "1.5", "3", "5", "--r", "0", "5"]).returncode == 0
        if not ok:
            subprocess.run([sys.executable, str(ROOT / "verification" / "glass_impact" / "plot_damage.py"), str(png), str(fig8),
                            "0.5", "1.5", "3", "5"], check=False)


if __name__ == "__main__":
    main()
