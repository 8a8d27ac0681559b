"""Figures of the sensitivity studies, drawn from their StudyResult tables (matplotlib, Agg backend).

    pivot_sensitivity_figures(result, directory) -> [paths]   registered plot of `pivot-sensitivity`
    plot_pivot_sensitivity(result, path)                      Kyy, Cyy (synchronous) and Kyy(0)
                                                              against the loaded pad's pivot stiffness
    plot_pivot_bars(result, path)                             % change of Kyy, Cyy vs the default
    cavitation_sensitivity_figures(result, directory)         registered plot of `cavitation-sensitivity`
    plot_cavitation(result, path)                             coefficients and pad loads against p_cav
    input_sensitivity_figures(result, directory)              registered plot of `input-sensitivity`
    plot_tornado(result, path, coefficient="kyy")             tornado chart of one coefficient

US-customary axes (lbf/in, lbf s/in, psi) because the reference cases are US-customary.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tpjb.reference.units import from_si
from tpjb.validation.plots.figure import pyplot, save


def _k(v):
    return from_si(v, "stiffness", "lbf/in")


def _c(v):
    return from_si(v, "damping", "lbf*s/in")


# ---- pivot ---------------------------------------------------------------------------------------
def plot_pivot_sensitivity(result, path) -> str:
    """Synchronous Kyy, Cyy and static Kyy(0) against the most loaded pad's pivot stiffness, one
    curve per bearing (flexures as lines, Hertz pivots as markers, rigid as a dashed level)."""
    plt = pyplot()
    rows = result.table
    tags = list(dict.fromkeys(r["bearing"] for r in rows))
    fig, axes = plt.subplots(1, 3, figsize=(14.0, 4.2))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, tag in enumerate(tags):
        col = colours[i % len(colours)]
        mine = [r for r in rows if r["bearing"] == tag]
        rigid = next(r for r in mine if r["family"] == "rigid")
        flex = sorted((r for r in mine if r["family"] == "flexure"), key=lambda r: r["stiffness_key"])
        hz = [r for r in mine if r["family"] in ("hertz", "default")]
        for ax, key, conv in zip(axes, ("kyy", "cyy", "k0yy"), (_k, _c, _k)):
            ax.plot([_k(r["pivot_stiffness"]) for r in flex], [conv(r[key]) for r in flex], "-",
                    color=col, label=f"{tag} flexure")
            ax.plot([_k(r["pivot_stiffness"]) for r in hz if r["pivot_stiffness"] > 0],
                    [conv(r[key]) for r in hz if r["pivot_stiffness"] > 0], "o", color=col,
                    mfc="none", label=f"{tag} Hertz")
            ax.axhline(conv(rigid[key]), color=col, ls="--", lw=0.8)
    for ax, lab in zip(axes, ("Kyy synchronous [lbf/in]", "Cyy synchronous [lbf s/in]",
                              "Kyy(0), zero frequency [lbf/in]")):
        ax.set_xscale("log")
        ax.set_xlabel("pivot stiffness of the most loaded pad [lbf/in]")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2)
    fig.suptitle("Pivot sensitivity (dashed: rigid pivot)")
    return save(fig, path, dpi=110)


def plot_pivot_bars(result, path) -> str:
    """Bar chart: % change of synchronous Kyy and Cyy of every pivot variant from the case default."""
    plt = pyplot()
    rows = result.table
    tags = list(dict.fromkeys(r["bearing"] for r in rows))
    fig, axes = plt.subplots(len(tags), 1, figsize=(10.0, 2.8 * len(tags)), squeeze=False)
    for ax, tag in zip(axes[:, 0], tags):
        mine = [r for r in rows if r["bearing"] == tag and r["family"] != "default"]
        d = next(r for r in rows if r["bearing"] == tag and r["family"] == "default")
        x = np.arange(len(mine))
        ax.bar(x - 0.2, [100 * (r["kyy"] / d["kyy"] - 1) for r in mine], 0.4, label="Kyy")
        ax.bar(x + 0.2, [100 * (r["cyy"] / d["cyy"] - 1) for r in mine], 0.4, label="Cyy")
        ax.set_xticks(x, [r["pivot"] for r in mine], rotation=30, ha="right", fontsize=7)
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylabel("change vs default [%]")
        ax.set_title(tag, fontsize=9)
        ax.grid(alpha=0.3, axis="y")
    axes[0, 0].legend(fontsize=8)
    return save(fig, path, dpi=110)


def pivot_sensitivity_figures(result, directory) -> list[str]:
    d = Path(directory)
    return [plot_pivot_sensitivity(result, d / "pivot-sensitivity.png"),
            plot_pivot_bars(result, d / "pivot-sensitivity-bars.png")]


# ---- cavitation ----------------------------------------------------------------------------------
def _p_axis(rows, x_inf):
    """(rows sorted by falling p_cav, their x positions [bar], -inf drawn at x_inf)."""
    rows = sorted(rows, key=lambda r: -r["p_cav_bar"])
    return rows, [r["p_cav_bar"] if math.isfinite(r["p_cav_bar"]) else x_inf for r in rows]


def plot_cavitation(result, path) -> str:
    """`cavitation-sensitivity` against p_cav [bar] (p_cav = -inf drawn at the left, marked):
    (1) change of the synchronous Kyy, Cyy at each static load; (2) the unloaded pads' film load at
    the frozen states (the whirl instants show the suction pulling the pads off their pivots) and
    their static pivot load; (3) cavitated fraction of the film area at the frozen states."""
    plt = pyplot()
    eq = [r for r in result.table if r.get("kind") == "equilibrium"]
    fixed = [r for r in result.table if str(r.get("kind", "")).startswith("fixed geometry")]
    fig, axes = plt.subplots(1, 3, figsize=(14.0, 4.2))
    finite = [r["p_cav_bar"] for r in eq + fixed if math.isfinite(r["p_cav_bar"])]
    x_inf = 1.5 * min(finite) if finite and min(finite) < 0 else -1.5
    for load in dict.fromkeys(r["load"] for r in eq):
        rows, x = _p_axis([r for r in eq if r["load"] == load], x_inf)
        ref = next(r for r in rows if r["p_cav_bar"] == 0.0)
        axes[0].plot(x, [100 * (r["kyy"] / ref["kyy"] - 1) for r in rows], "o-", label=f"Kyy, {load}")
        axes[0].plot(x, [100 * (r["cyy"] / ref["cyy"] - 1) for r in rows], "s--", label=f"Cyy, {load}")
        axes[1].plot(x, [from_si(r["unloaded_pad_load"], "force", "lbf") for r in rows], "o:",
                     label=f"static pivot load, {load}")
    for kind in dict.fromkeys(r["kind"] for r in fixed):
        rows, x = _p_axis([r for r in fixed if r["kind"] == kind], x_inf)
        state = kind.split(", ", 1)[1]
        axes[1].plot(x, [from_si(r["unloaded_pad_film_load"], "force", "lbf") for r in rows], "s-",
                     label=f"film load, frozen {state}")
        axes[2].plot(x, [r["cavitated_fraction"] for r in rows], "s-", label=f"frozen {state}")
    axes[0].set_ylabel("change from p_cav = 0 [%]")
    axes[1].set_ylabel("unloaded pads' load [lbf] (< 0: pulled off)")
    axes[2].set_ylabel("cavitated fraction of the film area")
    for ax in axes:
        ax.axvline(x_inf, color="grey", lw=0.6, ls=":")
        ax.set_xlabel(f"p_cav [bar] (at {x_inf:g}: -inf, no cavitation)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[1].axhline(0.0, color="k", lw=0.8)
    return save(fig, path, dpi=110)


def cavitation_sensitivity_figures(result, directory) -> list[str]:
    return [plot_cavitation(result, Path(directory) / "cavitation-sensitivity.png")]


# ---- inputs --------------------------------------------------------------------------------------
def plot_tornado(result, path, coefficient: str = "kyy") -> str:
    """Tornado chart: for each input of `input-sensitivity`, the % change of `coefficient` at its
    low and high value from the baseline, sorted by the larger swing."""
    plt = pyplot()
    rows = [r for r in result.table if r.get("input") not in (None, "baseline")]
    inputs = list(dict.fromkeys(r["input"] for r in rows))
    swings = []
    for name in inputs:
        ch = [r[f"{coefficient}_change_pct"] for r in rows if r["input"] == name]
        labels = [r["value"] for r in rows if r["input"] == name]
        swings.append((max(abs(c) for c in ch), name, ch, labels))
    swings.sort()
    fig, ax = plt.subplots(figsize=(8.0, 0.5 * len(swings) + 1.5))
    biggest = max((s[0] for s in swings), default=1.0)
    for i, (swing, name, ch, labels) in enumerate(swings):
        for c, lab in zip(ch, labels):
            ax.barh(i, c, color="tab:blue" if c >= 0 else "tab:orange", alpha=0.7)
            if swing >= 0.02 * biggest:            # label the visible bars only
                ax.text(c, i, f" {lab} ", va="center", ha="left" if c >= 0 else "right",
                        fontsize=7)
        if swing < 0.02 * biggest:
            ax.text(0, i, f"  max {swing:.2g} %", va="center", ha="left", fontsize=7)
    ax.set_yticks(range(len(swings)), [s[1] for s in swings])
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel(f"change of synchronous {coefficient.upper()} from the baseline [%]")
    ax.grid(alpha=0.3, axis="x")
    return save(fig, path, dpi=110)


def input_sensitivity_figures(result, directory) -> list[str]:
    d = Path(directory)
    return [plot_tornado(result, d / f"input-sensitivity-{c}.png", c) for c in ("kyy", "cyy")]
