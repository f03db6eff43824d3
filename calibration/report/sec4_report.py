#!/usr/bin/python3
"""Figures and a Markdown summary of a wet-bed fit, like the paper's Figs. 4 to 10.

Reads the campaigns' results (impacts.csv of each --results folder, and of each --check folder: beds
not fitted on) and the fit (fit.json written by `splash-calibrate fit ... --report DIR`); writes into
DIR fig4_rebound.png, fig5_ejecta_co.png, fig6_threshold_co.png, fig7_rescaled.png,
fig8_ejecta_omega.png, fig9_threshold_omega.png, fig10_check.png (each when the data hold its series)
and report.md. Needs Debian's python3-matplotlib and python3-numpy (scripts/setup installs them).

The laws drawn are the runtime library's (docs/theory.md): Fr_c = Fr_c0 max(1, s_F), N0 = N0^(0)
min(1, 1/s_N), s_X = (Co/Co_c0)^beta_X (Omega/Omega0)^delta_X, N0^(0)(theta) = alpha (1 - e(theta)^2),
e = A - B sin(theta); and Fr* = Fr N0 / N0^(0) (the erratum of Eqs. 15 and 26).
"""
import argparse
import json
import math
import os
import tomllib
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import LogLocator, NullFormatter, FuncFormatter  # noqa: E402
import numpy as np  # noqa: E402
from figure_caption import save_with_caption  # noqa: E402  (beside this script)
from model_laws import PAPER_LAW, Law  # noqa: E402
from results_io import load_impacts, mean_se  # noqa: E402
from validation_report import section as validation_section  # noqa: E402

# The paper's one-variable laws: Eqs. 13-14 (Co at Omega = 1 %) and 20-21 (Omega at Co = 100).
PAPER = {"Fr_c0": 12.0, "Co_c": 5.0, "beta1": 0.40, "beta2": 0.45, "Omega_c": 1e-4, "delta1": 0.125, "delta2": 0.11}




def broken(law, x):
    """A broken power law of fit.json at x."""
    p, xc, k = law["plateau"]["value"], law["x_c"]["value"], law["exponent"]["value"]
    return np.where(x <= xc, p, p * (x / xc) ** k)


def se(est):
    """The error the model file records: the largest of the fit's, the bootstrap's and the packings';
    infinite where the fit could not determine it (fit.json's null: a parameter traded against another)."""
    errors = [est["se_fit"], est["se_bootstrap"], est.get("se_packings", 0.0)]
    return math.inf if any(e is None for e in errors) else max(errors)


def fmt(est, digits=3):
    error = se(est)
    return f"{est['value']:.{digits}g} +- " + (f"{error:.2g}" if math.isfinite(error) else "(not determined)")


def lines_of(fit, variable, fixed):
    key_fixed, key_var = ("Omega", "Co") if variable == "Co" else ("Co", "Omega")
    return sorted((l for l in fit["lines"] if l[key_fixed] == fixed and l[key_var] > 0), key=lambda l: l[key_var])


