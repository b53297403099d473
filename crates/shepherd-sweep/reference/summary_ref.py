"""Reference values of tests/summary.rs, computed independently of the Rust code: Wilson by its
formula with scipy's normal quantile, descriptives by numpy (linear quantiles, ddof=1), the
bootstrap by shepherd-stats' Python reimplementation (reference/bootstrap_ref.py), the run_seed
derivation (SplitMix64) by hand, Mann-Whitney U by scipy (method='auto', two-sided), A12 by
pair counts, Holm by hand (statsmodels' multipletests(method='holm') rule).

    python3 -m venv /tmp/venv-sum && /tmp/venv-sum/bin/pip install scipy numpy
    /tmp/venv-sum/bin/python crates/shepherd-sweep/reference/summary_ref.py
"""
import math
import os
import sys

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../shepherd-stats/reference"))
from bootstrap_ref import bootstrap_mean_ci  # noqa: E402

M64 = (1 << 64) - 1

# The runs of tests/summary.rs: (policy, flock.n, steps, successes); cell 5 has no row.
CELLS = [
    ("strombom", 10, [310, 295, 402, 288, 350, 500], [1, 1, 1, 1, 1, 0]),
    ("strombom", 20, [330, 341, 298, 315, 322, 360], [1] * 6),
    ("unswdst", 10, [281, 290, 276, 301, 284, 279], [1] * 6),
    ("unswdst", 20, [500] * 6, [0] * 6),
    ("unswdst1", 10, [240, 251, 238, 290, 245, 500], [1, 1, 1, 1, 1, 0]),
]
SEED, RUNS = 7, 6


def run_seed(base, index):
    z = (base + ((index + 1) * 0x9E3779B97F4A7C15)) & M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def wilson(k, n):
    z = stats.norm.ppf(0.975)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


for cell, (policy, n, steps, ok) in enumerate(CELLS):
    good = np.array([s for s, o in zip(steps, ok) if o], dtype=float)
    lo, hi = wilson(sum(ok), len(ok))
    line = f"cell {cell} {policy} n={n}: rate {sum(ok) / len(ok)!r} wilson ({float(lo)!r}, {float(hi)!r})"
    seed = run_seed(run_seed(SEED, cell), RUNS)
    line += f" boot_seed {seed}"
    if len(good):
        q1, med, q3 = np.quantile(good, [0.25, 0.5, 0.75])
        ci = bootstrap_mean_ci(list(good), 10_000, 0.95, seed)
        line += (f" mean {float(good.mean())!r} std {float(good.std(ddof=1))!r}"
                 f" median {float(med)!r} iqr {float(q3 - q1)!r}"
                 f" ci ({float(ci[0])!r}, {float(ci[1])!r})")
    allv = np.array(steps, dtype=float)
    line += f" all_mean {float(allv.mean())!r} all_median {float(np.median(allv))!r}"
    print(line)

# Comparisons: every pair within each flock.n, in cell order.
pairs = [(0, 2), (0, 4), (2, 4), (1, 3)]
ps = []
for a, b in pairs:
    x, y = CELLS[a][2], CELLS[b][2]
    r = stats.mannwhitneyu(x, y, alternative="two-sided", method="auto")
    gt = sum(1 for u in x for v in y if u > v)
    eq = sum(1 for u in x for v in y if u == v)
    a12 = (gt + 0.5 * eq) / (len(x) * len(y))
    ps.append(r.pvalue)
    print(f"{a} vs {b}: U {float(r.statistic)!r} p {float(r.pvalue)!r} a12 {a12!r}")
order = sorted(range(len(ps)), key=lambda i: ps[i])
m, running, holm = len(ps), 0.0, [0.0] * len(ps)
for rank, i in enumerate(order):
    running = max(running, min(1.0, (m - rank) * ps[i]))
    holm[i] = running
print("holm", [float(h) for h in holm])
