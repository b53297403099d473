"""The reference values of shepherd-stats' unit tests, from scipy, numpy and statsmodels.

    python3 -m venv /tmp/venv-stats && /tmp/venv-stats/bin/pip install scipy numpy statsmodels
    /tmp/venv-stats/bin/python crates/shepherd-stats/reference/scipy_ref.py

The tests' comments name the versions the values came from (scipy 1.17.1, numpy 2.4.6,
statsmodels 0.15.0).
"""
import numpy as np
import scipy
import statsmodels
from scipy import special, stats
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.proportion import proportion_confint

print("scipy", scipy.__version__, "numpy", np.__version__, "statsmodels", statsmodels.__version__)

print("\n# normal: norm.sf(z); sqrt(2) * erfinv(c)")
for z in [0.0, 1.5, -2.0, 5.0, 10.0, -0.3]:
    print(z, repr(float(stats.norm.sf(z))))
for c in [0.95, 0.99, 0.5, 0.9, 1e-6, 0.999999999]:
    print(c, repr(float(np.sqrt(2) * special.erfinv(c))))

print("\n# wilson: proportion_confint(k, n, alpha=1-c, method='wilson')")
for k, n, c in [(0, 10, .95), (3, 10, .95), (10, 10, .95), (1, 1, .95), (17, 50, .95),
                (7, 20, .90), (999, 1000, .99)]:
    lo, hi = proportion_confint(k, n, alpha=1 - c, method="wilson")
    print(k, n, c, repr(float(lo)), repr(float(hi)))

print("\n# descriptives: mean, std(ddof=1), quantile(a, [.25, .5, .75])")
for a in [[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0], [2.5], [10.0, 20.0],
          [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1],
          [-5.0, 7.25, 3.5, 3.5, 100.0, -0.125, 42.0]]:
    a = np.array(a)
    std = repr(float(a.std(ddof=1))) if len(a) > 1 else None
    print(list(a), repr(float(a.mean())), std, [repr(float(q)) for q in np.quantile(a, [.25, .5, .75])])

MWU = [
    ("exact 5x4", [19.0, 22.0, 16.0, 29.0, 24.0], [20.0, 11.0, 17.0, 12.0]),
    ("exact 3x20", [3.5, 8.25, 12.5], [float(v) for v in range(1, 21)] ),
    ("exact middle", [1.0, 4.0], [2.0, 3.0]),
    ("exact 1x1", [2.0], [1.0]),
    ("exact 8x30", [5.5, 9.5, 14.5, 20.5, 21.5, 25.5, 28.5, 29.5], [float(v) for v in range(30)]),
    ("exact extreme 8x30", [float(v) for v in range(100, 108)], [float(v) for v in range(30)]),
    ("normal 9x9", [1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5],
     [3.0, 5.0, 7.0, 9.0, 11.0, 13.0, 15.0, 17.0, 19.0]),
    ("normal 10x12", [0.8, 2.3, 4.1, 5.0, 5.9, 7.7, 8.2, 9.6, 10.4, 12.9],
     [1.1, 3.3, 6.2, 6.8, 11.1, 11.7, 13.2, 13.9, 14.5, 15.8, 16.3, 17.0]),
    ("normal ties 5x4", [1.0, 2.0, 2.0, 3.0, 5.0], [2.0, 4.0, 5.0, 6.0]),
    ("normal ties 12x9", [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0, 5.0, 8.0],
     [9.0, 7.0, 9.0, 3.0, 2.0, 3.0, 8.0, 4.0, 6.0]),
    ("all equal", [4.0, 4.0, 4.0], [4.0, 4.0]),
]
print("\n# mannwhitneyu(x, y, alternative='two-sided') (method='auto', use_continuity=True)")
for name, x, y in MWU:
    r = stats.mannwhitneyu(x, y, alternative="two-sided")
    a = stats.mannwhitneyu(x, y, alternative="two-sided", method="asymptotic")
    print(name, repr(float(r.statistic)), repr(float(r.pvalue)), "asymptotic:", repr(float(a.pvalue)))

print("\n# A12 = P(X > Y) + 0.5 P(X = Y), by counting pairs")
for name, x, y in MWU:
    gt = sum(1 for a in x for b in y if a > b)
    eq = sum(1 for a in x for b in y if a == b)
    print(name, repr((gt + 0.5 * eq) / (len(x) * len(y))))

print("\n# multipletests(p, method='holm')[1]")
for p in [[0.01, 0.04, 0.03, 0.005], [0.2, 0.5, 0.01, 0.01, 0.9, 0.04], [0.03], [0.5, 0.6, 0.7]]:
    print(p, [repr(float(v)) for v in multipletests(p, method="holm")[1]])