def ejecta_figure(impacts, folders, fit, law, variable, fixed, theta, path, title):
    """Figs. 5 and 8: N_ej against Fr per bed of the series, with each bed's line; inset against Fr*."""
    key = "co" if variable == "Co" else "omega"
    other = "omega" if variable == "Co" else "co"
    by = defaultdict(list)
    for r in impacts:
        if r["theta"] == theta and r[other] == fixed:
            by[(r[key], r["fr"])].append(r["n_ej"])
    values = sorted({k for k, _ in by})
    fig, ax = plt.subplots(figsize=(6, 4.5))
    inset = ax.inset_axes([0.1, 0.55, 0.38, 0.4])
    cmap = plt.get_cmap("plasma")
    lines = {(l["Co"] if variable == "Co" else l["Omega"]): l for l in fit["lines"]
             if (l["Omega"] if variable == "Co" else l["Co"]) == fixed}
    for i, val in enumerate(values):
        pts = sorted((fr, *mean_se(v)) for (x, fr), v in by.items() if x == val)
        fr, m, se = (np.array(c) for c in zip(*pts))
        colour = cmap(i / max(1, len(values) - 1) * 0.9)
        label = f"{variable} = {val:g}" if variable == "Co" else f"Omega = {100 * val:g} %"
        ax.errorbar(fr, m, yerr=se, fmt="o", ms=4, capsize=2, color=colour, label=label)
        line = lines.get(val)
        if line and line["resolved"]:
            xs = np.linspace(0, fr.max(), 200)
            ax.plot(xs, line["N0"]["value"] * np.maximum(0, xs - line["Fr_c"]["value"]), "--", color=colour, lw=1)
        co, omega = (val, fixed) if variable == "Co" else (fixed, val)
        xs = np.linspace(0, fr.max(), 200)
        ax.plot(xs, PAPER_LAW.n_ej(xs, theta, co, omega), ":", color=colour, lw=0.8)
        scale = law.n0_factor(co, omega, theta)
        inset.errorbar(fr * scale, m, yerr=se, fmt="o", ms=2.5, color=colour)
    xs = np.linspace(0, ax.get_xlim()[1], 100)
    inset.plot(xs, law.n_ej(xs, theta, 0.0, 0.0), "k-", lw=1)
    inset.plot(xs, PAPER_LAW.n_ej(xs, theta, 0.0, 0.0), "k:", lw=1)
    inset.set_xlabel("Fr* = Fr N0 / N0^(0)", fontsize=7)
    inset.set_ylabel("N_ej", fontsize=7)
    inset.tick_params(labelsize=6)
    ax.set_xlabel("Fr")
    ax.set_ylabel("mean N_ej")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    save_with_caption(fig, path, [r for r in impacts if r["theta"] == theta and r[other] == fixed], folders)


PACKING_MARKERS = ("s", "D", "v")


