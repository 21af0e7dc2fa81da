#!/usr/bin/env bash
# Section 3.4 of the reference paper: D_fs, D_bs and D_c against impact speed (1.35 to 3.3 km/s,
# seven speeds) at 30 us, and the fit D_fs = a E_k^b (paper: a = 6.4012, b = 0.0895; D in mm,
# E in J). One resumable command: a finished speed is not rerun (msph sweep), so it can be
# stopped and started again. Usage:
#   [END=seconds] [SNAPSHOT=seconds] [THREADS=n] verification/glass_impact/speed_sweep.sh [SCENE [OUT [JOBS]]]
# Default: the quick distribution (quick.toml, 20/40 um) to END = 30 us, a snapshot every
# SNAPSHOT = 5 us, out/glass_speed_sweep, 1 job of THREADS = 1 thread; MSPH names the executable
# (default build/apps/msph).
# The incident-pressure theory in each point's summary is Eq. (8) at the scene's 3 km/s; only the
# spall measures are used here.
set -euo pipefail
cd "$(dirname "$0")/../.."
scene=${1:-verification/glass_impact/quick.toml}
out=${2:-out/glass_speed_sweep}
jobs=${3:-1}
end=${END:-3.0e-5}
snapshot=${SNAPSHOT:-5.0e-6}
threads=${THREADS:-1}
# The speeds are run in this order, the ends and the middle first, so that a sweep stopped part of
# the way still spans the range (fit_energy.py sorts them).
speeds="[0.0,-1350.0],[0.0,-3300.0],[0.0,-2300.0],[0.0,-3000.0],[0.0,-1700.0],[0.0,-2600.0],[0.0,-2000.0]"
"${MSPH:-build/apps/msph}" sweep "$scene" --vary "bodies.0.velocity=$speeds" \
  --set simulation.end_time=$end --set output.snapshot_interval=$snapshot --set output.series_interval=1.0e-7 \
  --report total_energy_initial_J --report front_spall_diameter_mm --report back_spall_diameter_mm \
  --report hole_diameter_mm --report perforated --report front_failed_diameter_mm --report back_failed_diameter_mm --jobs "$jobs" --threads "$threads" --out "$out" || true
/usr/bin/python3 verification/glass_impact/fit_energy.py "$out"
