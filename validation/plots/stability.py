"""Figures of the stability studies, drawn from their results (matplotlib, Agg backend).

    compressor_stability_figures(result, directory) -> [paths]   registered plot of `compressor-stability`:
        (1) least-stable log decrement and frequency vs speed per configuration; (2) the 6300 rpm
        sensitivity of the least-stable log decrement (horizontal bars, baseline line, zero line);
        (3) the per-element / per-pad log-decrement contributions of the baseline least-stable mode.
    instability_growth_figures(result, directory) -> [path]      registered plot of `instability-growth`
        (from its `GrowthRecord`, `result.data`):
        top, the free whirl's growth (maxima of the coupling-end journal, log scale) against the
        routes' exponential e^(sigma t); bottom, the largest journal radius per revolution (% of
        C_b) while the whirl grows on to where the run ends.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

from tpjb.validation.plots.figure import pyplot, save

COLORS = {"compressor_original": "tab:red", "compressor_reduced": "tab:blue",
          "compressor_alternate": "tab:green"}


def compressor_stability_figures(result, directory) -> list[str]:
    """Write the three figures into `directory`; returns their paths."""
    plt = pyplot()
    d = Path(directory)
    paths = []

    camp = [r for r in result.table if r["part"] == "campbell"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 7.0), sharex=True)
    for case, color in COLORS.items():
        for rank, style in ((1, "-o"), (2, "--s")):
            rows = sorted((r for r in camp if r["case"] == case and r["rank"] == rank),
                          key=lambda r: r["speed_rpm"])
            if not rows:
                continue
            s = [r["speed_rpm"] for r in rows]
            lab = case.replace("compressor_", "") + (" (least stable)" if rank == 1 else " (2nd)")
            a1.plot(s, [r["logdec"] for r in rows], style, color=color, ms=4, label=lab,
                    alpha=1.0 if rank == 1 else 0.5)
            a2.plot(s, [r["freq_cpm"] for r in rows], style, color=color, ms=4,
                    alpha=1.0 if rank == 1 else 0.5)
    a1.axhline(0.0, color="k", lw=0.8)
    a1.set_ylabel("log decrement")
    a1.legend(fontsize=7)
    a1.grid(alpha=0.3)
    a2.set_ylabel("damped frequency [cpm]")
    a2.set_xlabel("speed [rpm]")
    a2.grid(alpha=0.3)
    fig.suptitle("Compressor, pad DOFs in the state: least-stable modes vs speed")
    paths.append(save(fig, d / "compressor-stability-campbell.png", dpi=110))

    sens = [r for r in result.table if r["part"] == "sensitivity"]
    if sens:
        base = next((r["logdec"] for r in sens if r["variant"] == "case default"), math.nan)
        fig, ax = plt.subplots(figsize=(9.5, 0.35 * len(sens) + 1.5))
        y = list(range(len(sens)))[::-1]
        vals = [r["logdec"] if r.get("logdec") is not None and math.isfinite(r["logdec"]) else 0.0
                for r in sens]
        ax.barh(y, vals, color=["tab:green" if v > 0 else "tab:red" for v in vals])
        for yi, r, v in zip(y, sens, vals):
            txt = "no equilibrium" if r.get("error") else f"{v:+.3f}"
            ax.text(v, yi, " " + txt, va="center", fontsize=7)
        ax.set_yticks(y)
        ax.set_yticklabels([r["variant"] for r in sens], fontsize=7)
        ax.axvline(0.0, color="k", lw=0.8)
        if math.isfinite(base):
            ax.axvline(base, color="k", ls="--", lw=0.8)
        ax.set_xlabel("least-stable log decrement at 6300 rpm (original)")
        ax.grid(alpha=0.3, axis="x")
        paths.append(save(fig, d / "compressor-stability-sensitivity.png", dpi=110))

    en = [r for r in result.table if r["part"] == "energy"]
    if en:
        fig, ax = plt.subplots(figsize=(7.5, 0.3 * len(en) + 1.5))
        y = list(range(len(en)))[::-1]
        v = [r["logdec_contribution"] for r in en]
        ax.barh(y, v, color=["tab:green" if x > 0 else "tab:red" for x in v])
        ax.set_yticks(y)
        ax.set_yticklabels([r["element"] for r in en], fontsize=7)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_xlabel("contribution to the log decrement (exact energy split)")
        ax.grid(alpha=0.3, axis="x")
        paths.append(save(fig, d / "compressor-stability-energy.png", dpi=110))
    return paths


def instability_growth_figures(result, directory) -> list[str]:
    """Write the figure into `directory`; returns its path in a list."""
    plt = pyplot()

    g = result.data                                  # instability_growth.GrowthRecord
    speed = g.speed_rpm
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 7.0))
    if g.peak_times:
        t = g.peak_times
        a1.semilogy(t, g.peak_pct, "ko", label="transient: journal maxima")
        for route, style in (("linear", "r-"), ("jacobian", "b--")):
            if route in g.routes:
                s, cpm = g.routes[route]
                a1.semilogy(t, [g.peak_pct[0] * math.exp(s * (x - t[0])) for x in t], style,
                            label=f"{route}: sigma = {s:.3f} 1/s, {cpm:.0f} cpm")
        a1.set_xlabel("time [s]")
        a1.set_ylabel("coupling-end journal y, maxima [% C_b]")
        a1.set_title(f"compressor_original, {speed:.0f} rpm: free growth of the least-stable mode")
        a1.legend(fontsize=8)
        a1.grid(True, which="both", alpha=0.3)
    if g.revolutions:
        for name, color in (("coupling_end", "tab:red"), ("impeller_end", "tab:blue")):
            if name in g.max_radius_pct:
                a2.plot(g.revolutions, g.max_radius_pct[name], color=color, label=name)
        a2.set_xlabel("revolution after the fit window")
        a2.set_ylabel("largest journal radius [% C_b]")
        a2.set_title(textwrap.fill(g.outcome, 110), fontsize=7)
        a2.legend(fontsize=8)
        a2.grid(True, alpha=0.3)
    return [save(fig, Path(directory) / "instability_growth.png", dpi=120)]