def threshold_figure(impacts, folders, fit, law, variable, fixed, theta, path):
    """Figs. 6 and 9: Fr_c and (inset) N0 against Co or Omega, with this fit's broken power laws, the
    combined law, the paper's law and (Fig. 6) the energetic estimate of Eq. 31."""
    series = next((s for s in fit["series"] if s["variable"] == variable and s["fixed"] == fixed), None)
    lines = [l for l in lines_of(fit, variable, fixed) if l["resolved"]]
    if not lines:
        return
    key = "Co" if variable == "Co" else "Omega"
    x = np.array([l[key] for l in lines])
    fig, ax = plt.subplots(figsize=(8, 4.5))
    inset = ax.inset_axes([0.12, 0.55, 0.35, 0.38])
    err = lambda l, k: se(l[k])  # noqa: E731
    ax.errorbar(x, [l["Fr_c"]["value"] for l in lines], yerr=[err(l, "Fr_c") for l in lines], fmt="o", color="C0",
                capsize=2, label="this DEM, per bed" + (" (packings pooled)" if fit.get("packings") else ""))
    inset.errorbar(x, [l["N0"]["value"] for l in lines], yerr=[err(l, "N0") for l in lines], fmt="o", ms=3, color="C0")
    for i, p in enumerate(fit.get("packings", [])):  # an ensemble: each packing fitted alone, beside the pool
        own = [l for l in lines_of(p, variable, fixed) if l["resolved"]]
        px = [l[key] * 1.06 ** (i + 1) for l in own]  # nudged sideways so that the error bars stay apart
        ax.errorbar(px, [l["Fr_c"]["value"] for l in own], yerr=[err(l, "Fr_c") for l in own], fmt=PACKING_MARKERS[i % 3],
                    mfc="none", ms=4, lw=0.6, color="0.45", capsize=1, label=f"packing {p['seed']} alone")
        inset.plot(px, [l["N0"]["value"] for l in own], PACKING_MARKERS[i % 3], mfc="none", ms=2.5, color="0.45")
    xs = np.logspace(math.log10(x.min()) - 0.3, math.log10(x.max()) + 0.3, 200)
    if series and series["Fr_c"]:
        ax.plot(xs, broken(series["Fr_c"], xs), "C0--", lw=1, label="broken power law (this fit)")
    if series and series["N0"]:
        inset.plot(xs, broken(series["N0"], xs), "C0--", lw=1)
    both = [(c, fixed) if variable == "Co" else (fixed, c) for c in xs]
    ax.plot(xs, [law.fr_c(c, o) for c, o in both], "C2-", lw=1, label="combined law (this fit)")
    inset.plot(xs, [law.n0(c, o, theta) for c, o in both], "C2-", lw=1)
    if variable == "Co":
        paper_frc = PAPER["Fr_c0"] * np.maximum(1, xs / PAPER["Co_c"]) ** PAPER["beta1"]
        paper_n0 = 0.3 * np.maximum(1, xs / PAPER["Co_c"]) ** -PAPER["beta2"]
        ax.plot([l["Co"] for l in lines], [l["Fr_c_energetic"] for l in lines], "C3^", ms=5, label="energetic estimate, Eq. 31")
    else:
        paper_frc = PAPER["Fr_c0"] * np.maximum(1, xs / PAPER["Omega_c"]) ** PAPER["delta1"]
        paper_n0 = 0.3 * np.maximum(1, xs / PAPER["Omega_c"]) ** -PAPER["delta2"]
    label = "paper, Eq. 13" if variable == "Co" else "paper, Eq. 20 (as printed)"
    ax.plot(xs, paper_frc, "k:", lw=1, label=label)
    inset.plot(xs, paper_n0, "k:", lw=1)
    for a in (ax, inset):
        a.set_xscale("log")
        a.set_yscale("log")
        # Fr_c spans less than a decade: label 1, 2, 3, 5 of each decade, as plain numbers.
        a.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 3.0, 5.0)))
        a.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        a.yaxis.set_minor_formatter(NullFormatter())
    inset.set_ylabel(rf"$N_0$ ({theta:g}$^\circ$)", fontsize=7)
    inset.tick_params(labelsize=6)
    ax.set_xlabel(r"$Co$" if variable == "Co" else r"$\Omega$ (mass fraction)")
    ax.set_ylabel(r"threshold $Fr_c$")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))  # outside: the data fill the axes
    other = "omega" if variable == "Co" else "co"
    save_with_caption(fig, path, [r for r in impacts if r["theta"] == theta and r[other] == fixed], folders)


