#!/usr/bin/python3
"""Figures and a Markdown summary of a dry-bed fit, like the paper's Figs. 2a, 2b and 3 (with inset).

Reads the campaign's results (impacts.csv) and the fit (fit.json written by `splash-calibrate fit
--report DIR`); writes DIR/fig2a_restitution.png, fig2b_vertical_restitution.png, fig3_ejecta.png and
DIR/report.md. Needs Debian's python3-matplotlib and python3-numpy (scripts/setup installs them).
"""
import argparse
import json
import math
import os
import statistics
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from figure_caption import save_with_caption  # noqa: E402  (beside this script)
from model_laws import PAPER_LAW  # noqa: E402
from results_io import load_impacts, mean_se  # noqa: E402
from validation_report import section as validation_section  # noqa: E402

# The paper's constants as it prints them, for the table that sets the fit beside them; the figures'
# paper curves are the library's ralaiarisoa2022 (PAPER_LAW).
PAPER = {"A": 0.87, "B": 0.72, "A_z": 0.30, "B_z": 0.15, "Fr_c": 12.0, "alpha": 0.61}


def paper_rebound(sin_theta, which):
    """The paper's Eq. 8 (which = 0: e) or Eq. 9 (1: e_z) at sin(theta), evaluated by the library."""
    return PAPER_LAW.model.rebound(np.arcsin(np.clip(sin_theta, 0.0, 1.0)))[which]


def restitution_figure(impacts, folders, key, law, paper_law, ylabel, path):
    by = defaultdict(list)
    for r in impacts:
        if r["rebound"]:
            by[(r["fr"], r["theta"])].append(r[key])
    frs = sorted({fr for fr, _ in by})
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    cmap = plt.get_cmap("viridis")
    for i, fr in enumerate(frs):
        if fr < 20:
            continue  # the paper's Fig. 2 shows Fr from 20 to 80
        pts = sorted((th, *mean_se(v)) for (f, th), v in by.items() if f == fr)
        th, m, se = zip(*pts)
        th = [t + 0.8 * (i - len(frs) / 2) for t in th]  # side by side, not on top of each other
        ax.errorbar(th, m, yerr=se, fmt="o", ms=4, capsize=2, color=cmap(i / max(1, len(frs) - 1)), label=f"Fr = {fr:g}")
    theta = np.linspace(8, 90, 200)
    s = np.sin(np.radians(theta))
    ax.plot(theta, law(s), "k-", label="this fit")
    ax.plot(theta, paper_law(s), "k--", label="paper (Eqs. 8-9)")
    ax.set_xlabel(r"$\theta_i$ (deg)")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7)
    save_with_caption(fig, path, [r for r in impacts if r["rebound"] and r["fr"] >= 20], folders)


def ejecta_figure(impacts, folders, fit, path):
    by = defaultdict(list)
    for r in impacts:
        by[(r["theta"], r["fr"])].append(r["n_ej"])
    thetas = sorted({th for th, _ in by})
    slopes = {s["theta_deg"]: s["n0"] for s in fit["slopes"]}
    fig, ax = plt.subplots(figsize=(5.8, 4.4))
    inset = ax.inset_axes([0.08, 0.55, 0.38, 0.4])
    cmap = plt.get_cmap("plasma")
    A, B = fit["A"]["value"], fit["B"]["value"]
    fr_c, alpha = fit["Fr_c"]["value"], fit["alpha"]["value"]
    fr_line = np.linspace(0, max(f for _, f in by) * 1.05, 200)
    for i, th in enumerate(thetas):
        color = cmap(i / max(1, len(thetas)))
        pts = sorted((fr, *mean_se(v)) for (t, fr), v in by.items() if t == th)
        fr, m, se = (np.array(x) for x in zip(*pts))
        ax.errorbar(fr, m, yerr=se, fmt="o", ms=4, capsize=2, color=color, label=f"{th:g} deg")
        ax.plot(fr_line, slopes[th]["value"] * np.maximum(0, fr_line - fr_c), "-", color=color, lw=1)
        e = A - B * math.sin(math.radians(th))
        ax.plot(fr_line, PAPER_LAW.n_ej(fr_line, th), ":", color=color, lw=1)
        inset.errorbar(fr, m / (1 - e**2), yerr=se / (1 - e**2), fmt="o", ms=2, color=color)
    inset.plot(fr_line, alpha * np.maximum(0, fr_line - fr_c), "k-", lw=1)
    e_paper = PAPER_LAW.rebound(90.0)[0]  # any angle: N_ej / (1 - e^2) does not depend on it
    inset.plot(fr_line, PAPER_LAW.n_ej(fr_line, 90.0) / (1 - e_paper**2), "k:", lw=1)
    inset.set_xlabel("Fr", fontsize=7)
    inset.set_ylabel(r"$N_{ej}/(1-\bar e^2)$", fontsize=7)
    inset.tick_params(labelsize=6)
    ax.set_xlabel(r"Fr = $V_i/\sqrt{gd}$")
    ax.set_ylabel(r"$\bar N_{ej}$")
    ax.legend(fontsize=7, loc="lower right", title="solid: this fit; dotted: paper", title_fontsize=7)
    save_with_caption(fig, path, impacts, folders)


