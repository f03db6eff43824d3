#!/usr/bin/python3
"""Candidate laws for the mean restitution coefficient e of rebounds on wet beds, ranked by how well they
predict points they were not fitted on (the rebound counterpart of ejecta_law_candidates.py).

Eq. 8 gives e = A - B sin(theta) whatever the bed; on cohesive beds the DEM's e falls where the bonds
hold the impactor: a rebounding grain pays the energy of the bridges it breaks. The candidates:
  Eq. 8:             e = A - B sin(theta);
  bond energy:       e^2 = (A - B sin(theta))^2 - c X / Fr^2, with X = Co (Omega / Omega0)^(1/3), the
                     Co and Omega dependence of the bond energy of Eq. 31 (one parameter more);
  bond energy, a, b: the same with X = Co^a (Omega / Omega0)^b (three more);
each clipped at e_min, the least e a rebound can leave with (fitted; a grain below it is captured and
does not count), since e is averaged over rebounds only.
Each law is fitted by least squares over the rebounds (sqrt(rebounds) (point mean - law) per point);
then refitted with one bed (Co, Omega) left out, its point means pooled over packings predicted, and
with one packing left out, its point means predicted. z = (DEM mean - law) / error, the error holding
the DEM mean's standard error and the packings' spread of a point mean (estimated from the training
packings, over the root of the packings behind the mean), as `fit --validate` scores e. Only points with
two rebounds or more and Fr >= 20 are scored (as `fit --validate` does). Prints a Markdown table.

usage: rebound_law_candidates.py RESULTS...   (wet campaigns on several packings, e.g. dem2d-moist's)
"""
import math
import sys
from collections import defaultdict

import numpy as np
from scipy.optimize import least_squares

from law_ranking import gaussian_deviance, print_ranking, shared_by_packings  # beside this script
from results_io import load_impacts

OMEGA0 = 0.01
# name -> parameter names beyond A, B (ln c: the bond-energy coefficient; a, b: its exponents).
CANDIDATES = {
    "Eq. 8 (today's)": [],
    "Eq. 8, clipped at e_min": ["ln e_min"],
    "bond energy, X = Co (Omega/Omega0)^(1/3), no clip": ["ln c"],
    "bond energy, X = Co (Omega/Omega0)^(1/3)": ["ln c", "ln e_min"],
    "bond energy, X = Co^a (Omega/Omega0)^b": ["ln c", "a", "b", "ln e_min"],
}
START = {"A": 0.72, "B": 0.4, "ln c": math.log(0.2), "a": 1.0, "b": 1.0 / 3.0, "ln e_min": math.log(0.1)}
BOUNDS = {"A": (0.0, 1.5), "B": (-1.0, 1.5), "ln c": (math.log(1e-6), math.log(1e3)), "a": (0.0, 3.0),
          "b": (-2.0, 3.0), "ln e_min": (math.log(1e-3), math.log(0.6))}


class Points:
    """Mean e of the rebounds by (packing, Co, Omega, theta, Fr), or pooled over packings; points with
    two rebounds or more."""

    def __init__(self, impacts, pooled):
        groups = defaultdict(list)
        for r in impacts:
            if r["rebound"]:
                groups[(0 if pooled else r["packing"], r["co"], r["omega"], r["theta"], r["fr"])].append(r)
        keys = sorted(k for k, v in groups.items() if len(v) >= 2)
        self.keys = keys
        self.co, self.omega, self.theta, self.fr = (np.array([k[i] for k in keys]) for i in (1, 2, 3, 4))
        es = [np.array([r["e"] for r in groups[k]]) for k in keys]
        self.n = np.array([len(e) for e in es], dtype=float)
        self.mean = np.array([e.mean() for e in es])
        self.se = np.array([e.std(ddof=1) / math.sqrt(len(e)) for e in es])
        self.squares_within = sum(float(((e - e.mean()) ** 2).sum()) for e in es)
        self.packings = np.array([len({r["packing"] for r in groups[k]}) for k in keys], dtype=float)
        self.sin = np.sin(np.radians(self.theta))


def restitution(p, pts):
    """e of the law with parameters p (a dict by name) at the points."""
    e_dry = p["A"] - p["B"] * pts.sin
    if "ln c" in p:
        wet = (pts.co > 0) & (pts.omega > 0)
        omega = np.where(wet, pts.omega, OMEGA0) / OMEGA0
        x = np.where(wet, pts.co ** p.get("a", 1.0) * omega ** p.get("b", 1.0 / 3.0), 0.0)
        e_dry = np.sqrt(np.maximum(e_dry ** 2 - np.exp(p["ln c"]) * x / pts.fr ** 2, 0.0))
    if "ln e_min" in p:
        e_dry = np.maximum(e_dry, np.exp(p["ln e_min"]))
    return e_dry


def fit(extra, pts):
    """Least squares over rebounds, bounded: the parameters (dict) and the sum of squares over rebounds."""
    names = ["A", "B", *extra]
    lower, upper = zip(*(BOUNDS[k] for k in names))

    def residuals(v):
        return np.sqrt(pts.n) * (pts.mean - restitution(dict(zip(names, v)), pts))

    best = None
    for c in (0.01, 0.2, 3.0):
        x0 = np.clip([dict(START, **{"ln c": math.log(c)})[k] for k in names], lower, upper)
        r = least_squares(residuals, x0, bounds=(lower, upper), method="trf", max_nfev=3000)
        if best is None or r.cost < best.cost:
            best = r
    return dict(zip(names, best.x)), 2.0 * best.cost + pts.squares_within


def packing_spread(impacts):
    """sd of one packing's point mean e about the mean over packings, beyond its standard error."""
    shared = shared_by_packings(Points(impacts, pooled=False))
    return math.sqrt(max(0.0, sum(v for v, _ in shared) / len(shared))) if shared else 0.0


def cross_validate(extra, impacts, left_out, pooled):
    """|z| of every point the folds leave out (Fr >= 20); `left_out` maps an impact to its fold."""
    zs = []
    for fold in sorted({left_out(r) for r in impacts}):
        training = [r for r in impacts if left_out(r) != fold]
        test = Points([r for r in impacts if left_out(r) == fold], pooled)
        p, _ = fit(extra, Points(training, pooled=True))
        error = np.sqrt(test.se ** 2 + packing_spread(training) ** 2 / test.packings)
        z = (test.mean - restitution(p, test)) / error
        zs.append(z[test.fr >= 20])
    return np.abs(np.concatenate(zs))


def main():
    impacts = [r for folder in sys.argv[1:] for r in load_impacts(folder)]
    pooled = Points(impacts, pooled=True)
    rebounds = int(pooled.n.sum())
    print(f"{rebounds} rebounds at {len(pooled.keys)} points, {len({(r['co'], r['omega']) for r in impacts})} beds, "
          f"{len({r['packing'] for r in impacts})} packings; left-out points with Fr >= 20 and two rebounds or more.\n")
    def fit_all(extra):
        p, squares = fit(extra, pooled)
        return p, gaussian_deviance(squares, rebounds)

    print_ranking(CANDIDATES, impacts, fit_all,
                  lambda extra, fold_of, pooled_points: cross_validate(extra, impacts, fold_of, pooled_points), "rebound")


if __name__ == "__main__":
    main()
