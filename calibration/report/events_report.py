#!/usr/bin/python3
"""Histograms of the splash events: the DEM's against events sampled from the fitted model's
[distributions] (docs/distributions.md).

Reads the campaign's results (impacts.csv, ejecta.csv) and the model sample that `splash-calibrate fit
--report DIR` drew into DIR/model-sample (ten events per DEM impact, at the same beds, angles and Froude
numbers, so both histograms pool the same impacts); writes DIR/events_histograms.png and DIR/events.md.
Needs Debian's python3-matplotlib and python3-numpy (scripts/setup installs them).
"""
import argparse
import csv
import json
import math
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from results_io import load_impacts  # noqa: E402  (beside this script)

QUANTITIES = [  # (key, label, bins)
    ("e", "rebound e (speed ratio)", np.linspace(0, 1, 26)),
    ("rebound_angle", "rebound angle (deg)", np.linspace(0, 180, 25)),
    ("n_ej", "ejecta per impact", None),
    ("speed", "ejection speed / sqrt(g d)", np.linspace(0, 20, 41)),
    ("ejection_angle", "ejection angle (deg)", np.linspace(0, 180, 25)),
]


def load(folder):
    """Per (theta, Fr) point, pooled over beds: the values of each quantity."""
    points = defaultdict(lambda: defaultdict(list))
    point_of = {}
    with open(os.path.join(folder, "impacts.csv"), newline="") as f:
        for r in csv.DictReader(f):
            point = (float(r["theta_deg"]), float(r["fr"]))
            point_of[r["id"]] = point
            points[point]["n_ej"].append(int(r["n_ej"]))
            points[point]["rebounded"].append(r["rebound"] == "1")
            if r["rebound"] == "1":
                points[point]["e"].append(float(r["e"]))
                points[point]["rebound_angle"].append(float(r["rebound_angle_deg"]))
                points[point]["rebound_vz"].append(
                    float(r["e"]) * point[1] * math.sin(math.radians(float(r["rebound_angle_deg"]))))
    with open(os.path.join(folder, "ejecta.csv"), newline="") as f:
        for g in csv.DictReader(f):
            p = points[point_of[g["id"]]]
            p["speed"].append(float(g["speed"]))
            p["ejection_angle"].append(float(g["angle_deg"]))
            p["ejection_vz"].append(float(g["vz"]))
    return points


