"""The cross-validation of a fit (fit.json's "validation", from `splash-calibrate fit --validate`):
each left-out point mean against its prediction, with the DEM mean's error and the band the refitted
model states, and a Markdown table of the skill. Shared by the Sec. III and Sec. IV reports."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FOLDS = (("leave_packing_out", "a packing left out"), ("leave_bed_out", "a bed left out (its packings pooled)"))
QUANTITIES = (("N_ej", "n_ej", "N_ej, model's band"), ("e", "e", "e, model's band"), ("e_z", "e_z", "e_z, model's band"))


def num(value):
    """A number of fit.json, whose NaN are written as null."""
    return float("nan") if value is None else float(value)


def figure(validation, path):
    """Predicted against measured for N_ej and e, each fold kind its own marker; False if no points."""
    folds = [(name, label, validation[name]["points"]) for name, label in FOLDS if validation[name]["points"]]
    if not folds:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.4))
    for ax, (title, key) in zip(axes, (("N_ej", "n_ej"), ("e", "e"))):
        top = 0.0
        for (name, label, points), marker in zip(folds, ("o", "s")):
            pts = [p for p in points if np.isfinite(num(p[key])) and np.isfinite(num(p[f"{key}_predicted"]))]
            x = np.array([num(p[f"{key}_predicted"]) for p in pts])
            y = np.array([num(p[key]) for p in pts])
            err = np.array([num(p[f"{key}_se"]) if np.isfinite(num(p[f"{key}_se"])) else 0.0 for p in pts])
            ax.errorbar(x, y, yerr=err, fmt=marker, ms=3, lw=0.6, alpha=0.6, label=label)
            top = max(top, float(np.max(np.concatenate([x, y]))) if len(pts) else 0.0)
        ax.plot([0, top], [0, top], "k-", lw=0.8)
        ax.set_xlabel(f"{title}, predicted by the law refitted without it")
        ax.set_ylabel(f"{title}, DEM (point mean +- s.e.)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return True


def markdown(validation):
    """The skill table: the shares within 1 and 2 and the worst |z|, over all points and Fr >= 20."""
    s = validation["spread"]
    md = ["", "## Predicting what the fit left out (`--validate`)", "",
          f"z = {validation['z']}; with the model's band, the error also holds the band the refitted model "
          f"states (`Model::uncertainty_bands`): its mean band for a bed's point pooled over the packings, its bed "
          f"band for one packing's (a model without bands, as a dry calibration: the training packings' spread "
          f"alone). The packings' spread of one packing's point mean, over all packings ("
          f"{s['points']} points): N_ej variance {s.get('n_ej_poisson', 0.0):.3g} N_ej + "
          f"({s['n_ej_relative']:.3g} N_ej)^2, {s['e']:.3f} in e, {s['e_z']:.3f} in e_z. A calibrated band "
          f"holds about 68 % and 95 % within 1 and 2.", "",
          "| fold | quantity | all: within 1 / 2, worst | Fr >= 20 | near threshold | below threshold |",
          "|---|---|---|---|---|---|"]
    for name, label in FOLDS:
        skill = validation[name]["skill"]
        if not validation[name]["points"]:
            continue
        for title, _, banded in QUANTITIES + (("N_ej, the paper's law", None, None),):
            for row_name in (title, banded) if banded else (title,):
                cells = []
                for subset in ("all", "Fr >= 20", "near threshold", "below threshold"):
                    k = skill[row_name][subset]
                    cells.append("-" if not k["points"] else
                                 f"{100 * k['within_1']:.0f} % / {100 * k['within_2']:.0f} %, {k['worst']:.1f}")
                md.append(f"| {label} | {row_name} | " + " | ".join(cells) + " |")
    widths = band_widths(validation)
    if widths:
        md += ["", "How wide the model's band is for N_ej, beside the DEM's own standard errors (medians over the "
               "left-out points with Fr >= 20):", "", "| fold | band sd | DEM s.e. |", "|---|---|---|"]
        md += [f"| {label} | {band:.3g} | {se:.3g} |" for label, band, se in widths]
    for s in validation["skipped"]:
        md.append(f"\nSkipped: {s}")
    return md


def band_widths(validation):
    """(fold, median band sd, median DEM s.e.) of N_ej over the left-out points with Fr >= 20."""
    out = []
    for name, label in FOLDS:
        pts = [p for p in validation[name]["points"] if p["Fr"] >= 20 and "n_ej_band_sd" in p]
        if pts:
            out.append((label, float(np.median([num(p["n_ej_band_sd"]) for p in pts])),
                        float(np.nanmedian([num(p["n_ej_se"]) for p in pts]))))
    return out


def section(fit, out):
    """The report's cross-validation section and figure, or nothing when the fit was not validated."""
    validation = fit.get("validation")
    if not validation:
        return []
    md = markdown(validation)
    if figure(validation, os.path.join(out, "validation.png")):
        md += ["", "![Predicted against measured](validation.png)"]
    return md
