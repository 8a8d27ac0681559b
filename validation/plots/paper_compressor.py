"""Figures of study `paper-compressor`, drawn from its typed result (`result.data`, a
`paper_compressor_results.PaperCompressorResult`; matplotlib, Agg backend). Plots never compute:
every curve and number is in the result; here they are only converted to engineering units
(rpm, mil, lbf, oz in) and drawn. The judged bearing (the impeller end) is drawn; the coupling
end's numbers are in the study's table.

    paper_compressor_figures(result, directory) -> [paths]     registered plot of the study;
    files paper_compressor_<name>.png:
        startup_response    one row per configuration: journal response (half peak-to-peak)
                            and dynamic bearing load against speed, the unbalances overlaid,
                            each with the linear response beside it (dashed); a stopped run
                            drawn up to its stop, marked x and labelled with the stop speed
        peaks_vs_unbalance  critical speed, peak response and peak dynamic load against
                            unbalance per configuration, the linear model's straight line
                            (dashed); hollow markers: runs that stopped (peak up to the stop)
        steady_orbits       at the rated speed with the steady unbalance, per configuration:
                            the whirl orbit over the clearance circle (pads and pivots drawn)
                            and the pivot load history of every pad
        pivot_loads         largest and smallest pivot load against speed at the largest
                            unbalance, configurations overlaid; the fraction of the swept
                            speed range with a pivot unloaded, per configuration and unbalance
        jumps               the response of every run with a jump, each jump marked with its
                            speed and the size of the drop
        linear_1987         the 1987 linear study: bearing dynamic load against speed,
                            original and reduced shafts
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tpjb.reference.units import LBF, MIL, OZ_IN, RPM
from tpjb.validation.plots.figure import pyplot, save

ROLE_COLORS = {"original": "tab:red", "reduced": "tab:blue", "alternate": "tab:green"}


def _level_colors(levels):
    from matplotlib import colormaps

    cmap = colormaps["viridis"]
    n = max(1, len(levels) - 1)
    return {u: cmap(0.9 * i / n) for i, u in enumerate(levels)}


def _legend(ax, **kw) -> None:
    """A legend when the axes have labelled artists (matplotlib warns otherwise)."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def _label(s) -> str:
    text = f"{s.amount / OZ_IN:g} oz in"
    if not s.completed:
        text += f" ({s.status} at {s.reached / RPM:.0f} rpm)"
    return text


def startup_response_figure(data, path) -> str:
    plt = pyplot()
    roles = list(data.roles)
    fig, axes = plt.subplots(len(roles), 2, figsize=(12.0, 3.6 * len(roles)), squeeze=False)
    for row, role in zip(axes, roles):
        case = data.roles[role]
        colors = _level_colors(data.levels[case])
        lin = data.linear.get(case)
        for s in (s for s in data.startups if s.config == case):
            b = s.bearing(data.judged)
            c = colors.get(s.amount, "k")
            if b is not None and b.speed.size:
                row[0].plot(b.speed / RPM, b.half_pp / MIL, color=c, lw=1.0, label=_label(s))
                row[1].plot(b.speed / RPM, b.dynamic_load / LBF, color=c, lw=1.0, label=_label(s))
                if not s.completed:
                    row[0].plot(b.speed[-1] / RPM, b.half_pp[-1] / MIL, "x", color=c, ms=9)
                    row[1].plot(b.speed[-1] / RPM, b.dynamic_load[-1] / LBF, "x", color=c, ms=9)
            elif not s.completed:
                for ax in row:
                    ax.plot([], [], "x", color=c, label=_label(s) + ", nothing recorded")
            if lin is not None and data.judged in lin.bearings:
                j = lin.bearings.index(data.judged)
                row[0].plot(lin.speeds / RPM, s.amount * lin.response[:, j] / MIL, "--", color=c,
                            lw=0.7)
                row[1].plot(lin.speeds / RPM, s.amount * lin.load[:, j] / LBF, "--", color=c,
                            lw=0.7)
        row[0].set_ylabel("half peak-to-peak [mil]")
        row[1].set_ylabel("dynamic bearing load [lbf]")
        for ax in row:
            ax.set_title(f"{role} ({case}), {data.judged}; dashed: linear", fontsize=9)
            ax.set_xlabel("speed [rpm]")
            ax.grid(alpha=0.3)
            _legend(ax, fontsize=7)
    return save(fig, path, dpi=100)