def rebound_figure(impacts, folders, law, fixed_omega, path):
    """Fig. 4: e and e_z at Fr = 60 against Co, one curve per angle; lines: Eqs. 8-9, this fit's and the
    paper's."""
    by = defaultdict(list)  # (packing, theta, Co): the rebounds; each packing its own curves
    for r in impacts:
        if r["rebound"] and r["fr"] == 60 and r["omega"] == fixed_omega and r["co"] > 0:
            by[(r["packing"], r["theta"], r["co"])].append(r)
    if not by:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    packings = sorted({p for p, _, _ in by})
    angles = sorted({t for _, t, _ in by})
    cos = np.logspace(math.log10(min(c for _, _, c in by)), math.log10(max(c for _, _, c in by)), 60)
    for i, theta in enumerate(angles):
        # The fitted rebound on each bed of the series (Eqs. 8-9 less the bonds' energy, at Fr = 60).
        fitted_curves = np.array([law.rebound(theta, 60.0, c, fixed_omega) for c in cos]).T
        for ax, key, fitted in zip(axes, ("e", "e_z"), fitted_curves):
            for k, packing in enumerate(packings):
                pts = sorted(c for p, t, c in by if t == theta and p == packing)
                m, err = zip(*(mean_se([r[key] for r in by[(packing, theta, c)]]) for c in pts))
                first = k == 0
                ax.errorbar(pts, m, yerr=err, fmt="o-" if first else PACKING_MARKERS[k % 3] + ":", ms=4 if first else 3,
                            mfc=None if first else "none", lw=1.2 if first else 0.7, capsize=2, color=f"C{i}",
                            label=f"{theta:g} deg" + (f", packing {packing}" if len(packings) > 1 else "")
                            if first or i == 0 else None)
            ax.plot(cos, fitted, color=f"C{i}", ls="--", lw=0.8)
        for ax, paper in zip(axes, PAPER_LAW.rebound(theta)):
            ax.axhline(paper, color=f"C{i}", ls="-.", lw=0.8)
    for ax, name in zip(axes, ("e", "e_z")):
        ax.set_xscale("log")
        ax.set_xlabel("Co")
        ax.set_ylabel(f"mean {name}")
    axes[0].legend(fontsize=7)
    fig.suptitle(f"Rebound at Fr = 60, $\\Omega$ = {100 * fixed_omega:g} %\ndashed: this fit, Eqs. 8-9 less the bonds' energy; "
                 "dash-dot: the paper's" + ("; open markers: other packings" if len(packings) > 1 else ""), fontsize=9)
    save_with_caption(fig, path, [r for rows in by.values() for r in rows], folders)
    return True


def rescaled_figure(impacts, folders, fixed_omega, path):
    """Fig. 7: N_ej / (1 - e^2) at each angle and Co (e the bed's own mean at that angle)."""
    by = defaultdict(list)
    for r in impacts:
        if r["omega"] == fixed_omega and r["co"] > 0:
            by[(r["co"], r["theta"], r["fr"])].append(r)
    angles = sorted({t for _, t, _ in by})
    if len(angles) < 2:
        return False
    fig, ax = plt.subplots(figsize=(6, 4.5))
    cos = sorted({c for c, _, _ in by})
    cmap = plt.get_cmap("plasma")
    markers = "osD^v<>"
    for i, co in enumerate(cos):
        for j, theta in enumerate(angles):
            rows = [(fr, v) for (c, t, fr), v in by.items() if c == co and t == theta]
            if not rows:
                continue
            es = [r["e"] for _, v in rows for r in v if r["rebound"]]
            e = float(np.mean(es)) if es else 0.0
            pts = sorted((fr, *mean_se([r["n_ej"] for r in v])) for fr, v in rows)
            fr, m, se = zip(*pts)
            k = 1.0 / max(1e-9, 1 - e * e)
            ax.errorbar(fr, np.array(m) * k, yerr=np.array(se) * k, fmt=markers[j % len(markers)], ms=4, capsize=2,
                        color=cmap(i / max(1, len(cos) - 1) * 0.9), label=f"Co = {co:g}" if j == 0 else None)
        # The paper's law (Eqs. 11, 22-24): N_ej / (1 - e^2) the same at every angle.
        xs = np.linspace(0, max(fr for (c, _, fr) in by if c == co), 100)
        e_ref = PAPER_LAW.rebound(10.0)[0]  # any angle: the ratio does not depend on it
        ax.plot(xs, PAPER_LAW.n_ej(xs, 10.0, co, fixed_omega) / (1.0 - e_ref * e_ref), ":",
                color=cmap(i / max(1, len(cos) - 1) * 0.9), lw=0.8)
    ax.set_xlabel(r"$Fr$")
    ax.set_ylabel(r"$N_{ej} / (1 - e^2)$")
    # A legend for the colours (Co), one for the markers (angles) and the paper's line.
    angle_handles = [Line2D([], [], color="0.3", marker=markers[j % len(markers)], ls="none", ms=4,
                            label=rf"$\theta$ = {t:g}$^\circ$") for j, t in enumerate(angles)]
    paper_handle = [Line2D([], [], color="0.3", ls=":", lw=0.8, label="the paper's Eqs. 11, 22-24")]
    first = ax.legend(fontsize=7, loc="upper left", title=r"$Co$", title_fontsize=7)
    ax.add_artist(first)
    ax.legend(handles=angle_handles + paper_handle, fontsize=7, loc="lower right")
    save_with_caption(fig, path, [r for rows in by.values() for r in rows], folders)
    return True


