"""Reading a campaign's impacts.csv (docs/calibration.md) and the point statistics the reports share."""
import csv
import math
import os

import numpy as np


def load_impacts(folder):
    """One dict per impact: packing (its seed), fr, theta (deg), co, omega, rebound (bool), e, e_z, n_ej."""
    with open(os.path.join(folder, "impacts.csv"), newline="") as f:
        return [
            {
                "packing": int(r["packing"]),
                "fr": float(r["fr"]),
                "theta": float(r["theta_deg"]),
                "co": float(r["co"]),
                "omega": float(r["omega"]),
                "rebound": r["rebound"] == "1",
                "e": float(r["e"]),
                "e_z": float(r["e_z"]),
                "n_ej": int(r["n_ej"]),
            }
            for r in csv.DictReader(f)
        ]


def mean_se(values):
    """Mean and its standard error (0 for one value, nan for none)."""
    v = np.asarray(values, dtype=float)
    if len(v) == 0:
        return math.nan, math.nan
    return float(v.mean()), (float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else 0.0)
