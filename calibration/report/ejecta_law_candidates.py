#!/usr/bin/python3
"""Candidate laws for the mean ejecta count on wet beds, N_ej(Fr, theta, Co, Omega), ranked by how well
they predict impacts they were not fitted on. Each law is fitted by Poisson maximum likelihood over
every impact (the deviance, as `splash-calibrate fit` fits the combined law), the rebound e(theta) =
A - B sin(theta) from the same impacts; then refitted with one bed left out (its point means pooled
over packings predicted) and with one packing left out (its point means predicted). z = (DEM mean -
law) / error, the error holding the DEM mean's standard error and the packings' spread of a point mean
(relative, estimated from the training packings, over the root of the packings behind the mean), as
`fit --validate` scores them. Prints a Markdown table: each law's parameters, AIC (Poisson deviance
plus twice the parameters) against the paper's form, and the shares of left-out points with Fr >= 20
within |z| <= 1 and 2, and the worst |z|.

The laws, all N_ej = N0 Fr_c g(Fr / Fr_c) with N0 = alpha (1 - e^2) f_N(Co, Omega) and
Fr_c = Fr_c0 f_F(Co, Omega) (1 - e^2)^-gamma (docs/theory.md):
  g: the hinge max(0, x - 1) of Eq. 10, or its smooth onset w softplus((x - 1) / w), shifted to 0 at x = 0,
     its width w relative to Fr_c or to the cohesionless threshold Fr_c0 (1 - e^2)^-gamma;
  f: the paper's clipped power laws (Eqs. 22-23) with one break or N0's own, or the smooth broken power
     laws f_F = 1 + X_F, f_N = 1 / (1 + X_N), X = (Co / Co_c)^beta (Omega / Omega0)^delta;
  gamma: 0 (the paper's angle-free threshold), 1/2 (a threshold on the energy the bed takes,
     (1 - e^2) Fr^2) or fitted;
  kappa: 0, or the bonds' part of the threshold, Fr_c0 (f_F - 1), with its own angle exponent,
     Fr_c = Fr_c0 [(1 - e^2)^-gamma + (f_F - 1) (1 - e^2)^(kappa - gamma)] (EjectaLaw).
Bounded as the calibration bounds them: exponents >= 0 (cohesion neither raises N0 nor lowers Fr_c),
breaks at or above the smallest wet Co (below it no bed resolves them).

usage: ejecta_law_candidates.py RESULTS...   (wet campaigns on several packings, e.g. dem2d-moist's)
"""
import math
import sys
from collections import defaultdict

import numpy as np
from scipy.optimize import least_squares

from law_ranking import print_ranking, shared_by_packings  # beside this script
from results_io import load_impacts

OMEGA0 = 0.01
SMALLEST_MEAN = 1e-3  # a law's mean below it counts as it (as the calibration's deviance does)
# name -> (onset, cohesion form, gamma, kappa): onset "hinge", "smooth" (width relative to Fr_c) or
# "smooth, cohesionless width"; cohesion "one break", "two breaks", "smooth"; gamma 0, 0.5 or None
# (fitted); kappa fitted (True) or 0.
CANDIDATES = {
    "paper: Eqs. 22-24, one break": ("hinge", "one break", 0.0, False),
    "N0's own break (dem2d-moist 0.1)": ("hinge", "two breaks", 0.0, False),
    "+ smooth onset": ("smooth", "two breaks", 0.0, False),
    "smooth power laws": ("hinge", "smooth", 0.0, False),
    "smooth onset, smooth power laws": ("smooth", "smooth", 0.0, False),
    "smooth onset, smooth power laws, gamma = 1/2": ("smooth", "smooth", 0.5, False),
    "smooth onset, smooth power laws, gamma fitted": ("smooth", "smooth", None, False),
    "... the onset's width of the cohesionless threshold": ("smooth, cohesionless width", "smooth", None, False),
    "... the bonds' threshold angle shift kappa": ("smooth", "smooth", None, True),
    "... both: dem2d-moist": ("smooth, cohesionless width", "smooth", None, True),
}