def chosen_points(points):
    """Up to six (theta, Fr): the lowest, a middle and the highest angle, each at the Fr nearest 20 and
    nearest 60 (where impacts eject grains)."""
    thetas = sorted({t for t, _ in points})
    picks = sorted({thetas[0], thetas[len(thetas) // 2], thetas[-1]})
    out = []
    for t in picks:
        frs = sorted(fr for tt, fr in points if tt == t)
        for target in (20.0, 60.0):
            fr = min(frs, key=lambda x: abs(x - target))
            if (t, fr) not in out:
                out.append((t, fr))
    return out


def overlap(a, b, bins):
    """Histogram overlap, sum of min(p_dem, p_model) over the bins: 1 for identical shapes, 0 for disjoint."""
    ha, _ = np.histogram(a, bins=bins)
    hb, _ = np.histogram(b, bins=bins)
    if ha.sum() == 0 or hb.sum() == 0:
        return float("nan")
    return float(np.minimum(ha / ha.sum(), hb / hb.sum()).sum())


def slow_share(values):
    """Share of vertical speeds that cannot lift a grain 1 d, v_z < sqrt(2 g d)."""
    return sum(v < math.sqrt(2.0) for v in values) / len(values) if values else float("nan")


def rise_cut_table(dem, sample):
    """The rise cut at each angle's three lowest Froude numbers: the rebound probability, and the shares
    of rebounds and of ejecta too slow to rise 1 d, in the DEM and in the model's sample."""
    lines = ["", "## Grains that cannot rise 1 d", "",
             "The DEM counts a rebound or an ejectum once the grain rises 1 d, and records its velocity as it "
             "leaves contact; the model's rise cut (docs/distributions.md) draws only ejecta that can rise 1 d "
             "(v_z >= sqrt(2 g d)), where the DEM's ejecta obey it (`rise` in the model file's "
             "[distributions.ejecta]); rebounds have none. "
             "Rebound probability, and the share of rebounds and of ejecta whose recorded or sampled v_z "
             "could not lift them 1 d (DEM / model):", "",
             "| theta (deg) | Fr | rebound probability | slow rebounds | slow ejecta |", "|---|---|---|---|---|"]
    pct = lambda x: f"{100 * x:.0f} %" if x == x else "-"  # noqa: E731 (NaN: no grains)
    for theta in sorted({t for t, _ in dem}):
        for fr in sorted(fr for t, fr in dem if t == theta)[:3]:
            a, b = dem[(theta, fr)], sample[(theta, fr)]
            p_a = sum(a["rebounded"]) / len(a["rebounded"])
            p_b = sum(b["rebounded"]) / len(b["rebounded"])
            lines.append(f"| {theta:g} | {fr:g} | {p_a:.2f} / {p_b:.2f} | {pct(slow_share(a['rebound_vz']))} / "
                         f"{pct(slow_share(b['rebound_vz']))} | {pct(slow_share(a['ejection_vz']))} / "
                         f"{pct(slow_share(b['ejection_vz']))} |")
    every = lambda pts, key: [v for p in pts.values() for v in p[key]]  # noqa: E731
    lines += ["", f"Over every impact: slow rebounds {pct(slow_share(every(dem, 'rebound_vz')))} of the DEM's, "
              f"{pct(slow_share(every(sample, 'rebound_vz')))} of the model's; slow ejecta "
              f"{pct(slow_share(every(dem, 'ejection_vz')))} and {pct(slow_share(every(sample, 'ejection_vz')))}."]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--fit", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--results", action="append", required=True)
    args = ap.parse_args()
    with open(args.fit) as f:
        model = json.load(f)["model"]
    dem = defaultdict(lambda: defaultdict(list))
    for folder in args.results:
        for point, values in load(folder).items():
            for k, v in values.items():
                dem[point][k].extend(v)
    sample = load(os.path.join(args.out, "model-sample"))
    picks = chosen_points(dem)
    rng = np.random.default_rng(1)

    fig, axes = plt.subplots(len(picks), len(QUANTITIES), figsize=(3.0 * len(QUANTITIES), 2.3 * len(picks)),
                             squeeze=False)
    rows = []
    for i, point in enumerate(picks):
        overlaps = []
        for j, (key, label, bins) in enumerate(QUANTITIES):
            ax = axes[i][j]
            a, b = dem[point][key], sample[point][key]
            if bins is None:
                top = max(max(a, default=0), max(b, default=0))
                bins = np.arange(-0.5, top + 1.5, max(1, (top + 1) // 25))
            if a:
                ax.hist(a, bins=bins, density=True, color="0.7", label=f"DEM ({len(a)})")
            if b:
                ax.hist(b, bins=bins, density=True, histtype="step", color="C3", lw=1.5, label="model")
            # The overlap a sample of the DEM's size drawn from the model itself reaches: the noise floor.
            floor = overlap(rng.choice(b, size=len(a), replace=False), b, bins) if 0 < len(a) <= len(b) else float("nan")
            overlaps.append((overlap(a, b, bins), floor))
            if i == len(picks) - 1:
                ax.set_xlabel(label)
            if j == 0:
                ax.set_ylabel(f"probability density\ntheta {point[0]:g} deg, Fr {point[1]:g}", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.legend(fontsize=6)
        rows.append((point, overlaps))
    names = [os.path.basename(os.path.normpath(folder)) for folder in args.results]
    impacts = [r for folder in args.results for r in load_impacts(folder)]
    beds = sorted({(r["co"], r["omega"]) for r in impacts})
    packings = len({r["packing"] for r in impacts})
    fig.suptitle(f"{os.path.basename(model)} against the DEM ({', '.join(names[:3])}{', ...' if len(names) > 3 else ''}; "
                 f"{packings} packing(s); beds pooled: "
                 + ", ".join(f"Co {c:g}, Omega {o:g}" for c, o in beds[:4]) + (", ..." if len(beds) > 4 else "") + ")",
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "events_histograms.png"), dpi=110)

    with open(os.path.join(args.out, "events.md"), "w") as f:
        f.write(f"# Splash events: the DEM against `{os.path.basename(model)}`\n\n")
        f.write("Histograms of the DEM's impacts (grey) and of ten times as many events sampled from the fitted "
                "model's [distributions] at the same beds, angles and Froude numbers (red), pooled over beds: "
                "`events_histograms.png`. The overlap of two histograms is the sum over bins of the smaller of "
                "their probabilities (1: the same shape); beside it, in brackets, the overlap that a sample of the "
                "DEM's size drawn from the model itself reaches with the model (the sampling noise floor: a DEM "
                "overlap near it means the family describes the DEM within what its sample can tell).\n\n")
        f.write("| theta (deg) | Fr | " + " | ".join(label for _, label, _ in QUANTITIES) + " |\n")
        f.write("|---|---|" + "---|" * len(QUANTITIES) + "\n")
        for (theta, fr), overlaps in rows:
            f.write(f"| {theta:g} | {fr:g} | " + " | ".join(f"{o:.2f} ({n:.2f})" for o, n in overlaps) + " |\n")
        f.write("\n![events](events_histograms.png)\n")
        f.write(rise_cut_table(dem, sample))


if __name__ == "__main__":
    main()
