"""verification/glass_impact/contact_force.py on a constructed run: a sphere (R = 0.25 mm,
3 km/s) whose momentum follows the planar contact exactly, dp/dt = -p pi (2 R v tau - v^2 tau^2)
with p = 30 GPa and first contact t0 = 1.3 ns, recorded every 0.4 ns. Every window after t0
must give p to 0.1 % and t0 to 0.01 ns. The only error is that of the central differences, h^2/6
times d2F/dt2 = -2 p pi v^2, relative to F about h^2 v / (6 R tau): at most 4.6e-4, at the first
sample of a window (tau = 0.7 ns), and the printed two decimals add 1.7e-4, so 0.1 % could fail
only if the fit were wrong. A run without the body columns must stop with exit status 2 and
name series.csv.
Usage: python3 check_contact_force.py SOURCE_DIR. Exit 0 pass, 1 fail."""
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from checks import check, finish, table_rows  # noqa: E402

src = Path(sys.argv[1])
script = src / "verification/glass_impact/contact_force.py"


R, v, P, t0, m = 2.5e-4, 3000.0, 30e9, 1.3e-9, 5.1e-7
SCENE = """[[bodies]]
name = "sphere"
shape = "sphere"
radius = 2.5e-4
velocity = [0.0, -3000.0]
"""
with tempfile.TemporaryDirectory() as d:
    run = Path(d) / "run"
    run.mkdir()
    (run / "scene.toml").write_text(SCENE)
    (run / "summary.json").write_text(json.dumps({"incident_pressure_theory_GPa": 30.87}))
    lines = ["t,momentum_y,sphere_momentum_x,sphere_momentum_y,sphere_kinetic_energy"]
    for k in range(101):
        t = 0.4e-9 * k
        tau = max(t - t0, 0.0)
        lost = P * math.pi * (R * v * tau**2 - v * v * tau**3 / 3.0)  # momentum given to the plate
        lines.append(f"{t:.9e},{-m * v:.12e},0.0,{-(m * v - lost):.15e},0.0")
    (run / "series.csv").write_text("\n".join(lines) + "\n")
    windows = "2:10,2:8,3:12,5:20"
    out = subprocess.run([sys.executable, str(script), str(run), "--windows", windows],
                         capture_output=True, text=True)
    check(out.returncode == 0, f"the script runs (exit {out.returncode}: {out.stderr.strip()})")
    rows = table_rows(out.stdout)[1:]  # after the header
    check(len(rows) == 4, "one row per window")
    for r in rows:
        p_fit, t0_fit = float(r[2]) * 1e9, float(r[4]) * 1e-9
        check(abs(p_fit / P - 1.0) < 1e-3, f"window {r[0]} ns: p = {r[2]} GPa against 30.00")
        check(abs(t0_fit - t0) < 1e-11, f"window {r[0]} ns: t0 = {r[4]} ns against 1.30")
        check(r[3] == "-2.8%", f"window {r[0]} ns: against Eq. (8) {r[3]} (30 / 30.87 - 1 = -2.8 %)")
    # a run without output.body_sums
    (run / "series.csv").write_text("t,momentum_y\n0.0,-1.0\n1e-9,-1.0\n")
    out = subprocess.run([sys.executable, str(script), str(run)], capture_output=True, text=True)
    check(out.returncode == 2 and "series.csv" in out.stderr and "body_sums" in out.stderr,
          f"no body columns: exit 2 naming series.csv and the key ({out.returncode}: {out.stderr.strip()})")
finish()
