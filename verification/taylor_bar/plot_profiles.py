#!/usr/bin/python3
"""Overlay the final profiles r(z) of Taylor bar runs (profile.csv + summary.json in each run
folder, written by the taylor_bar measurement) with the initial bar and the experiment's final
length (Johnson & Cook 1983: Lf / L0 = 0.885 for 4340 steel at 208 m/s).

Usage: verification/taylor_bar/plot_profiles.py OUT.png RUN_DIR[=LABEL] ...
Needs matplotlib (Debian python3-matplotlib; run with /usr/bin/python3).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import msph_results  # noqa: E402

EXPERIMENT_LF_OVER_L0 = 0.885  # Johnson & Cook (1983), steel_4340_208.toml


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, runs = sys.argv[1], sys.argv[2:]
    fig, ax = plt.subplots(figsize=(5, 7))
    L0 = D0 = None
    for run in runs:
        path, _, label = run.partition("=")
        s = msph_results.read_summary(path)
        L0 = s["final_length_mm"] / s["final_length_ratio"]
        D0 = s["footprint_diameter_mm"] / s["footprint_diameter_ratio"]
        profile = msph_results.read_profile(path)  # mm
        z, r = profile["z_mm"], profile["r_mm"]
        name = label or "%s%s" % (s["method"], "" if s["method"] == "classic" else "-%d" % s["order"])
        ax.plot(r, z, label="%s: Lf/L0 = %.4f" % (name, s["final_length_ratio"]))
    ax.plot([D0 / 2, D0 / 2], [0, L0], "k:", label="initial bar")
    ax.axhline(EXPERIMENT_LF_OVER_L0 * L0, color="k", ls="--", lw=0.8,
               label="experiment Lf/L0 = %.3f" % EXPERIMENT_LF_OVER_L0)
    ax.set_xlabel("radius r (mm)")
    ax.set_ylabel("height above the anvil z (mm)")
    ax.set_xlim(0, None)
    ax.set_ylim(0, None)
    ax.set_title("Taylor bar, final profiles")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
