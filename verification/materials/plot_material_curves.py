#!/usr/bin/python3
"""Plots the CSV tables written by msph_material_curves (in the folder given, default this
script's folder) to PNG: JH-2 strength of both glass sets and the Johnson-Cook flow stress of
4340 steel. Debian's matplotlib: run with /usr/bin/python3."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SETS = {"fused_silica_table1": "fused silica (paper Table 1)",
        "float_glass_holmquist": "float glass (Holmquist et al.)"}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plot_jh2(folder):
    hel = {r["set"]: r for r in read(os.path.join(folder, "jh2_hel.csv"))}
    fig, ax = plt.subplots(figsize=(7, 5))
    for (name, label), colour in zip(SETS.items(), ("tab:blue", "tab:red")):
        rows = read(os.path.join(folder, f"jh2_{name}.csv"))
        p = [float(r["p_Pa"]) / 1e9 for r in rows]
        ax.plot(p, [float(r["intact_Pa"]) / 1e9 for r in rows], color=colour, label=f"{label}: intact, D = 0")
        ax.plot(p, [float(r["fractured_Pa"]) / 1e9 for r in rows], color=colour, linestyle="--",
                label=f"{label}: fractured, D = 1")
        h = hel[name]
        ax.plot(float(h["hel_pressure_Pa"]) / 1e9, float(h["sigma_hel_Pa"]) / 1e9, "o", color=colour,
                label=f"{label}: (P_HEL, sigma_HEL)")
    ax.set_xlabel("pressure p [GPa] (positive in compression)")
    ax.set_ylabel("flow stress sigma_y [GPa]")
    ax.set_title("JH-2 strength of glass (Eq. 2), strain rate 1/s")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    out = os.path.join(folder, "jh2_strength.png")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


def plot_jc(folder):
    rows = read(os.path.join(folder, "jc_steel_4340.csv"))
    curves = {}
    for r in rows:
        key = (float(r["strain_rate_1_s"]), float(r["temperature_K"]))
        curves.setdefault(key, ([], []))
        curves[key][0].append(float(r["eps_p"]))
        curves[key][1].append(float(r["sigma_y_Pa"]) / 1e6)
    fig, ax = plt.subplots(figsize=(7, 5))
    for (rate, theta), (eps, sig) in curves.items():
        ax.plot(eps, sig, label=f"strain rate {rate:g} 1/s, {theta:g} K")
    ax.set_xlabel("equivalent plastic strain [-]")
    ax.set_ylabel("flow stress sigma_y [MPa]")
    ax.set_title("Johnson-Cook flow stress of 4340 steel (Eq. 5, C = 0.014)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    out = os.path.join(folder, "jc_steel_4340.png")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else HERE
    plot_jh2(folder)
    plot_jc(folder)
