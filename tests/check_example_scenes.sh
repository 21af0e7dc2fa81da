#!/usr/bin/env bash
# Every example scene of the repository (not the recorded runs' scenes under a results/ folder)
# passes `msph check` (validation, particle generation,
# the first neighbour search and time-step vote), and docs/scenes.md is what
# `msph scene-reference` generates now (the reference and the validator cannot drift).
# Usage: check_example_scenes.sh MSPH_EXECUTABLE SOURCE_DIR
set -euo pipefail
msph=$1
src=$2
n=0
while IFS= read -r scene; do
  if ! out=$("$msph" check "$scene" 2>&1); then
    echo "FAIL: msph check $scene"
    echo "$out"
    exit 1
  fi
  n=$((n + 1))
done < <(find "$src/verification" "$src/bench" -type d -name results -prune -o -name '*.toml' ! -name verify.toml -print | sort)
echo "$n example scenes pass msph check"
[ "$n" -ge 15 ] || { echo "FAIL: expected at least 15 example scenes, found $n"; exit 1; }
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$msph" scene-reference --out "$tmp" >/dev/null
if ! diff -u "$src/docs/scenes.md" "$tmp"; then
  echo "FAIL: docs/scenes.md is out of date: run build/apps/msph scene-reference --out docs/scenes.md"
  exit 1
fi
echo "docs/scenes.md is current"
