#!/usr/bin/python3
"""A model against campaigns it was not fitted on: each point (packing, Co, Omega, theta, Fr) of the
folders, one packing's mean N_ej and e against the model's prediction with its bed band (`splash eval
--uncertainty`: the band of one bed realisation's mean, docs/theory.md "Two bands"), z = (DEM mean -
model) / sqrt(se^2 + bed_sd^2); e where two impactors or more rebounded. Prints Markdown: the shares within |z| <= 1 and 2 and the worst |z|,
by angle, then every point.

    /usr/bin/python3 calibration/report/model_check.py --splash build/release/src/splash \\
        --model dem2d-moist results/paper-sec4-threshold-angles > docs/reproduction/sec4/threshold-angles-check.md
"""
import argparse
import collections
import csv
import io
import math
import subprocess

from results_io import load_impacts, mean_se


def predictions(splash, model, co, omega, frs, thetas):
    """(fr, theta) -> the CLI's row at this bed, for every combination."""
    out = subprocess.run(
        [splash, "eval", "--model", model, "--co", repr(co), "--omega", repr(omega),
         "--fr", ",".join(repr(f) for f in frs), "--theta", ",".join(repr(t) for t in thetas),
         "--uncertainty", "--format", "csv", "--range-policy", "extrapolate"],
        check=True, capture_output=True, text=True).stdout
    rows = csv.DictReader(line for line in io.StringIO(out) if not line.startswith("#"))  # the provenance line
    return {(float(r["Fr"]), float(r["theta_deg"])): r for r in rows}


def score(zs):
    a = [abs(z) for z in zs if math.isfinite(z)]
    if not a:
        return "-", "-", "-", 0
    return (f"{100 * sum(x <= 1 for x in a) / len(a):.0f} %", f"{100 * sum(x <= 2 for x in a) / len(a):.0f} %",
            f"{max(a):.1f}", len(a))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--splash", required=True, help="the splash CLI")
    ap.add_argument("--model", required=True, help="built-in model name or model file")
    ap.add_argument("folders", nargs="+", help="results folders (impacts.csv)")
    args = ap.parse_args()

    points = collections.defaultdict(list)
    for folder in args.folders:
        for r in load_impacts(folder):
            points[(r["packing"], r["co"], r["omega"], r["theta"], r["fr"])].append(r)
    beds = collections.defaultdict(set)
    for (_, co, omega, theta, fr) in points:
        beds[(co, omega)].add((fr, theta))
    model_rows = {}
    for (co, omega), pts in beds.items():
        rows = predictions(args.splash, args.model, co, omega, sorted({p[0] for p in pts}), sorted({p[1] for p in pts}))
        for (fr, theta), row in rows.items():
            model_rows[(co, omega, theta, fr)] = row

    table, by_angle = [], collections.defaultdict(lambda: ([], []))
    for key in sorted(points):
        packing, co, omega, theta, fr = key
        impacts, row = points[key], model_rows[(co, omega, theta, fr)]
        n, n_se = mean_se([r["n_ej"] for r in impacts])
        rebounds = [r["e"] for r in impacts if r["rebound"]]
        # A mean e needs two rebounds for its standard error, as the fit's cross-validation asks.
        e, e_se = mean_se(rebounds) if len(rebounds) >= 2 else (math.nan, math.nan)
        n_model, n_band = float(row["N_ej"]), float(row["N_ej_bed_sd"])
        e_model, e_band = float(row["e"]), float(row["e_bed_sd"])
        z_n = (n - n_model) / math.hypot(n_se, n_band)
        z_e = (e - e_model) / math.hypot(e_se, e_band) if math.isfinite(e) else math.nan
        table.append((packing, co, omega, theta, fr, len(impacts), n, n_se, n_model, n_band, z_n, e, e_se, e_model, e_band, z_e))
        for group in (theta, "all"):
            if fr >= 20:
                by_angle[group][0].append(z_n)
                by_angle[group][1].append(z_e)

    print(f"# {args.model} against {', '.join(f.rstrip('/').split('/')[-1] for f in args.folders)}\n")
    print("Made by `calibration/report/model_check.py` (its docstring gives the command). Points with Fr >= 20, one")
    print("packing's mean against the model's bed band:\n")
    print("| theta (deg) | points | N_ej within 1 / 2, worst | e within 1 / 2, worst |")
    print("|---|---|---|---|")
    for group in sorted((g for g in by_angle if g != "all")) + ["all"]:
        zn, ze = by_angle[group]
        a1, a2, aw, count = score(zn)
        b1, b2, bw, _ = score(ze)
        label = "all" if group == "all" else f"{group:g}"
        print(f"| {label} | {count} | {a1} / {a2}, {aw} | {b1} / {b2}, {bw} |")
    print("\nEvery point (DEM mean +- its standard error; model +- its bed band):\n")
    print("| packing | Co | Omega | theta | Fr | impacts | N_ej DEM | model | z | e DEM | model | z |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (packing, co, omega, theta, fr, k, n, n_se, nm, nb, zn, e, e_se, em, eb, ze) in table:
        print(f"| {packing} | {co:g} | {omega:g} | {theta:g} | {fr:g} | {k} | {n:.2f} +- {n_se:.2f} | {nm:.2f} +- {nb:.2f} | "
              f"{zn:+.1f} | {e:.3f} +- {e_se:.3f} | {em:.3f} +- {eb:.3f} | {ze:+.1f} |")


if __name__ == "__main__":
    main()
