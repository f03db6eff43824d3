#!/usr/bin/python3
"""Recount a campaign's ejecta under the paper's literal definition, for comparison.

PHYSICS.md (and the campaigns) count a bed grain as ejected when its centre rises more than one
diameter above its own height before the impact. The paper's text says "a vertical position greater
than a particle diameter above the bed surface". The two agree for surface grains and differ for
grains lifted from below the surface. This script keeps only the ejecta whose ballistic peak (from
their pre-impact height and launch velocity, z0 + vz^2 / (2 g)) is more than one diameter above the
pre-impact bed surface at their abscissa, and writes a results folder that `splash-calibrate fit`
reads like any other.

usage: ejection_definition.py RESULTS PACKING OUT
"""
import csv
import math
import os
import shutil
import sys


def read_packing(path):
    lines = open(path).read().split("\n")
    start = next(k for k, line in enumerate(lines) if line.startswith("grains "))
    n = int(lines[start].split()[1])
    grains = []
    for line in lines[start + 1 : start + 1 + n]:
        f = line.split()
        grains.append((float.fromhex(f[0]), float.fromhex(f[1]), float.fromhex(f[5]), f[6] == "1"))
    return grains


def surface_height(mobile, x):
    top = -math.inf
    for gx, gz, d, _ in mobile:
        r, dx = d / 2, x - gx
        if abs(dx) < r:
            top = max(top, gz + math.sqrt(r * r - dx * dx))
    return top


def main():
    results, packing, out = sys.argv[1:4]
    grains = read_packing(packing)
    mobile = [g for g in grains if not g[3]]
    os.makedirs(out, exist_ok=True)
    for kept_file in ("campaign.toml", "run.toml"):
        shutil.copy(os.path.join(results, kept_file), out)
    kept = {}
    with open(os.path.join(results, "ejecta.csv"), newline="") as f, open(os.path.join(out, "ejecta.csv"), "w", newline="") as g:
        reader = csv.reader(f)
        writer = csv.writer(g, lineterminator="\n")
        writer.writerow(next(reader))
        for row in reader:
            x, z0, d, _ = grains[int(row[1])]
            vz = float(row[3])
            if z0 + vz * vz / 2.0 > surface_height(mobile, x) + 1.0:
                writer.writerow(row)
                kept[row[0]] = kept.get(row[0], 0) + 1
    with open(os.path.join(results, "impacts.csv"), newline="") as f, open(os.path.join(out, "impacts.csv"), "w", newline="") as g:
        reader = csv.reader(f)
        writer = csv.writer(g, lineterminator="\n")
        header = next(reader)
        writer.writerow(header)
        n_ej = header.index("n_ej")
        for row in reader:
            row[n_ej] = str(kept.get(row[0], 0))
            writer.writerow(row)


if __name__ == "__main__":
    main()