def check_figure(checks, folders, law, theta, path):
    """Fig. 10: beds not fitted on, against the combined law's prediction (Eq. 25)."""
    rows = []
    fig, ax = plt.subplots(figsize=(6, 4.5))
    by = defaultdict(list)
    for r in checks:
        if r["theta"] == theta:
            by[(r["co"], r["omega"], r["fr"])].append(r["n_ej"])
    beds = sorted({(c, o) for c, o, _ in by})
    for i, (co, omega) in enumerate(beds):
        pts = sorted((fr, *mean_se(v)) for (c, o, fr), v in by.items() if (c, o) == (co, omega))
        fr, m, se = (np.array(c) for c in zip(*pts))
        ax.errorbar(fr, m, yerr=se, fmt="o", color=f"C{i}", capsize=2, label=f"DEM, Co = {co:g}, Omega = {100 * omega:g} %")
        xs = np.linspace(0, fr.max(), 200)
        ax.plot(xs, law.n_ej(xs, theta, co, omega), f"C{i}-", lw=1, label="prediction (this fit, Eqs. 22-25)")
        ax.plot(xs, PAPER_LAW.n_ej(xs, theta, co, omega), "k:", lw=1, label="the paper's law (Eqs. 22-25)")
        for f_, m_, se_ in zip(fr, m, se):
            rows.append((co, omega, f_, m_, se_, law.n_ej(f_, theta, co, omega)))
    ax.set_xlabel("Fr")
    ax.set_ylabel("mean N_ej")
    ax.legend(fontsize=7)
    save_with_caption(fig, path, [r for r in checks if r["theta"] == theta], folders)
    return rows


def packing_seed(folder):
    """The packing seed of a results folder's campaign (its [packing] seed; the first of a list)."""
    with open(os.path.join(folder, "campaign.toml"), "rb") as f:
        seed = tomllib.load(f).get("packing", {}).get("seed", 1)
    return seed[0] if isinstance(seed, list) else seed