class Points:
    """Point means of the impacts, by (packing, Co, Omega, theta, Fr), or pooled over packings."""

    def __init__(self, impacts, pooled):
        groups = defaultdict(list)
        for r in impacts:
            groups[(0 if pooled else r["packing"], r["co"], r["omega"], r["theta"], r["fr"])].append(r)
        keys = sorted(groups)
        self.keys = keys
        self.co, self.omega, self.theta, self.fr = (np.array([k[i] for k in keys]) for i in (1, 2, 3, 4))
        counts = [np.array([r["n_ej"] for r in groups[k]], dtype=float) for k in keys]
        self.n = np.array([len(c) for c in counts], dtype=float)
        self.mean = np.array([c.mean() for c in counts])
        self.se = np.array([c.std(ddof=1) / math.sqrt(len(c)) if len(c) > 1 else 0.0 for c in counts])
        self.packings = np.array([len({r["packing"] for r in groups[k]}) for k in keys], dtype=float)
        self.sin = np.sin(np.radians(self.theta))


def rebound_law(impacts):
    """(A, B) of e = A - B sin(theta), least squares over the rebounds."""
    s = np.array([math.sin(math.radians(r["theta"])) for r in impacts if r["rebound"]])
    e = np.array([r["e"] for r in impacts if r["rebound"]])
    slope, intercept = np.polyfit(s, e, 1)
    return intercept, -slope


def parameter_names(candidate):
    onset, cohesion, gamma, kappa = candidate
    names = ["ln Fr_c0", "ln alpha", "ln Co_c0", "beta_Frc", "beta_N0", "delta_Frc", "delta_N0"]
    if cohesion != "one break":
        names.append("ln Co_c0_N0")
    if onset != "hinge":
        names.append("ln w")
    if gamma is None:
        names.append("gamma")
    if kappa:
        names.append("kappa")
    return names


def softplus(x):
    return np.where(x > 30.0, x, np.log1p(np.exp(np.minimum(x, 30.0))))


def ejecta(candidate, p, pts, rebound):
    """N_ej of the law with parameters p (a dict by name) at the points."""
    onset, cohesion, gamma, _ = candidate
    a, b = rebound
    energy = np.clip(1.0 - (a - b * pts.sin) ** 2, 1e-12, None)
    wet = (pts.co > 0) & (pts.omega > 0)
    ln_co = np.log(np.where(wet, pts.co, 1.0))
    ln_omega = np.log(np.where(wet, pts.omega, OMEGA0) / OMEGA0)
    ln_break_n0 = p.get("ln Co_c0_N0", p["ln Co_c0"])
    x_f = np.exp(p["beta_Frc"] * (ln_co - p["ln Co_c0"]) + p["delta_Frc"] * ln_omega)
    x_n = np.exp(p["beta_N0"] * (ln_co - ln_break_n0) + p["delta_N0"] * ln_omega)
    if cohesion == "smooth":
        f_f, f_n = 1.0 + x_f, 1.0 / (1.0 + x_n)
    else:
        f_f, f_n = np.maximum(1.0, x_f), np.minimum(1.0, 1.0 / x_n)
    f_f, f_n = np.where(wet, f_f, 1.0), np.where(wet, f_n, 1.0)
    g = 0.5 if gamma == 0.5 else p.get("gamma", 0.0)
    cohesionless = np.exp(p["ln Fr_c0"]) * energy ** -g
    fr_c = cohesionless * (1.0 + (f_f - 1.0) * energy ** p.get("kappa", 0.0))
    n0 = np.exp(p["ln alpha"]) * energy * f_n
    if onset == "hinge":
        return n0 * np.maximum(0.0, pts.fr - fr_c)
    scale = np.exp(p["ln w"]) * (cohesionless if onset == "smooth, cohesionless width" else fr_c)
    return n0 * scale * (softplus((pts.fr - fr_c) / scale) - softplus(-fr_c / scale))


START = {"ln Fr_c0": math.log(15.0), "ln alpha": math.log(0.5), "ln Co_c0": math.log(5.0), "beta_Frc": 0.1,
         "beta_N0": 0.5, "delta_Frc": 0.05, "delta_N0": 0.2, "ln Co_c0_N0": math.log(5.0), "ln w": math.log(0.3),
         "gamma": 0.5, "kappa": 0.0}


