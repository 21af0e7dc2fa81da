#!/usr/bin/python3
"""MSPH's cost per step against classic SPH's (issue #8: MSPH-2 at most 2x), as paired rounds.

This machine's speed drifts by 5-10 % from minute to minute (bench/README.md), so one run of each
method, or the fastest of several, gives a ratio that moves by as much as the margin we are
asked about. Here each round runs every method once, one after the other, on the same scene
(bench_glass_axisymmetric: the 2D axisymmetric glass impact), and its ratio t_msph / t_classic
per particle-step is taken within the round, where the drift is smallest. The order of the
methods rotates from round to round, so no method always runs first. Reported per method and
thread count: every round's ratio, their median, and a distribution-free confidence interval
for the median from the order statistics (the rounds' ratios taken as independent draws: the
k-th smallest to the (n+1-k)-th smallest, with k the largest for which the binomial(n, 1/2)
coverage is at least the level asked; W.J. Conover, Practical Nonparametric Statistics, 3rd ed.,
1999, section 3.2). A target "at most 2x" is met with this confidence when the interval's upper
end is below 2.

Usage: bench/msph_cost_ratio.py [--bench PATH] [--rounds R] [--n N] [--steps S]
                                [--threads T ...] [--pin] [--level L]
--pin runs the 1-thread cases pinned to core 0 (taskset). Not a test: a benchmark (bench/README.md).
"""
import argparse
import math
import statistics
import subprocess
import sys

# The cases: the reference first; each other is divided by it.
CASES = [
    ("classic", ["--method", "classic"]),
    ("MSPH-2 conservative", ["--method", "msph", "--order", "2", "--form", "conservative"]),
    ("MSPH-2 strong", ["--method", "msph", "--order", "2", "--form", "strong"]),
]


def particle_steps_per_second(bench, n, steps, threads, extra, pin):
    """One run of the benchmark; its particle-steps per second (the table's fifth column)."""
    cmd = [bench, str(n), "--steps", str(steps), "--threads", str(threads), "--repeat", "1"] + extra
    if pin and threads == 1:
        cmd = ["taskset", "-c", "0"] + cmd
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = [line for line in out.splitlines() if line.startswith("| ") and line[2].isdigit()]
    if len(rows) != 1:
        sys.exit(f"msph_cost_ratio: expected one result row from {' '.join(cmd)}, got:\n{out}")
    return float(rows[0].split("|")[5])


def bad_input(message):
    """One line on standard error and exit status 2, as for any bad input (README.md)."""
    print(message, file=sys.stderr)
    sys.exit(2)


def median_interval(values, level):
    """(low, high, coverage): the order-statistic interval for the median (see the header)."""
    x = sorted(values)
    n = len(x)
    best = None
    for k in range(1, n // 2 + 1):
        # P(x_(k) <= median <= x_(n+1-k)) = 1 - 2 P(Binomial(n, 1/2) <= k - 1)
        tail = sum(math.comb(n, i) for i in range(k)) / 2.0**n
        coverage = 1.0 - 2.0 * tail
        if coverage >= level:
            best = (x[k - 1], x[n - k], coverage)
    return best


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bench", default="build/bench/bench_glass_axisymmetric")
    p.add_argument("--rounds", type=int, default=11)
    p.add_argument("--n", default="1e5")
    p.add_argument("--steps", type=int, default=40)
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--pin", action="store_true")
    p.add_argument("--level", type=float, default=0.95)
    a = p.parse_args()
    if a.rounds < 1 or a.steps < 1 or not 0.0 < a.level < 1.0 or min(a.threads) < 1:
        bad_input("msph_cost_ratio: --rounds and --steps must be >= 1, --threads >= 1, --level in (0, 1)")

    speed = {(name, t): [] for name, _ in CASES for t in a.threads}
    for r in range(a.rounds):
        for t in a.threads:
            order = CASES[r % len(CASES):] + CASES[:r % len(CASES)]  # rotated each round
            for name, extra in order:
                speed[(name, t)].append(particle_steps_per_second(a.bench, a.n, a.steps, t, extra, a.pin))
        print(f"round {r + 1}/{a.rounds}: " + ", ".join(
            f"{name} {t}T {speed[(name, t)][-1]:.4g}" for name, _ in CASES for t in a.threads), flush=True)

    print(f"\n{a.n} particles, {a.steps} steps, {a.rounds} rounds; cost ratio = classic particle-steps/s "
          f"over the method's, within each round\n")
    print(f"| method | threads | per round | median | {a.level:.0%} interval of the median (coverage) | "
          "best against best |")
    print("|---|---|---|---|---|---|")
    ref = CASES[0][0]
    for name, _ in CASES[1:]:
        for t in a.threads:
            ratios = [c / m for c, m in zip(speed[(ref, t)], speed[(name, t)])]
            iv = median_interval(ratios, a.level)
            iv_text = f"{iv[0]:.3f}-{iv[1]:.3f}x ({iv[2]:.1%})" if iv else "too few rounds"
            best = max(speed[(ref, t)]) / max(speed[(name, t)])
            print(f"| {name} | {t} | {' / '.join(f'{x:.2f}' for x in ratios)} | "
                  f"**{statistics.median(ratios):.3f}x** | {iv_text} | {best:.3f}x |")
    print()
    for t in a.threads:
        v = speed[(ref, t)]
        print(f"{ref}, {t} thread(s): median {statistics.median(v):.4g}, range {min(v):.4g}-{max(v):.4g} "
              "particle-steps/s")


if __name__ == "__main__":
    main()
