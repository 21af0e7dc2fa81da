#!/usr/bin/env bash
# Peak memory per particle of the 2D axisymmetric glass impact (issue #8: under 1 KB in 2D):
# distribution 1 (100,988 particles) and the same plate three times as wide (300,988), 3 steps
# each (the set-up, the t = 0 snapshot, three steps with a neighbour rebuild, the final snapshot),
# peak resident memory from summary.json (getrusage). Prints both totals and the marginal bytes per
# particle between them, which leave out the fixed part (the executable, its libraries, the
# OpenMP threads' stacks: about 16 MiB). Usage: bench/memory_per_particle.sh [--set key=value ...]
# (e.g. --set scheme.neighbour_skin=0, --set scheme.method=msph). See bench/README.md.
set -euo pipefail
cd "$(dirname "$0")/.."
msph=build/apps/msph
scene=verification/glass_impact/distribution_1.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A mib n
for width in 2.0e-2 6.0e-2; do
  clamp=$(awk -v w="$width" 'BEGIN { printf "%.6e", w - 4.0e-5 }')
  "$msph" run "$scene" --out "$tmp/$width" --max-steps 3 --threads 2 --quiet \
    --set "bodies.1.upper=[$width,0.0]" --set "boundaries.0.lower=[$clamp,-1.0]" "$@"
  mib[$width]=$(sed -n 's/.*"peak_memory_MiB": *\([0-9.eE+-]*\).*/\1/p' "$tmp/$width/summary.json")
  n[$width]=$(sed -n 's/.*"particles": *\([0-9]*\).*/\1/p' "$tmp/$width/summary.json" | head -1)
  awk -v m="${mib[$width]}" -v p="${n[$width]}" \
    'BEGIN { printf "%9d particles: peak %8.1f MiB, %6.0f bytes per particle\n", p, m, m * 1048576 / p }'
done
awk -v m1="${mib[2.0e-2]}" -v m2="${mib[6.0e-2]}" -v n1="${n[2.0e-2]}" -v n2="${n[6.0e-2]}" \
  'BEGIN { printf "marginal: %.0f bytes per particle (target: under 1024 in 2D)\n", (m2 - m1) * 1048576 / (n2 - n1) }'
