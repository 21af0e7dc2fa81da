#!/usr/bin/env bash
# The speed-for-accuracy trade (issue #8): error against cost for every kernel, classic SPH,
# MSPH-1 and MSPH-2 and three resolutions on three problems with trusted answers, the
# Pareto-optimal choices marked. One resumable command (each problem is an `msph sweep`: a
# finished point is not rerun), then pareto.py writes pareto.md, pareto.csv and pareto.png.
# Usage (from anywhere):
#   verification/pareto/pareto.sh [OUT [JOBS]]         default out/pareto, 1 run at a time
#   PROBLEMS="elastic_wave taylor_bar glass_impact" ... (the subset to run; all by default)
# Every run uses one thread, so that wall times compare; JOBS > 1 runs points side by side (on
# a machine with fewer free cores than JOBS the wall times are inflated: keep JOBS <= cores).
# What is varied and why is in verification/pareto/README.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/pareto}
jobs=${2:-1}
problems=${PROBLEMS:-elastic_wave taylor_bar glass_impact}
msph=${MSPH:-build/apps/msph}
kernels_all=cubic_spline,quintic_spline,wendland_c2,wendland_c4,wendland_c6,gaussian,super_gaussian,revised_super_gaussian
methods=scheme.method:scheme.order=classic:1,msph:1,msph:2
common=(--set scheme.h_over_dx=1.3 --set output.snapshot_interval=1.0 --jobs "$jobs" --threads 1)

for p in $problems; do
  case $p in
    elastic_wave)
      # closed form c_l = 6086 m/s; the strip widened to 0.4 mm (a periodic width must exceed twice
      # the support: 3.9 dx for the 3h kernels at h/dx = 1.3), spacings that divide it: 8, 10, 16 rows;
      # no neighbour skin: the skin's 20 % larger cells (CellList) exceed half of 0.4 mm for the 3h
      # kernels at 50 um, and the skin changes the cost only, not the results
      w=(--set scheme.neighbour_skin=0 --set "domain.upper=[1.0,4.0e-4]" --set "bodies.0.upper=[0.010,4.0e-4]" --set "boundaries.0.upper=[6.0e-5,4.0e-4]"
         --set "measurements.0.probe_a=[0.003,2.0e-4]" --set "measurements.0.probe_b=[0.007,2.0e-4]")
      "$msph" sweep verification/elastic_wave/plane_strain.toml --out "$out/elastic_wave" "${common[@]}" "${w[@]}" \
        --vary "scheme.kernel=$kernels_all" --vary "$methods" --vary "bodies.0.spacing=5.0e-5,4.0e-5,2.5e-5" \
        --report wave_speed_relative_error || true ;;
    taylor_bar)
      # experiment Lf/L0 = 0.885, Df = 11.1 mm (1.457 D0); 10, 15 and 20 particles across R
      "$msph" sweep verification/taylor_bar/steel_4340_208.toml --out "$out/taylor_bar" "${common[@]}" \
        --vary "scheme.kernel=$kernels_all" --vary "$methods" \
        --vary "bodies.0.spacing:measurements.0.layer=3.81e-4:3.81e-4,2.54e-4:2.54e-4,1.905e-4:1.905e-4" \
        --report final_length_ratio --report footprint_diameter_ratio || true ;;
    glass_impact)
      # the quick plate (12 mm) to 2 us; steel/glass spacing 30/60, 20/40, 15/30 um; reference:
      # the finest run, classic cubic spline at 10/20 um (distribution 1's spacings)
      g=(--set simulation.end_time=2.0e-6 --set output.series_interval=5.0e-8)
      "$msph" sweep verification/glass_impact/quick.toml --out "$out/glass_impact" "${common[@]}" "${g[@]}" \
        --vary "scheme.kernel=cubic_spline,wendland_c2" --vary "$methods" \
        --vary "bodies.0.spacing:bodies.1.spacing:measurements.0.spacing=3.0e-5:6.0e-5:6.0e-5,2.0e-5:4.0e-5:4.0e-5,1.5e-5:3.0e-5:3.0e-5" \
        --report front_spall_diameter_mm --report back_spall_diameter_mm || true
      # MSPH in its conservative form (scheme.msph_form; the strong form's points above are all
      # stopped by the energy guard): its own sweep, so that the points above are not rerun
      "$msph" sweep verification/glass_impact/quick.toml --out "$out/glass_impact_conservative" "${common[@]}" "${g[@]}" \
        --set scheme.msph_form=conservative --vary "scheme.kernel=cubic_spline,wendland_c2" \
        --vary "scheme.method:scheme.order=msph:1,msph:2" \
        --vary "bodies.0.spacing:bodies.1.spacing:measurements.0.spacing=3.0e-5:6.0e-5:6.0e-5,2.0e-5:4.0e-5:4.0e-5,1.5e-5:3.0e-5:3.0e-5" \
        --report front_spall_diameter_mm --report back_spall_diameter_mm || true
      "$msph" sweep verification/glass_impact/quick.toml --out "$out/glass_impact_reference" "${common[@]}" "${g[@]}" \
        --vary "bodies.0.spacing:bodies.1.spacing:measurements.0.spacing=1.0e-5:2.0e-5:2.0e-5" \
        --report front_spall_diameter_mm --report back_spall_diameter_mm || true ;;
    *) echo "pareto.sh: PROBLEMS: unknown problem '$p' (allowed: elastic_wave taylor_bar glass_impact)" >&2; exit 2 ;;
  esac
done
/usr/bin/python3 verification/pareto/pareto.py "$out"