def packing_rows(fit):
    """Each packing's own fit (no bootstrap): the combined law and the series' exponents."""
    if not fit.get("packings"):
        return []
    keys = ["A", "B", "Fr_c0", "alpha", "Co_c0", "Co_c0_N0", "beta_Frc", "beta_N0", "delta_Frc", "delta_N0"]
    md = ["", "## Each packing alone", "",
          "| seed | impacts | " + " | ".join(keys) + " | beta1 | Co_c (N0) | beta2 | delta2 |",
          "|" + "---|" * (len(keys) + 6)]
    for p in fit["packings"]:
        cells = [f"{p[k]['value']:.3g}" for k in keys]
        by_variable = {s["variable"]: s for s in p["series"] if s["Fr_c"] and s["N0"]}
        co, om = by_variable.get("Co"), by_variable.get("Omega")
        cells += [fmt(co["Fr_c"]["exponent"]) if co else "-", f"{co['N0']['x_c']['value']:.3g}" if co else "-",
                  f"{-co['N0']['exponent']['value']:.3g} +- {se(co['N0']['exponent']):.2g}" if co else "-",
                  f"{-om['N0']['exponent']['value']:.3g} +- {se(om['N0']['exponent']):.2g}" if om else "-"]
        md.append(f"| {p['seed']} | {p['impacts']} | " + " | ".join(cells) + " |")
    return md


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", action="append", required=True, help="a results folder (repeatable)")
    ap.add_argument("--check", action="append", default=[], help="results of beds not fitted on (repeatable)")
    ap.add_argument("--fit", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    with open(args.fit) as f:
        fit = json.load(f)
    impacts = []
    for folder in args.results:
        packing = packing_seed(folder)
        impacts += [dict(r, packing=packing) for r in load_impacts(folder)]
    checks = [r for folder in args.check for r in load_impacts(folder)]
    law = Law(fit["model"])
    theta = fit["theta_ref"]
    out = args.out
    figures = []
    co_series = [s for s in fit["series"] if s["variable"] == "Co"]
    omega_series = [s for s in fit["series"] if s["variable"] == "Omega"]
    for s in co_series:
        if rebound_figure(impacts, args.results, law, s["fixed"], os.path.join(out, "fig4_rebound.png")):
            figures.append(("Fig. 4: rebound against Co", "fig4_rebound.png"))
        ejecta_figure(impacts, args.results, fit, law, "Co", s["fixed"], theta, os.path.join(out, "fig5_ejecta_co.png"),
                      f"theta = {theta:g} deg, Omega = {100 * s['fixed']:g} % (dashed: each bed's Eq. 10; dotted: the paper's law)")
        threshold_figure(impacts, args.results, fit, law, "Co", s["fixed"], theta, os.path.join(out, "fig6_threshold_co.png"))
        figures += [("Fig. 5: ejecta against Fr for each Co (inset: against Fr*)", "fig5_ejecta_co.png"),
                    ("Fig. 6: Fr_c and N0 (inset) against Co", "fig6_threshold_co.png")]
        if rescaled_figure(impacts, args.results, s["fixed"], os.path.join(out, "fig7_rescaled.png")):
            figures.append(("Fig. 7: N_ej / (1 - e^2) for each angle and Co", "fig7_rescaled.png"))
        break  # one Co series is what the paper has
    for s in omega_series:
        ejecta_figure(impacts, args.results, fit, law, "Omega", s["fixed"], theta, os.path.join(out, "fig8_ejecta_omega.png"),
                      f"theta = {theta:g} deg, Co = {s['fixed']:g} (dashed: each bed's Eq. 10; dotted: the paper's law)")
        threshold_figure(impacts, args.results, fit, law, "Omega", s["fixed"], theta, os.path.join(out, "fig9_threshold_omega.png"))
        figures += [("Fig. 8: ejecta against Fr for each Omega (inset: against Fr*)", "fig8_ejecta_omega.png"),
                    ("Fig. 9: Fr_c and N0 (inset) against Omega", "fig9_threshold_omega.png")]
        break
    check_rows = check_figure(checks, args.check, law, theta, os.path.join(out, "fig10_check.png")) if checks else []
    if check_rows:
        figures.append(("Fig. 10: beds not fitted on, against the prediction", "fig10_check.png"))

    md = [f"# Wet-bed fit: {fit['model']}", "",
          f"{fit['impacts']} impacts, {fit['rebounds']} rebounds, {fit['bootstrap_samples']} bootstrap refits. "
          "Errors: the largest of the fit's and the bootstrap's standard errors and, for an ensemble of three "
          "packings or more, the spread of the packings' own fits over the square root of their number.", "",
          f"## Per bed, at {theta:g} deg (Eq. 10)", "",
          "| Co | Omega | impacts | Fr_c | N0 | Fr_c, energetic estimate (Eq. 31) |", "|---|---|---|---|---|---|"]
    for l in fit["lines"]:
        cells = (fmt(l["Fr_c"]), fmt(l["N0"])) if l["resolved"] else ("no ejecta", "")
        md.append(f"| {l['Co']:g} | {l['Omega']:g} | {l['impacts']} | {cells[0]} | {cells[1]} | {l['Fr_c_energetic']:.3g} |")
    md += ["", "## Series (Eqs. 13-14 and 20-21)", "", "| series | parameter | this DEM | paper |", "|---|---|---|---|"]
    for s in fit["series"]:
        name = f"{s['variable']} at {'Omega' if s['variable'] == 'Co' else 'Co'} = {s['fixed']:g}"
        if not s["Fr_c"]:
            md.append(f"| {name} | (not fitted: {s['problem']}) | | |")
            continue
        if s["variable"] == "Co":
            md += [f"| {name} | Co_c (from Fr_c) | {fmt(s['Fr_c']['x_c'])} | 5 |",
                   f"| {name} | Co_c (from N0) | {fmt(s['N0']['x_c'])} | 5 |",
                   f"| {name} | beta1 | {fmt(s['Fr_c']['exponent'])} | 0.40 |",
                   f"| {name} | beta2 | {-s['N0']['exponent']['value']:.3g} +- {se(s['N0']['exponent']):.2g} | 0.45 |"]
        else:
            md += [f"| {name} | Omega_c (from Fr_c) | {fmt(s['Fr_c']['x_c'])} | 1e-4 |",
                   f"| {name} | Omega_c (from N0) | {fmt(s['N0']['x_c'])} | 1e-4 |",
                   f"| {name} | delta1 | {fmt(s['Fr_c']['exponent'])} | 0.125 |",
                   f"| {name} | delta2 | {-s['N0']['exponent']['value']:.3g} +- {se(s['N0']['exponent']):.2g} | 0.11 |"]
    smooth = fit.get("law") == "smooth"
    title = ("the smooth form (docs/theory.md: smooth onset, threshold on the energy the bed takes, smooth power laws)"
             if smooth else "Eqs. 22-24")
    md += ["", f"## The combined law, {title}, fitted to every impact", "", "| parameter | this DEM | paper |", "|---|---|---|"]
    rows = [("A", "0.87"), ("B", "0.72"), ("A_z", "0.30"), ("B_z", "0.15"), ("Fr_c0", "12"), ("alpha", "0.61"),
            ("Co_c0", "5"), ("Co_c0_N0", "5 (one break)"), ("beta_Frc", "0.4 (beta)"), ("beta_N0", "0.4 (beta)"), ("delta_Frc", "0.125 (delta)"),
            ("delta_N0", "0.125 (delta)")]
    if smooth:
        rows += [("onset_width", "0 (the hinge)"), ("threshold_angle_exponent", "0 (no angle)")]
    for key, paper in rows:
        kept = (key in ("Co_c0", "beta_Frc", "beta_N0") and not fit["co_fitted"]) or \
               (key in ("delta_Frc", "delta_N0") and not fit["omega_fitted"])
        if key in fit.get("at_bound", {}):
            md.append(f"| {key} | 0 (held at its bound; the free fit preferred {fit['at_bound'][key]:.3g}) | {paper} |")
            continue
        if key in fit.get("breaks_held", {}):
            md.append(f"| {key} | {fit['co_floor']:g} (held at the smallest Co of the wet beds; the free fit put it at "
                      f"{fit['breaks_held'][key]:.3g}, below every bed) | {paper} |")
            continue
        if key == "Co_c0_N0" and fit.get(key, {}).get("value", 0.0) <= 0.0:
            md.append(f"| {key} | (the law's one break, Co_c0) | {paper} |")
            continue
        md.append(f"| {key} | {'(not constrained: the paper' + chr(39) + 's)' if kept else fmt(fit[key])} | {paper} |")
    md += packing_rows(fit)
    if check_rows:
        md += ["", "## Beds not fitted on (Fig. 10)", "", "| Co | Omega | Fr | N_ej, DEM | N_ej, predicted |", "|---|---|---|---|---|"]
        md += [f"| {c:g} | {o:g} | {fr:g} | {m:.2f} +- {se:.2f} | {p:.2f} |" for c, o, fr, m, se, p in check_rows]
    md += validation_section(fit, out)
    md += ["", "## Figures", ""] + [f"![{t}]({p})" for t, p in figures]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