def report(impacts, fit, out):
    ensemble = bool(fit.get("packings"))

    def row(name, key, paper):
        est = fit[key]
        diff = 100.0 * (est["value"] - paper) / paper
        beds = f" {est.get('se_packings', 0.0):.3f} |" if ensemble else ""
        return f"| {name} | {est['value']:.3f} | {est['se_fit']:.3f} | {est['se_bootstrap']:.3f} |{beds} {paper:g} | {diff:+.0f} % |"

    lines = [
        f"# Fit of campaign `{fit['campaign']}`",
        "",
        f"{fit['impacts']} impacts, {fit['rebounds']} rebounds, {fit['bootstrap_samples']} bootstrap refits "
        f"(resampling impacts within each (theta, Fr) point). Model file: `{fit['model']}`.",
        "",
        "| parameter | this fit | s.e. (fit) | s.e. (bootstrap) |" + (" s.e. (between packings) |" if ensemble else "") +
        " paper | difference |",
        "|---|---|---|---|---|---|" + ("---|" if ensemble else ""),
        row("A (Eq. 8)", "A", PAPER["A"]),
        row("B (Eq. 8)", "B", PAPER["B"]),
        row("A_z (Eq. 9)", "A_z", PAPER["A_z"]),
        row("B_z (Eq. 9)", "B_z", PAPER["B_z"]),
        row("Fr_c (Eq. 10)", "Fr_c", PAPER["Fr_c"]),
        row("alpha (Eq. 11)", "alpha", PAPER["alpha"]),
        "",
        "| theta (deg) | N0 | s.e. (fit) | s.e. (bootstrap) | paper alpha (1 - e^2) |",
        "|---|---|---|---|---|",
    ]
    for s in fit["slopes"]:
        n0 = s["n0"]
        paper_n0 = PAPER_LAW.n0(0.0, 0.0, s["theta_deg"])
        lines.append(f"| {s['theta_deg']:g} | {n0['value']:.3f} | {n0['se_fit']:.3f} | {n0['se_bootstrap']:.3f} | "
                     f"{paper_n0:.3f} |")
    packings = fit.get("packings", [])
    if packings:
        keys = ("A", "B", "A_z", "B_z", "Fr_c", "alpha")
        lines += ["", "Each packing alone (the same impacts on every bed; standard errors of the fit):", "",
                  "| packing seed | impacts | " + " | ".join(keys) + " |", "|---" * (2 + len(keys)) + "|"]
        for p in packings:
            lines.append(f"| {p['seed']} | {p['impacts']} | " +
                         " | ".join(f"{p[k]['value']:.3g} +- {p[k]['se_fit']:.2g}" for k in keys) + " |")
        spreads = []
        for k in keys:
            v = [p[k]["value"] for p in packings]
            within = math.sqrt(sum(p[k]["se_fit"] ** 2 for p in packings) / len(packings))
            spreads.append(f"{statistics.stdev(v):.3g} ({statistics.stdev(v) / within:.1f} x)")
        lines.append("| spread between packings (sd; times the mean within-packing s.e.) | | " + " | ".join(spreads) + " |")
    lines += [
        "",
        "![Fig. 2a](fig2a_restitution.png) ![Fig. 2b](fig2b_vertical_restitution.png)",
        "",
        "![Fig. 3](fig3_ejecta.png)",
        "",
    ]
    lines += validation_section(fit, out)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--results", required=True)
    ap.add_argument("--fit", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    impacts = load_impacts(a.results)
    with open(a.fit) as f:
        fit = json.load(f)
    os.makedirs(a.out, exist_ok=True)
    A, B, Az, Bz = (fit[k]["value"] for k in ("A", "B", "A_z", "B_z"))
    folders = [a.results]
    restitution_figure(impacts, folders, "e", lambda s: A - B * s, lambda s: paper_rebound(s, 0),
                       r"$\bar e$", os.path.join(a.out, "fig2a_restitution.png"))
    restitution_figure(impacts, folders, "e_z", lambda s: Az / s - Bz, lambda s: paper_rebound(s, 1),
                       r"$\bar e_z$", os.path.join(a.out, "fig2b_vertical_restitution.png"))
    ejecta_figure(impacts, folders, fit, os.path.join(a.out, "fig3_ejecta.png"))
    report(impacts, fit, a.out)


if __name__ == "__main__":
    main()