def peaks_figure(data, path) -> str:
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(15.0, 4.6))
    for role, case in data.roles.items():
        color = ROLE_COLORS.get(role, "k")
        pts = {"done": ([], [], [], []), "stopped": ([], [], [], [])}
        for s in (s for s in data.startups if s.config == case):
            b = s.bearing(data.judged)
            if b is None or not b.speed.size:
                continue
            p = pts["done" if s.completed else "stopped"]
            p[0].append(s.amount / OZ_IN)
            p[1].append(b.peak_speed / RPM)
            p[2].append(b.peak_half_pp / MIL)
            p[3].append(b.peak_dynamic_load / LBF)
        for kind, marker in (("done", "o"), ("stopped", "o")):
            u, n, a, f = pts[kind]
            face = color if kind == "done" else "none"
            lab = role if kind == "done" else f"{role}, stopped (peak up to the stop)"
            for ax, v in zip(axes, (n, a, f)):
                if u:
                    ax.plot(u, v, marker, mfc=face, mec=color, ls="", label=lab)
        lin = data.linear.get(case)
        if lin is not None and data.judged in lin.bearings:
            j = lin.bearings.index(data.judged)
            u = np.array([0.0, max(data.levels[case]) / OZ_IN])
            axes[0].axhline(lin.speeds[int(np.argmax(lin.response[:, j]))] / RPM, color=color,
                            ls="--", lw=0.8)
            axes[1].plot(u, u * OZ_IN * lin.response[:, j].max() / MIL, "--", color=color, lw=0.8)
            axes[2].plot(u, u * OZ_IN * lin.load[:, j].max() / LBF, "--", color=color, lw=0.8,
                         label=f"{role}, linear")
    for ax, lab in zip(axes, ("critical speed [rpm]", "peak half peak-to-peak [mil]",
                              "peak dynamic load [lbf]")):
        ax.set_xlabel("unbalance [oz in]")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        _legend(ax, fontsize=7)
    fig.suptitle(f"{data.judged}: nonlinear startups (points) and linear model (dashed)",
                 fontsize=10)
    return save(fig, path, dpi=100)


def _draw_bearing(ax, b, reach: float = 1.0) -> None:
    """Clearance circle (radius 1 in units of C_b), pads as arcs outside it, pivots as markers;
    equal axes wide enough for an orbit reaching `reach` C_b."""
    th = np.linspace(0, 2 * math.pi, 361)
    ax.plot(np.cos(th), np.sin(th), "k--", lw=0.8)
    for k, (phi, (a0, a1)) in enumerate(zip(b.pivot_angles, b.pad_edges)):
        arc = np.linspace(a0, a1, 40)
        ax.plot(1.12 * np.cos(arc), 1.12 * np.sin(arc), color="tab:gray", lw=4,
                solid_capstyle="butt")
        ax.plot(1.25 * math.cos(phi), 1.25 * math.sin(phi), "v", color="tab:red", ms=6)
        ax.annotate(f"{k}", (1.42 * math.cos(phi), 1.42 * math.sin(phi)), ha="center",
                    va="center", fontsize=8)
    lim = max(1.6, 1.1 * reach)
    ax.set_aspect("equal")
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)


def steady_figure(data, path) -> str:
    plt = pyplot()
    runs = list(data.steady)
    fig, axes = plt.subplots(2, max(1, len(runs)), figsize=(5.5 * max(1, len(runs)), 10.0),
                             squeeze=False, gridspec_kw={"height_ratios": [1.3, 1.0]})
    role_of = {c: r for r, c in data.roles.items()}
    for col, s in enumerate(runs):
        ax, bx = axes[0, col], axes[1, col]
        title = (f"{role_of.get(s.config, s.config)}: {s.speed / RPM:.0f} rpm, "
                 f"{s.amount / OZ_IN:g} oz in")
        if not s.completed:
            title += f"\n{s.status} after {s.revolutions_done} of {s.revolutions} rev"
        b = s.bearing(data.judged)
        if b is None:
            ax.set_title(title + " (nothing recorded)", fontsize=9)
            continue
        reach = float(np.max(np.hypot(b.x, b.y)) / b.clearance) if b.x.size else 1.0
        _draw_bearing(ax, b, reach)
        ax.plot(b.x / b.clearance, b.y / b.clearance, color="tab:blue", lw=1.0)
        ax.set_title(f"{title}\n{data.judged}, last {s.window_revolutions} rev", fontsize=9)
        ax.set_xlabel("x / C_b")
        ax.set_ylabel("y / C_b")
        t_rev = b.t * s.speed / (2 * math.pi)
        for k in range(b.pivot_load.shape[1]):
            bx.plot(t_rev, b.pivot_load[:, k] / LBF, lw=1.0, label=f"pad {k}")
        bx.set_xlabel("time [revolutions]")
        bx.set_ylabel("pivot load [lbf]")
        bx.grid(alpha=0.3)
        _legend(bx, fontsize=7, ncol=3)
    return save(fig, path, dpi=100)


