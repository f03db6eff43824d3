"""The caption line every report figure carries: the campaigns, packings, angles, Co and Omega of the
impacts it draws, so that a figure read without its page says what it shows."""
import os

import matplotlib.pyplot as plt  # after the caller chose its backend


def _values(impacts, key, unit="", scale=1.0):
    v = sorted({r[key] for r in impacts})
    if not v:
        return "-"
    text = ", ".join(f"{scale * x:g}" for x in v) if len(v) <= 6 else f"{scale * v[0]:g} to {scale * v[-1]:g} ({len(v)} values)"
    return text + unit


def caption(impacts, folders):
    """One line: the results folders' names (first and last of many), then what the impacts span."""
    names = [os.path.basename(os.path.normpath(f)) for f in folders]
    campaigns = ", ".join(names) if len(names) <= 3 else f"{len(names)} campaigns ({names[0]} ... {names[-1]})"
    return (f"{campaigns}; packings {_values(impacts, 'packing')}; $\\theta$ {_values(impacts, 'theta', ' deg')}; "
            f"Co {_values(impacts, 'co')}; $\\Omega$ {_values(impacts, 'omega', ' %', 100.0)}; {len(impacts)} impacts")


def save_with_caption(fig, path, impacts, folders, dpi=130):
    """Lays the figure out above its caption line, writes it to `path` and closes it."""
    fig.text(0.5, 0.008, caption(impacts, folders), ha="center", va="bottom", fontsize=6, color="0.35")
    fig.tight_layout(rect=(0, 0.035, 1, 1))
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
