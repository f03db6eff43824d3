#!/usr/bin/python3
"""A campaign over MPI ranks, simulated from the committed campaigns' impacts: makespan and efficiency
at 1 to 1,024 ranks of one thread, and what bounds them (docs/cluster.md, docs/performance.md).

    tests/bench/cluster_scaling.py [--inputs tests/bench/cluster_scaling_inputs.json] [--ranks 1 16 ...]

Run from the repository's root. What it reads:
- every impact of the workloads' results folders (results/NAME/impacts.csv: its Fr and its simulated
  duration end_time; run.toml: its bed's step dt and box), and
- the constants measured on this engine, in the inputs file (each with the command that measured it).

The model is the runner's (calibration/cluster/mpi_run.cpp):
- an impact costs `ns_per_grain_step * grains * end_time / dt` seconds of a core, grains in proportion
  to the box's area;
- first the packings: cached, rank 0 loads them; else the pours, then the settlings, are shared out
  round robin over the ranks (packings.hpp: ceil(pours / N) pours, then ceil(settlings / N)
  settlings on the busiest rank); each bed's is broadcast (a binomial tree: ceil(log2 N) steps of
  `latency + bytes / bandwidth`);
- it hands the impacts out costliest first by the runner's cost model (progress.hpp: grains / dt *
  (1.21 + 0.0162 Fr)), one at a time, to whichever rank is free first; every hand-out to another rank
  takes rank 0's main thread `serve_us` (one server: a rank waits while rank 0 serves another) and the
  rank `handout_ms` (the polling naps of both sides); rank 0's own thread takes impacts locally.
The cost model also prints its own fit (the mean duration against Fr over every committed impact).
"""
import argparse
import csv
import glob
import heapq
import json
import math
import os
import tomllib

import numpy as np


def read_impacts(folder, inputs):
    """[(expected cost, true cost in s)] of a results folder's impacts, and its beds."""
    with open(os.path.join(folder, "run.toml"), "rb") as f:
        run = tomllib.load(f)
    area = run["packing"]["box_width"] * run["packing"]["fill_height"]
    grains = inputs["grains_per_40d_box"] * area / 1600.0
    beds = run["bed"]
    impacts = []
    with open(os.path.join(folder, "impacts.csv")) as f:
        for row in csv.DictReader(f):
            dt = beds[int(row["bed"])]["dt"]
            fr = float(row["fr"])
            expected = grains / dt * (1.21 + 0.0162 * fr)
            true = inputs["ns_per_grain_step"] * 1e-9 * grains * float(row["end_time"]) / dt
            impacts.append((expected, true))
    wet = sum(1 for b in beds if b["Co"] > 0 and b["Omega"] > 0)
    packings = len({b["packing"] for b in beds})
    return impacts, len(beds), wet, packings


def simulate(impacts, beds, prep_seconds, ranks, inputs):
    """Makespan (s) on `ranks` ranks of one thread, and the bounds that compete for it."""
    steps = math.ceil(math.log2(ranks)) if ranks > 1 else 0
    per_step = inputs["latency_us"] * 1e-6 + inputs["packing_bytes"] / (inputs["bandwidth_gb_per_s"] * 1e9)
    broadcast = beds * steps * per_step
    start = prep_seconds + broadcast
    serve = inputs["serve_us"] * 1e-6
    handout = inputs["handout_ms"] * 1e-3
    order = sorted(impacts, key=lambda c: -c[0])
    free = [(start, r) for r in range(ranks)]  # rank 0 is rank 0's own thread
    heapq.heapify(free)
    server_free = start
    served = 0.0
    finish = start
    for _, cost in order:
        t, r = heapq.heappop(free)
        if r != 0:
            begin_service = max(t, server_free)
            server_free = begin_service + serve
            served += serve
            t = server_free + handout
        done = t + cost
        finish = max(finish, done)
        heapq.heappush(free, (done, r))
    return finish, broadcast, served


def cost_model_fit():
    fr, duration = [], []
    for path in glob.glob("results/*/impacts.csv"):
        with open(path) as f:
            for row in csv.DictReader(f):
                fr.append(float(row["fr"]))
                duration.append(float(row["end_time"]))
    fr, duration = np.array(fr), np.array(duration)
    a, b = np.polyfit(fr, duration, 1)[::-1]
    close = sum((fr == x).sum() for x in set(fr) if abs(a + b * x - duration[fr == x].mean()) <= 0.1 * duration[fr == x].mean())
    return len(fr), a, b, close / len(fr)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--inputs", default="tests/bench/cluster_scaling_inputs.json")
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 16, 64, 256, 1024])
    args = parser.parse_args()
    with open(args.inputs) as f:
        inputs = json.load(f)
    n, a, b, close = cost_model_fit()
    print(f"cost model: mean duration {a:.2f} + {b:.4f} Fr time units over {n} committed impacts "
          f"(within 10 % of the mean at the Fr values of {100 * close:.0f} % of them)\n")
    for workload in inputs["workloads"]:
        impacts, beds, wet, packings = [], 0, 0, 0
        for name in workload["folders"]:
            i, nb, nw, npk = read_impacts(os.path.join("results", name), inputs)
            impacts += i
            beds += nb
            wet += nw
            packings += npk
        work = sum(c for _, c in impacts)
        longest = max(c for _, c in impacts)
        cold_one = packings * inputs["pour_seconds"] + wet * inputs["settle_seconds"]
        cached = beds * inputs["load_seconds"]

        def cold(r):
            return math.ceil(packings / r) * inputs["pour_seconds"] + math.ceil(wet / r) * inputs["settle_seconds"]
        print(f"### {workload['name']}: {len(impacts)} impacts on {beds} beds, {work / 3600:.1f} h of a core; "
              f"making its packings ({packings} pours, {wet} wet beds settled) takes one rank {cold_one:.0f} s")
        print("| ranks | makespan, packings cached | efficiency | work / ranks | longest impact | broadcast | "
              "rank 0 serving | largest lower bound | makespan, packings made first | efficiency |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        t1 = simulate(impacts, beds, cached, 1, inputs)[0]
        t1_cold = simulate(impacts, beds, cold(1), 1, inputs)[0]
        for r in args.ranks:
            warm, broadcast, served = simulate(impacts, beds, cached, r, inputs)
            cold_span = simulate(impacts, beds, cold(r), r, inputs)[0]
            bounds = {"the work": work / r, "the longest impact": longest, "the broadcast": broadcast,
                      "rank 0's serving": served}
            bound = max(bounds, key=bounds.get)
            print(f"| {r} | {warm:.0f} s | {t1 / (r * warm):.2f} | {work / r:.0f} s | {longest:.1f} s | "
                  f"{broadcast * 1e3:.1f} ms | {served:.1f} s | {bound} | {cold_span:.0f} s | {t1_cold / (r * cold_span):.2f} |")
        print()


if __name__ == "__main__":
    main()
