"""The ranking both candidate scripts print (ejecta_law_candidates.py, rebound_law_candidates.py): each
candidate law fitted to every point, its AIC against the first candidate's, and its cross-validated
skill when one bed (Co, Omega) or one packing is left out."""
import math
from collections import defaultdict

import numpy as np


def shared_by_packings(per_packing):
    """(the excess variance of one packing's point mean beyond its standard error, the mean) for each
    point two packings or more share, from point means keyed (packing, Co, Omega, theta, Fr): what the
    packings' spread is estimated from by the method of moments, as `fit --validate` estimates it."""
    shared = defaultdict(list)
    for i, k in enumerate(per_packing.keys):
        shared[k[1:]].append(i)
    return [(per_packing.mean[m].var(ddof=1) - np.mean(per_packing.se[m] ** 2), per_packing.mean[m].mean())
            for m in shared.values() if len(m) >= 2]


def skill(z):
    """Shares of |z| within 1 and 2, and the worst, as a table's two cells."""
    return f"{np.mean(z <= 1) * 100:.0f} % / {np.mean(z <= 2) * 100:.0f} % | {z.max():.1f}"


def shown(parameters):
    """A fit's parameters as text, the logarithms ("ln x") as their values."""
    return ", ".join(f"{k.replace('ln ', '')} {math.exp(v) if k.startswith('ln ') else v:.3g}" for k, v in parameters.items())


def gaussian_deviance(squares, count):
    """-2 log-likelihood, up to a constant, of a least-squares fit with `squares` over `count` items."""
    return count * math.log(squares / count)


def print_ranking(candidates, impacts, fit_all, cross_validate, what):
    """Fits each candidate (fit_all(candidate) -> (parameters, -2 log-likelihood up to a constant
    shared by the candidates)), cross-validates it (cross_validate(candidate, fold_of, pooled) -> |z| of
    the left-out points) by bed and by packing, and prints the Markdown table; `what` names the items
    ("impact", "rebound")."""
    rows, aic = [], {}
    for name, candidate in candidates.items():
        p, deviance = fit_all(candidate)
        aic[name] = deviance + 2 * len(p)
        bed_out = cross_validate(candidate, lambda r: (r["co"], r["omega"]), True)
        packing_out = cross_validate(candidate, lambda r: r["packing"], False)
        rows.append((name, len(p), bed_out, packing_out, shown(p)))
    reference = aic[next(iter(candidates))]
    print(f"| law | parameters | AIC - the first's | bed out: within 1 / 2 | worst | packing out: within 1 / 2 | worst | "
          f"fitted to every {what} |")
    print("|---|---|---|---|---|---|---|---|")
    for name, k, bed_out, packing_out, text in rows:
        print(f"| {name} | {k} | {aic[name] - reference:+.0f} | {skill(bed_out)} | {skill(packing_out)} | {text} |")
