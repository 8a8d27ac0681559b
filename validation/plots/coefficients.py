"""Plots of coefficient sweeps (separate from the computation; matplotlib, Agg backend).

    coefficient_figure(series, units="us", path=None) -> matplotlib Figure

series: list of (label, CoefficientSweep). Three panels against speed [rpm]: direct and cross
stiffness (Kxx, Kyy solid/dashed; Kxy, Kyx thin), direct damping (Cxx, Cyy), minimum film
thickness. units "us": lbf/in, lbf s/in, mil; "si": N/m, N s/m, micrometre. Colours per series.
"""

from __future__ import annotations

import numpy as np

from tpjb.reference.units import from_si
from tpjb.validation.plots.figure import pyplot

UNIT_LABELS = {"us": {"k": "lbf/in", "c": "lbf*s/in", "h": "mil"},
               "si": {"k": "N/m", "c": "N*s/m", "h": "micrometer"}}


def convert(values, kind: str, units: str) -> np.ndarray:
    """SI values of kind 'k' (stiffness), 'c' (damping), 'h' (length) in the display units."""
    dim = {"k": "stiffness", "c": "damping", "h": "length"}[kind]
    factor = from_si(1.0, dim, UNIT_LABELS[units][kind])
    return np.asarray(values, dtype=float) * factor


def coefficient_figure(series, units: str = "us", path: str | None = None):
    """Stiffness, damping and minimum film against speed for every (label, sweep); saved to `path`."""
    plt = pyplot()

    lab = UNIT_LABELS[units]
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 9.5), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (label, sw) in enumerate(series):
        col = colours[i % len(colours)]
        rpm = sw.speeds * 30.0 / np.pi
        ax = axes[0]
        ax.plot(rpm, convert(sw.column("kxx"), "k", units), "-", color=col, label=f"{label} Kxx")
        ax.plot(rpm, convert(sw.column("kyy"), "k", units), "--", color=col, label=f"{label} Kyy")
        ax.plot(rpm, convert(sw.column("kxy"), "k", units), ":", color=col, lw=1,
                label=f"{label} Kxy")
        ax = axes[1]
        ax.plot(rpm, convert(sw.column("cxx"), "c", units), "-", color=col, label=f"{label} Cxx")
        ax.plot(rpm, convert(sw.column("cyy"), "c", units), "--", color=col, label=f"{label} Cyy")
        axes[2].plot(rpm, convert(sw.column("min_film"), "h", units), "-", color=col, label=label)
    axes[0].set_ylabel(f"stiffness [{lab['k']}]")
    axes[1].set_ylabel(f"damping [{lab['c']}]")
    axes[2].set_ylabel(f"minimum film [{lab['h']}]")
    axes[2].set_xlabel("speed [rpm]")
    ratio = series[0][1].points[0].reduced.whirl_ratio if series else 1.0
    axes[0].set_title(f"Reduced bearing coefficients (whirl ratio {ratio:g})")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig
