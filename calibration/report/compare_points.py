#!/usr/bin/python3
"""Compare two campaigns point by point (bed's Co and Omega, theta, Fr): mean ejecta count and mean e
and e_z, each with its standard error, and the difference in units of the combined standard error.
Points present in both are compared. Writes a Markdown table to stdout, then how many differences
lie beyond 2 and the largest.

usage: compare_points.py RESULTS_A RESULTS_B [--per-impact]
  --per-impact  the campaigns ran the same impacts (same seeds): also count the impacts whose outcome
                differs (rebound flag or ejecta count)
"""
import csv
import math
import os
import sys
from collections import defaultdict

from results_io import mean_se  # beside this script


def load(folder):
    with open(os.path.join(folder, "impacts.csv"), newline="") as f:
        return list(csv.DictReader(f))


def z(a, b):
    se = math.hypot(a[1], b[1])
    return (a[0] - b[0]) / se if se > 0 else 0.0


def main():
    a_dir, b_dir = sys.argv[1], sys.argv[2]
    per_impact = "--per-impact" in sys.argv
    a, b = load(a_dir), load(b_dir)
    ga, gb = _group(a), _group(b)
    print(f"| Co | Omega | theta | Fr | N_ej {os.path.basename(a_dir)} | N_ej {os.path.basename(b_dir)} | z | e A | e B | z | e_z A | e_z B | z |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    worst = 0.0
    all_z = []
    for key in sorted(set(ga) & set(gb)):
        ra, rb = ga[key], gb[key]
        na, nb = mean_se([float(r["n_ej"]) for r in ra]), mean_se([float(r["n_ej"]) for r in rb])
        ea, eb = mean_se([float(r["e"]) for r in ra if r["rebound"] == "1"]), mean_se([float(r["e"]) for r in rb if r["rebound"] == "1"])
        za, zb = mean_se([float(r["e_z"]) for r in ra if r["rebound"] == "1"]), mean_se([float(r["e_z"]) for r in rb if r["rebound"] == "1"])
        zs = (z(na, nb), z(ea, eb), z(za, zb))
        finite = [abs(v) for v in zs if math.isfinite(v)]
        all_z += finite
        worst = max([worst] + finite)
        print(f"| {key[0]:g} | {key[1]:g} | {key[2]:g} | {key[3]:g} | {na[0]:.2f} +- {na[1]:.2f} | {nb[0]:.2f} +- {nb[1]:.2f} | "
              f"{zs[0]:+.1f} | {ea[0]:.3f} | {eb[0]:.3f} | {zs[1]:+.1f} | {za[0]:.3f} | {zb[0]:.3f} | {zs[2]:+.1f} |")
    beyond = sum(v > 2 for v in all_z)
    print(f"\n{len(all_z)} differences, {beyond} beyond 2 ({len(all_z) * 0.0455:.1f} expected by chance for independent "
          f"runs); largest |z|: {worst:.1f}")
    if per_impact:
        by_seed = {(r["seed"], r["co"], r["omega"]): r for r in b}  # every bed takes the same seeds
        same = differ = 0
        diffs = []
        for r in a:
            other = by_seed.get((r["seed"], r["co"], r["omega"]))
            if other is None:
                continue
            if r["rebound"] == other["rebound"] and r["n_ej"] == other["n_ej"]:
                same += 1
            else:
                differ += 1
                diffs.append(f"Co {r['co']}, theta {r['theta_deg']}, Fr {r['fr']}: rebound {r['rebound']}/{other['rebound']}, "
                             f"N_ej {r['n_ej']}/{other['n_ej']}")
        print(f"\nsame impacts: {same} with the same outcome, {differ} different" + (": " + "; ".join(diffs) if diffs else ""))


def _group(rows):
    g = defaultdict(list)
    for r in rows:
        g[(float(r["co"]), float(r["omega"]), float(r["theta_deg"]), float(r["fr"]))].append(r)
    return g


if __name__ == "__main__":
    main()
