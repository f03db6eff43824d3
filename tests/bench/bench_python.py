"""Python package speed: N_ej over 1e6 impacts by one vectorised call, on one bed and with a bed of
its own for every impact, against a Python loop over the scalar call; and one scalar call (a float
Fr and theta: the C scalar path) of Bed.ejecta, Bed.rebound and Model.ejecta, the per-impact call of a
host's time step. Prints medians of 5 repeats and the ratios.

    PYTHONPATH=PREFIX/lib/python3/dist-packages python3 tests/bench/bench_python.py [--loop-impacts N]

The loop is timed on N impacts (default 1e5) and scaled to 1e6 per impact, so that the benchmark
stays short; it is linear in N."""
import argparse
import math
import statistics
import time

import numpy as np

import splash


def median_seconds(f, repeats=5):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--loop-impacts", type=int, default=100_000)
    args = ap.parse_args()
    n = 1_000_000
    rng = np.random.default_rng(1)
    fr = rng.uniform(20, 120, n)
    theta = np.radians(rng.uniform(10, 45, n))
    model = splash.Model("ralaiarisoa2022")
    co = rng.uniform(0, 1000, n)
    omega = rng.uniform(0, 0.1, n)
    vectorised = median_seconds(lambda: model.ejecta(fr, theta, 100.0, 0.01))
    varying = median_seconds(lambda: model.ejecta(fr, theta, co, omega))
    m = args.loop_impacts

    def loop():
        for i in range(m):
            model.ejecta_detail(fr[i], theta[i], co[i], omega[i])

    looped = median_seconds(loop) * n / m
    print(f"1e6 impacts, Python loop over the scalar call: {looped:.2f} s ({n / looped:.3g} impacts/s)")
    print(f"  one vectorised call, one bed:          {vectorised * 1e3:7.1f} ms ({n / vectorised:.3g} impacts/s), "
          f"{looped / vectorised:.0f} times faster")
    print(f"  one vectorised call, a bed per impact: {varying * 1e3:7.1f} ms ({n / varying:.3g} impacts/s), "
          f"{looped / varying:.0f} times faster")
    bed = model.bed(100.0, 0.01)
    calls = 100_000
    a, t = 60.0, math.radians(20)
    for name, call in [("Bed.ejecta(60.0, theta)", lambda: bed.ejecta(a, t)),
                       ("Bed.rebound(60.0, theta)", lambda: bed.rebound(a, t)),
                       ("Model.ejecta(60.0, theta, 100.0, 0.01)", lambda: model.ejecta(a, t, 100.0, 0.01))]:
        def repeat():
            for _ in range(calls):
                call()
        print(f"one scalar call, {name}: {median_seconds(repeat) / calls * 1e6:.2f} us")


if __name__ == "__main__":
    main()
