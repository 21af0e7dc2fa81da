#!/usr/bin/python3
"""Error against cost for the Pareto study (verification/pareto/pareto.sh, issue #8).

Reads the sweep tables under OUT (elastic_wave/, taylor_bar/, glass_impact/ and
glass_impact_reference/ sweep.csv, written by `msph sweep`), computes each run's error against its
problem's trusted answer, marks the Pareto-optimal runs (no other run of the same problem is both
as cheap and as accurate, and better in one), and writes OUT/pareto.csv, OUT/pareto.md and
OUT/pareto.png (error against wall time, log-log, one panel per problem).

Errors (what "trusted" means for each problem; README.md beside this file says why):
  elastic wave  |c - c_l| / c_l, c_l = sqrt((K + 4 mu/3) / rho0) = 6086 m/s (closed form, the
                value the run itself reports as wave_speed_theory_m_s from the scene's K, mu, rho0)
  Taylor bar    the larger of |Lf/L0 / 0.885 - 1| and |Df/D0 / 1.457 - 1| (Johnson & Cook 1983,
                4340 steel at 208 m/s: Lf/L0 = 0.885, Df = 11.1 mm = 1.457 D0); also listed: the
                same errors against the converged fine run of verification/taylor_bar/README.md
                (classic, cubic spline, 45 particles across R: Lf/L0 = 0.8862, Df/D0 = 1.398)
  glass impact  the larger of the relative D_fs and D_bs differences from the finest run (classic,
                cubic spline, steel/glass 10/20 um, same plate and end time; glass_impact_reference)
Usage: pareto.py OUT
"""
import csv
import json
import os
import re
import sys

TAYLOR_EXP = {"L": 0.885, "D": 11.1 / 7.62}
TAYLOR_FINE = {"L": 0.8862, "D": 1.398}
METHOD = {"classic:1": "classic", "msph:1": "MSPH-1", "msph:2": "MSPH-2"}
LINKED_METHOD = "scheme.method:scheme.order"


