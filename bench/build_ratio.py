#!/usr/bin/python3
"""Two builds of bench_glass_axisymmetric against each other, as paired rounds (a speed-up's size).

A change to a hot loop is worth a few per cent, and this machine's speed drifts by 5-10 % from
minute to minute (bench/README.md), so a speed-up is measured as msph_cost_ratio.py measures the
MSPH / classic ratio: each round runs the old and the new build once on each case, one after
the other (which runs first alternates from round to round), and the round's speed-up is
new / old particle-steps per second. Reported per case and thread count: every round's speed-up,
their median, and the order-statistic interval for the median (msph_cost_ratio.median_interval).
A speed-up is shown at that confidence when the interval lies above 1.

Usage: bench/build_ratio.py --old PATH --new PATH [--case "ARGS" ...] [--rounds R] [--n N]
                            [--steps S] [--threads T ...] [--pin] [--level L]
ARGS: bench_glass_axisymmetric options of one case, e.g. "--method msph --order 2 --form strong";
default: classic, MSPH-1 conservative, MSPH-2 conservative and MSPH-2 strong.
Not a test: a benchmark (bench/README.md). Build the old commit's bench in a second build folder,
e.g. git worktree add /tmp/old OLD && cmake -S /tmp/old -B /tmp/old/build -DCMAKE_BUILD_TYPE=Release
&& cmake --build /tmp/old/build --target bench_glass_axisymmetric.
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from msph_cost_ratio import bad_input, median_interval, particle_steps_per_second  # noqa: E402

DEFAULT_CASES = [
    "--method classic",
    "--method msph --order 1 --form conservative",
    "--method msph --order 2 --form conservative",
    "--method msph --order 2 --form strong",
]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--old", required=True, help="the reference build's bench_glass_axisymmetric")
    p.add_argument("--new", required=True, help="the candidate build's bench_glass_axisymmetric")
    p.add_argument("--case", action="append", help="one case's options (repeatable)")
    p.add_argument("--rounds", type=int, default=9)
    p.add_argument("--n", default="1e5")
    p.add_argument("--steps", type=int, default=20)
    p.add_argument("--threads", type=int, nargs="+", default=[1])
    p.add_argument("--pin", action="store_true")
    p.add_argument("--level", type=float, default=0.95)
    a = p.parse_args()
    if a.rounds < 1 or a.steps < 1 or not 0.0 < a.level < 1.0 or min(a.threads) < 1:
        bad_input("build_ratio: --rounds and --steps must be >= 1, --threads >= 1, --level in (0, 1)")
    for path in (a.old, a.new):
        if not os.access(path, os.X_OK):
            bad_input(f"build_ratio: {path} is not an executable benchmark")
    cases = a.case or DEFAULT_CASES

    speed = {(c, t, b): [] for c in cases for t in a.threads for b in ("old", "new")}
    for r in range(a.rounds):
        builds = [("old", a.old), ("new", a.new)] if r % 2 == 0 else [("new", a.new), ("old", a.old)]
        for t in a.threads:
            for c in cases:
                for b, path in builds:
                    speed[(c, t, b)].append(particle_steps_per_second(path, a.n, a.steps, t, c.split(), a.pin))
        print(f"round {r + 1}/{a.rounds}: " + ", ".join(
            f"[{c}] {t}T {speed[(c, t, 'new')][-1] / speed[(c, t, 'old')][-1]:.3f}"
            for c in cases for t in a.threads), flush=True)

    print(f"\n{a.n} particles, {a.steps} steps, {a.rounds} rounds; speed-up = new / old particle-steps/s "
          f"within each round\nold: {a.old}\nnew: {a.new}\n")
    print(f"| case | threads | per round | median | {a.level:.0%} interval of the median (coverage) | "
          "old median, particle-steps/s |")
    print("|---|---|---|---|---|---|")
    for c in cases:
        for t in a.threads:
            old, new = speed[(c, t, "old")], speed[(c, t, "new")]
            ratios = [n / o for n, o in zip(new, old)]
            iv = median_interval(ratios, a.level)
            iv_text = f"{iv[0]:.3f}-{iv[1]:.3f} ({iv[2]:.1%})" if iv else "too few rounds"
            print(f"| `{c}` | {t} | {' / '.join(f'{x:.3f}' for x in ratios)} | "
                  f"**{statistics.median(ratios):.3f}** | {iv_text} | {statistics.median(old):.4g} |")


if __name__ == "__main__":
    main()
