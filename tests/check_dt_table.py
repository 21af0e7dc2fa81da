"""The front speed of verification/glass_impact/dt_table.py --front-speed on constructed
snapshot measures: a region whose outer radius grows at exactly v = 2,000 m/s (2 mm/us) from
t = 0.1 us and stops at 2 mm, sampled every 50 ns, so the least-squares slope over the samples
between 0 and 90 % of the final radius is v (to the printed digit); a region that jumps from 0
to its final radius has fewer than two such samples and no speed ("-").
Usage: python3 check_dt_table.py SOURCE_DIR. Exit 0 pass, 1 fail."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

src = Path(sys.argv[1])
entries = []
for k in range(31):
    t = k * 0.05  # us
    r = min(max(0.0, 2.0 * (t - 0.1)), 2.0)  # mm
    keys = {f"{s}_{w}_radius_mm": 0.0 for s in ("front", "back") for w in ("spalled", "failed")}
    keys["front_failed_radius_mm"] = r
    keys["back_failed_radius_mm"] = 1.5 if t > 0.5 else 0.0
    entries.append(dict(t_s=t * 1e-6, **keys))
with tempfile.TemporaryDirectory() as d:
    (Path(d) / "snapshot_measures.json").write_text(json.dumps(entries))
    out = subprocess.run([sys.executable, str(src / "verification/glass_impact/dt_table.py"), d, "--front-speed"],
                         capture_output=True, text=True, check=True).stdout
speeds = [line for line in out.splitlines() if line.startswith("| front speed m/s |")]
if len(speeds) != 1:
    print("FAIL: no front-speed row in\n" + out)
    sys.exit(1)
cells = [c.strip() for c in speeds[0].strip("|").split("|")][1:]
print(speeds[0])
# columns: front tension, front D = 1, back tension, back D = 1
if cells != ["-", "2000", "-", "-"]:
    print("FAIL: expected | - | 2000 | - | - |")
    sys.exit(1)
print("PASS")