def read_sweep(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    v = row.get(key, "")
    try:
        return float(v)
    except ValueError:
        return None


def resolution_label(row):
    """The body spacings of the point, in um ("20/40 um" for steel/glass)."""
    for key, value in row.items():
        keys = key.split(":")
        if "bodies.0.spacing" in keys:
            parts = [v for k, v in zip(keys, value.split(":")) if k.startswith("bodies.")]
            return "/".join("%g" % (float(v) * 1e6) for v in parts) + " um"
    return "-"


def failure_note(sweep_dir, row):
    """'guard <check> at t = ... us' from the point's failure.json, when the run was stopped."""
    path = os.path.join(sweep_dir, row.get("folder", ""), "failure.json")
    if not row.get("folder") or not os.path.exists(path):
        return ""
    f = json.load(open(path))
    m = re.search(r"at t = ([0-9.e+-]+) s", f.get("reason", ""))
    return "stopped by guard '%s'%s" % (f.get("check", "?"), " at t = %.3g us" % (1e6 * float(m.group(1))) if m else "")


def base_point(row, sweep_dir):
    return {
        "kernel": row.get("scheme.kernel", "cubic_spline"),
        "method": METHOD.get(row.get(LINKED_METHOD, "classic:1"), row.get(LINKED_METHOD, "classic:1")),
        "resolution": resolution_label(row),
        "status": row["status"],
        "particles": num(row, "particles"),
        "steps": num(row, "steps"),
        "wall_s": num(row, "wall_time_s"),
        "energy_change": None,
        "error": None,
        "note": failure_note(sweep_dir, row),
    }


def elastic_wave(out):
    pts = []
    for row in read_sweep(os.path.join(out, "elastic_wave", "sweep.csv")):
        p = base_point(row, os.path.join(out, "elastic_wave"))
        e = num(row, "wave_speed_relative_error")
        if p["status"] == "completed" and e is not None:
            p["error"] = abs(e)
            p["note"] = "c = %.0f m/s" % num(row, "wave_speed_m_s")
        pts.append(p)
    return pts


def taylor_bar(out):
    pts = []
    for row in read_sweep(os.path.join(out, "taylor_bar", "sweep.csv")):
        p = base_point(row, os.path.join(out, "taylor_bar"))
        L, D = num(row, "final_length_ratio"), num(row, "footprint_diameter_ratio")
        if p["status"] == "completed" and L is not None and D is not None:
            p["error"] = max(abs(L / TAYLOR_EXP["L"] - 1), abs(D / TAYLOR_EXP["D"] - 1))
            fine = max(abs(L / TAYLOR_FINE["L"] - 1), abs(D / TAYLOR_FINE["D"] - 1))
            p["note"] = "Lf/L0 %.4f, Df/D0 %.3f; vs fine run %.1f %%" % (L, D, 100 * fine)
        pts.append(p)
    return pts


def glass_impact(out):
    ref_rows = [r for r in read_sweep(os.path.join(out, "glass_impact_reference", "sweep.csv")) if r["status"] == "completed"]
    if not ref_rows:
        return [], None
    ref = ref_rows[0]
    fs0, bs0 = num(ref, "front_spall_diameter_mm"), num(ref, "back_spall_diameter_mm")
    pts = []
    rows = [(row, "glass_impact", "") for row in read_sweep(os.path.join(out, "glass_impact", "sweep.csv"))]
    rows += [(row, "glass_impact_conservative", " cons.")
             for row in read_sweep(os.path.join(out, "glass_impact_conservative", "sweep.csv"))]
    for row, sweep, suffix in rows:
        p = base_point(row, os.path.join(out, sweep))
        p["method"] += suffix
        fs, bs = num(row, "front_spall_diameter_mm"), num(row, "back_spall_diameter_mm")
        e0, e1 = num(row, "total_energy_initial_J"), num(row, "total_energy_final_J")
        if e0 and e1 is not None:
            p["energy_change"] = e1 / e0 - 1
        if p["status"] == "completed" and fs is not None and bs is not None and fs0 and bs0:
            p["error"] = max(abs(fs / fs0 - 1), abs(bs / bs0 - 1))
            p["note"] = "D_fs %.2f mm (%+.0f %%), D_bs %.2f mm (%+.0f %%)" % (fs, 100 * (fs / fs0 - 1), bs, 100 * (bs / bs0 - 1))
        pts.append(p)
    reference = {"D_fs": fs0, "D_bs": bs0, "wall_s": num(ref, "wall_time_s"), "particles": num(ref, "particles")}
    return pts, reference


def mark_pareto(pts):
    ok = [p for p in pts if p["error"] is not None and p["wall_s"] is not None]
    for p in pts:
        p["pareto"] = False
    for p in ok:
        p["pareto"] = not any(
            q is not p and q["wall_s"] <= p["wall_s"] and q["error"] <= p["error"]
            and (q["wall_s"] < p["wall_s"] or q["error"] < p["error"]) for q in ok)


def fmt(v, f):
    return "-" if v is None else f % v


def table(name, pts, with_energy=False):
    lines = ["### %s" % name, ""]
    head = "| Pareto | kernel | method | spacing | particles | steps | particle-steps | wall s | error |"
    if with_energy:
        head += " energy change |"
    head += " notes |"
    lines += [head, "|" + "---|" * (head.count("|") - 1)]
    for p in sorted(pts, key=lambda p: (p["wall_s"] is None, p["wall_s"] or 0)):
        ps = p["particles"] * p["steps"] if p["particles"] and p["steps"] else None
        err = "%.2f %%" % (100 * p["error"]) if p["error"] is not None else p["status"]
        row = "| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            "**yes**" if p["pareto"] else "", p["kernel"], p["method"], p["resolution"], fmt(p["particles"], "%d"),
            fmt(p["steps"], "%d"), fmt(ps, "%.2e"), fmt(p["wall_s"], "%.1f"), err)
        if with_energy:
            row += " %s |" % ("-" if p["energy_change"] is None else "%+.1f %%" % (100 * p["energy_change"]))
        row += " %s |" % p["note"]
        lines.append(row)
    front = [p for p in sorted(pts, key=lambda p: p["wall_s"] or 0) if p["pareto"]]
    lines += ["", "Pareto front (cheapest first): " + "; ".join(
        "%s %s %s (%.1f s, %.2f %%)" % (p["kernel"], p["method"], p["resolution"], p["wall_s"], 100 * p["error"]) for p in front), ""]
    return lines


