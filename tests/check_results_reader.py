"""Reads a run of verification/elastic_wave/bar_1d.toml with verification/common/msph_results.py
and checks what the files must agree on physically: the snapshots' mass equals the bar's
(density x length, the scene's one box body), the energy of the first snapshot and the first
row of series.csv equal summary.json's initial total energy, the snapshot count and times agree
between summary.json, snapshots.xdmf and the HDF5 files.
Usage: /usr/bin/python3 check_results_reader.py RUN_DIR SOURCE_DIR
Exit 0 pass, 1 fail, 77 skipped (numpy or h5py missing)."""
import os
import sys

try:
    import h5py  # noqa: F401
    import numpy as np
except ImportError as e:
    print("SKIP: %s (Debian python3-numpy, python3-h5py)" % e)
    sys.exit(77)

run, src = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "verification", "common"))
import msph_results as mr  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


summary = mr.read_summary(run)
scene = mr.read_scene(run)
series = mr.read_series(run)
snaps = mr.snapshots(run)

# the scene's body masses: boxes in 1d / plane_strain / 3d, density x measure of the box
# (the lattice fills each box exactly at these spacings; per unit area in 1d)
assert scene["simulation"]["geometry"] != "axisymmetric"
body_mass = sum(b["initial_density"] * np.prod(np.subtract(b["upper"], b["lower"]))
                for b in scene["bodies"] if b["shape"] == "box")
check(all(b["shape"] == "box" for b in scene["bodies"]), "every body is a box")

check(len(snaps) == summary["snapshots"],
      "snapshots listed %d == summary.json snapshots %d" % (len(snaps), summary["snapshots"]))
check(len(snaps) == len(os.listdir(os.path.join(run, "snapshots"))), "one HDF5 file per snapshot")
times = [s[0] for s in snaps]
steps = [s[1] for s in snaps]
check(times[0] == 0.0 and all(b > a for a, b in zip(times, times[1:])), "times start at 0, increase")
check(all(b > a for a, b in zip(steps, steps[1:])) and steps[-1] <= summary["steps"],
      "steps increase, last %d <= summary steps %d" % (steps[-1], summary["steps"]))

bad_attrs, bad_mass = [], []
for k, (t, step, path) in enumerate(snaps):
    s = mr.read_snapshot(path)
    n = len(s["mass"])
    if k == 0:
        check(n == summary["particles"], "particles %d == summary %d" % (n, summary["particles"]))
        check(s["position"].shape == (n, 3) and s["velocity"].shape == (n, 3), "position, velocity (n, 3)")
        check(sorted(s["id"]) == list(range(n)), "ids are 0..n-1")
        for name in ("density", "pressure", "internal_energy", "body", "material", "deviatoric_stress"):
            check(name in s, "field %s present" % name)
        # energy at t = 0 from the particles: kinetic + internal
        e0 = 0.5 * np.sum(s["mass"] * np.sum(s["velocity"] ** 2, axis=1)) + np.sum(s["mass"] * s["internal_energy"])
        check(rel(e0, summary["total_energy_initial_J"]) < 1e-12,
              "snapshot 0 energy %.15g == summary initial %.15g" % (e0, summary["total_energy_initial_J"]))
        px = np.sum(s["mass"] * s["velocity"][:, 0])
        check(rel(px, series["momentum_x"][0]) < 1e-11, "snapshot 0 momentum %.12g == series %.12g"
              % (px, series["momentum_x"][0]))
    if not (s["time"] == t and s["step"] == step):
        bad_attrs.append(k)
    m = np.sum(s["mass"]) + summary["removed_mass_kg"]
    if rel(m, body_mass) >= 1e-12:
        bad_mass.append("%d: %.15g" % (k, m))
check(not bad_attrs, "every file's time and step attributes match snapshots.xdmf (bad: %s)" % bad_attrs)
check(not bad_mass, "every snapshot's mass (+ removed) == the scene's body mass %.15g within 1e-12 "
      "relative (bad: %s)" % (body_mass, bad_mass))

check(series["t"][0] == 0.0 and series["particles"].dtype.kind == "i", "series starts at t = 0, counts are ints")
check(rel(series["total_energy"][0], summary["total_energy_initial_J"]) < 1e-11,
      "series total_energy[0] %.13g == summary initial %.13g"
      % (series["total_energy"][0], summary["total_energy_initial_J"]))
check(np.allclose(series["total_energy"], series["kinetic_energy"] + series["internal_energy"], rtol=1e-11),
      "series total = kinetic + internal")

# the snapshot nearest a time
t_mid = 0.5 * (times[3] + times[4]) - 1e-3 * (times[4] - times[3])
near = mr.read_snapshot((run, t_mid), ["pressure"])
check(near["step"] == steps[3] and set(near) == {"pressure", "time", "step"},
      "read_snapshot((run, t)) gives the nearest snapshot, only the fields asked for")

finish()