def bounds(name, co_floor):
    if name in ("ln Co_c0", "ln Co_c0_N0"):
        return math.log(co_floor), math.log(1e5)
    return {"ln Fr_c0": (0.0, math.log(300.0)), "ln alpha": (math.log(1e-3), math.log(10.0)), "ln w": (math.log(0.01), math.log(3.0)),
            "gamma": (0.0, 3.0), "kappa": (-5.0, 5.0)}.get(name, (0.0, 5.0))


def deviance_residuals(pts, mu):
    """Signed roots of each point's Poisson deviance over its impacts, 2 n (y ln(y / mu) - (y - mu)) at
    the point mean y: their squares sum to the impacts' deviance less a constant of the data."""
    mu = np.maximum(mu, SMALLEST_MEAN)
    y = pts.mean
    deviance = 2.0 * pts.n * (np.where(y > 0, y * np.log(np.maximum(y, 1e-300) / mu), 0.0) - (y - mu))
    return np.sign(y - mu) * np.sqrt(np.maximum(deviance, 0.0))


def fit(candidate, pts, rebound):
    """Poisson maximum likelihood over impacts (deviance_residuals), bounded, from a grid of starts: the
    parameters (dict) and the deviance less a constant of the data."""
    names = parameter_names(candidate)
    co_floor = pts.co[(pts.co > 0) & (pts.omega > 0)].min()
    lower, upper = zip(*(bounds(k, co_floor) for k in names))

    def residuals(v):
        r = deviance_residuals(pts, ejecta(candidate, dict(zip(names, v)), pts, rebound))
        return np.nan_to_num(r, nan=1e6, posinf=1e6, neginf=-1e6)  # a trial step beyond any sensible law

    best = None
    for fr_c0 in (10.0, 20.0, 30.0):
        for co_c in (1.0, 5.0, 30.0):
            start = dict(START, **{"ln Fr_c0": math.log(fr_c0), "ln Co_c0": math.log(co_c), "ln Co_c0_N0": math.log(co_c)})
            x0 = np.clip([start[k] for k in names], lower, upper)
            try:
                r = least_squares(residuals, x0, bounds=(lower, upper), method="trf", max_nfev=2000)
            except (ValueError, FloatingPointError):
                continue
            if best is None or r.cost < best.cost:
                best = r
    return dict(zip(names, best.x)), 2.0 * best.cost


def packing_spread(impacts):
    """Relative sd of one packing's point mean about the mean over packings, beyond its standard error."""
    shared = shared_by_packings(Points(impacts, pooled=False))
    between, scale = sum(v for v, _ in shared), sum(m * m for _, m in shared)
    return math.sqrt(max(0.0, between / scale)) if scale > 0 else 0.0


def z_scores(pts, predicted, spread):
    error = np.where(pts.se > 0, pts.se, np.sqrt(np.maximum(predicted, 1e-12) / pts.n))
    error = np.sqrt(error ** 2 + (spread * predicted) ** 2 / pts.packings)
    return (pts.mean - predicted) / error


def cross_validate(candidate, impacts, left_out, pooled):
    """z of every point the folds leave out (Fr >= 20); `left_out` maps an impact to its fold."""
    zs = []
    for fold in sorted({left_out(r) for r in impacts}):
        training = [r for r in impacts if left_out(r) != fold]
        test = Points([r for r in impacts if left_out(r) == fold], pooled)
        rebound = rebound_law(training)
        p, _ = fit(candidate, Points(training, pooled=True), rebound)
        z = z_scores(test, ejecta(candidate, p, test, rebound), packing_spread(training))
        zs.append(z[test.fr >= 20])
    return np.abs(np.concatenate(zs))


def main():
    impacts = [r for folder in sys.argv[1:] for r in load_impacts(folder)]
    pooled = Points(impacts, pooled=True)
    rebound = rebound_law(impacts)
    print(f"{len(impacts)} impacts, {len({(r['co'], r['omega']) for r in impacts})} beds, "
          f"{len({r['packing'] for r in impacts})} packings; left-out points with Fr >= 20.\n")
    print_ranking(CANDIDATES, impacts, lambda c: fit(c, pooled, rebound),
                  lambda c, fold_of, pooled_points: cross_validate(c, impacts, fold_of, pooled_points), "impact")


if __name__ == "__main__":
    main()