def plot(problems, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(problems), figsize=(5.2 * len(problems), 4.6))
    if len(problems) == 1:
        axes = [axes]
    marker = {"classic": "o", "MSPH-1": "s", "MSPH-2": "^", "MSPH-1 cons.": "D", "MSPH-2 cons.": "v"}
    kernels = sorted({p["kernel"] for _, pts in problems for p in pts})
    colour = {k: plt.cm.tab10(i % 10) for i, k in enumerate(kernels)}
    for ax, (name, pts) in zip(axes, problems):
        ok = [p for p in pts if p["error"] is not None and p["wall_s"]]
        for p in ok:
            ax.loglog(p["wall_s"], max(p["error"], 1e-5), marker[p["method"]], color=colour[p["kernel"]],
                      mfc="none" if not p["pareto"] else colour[p["kernel"]], ms=7)
        front = sorted([p for p in ok if p["pareto"]], key=lambda p: p["wall_s"])
        if front:
            ax.loglog([p["wall_s"] for p in front], [max(p["error"], 1e-5) for p in front], "k--", lw=0.8)
        ax.set_title(name)
        ax.set_xlabel("wall time, s (1 thread)")
        ax.set_ylabel("relative error")
        ax.grid(True, which="both", lw=0.3)
    used = {p["method"] for _, pts in problems for p in pts}
    handles = [plt.Line2D([], [], ls="", marker=m, color="k", mfc="none", label=k) for k, m in marker.items() if k in used]
    handles += [plt.Line2D([], [], ls="", marker="o", color=c, label=k) for k, c in colour.items()]
    fig.legend(handles=handles, loc="lower center", ncol=6, fontsize=8, frameon=False)
    fig.suptitle("error against cost; filled: Pareto-optimal, dashed: the front", fontsize=10)
    fig.tight_layout(rect=(0, 0.1, 1, 0.95))
    fig.savefig(path, dpi=120)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: pareto.py OUT")
    out = sys.argv[1]
    ew, tb = elastic_wave(out), taylor_bar(out)
    gi, ref = glass_impact(out)
    problems = [(n, p) for n, p in [("elastic wave (closed form)", ew), ("Taylor bar (experiment)", tb),
                                    ("glass impact D_fs, D_bs (finest run)", gi)] if p]
    if not problems:
        sys.exit("pareto.py: no sweep results under %s (run verification/pareto/pareto.sh first)" % out)
    md = ["# Error against cost: the Pareto table", "",
          "Generated by `verification/pareto/pareto.py %s` from the sweeps of `verification/pareto/pareto.sh`;" % out,
          "one thread per run; wall time as measured (see README.md for the machine and its load).", ""]
    rows = []
    for name, pts in problems:
        mark_pareto(pts)
        md += table(name, pts, with_energy=pts is gi)
        if pts is gi and ref:
            md += ["Reference (finest run, classic cubic spline, 10/20 um): D_fs = %.3f mm, D_bs = %.3f mm, %d particles, %.0f s." % (
                ref["D_fs"], ref["D_bs"], ref["particles"], ref["wall_s"]), ""]
        for p in pts:
            rows.append([name, p["kernel"], p["method"], p["resolution"], p["status"], p["particles"], p["steps"], p["wall_s"],
                         p["error"], p["energy_change"], int(p["pareto"])])
    with open(os.path.join(out, "pareto.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out, "pareto.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["problem", "kernel", "method", "spacing", "status", "particles", "steps", "wall_time_s", "error",
                    "energy_change", "pareto"])
        w.writerows(rows)
    plot(problems, os.path.join(out, "pareto.png"))
    print("pareto.py: wrote %s/pareto.md, pareto.csv, pareto.png" % out)


if __name__ == "__main__":
    main()
