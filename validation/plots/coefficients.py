"""Figures of bearing coefficients: sweeps against speed (`tpjb coefficients`) and the
coeff-frequency study's coefficients against whirl frequency.

    coefficient_figure(series, units="us", path) -> path
        series: list of (label, CoefficientSweep). Three panels against speed [rpm]: direct and
        cross stiffness (Kxx, Kyy solid/dashed; Kxy thin), direct damping (Cxx, Cyy), minimum film
        thickness. units "us": lbf/in, lbf s/in, mil; "si": N/m, N s/m, micrometre.
    coeff_frequency_figures(result, directory) -> [paths]   registered plot of `coeff-frequency`
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tpjb.reference.units import LBF_PER_IN, LBF_S_PER_IN, from_si
from tpjb.validation.plots.figure import pyplot, save

UNIT_LABELS = {"us": {"k": "lbf/in", "c": "lbf*s/in", "h": "mil"},
               "si": {"k": "N/m", "c": "N*s/m", "h": "micrometer"}}


def convert(values, kind: str, units: str) -> np.ndarray:
    """SI values of kind 'k' (stiffness), 'c' (damping), 'h' (length) in the display units."""
    dim = {"k": "stiffness", "c": "damping", "h": "length"}[kind]
    factor = from_si(1.0, dim, UNIT_LABELS[units][kind])
    return np.asarray(values, dtype=float) * factor


def coefficient_figure(series, units: str, path) -> str:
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
    return save(fig, path, dpi=120)


# ---- coeff-frequency -----------------------------------------------------------------------------
COLORS = {"default": "tab:blue", "rigid": "tab:orange", "sphere1in": "tab:green"}
LABELS = {"default": "default (ball in socket)", "rigid": "rigid pivots",
          "sphere1in": "1-in sphere on flat"}


def coeff_frequency_figures(result, directory) -> list[str]:
    """(1) Kxx, Kxy, Cxx, Cxy [lbf/in, lbf s/in] against whirl ratio per pivot (the dense "curve"
    rows, else the "reduced" rows), with the time-domain identifications as markers; (2) identification error against whirl ratio, with the tolerance."""
    plt = pyplot()
    red = [r for r in result.table if r["part"] == "curve"] or \
        [r for r in result.table if r["part"] == "reduced"]
    td = [r for r in result.table if r["part"] == "time-domain"]
    lbf_in, lbf_s_in = 1.0 / LBF_PER_IN, 1.0 / LBF_S_PER_IN     # N/m -> lbf/in, N s/m -> lbf s/in
    fig, axes = plt.subplots(2, 2, figsize=(10.5, 7.5), sharex=True)
    panels = (("kxx", lbf_in, "Kxx [lbf/in]"), ("kxy", lbf_in, "Kxy [lbf/in]"),
              ("cxx", lbf_s_in, "Cxx [lbf s/in]"), ("cxy", lbf_s_in, "Cxy [lbf s/in]"))
    for ax, (name, f, label) in zip(axes.ravel(), panels):
        for tag in COLORS:
            rows = sorted((r for r in red if r["pivot"] == tag), key=lambda r: r["whirl_ratio"])
            if not rows:
                continue
            ax.plot([r["whirl_ratio"] for r in rows], [r[name] * f for r in rows], "-",
                    color=COLORS[tag], label=LABELS[tag])
            pts = [r for r in td if r["pivot"] == tag]
            if pts:
                ax.plot([r["whirl_ratio"] for r in pts], [r[f"{name}_td"] * f for r in pts], "o",
                        mfc="none", color=COLORS[tag])
        ax.axhline(0.0, color="k", lw=0.7)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("whirl ratio omega / Omega")
    axes[0, 0].legend(fontsize=8, title="lines: reduced linear; o: time domain", title_fontsize=8)
    fig.suptitle("Table-1 bearing, 3600 rpm, 1000 lbf: reduced coefficients vs whirl frequency")
    d = Path(directory)
    p1 = save(fig, d / "coeff-frequency.png", dpi=110)

    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    for tag in COLORS:
        pts = sorted((r for r in td if r["pivot"] == tag), key=lambda r: r["whirl_ratio"])
        if not pts:
            continue
        ax.semilogy([r["whirl_ratio"] for r in pts], [r["z_err"] for r in pts], "o-",
                    color=COLORS[tag], label=f"{LABELS[tag]}, A = 1 % C_b")
        half = [r for r in pts if "z_err_half" in r]
        ax.semilogy([r["whirl_ratio"] for r in half], [r["z_err_half"] for r in half], "s--",
                    color=COLORS[tag], mfc="none", label=f"{LABELS[tag]}, A = 0.5 % C_b")
        ax.semilogy([r["whirl_ratio"] for r in pts], [r["tolerance"] for r in pts], ":",
                    color=COLORS[tag], lw=1)
    ax.set_xlabel("whirl ratio omega / Omega")
    ax.set_ylabel("max |Z_td - Z_r| / max |Z_r|")
    ax.set_title("time-domain identification vs reduced impedance (dotted: tolerance)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    p2 = save(fig, d / "coeff-frequency-error.png", dpi=110)
    return [p1, p2]
