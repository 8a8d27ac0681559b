"""Figures of study `backbone`, drawn from its typed result (`backbone.BackboneData`, the
StudyResult's `data`); nothing is computed here but unit conversion.

    backbone_figures(result, directory) -> [paths]
        backbone.png: K_eff (top) and C_eff (bottom) [lbf/in, lbf s/in] against the forward orbit
            radius |r_f| / C_b, one column per bearing, one line per reading; the linear model's
            value at zero amplitude as a marker on the axis, a cross at the last orbit before a
            film contact.
        backbone_split.png: the "built-in" reading's K (log scale when all positive) and C of the
            whole bearing, the film and the pivot (series parts, 1/Z = 1/Z_film + 1/Z_pivot)
            against |r_f| / C_b, one column per bearing.
"""

from __future__ import annotations

import math
from pathlib import Path

from tpjb.reference.units import LBF_PER_IN, LBF_S_PER_IN
from tpjb.validation.plots.figure import new_figure, save


def _bearings(data) -> list[str]:
    out = []
    for c in data.curves:
        if c.bearing not in out:
            out.append(c.bearing)
    return out


def _effective(data, path) -> str:
    names = _bearings(data)
    fig, axes = new_figure(2, len(names), size=(4.2 * len(names), 7.0))
    for j, name in enumerate(names):
        ax_k, ax_c = axes[0, j], axes[1, j]
        for i, c in enumerate(x for x in data.curves if x.bearing == name):
            color = f"C{i % 10}"
            label = c.reading if not c.unstable else f"{c.reading} (unstable, not swept)"
            o, k, cc = c.series("eff")
            ax_k.plot(o, k / LBF_PER_IN, "o-", ms=3, color=color, label=label)
            ax_c.plot(o, cc / LBF_S_PER_IN, "o-", ms=3, color=color, label=label)
            lin = c.linear
            ax_k.plot([0.0], [lin.Z.real / LBF_PER_IN], "<", color=color, ms=6)
            ax_c.plot([0.0], [lin.Z.imag / lin.speed / LBF_S_PER_IN], "<", color=color, ms=6)
            if c.contact and o.size:
                ax_k.plot(o[-1:], k[-1:] / LBF_PER_IN, "x", color=color, ms=9)
                ax_c.plot(o[-1:], cc[-1:] / LBF_S_PER_IN, "x", color=color, ms=9)
        ax_k.set_title(f"{name}: K_eff = Re Z", fontsize=9)
        ax_c.set_title(f"{name}: C_eff = Im Z / Omega", fontsize=9)
        ax_k.set_ylabel("K_eff [lbf/in]")
        ax_c.set_ylabel("C_eff [lbf s/in]")
        for ax in (ax_k, ax_c):
            ax.set_xlabel("forward orbit radius |r_f| / C_b")
            ax.set_xlim(left=0.0)
            ax.grid(True, alpha=0.3)
        ax_k.legend(fontsize=7)
    fig.suptitle("First-harmonic effective impedance Z = -f_f / r_f vs orbit size "
                 "(triangle: linear model; cross: last orbit before film contact)", fontsize=10)
    return save(fig, path, dpi=110)


def _split(data, path, reading: str = "built-in") -> str:
    names = [n for n in _bearings(data)
             if any(c.bearing == n and c.reading == reading for c in data.curves)]
    fig, axes = new_figure(2, max(1, len(names)), size=(4.2 * max(1, len(names)), 7.0))
    for j, name in enumerate(names):
        c = data.curve(name, reading)
        positive = True
        for part, style in (("eff", "k-"), ("film", "b--"), ("pivot", "r:")):
            o, k, cc = c.series(part)
            finite = [math.isfinite(v) for v in k]
            if not any(finite):
                continue
            positive = positive and bool(min(k[finite]) > 0)
            axes[0, j].plot(o[finite], k[finite] / LBF_PER_IN, style, marker="o", ms=3,
                            label=part)
            axes[1, j].plot(o[finite], cc[finite] / LBF_S_PER_IN, style, marker="o", ms=3,
                            label=part)
        if positive and c.points:
            axes[0, j].set_yscale("log")         # pivot and film K differ by up to 100 x
        axes[0, j].set_title(f"{name} ({reading}): K", fontsize=9)
        axes[1, j].set_title(f"{name} ({reading}): C", fontsize=9)
        axes[0, j].set_ylabel("K [lbf/in]")
        axes[1, j].set_ylabel("C [lbf s/in]")
        for ax in axes[:, j]:
            ax.set_xlabel("forward orbit radius |r_f| / C_b")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7)
    fig.suptitle("Film and pivot parts in series: 1/Z = 1/Z_film + 1/Z_pivot", fontsize=10)
    return save(fig, path, dpi=110)


def backbone_figures(result, directory) -> list[str]:
    """Both figures of the module docstring into `directory`; [] when the result carries no data
    (a failed run)."""
    data = getattr(result, "data", None)
    if data is None or not data.curves:
        return []
    d = Path(directory)
    return [_effective(data, d / "backbone.png"), _split(data, d / "backbone_split.png")]