def pivot_figure(data, path) -> str:
    plt = pyplot()
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(13.0, 4.8))
    for role, case in data.roles.items():
        color = ROLE_COLORS.get(role, "k")
        top = max(data.levels[case])
        s = next((s for s in data.startups if s.config == case and s.amount == top), None)
        b = s.bearing(data.judged) if s is not None else None
        if b is None or not b.speed.size:
            continue
        lab = f"{role}, {top / OZ_IN:g} oz in" + ("" if s.completed else
                                                 f" ({s.status} at {s.reached / RPM:.0f} rpm)")
        ax.plot(b.speed / RPM, b.pivot_max / LBF, "-", color=color, lw=1.0, label=f"{lab}: max")
        ax.plot(b.speed / RPM, b.pivot_min / LBF, ":", color=color, lw=1.0, label=f"{lab}: min")
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel(f"pivot load over the pads of {data.judged} [lbf]")
    ax.grid(alpha=0.3)
    _legend(ax, fontsize=7)
    labels, values, colors = [], [], []
    for s in data.startups:
        b = s.bearing(data.judged)
        role = next(r for r, c in data.roles.items() if c == s.config)
        labels.append(f"{role}\n{s.amount / OZ_IN:g}" + ("" if s.completed else "*"))
        values.append(100 * b.unloaded_speed_fraction if b is not None else 0.0)
        colors.append(ROLE_COLORS.get(role, "k"))
    bx.bar(range(len(values)), values, color=colors)
    bx.set_xticks(range(len(values)), labels, fontsize=7)
    bx.set_ylabel("speed range with a pivot unloaded [%]")
    bx.set_title("per configuration and unbalance [oz in] (* stopped: up to the stop)", fontsize=9)
    bx.grid(alpha=0.3, axis="y")
    return save(fig, path, dpi=100)


def jumps_figure(data, path) -> str:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    any_jump = False
    for s in data.startups:
        b = s.bearing(data.judged)
        if b is None or not b.jumps:
            continue
        any_jump = True
        role = next(r for r, c in data.roles.items() if c == s.config)
        line, = ax.plot(b.speed / RPM, b.half_pp / MIL, lw=1.0, label=f"{role}, {_label(s)}")
        for w, before, after in b.jumps:
            ax.annotate(f"{w / RPM:.0f} rpm\n-{(before - after) / MIL:.2f} mil",
                        (w / RPM, before / MIL), fontsize=7, color=line.get_color(),
                        xytext=(5, 5), textcoords="offset points")
            ax.plot([w / RPM, w / RPM], [before / MIL, after / MIL], color=line.get_color(),
                    lw=2.0)
    if not any_jump:
        ax.text(0.5, 0.5, f"no jumps in any run ({data.judged})", ha="center", va="center",
                transform=ax.transAxes)
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("half peak-to-peak [mil]")
    ax.set_title(f"jumps: the response drops (> 30 %, lasting 3 revolutions), {data.judged}",
                 fontsize=9)
    ax.grid(alpha=0.3)
    _legend(ax, fontsize=7)
    return save(fig, path, dpi=100)


def linear_1987_figure(data, path) -> str | None:
    loads = data.linear_1987
    if not loads or "speed_rpm" not in loads:
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    for k, v in loads.items():
        if k != "speed_rpm":
            ax.plot(loads["speed_rpm"], v, lw=1.0, label=k.removesuffix("_lbf"))
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("bearing dynamic load [lbf]")
    ax.set_title("1987 linear study: constant bearing stiffness, 1987 unbalance", fontsize=9)
    ax.grid(alpha=0.3)
    _legend(ax, fontsize=7)
    return save(fig, path, dpi=100)


def paper_compressor_figures(result, directory) -> list[str]:
    """Write the study's figures into `directory` (module docstring); returns their paths."""
    data = result.data
    d = Path(directory)
    paths = [startup_response_figure(data, d / "paper_compressor_startup_response.png"),
             peaks_figure(data, d / "paper_compressor_peaks_vs_unbalance.png"),
             steady_figure(data, d / "paper_compressor_steady_orbits.png"),
             pivot_figure(data, d / "paper_compressor_pivot_loads.png"),
             jumps_figure(data, d / "paper_compressor_jumps.png"),
             linear_1987_figure(data, d / "paper_compressor_linear_1987.png")]
    return [p for p in paths if p is not None]
