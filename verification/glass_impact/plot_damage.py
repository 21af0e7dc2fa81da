#!/usr/bin/python3
"""Snapshots of the glass plate's damage in the manner of the reference paper's Fig. 8: the
central 10 mm (r < 5 mm) of the 2 mm plate, spalled particles black (failed = 1), JH-2-damaged
grey (damage > 0), intact light grey, steel red.

Usage: verification/glass_impact/plot_damage.py OUT.png RUN_DIR T_US [T_US ...]
  (the snapshot nearest each time, in microseconds; read with verification/common/msph_results.py)
Needs h5py and matplotlib (Debian python3-h5py, python3-matplotlib; /usr/bin/python3).
"""
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import msph_results  # noqa: E402

STEEL_BODY = 0  # the sphere is the scenes' first body


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, run, times = sys.argv[1], sys.argv[2], [float(t) for t in sys.argv[3:]]
    snaps = msph_results.snapshots(run)
    fig, axes = plt.subplots(len(times), 1, figsize=(10, 2.3 * len(times)), squeeze=False)
    for ax, t in zip(axes[:, 0], times):
        k = min(range(len(snaps)), key=lambda i: abs(snaps[i][0] - t * 1e-6))
        s = msph_results.read_snapshot(snaps[k][2], ["position", "body", "failed", "damage"])
        x, body = s["position"] * 1e3, s["body"]  # mm
        glass = (body != STEEL_BODY) & (x[:, 0] < 5.0)
        shade = np.where(s["failed"][glass] > 0, 2.0, np.where(s["damage"][glass] > 0, 1.0, 0.0))
        ax.scatter(x[glass, 0], x[glass, 1], c=shade, s=0.3, cmap="Greys", vmin=-0.5, vmax=2)
        steel = body == STEEL_BODY
        ax.scatter(x[steel, 0], x[steel, 1], s=0.3, c="tab:red")
        ax.set_xlim(0, 5)
        ax.set_ylim(-2.05, 0.3)
        ax.set_aspect("equal")
        ax.set_ylabel("z (mm)")
        ax.set_title("t = %.2f us (snapshot %d)" % (s["time"] * 1e6, k), fontsize=9)
    axes[-1, 0].set_xlabel("r (mm)")
    fig.suptitle("spalled: black; JH-2 damaged: grey; intact: light grey; steel: red", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
