"""Figures of transient results: orbits, pivot loads, startup responses (drawn from result
objects; matplotlib, Agg backend). Each returns the path written (`figure.save`).

    orbit_figure(result, bearing, revolutions, path)       bearing-only run (`tpjb orbit`)
        Top: the journal orbit of the last `revolutions`, normalised by the set clearance C_b, with
        the clearance circle, each pad drawn as an arc (schematically, outside the circle) and its
        pivot as a marker at the pivot angle. Bottom: every pad's pivot load [lbf] against time in
        revolutions over the same window (a load of exactly 0 is a separated pivot).
    machine_orbit_figure(result, machine, revolutions, path)   every journal of a machine run
    startup_figure(curves, path)                           response and dynamic load vs speed
    startup_summary_figure(curves, amounts, path)          peaks vs unbalance
        curves: {label: (MachineResult, [speed_response(result, b) per bearing])}
        (`tpjb.nonlinear.results.speed_response`, computed by the caller)
    startup_linear_figures(result, directory)              registered plot of `startup-vs-linear`
                                                           (from its `RampCurves`, `result.data`)
    run_title(result) -> str                               case and film cavitation pressure(s)
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tpjb.reference.units import LBF, OZ_IN, PSI
from tpjb.validation.plots.figure import pyplot, save


def _draw_bearing(ax, bearing, pad_label: str = "", marker_size: float = 7,
                  clearance_label: str | None = None) -> None:
    """Clearance circle (radius 1 in units of C_b), each pad as an arc outside it and its pivot as
    a marker at the pivot angle, labelled `pad_label` + pad index; equal axes to +-1.6."""
    th = np.linspace(0, 2 * math.pi, 361)
    ax.plot(np.cos(th), np.sin(th), "k--", lw=0.8, label=clearance_label)
    for k, phi in enumerate(bearing.pivot_angles_rad):
        a0, a1 = bearing.pad_edges(k)
        arc = np.linspace(a0, a1, 60)
        ax.plot(1.12 * np.cos(arc), 1.12 * np.sin(arc), color="tab:gray", lw=4, solid_capstyle="butt")
        ax.plot(1.25 * math.cos(phi), 1.25 * math.sin(phi), "v", color="tab:red", ms=marker_size)
        ax.annotate(f"{pad_label}{k}", (1.42 * math.cos(phi), 1.42 * math.sin(phi)), ha="center",
                    va="center", fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.6, 1.6)


def orbit_figure(result, bearing, revolutions: int, path) -> str:
    """Orbit (normalised by C_b) and pivot-load histories, saved to `path`."""
    plt = pyplot()

    from tpjb.nonlinear.results import last_revolutions

    n_rev = result.rev_start.shape[0]
    revolutions = max(1, min(revolutions, n_rev))
    mask = last_revolutions(result, revolutions)
    C = result.clearance
    x, y = result.state[mask, 0] / C, result.state[mask, 1] / C
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.0, 10.0),
                                 gridspec_kw={"height_ratios": [1.4, 1.0]})
    _draw_bearing(ax, bearing, pad_label="pad ", marker_size=8, clearance_label="set clearance $C_b$")
    ax.plot(x, y, color="tab:blue", lw=1.2, label=f"orbit, last {revolutions} rev")
    ax.plot(x[-1], y[-1], "o", color="tab:blue", ms=4)
    ax.set_xlabel("x / C_b")
    ax.set_ylabel("y / C_b")
    meta = result.metadata.get("input", {})
    rpm = meta.get("speed_rad_s", 0.0) * 60 / (2 * math.pi)
    fu = meta.get("rotating_load_N", 0.0) / LBF
    ax.set_title(f"{bearing.name}: {rpm:.0f} rpm, rotating load {fu:.0f} lbf")
    ax.legend(loc="lower right", fontsize=8)
    t_rev = (result.t[mask] - result.metadata.get("t0_s", 0.0)) / result.period
    for k in range(result.n_pads):
        bx.plot(t_rev, result.pivot_load[mask, k] / LBF, lw=1.0, label=f"pad {k}")
    bx.set_xlabel("time [revolutions]")
    bx.set_ylabel("pivot load [lbf]")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=8, ncol=min(5, result.n_pads))
    return save(fig, path, dpi=120)


def machine_orbit_figure(result, machine, revolutions: int, path) -> str:
    """Orbit of every journal (normalised by its C_b, pads and pivots drawn) over the last
    `revolutions` of a constant-speed machine run, with each bearing's pivot loads beneath."""
    plt = pyplot()

    nb = len(machine.bearings)
    fig, axes = plt.subplots(2, nb, figsize=(6.0 * nb, 10.0), squeeze=False,
                             gridspec_kw={"height_ratios": [1.4, 1.0]})
    fig.suptitle(run_title(result), fontsize=10)
    w = float(result.speed[-1])
    T = 2 * math.pi / w
    mask = result.t >= result.t[-1] - revolutions * T * (1 + 1e-9)
    for b, sup in enumerate(machine.bearings):
        C = sup.bearing.set_clearance
        ax, bx = axes[0, b], axes[1, b]
        _draw_bearing(ax, sup.bearing)
        x, y = result.journal[mask, 2 * b] / C, result.journal[mask, 2 * b + 1] / C
        ax.plot(x, y, color="tab:blue", lw=1.2)
        ax.set_title(f"{sup.name}: {w * 30 / math.pi:.0f} rpm")
        ax.set_xlabel("x / C_b")
        ax.set_ylabel("y / C_b")
        sl = result.pad_slice(b)
        t_rev = (result.t[mask] - result.t[mask][0]) / T
        for k, col in enumerate(range(sl.start, sl.stop)):
            bx.plot(t_rev, result.pivot_load[mask, col] / LBF, lw=1.0, label=f"pad {k}")
        bx.set_xlabel("time [revolutions]")
        bx.set_ylabel("pivot load [lbf]")
        bx.grid(alpha=0.3)
        bx.legend(fontsize=8, ncol=3)
    return save(fig, path, dpi=110)


def run_title(result) -> str:
    """Case name and film cavitation pressure(s) of a machine run, for figure titles (a what-if
    override of p_cav must be visible on the plot it produced)."""
    meta = result.metadata
    inp = meta.get("input", {})
    if isinstance(inp, str):
        return str(meta.get("case", ""))
    pc = sorted({b.get("lubricant", {}).get("cavitation_pressure", 0.0)
                 for b in inp.get("bearings", {}).values()})
    pcs = ", ".join(f"{p / PSI:g} psi" for p in pc)
    return f"{meta.get('case', inp.get('machine', ''))}: film cavitation pressure {pcs}"


def startup_figure(curves: dict, path) -> str:
    """Response (half peak-to-peak / C_b) and dynamic bearing load [lbf] against speed [rpm] at
    every bearing, one curve per unbalance level; curves: {label: (MachineResult, responses)}."""
    plt = pyplot()

    first = next(iter(curves.values()))[0]
    names = first.bearings
    fig, axes = plt.subplots(2, len(names), figsize=(6.0 * len(names), 8.0), squeeze=False)
    fig.suptitle(run_title(first), fontsize=10)
    for label, (r, responses) in curves.items():
        for b, s in enumerate(responses):
            C = r.metadata["clearances_m"][b]
            rpm = s["speed"] * 30 / math.pi
            axes[0, b].plot(rpm, s["half_pp"] / C, lw=1.0, label=label)
            axes[1, b].plot(rpm, s["dynamic_load"] / LBF, lw=1.0, label=label)
    for b, name in enumerate(names):
        axes[0, b].set_title(name)
        axes[0, b].set_ylabel("half peak-to-peak / C_b")
        axes[1, b].set_ylabel("dynamic bearing load [lbf]")
        for ax in axes[:, b]:
            ax.set_xlabel("speed [rpm]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    return save(fig, path, dpi=110)


def startup_summary_figure(curves: dict, amounts: dict, path) -> str:
    """Speed of peak response, peak response (/C_b) and peak dynamic load against unbalance
    [oz in], per bearing; curves as `startup_figure`, amounts: {label: unbalance [kg m]}."""
    plt = pyplot()

    first = next(iter(curves.values()))[0]
    fig, axes = plt.subplots(1, 3, figsize=(15.0, 4.5))
    fig.suptitle(run_title(first), fontsize=10)
    for b, name in enumerate(first.bearings):
        u, sp, pk, dl = [], [], [], []
        for label, (r, responses) in curves.items():
            s = responses[b]
            u.append(amounts[label] / OZ_IN)
            sp.append(s["peak_speed"] * 30 / math.pi)
            pk.append(s["peak_half_pp"] / r.metadata["clearances_m"][b])
            dl.append(s["peak_dynamic_load"] / LBF)
        order = np.argsort(u)
        u, sp, pk, dl = (np.asarray(v)[order] for v in (u, sp, pk, dl))
        axes[0].plot(u, sp, "o-", label=name)
        axes[1].plot(u, pk, "o-", label=name)
        axes[2].plot(u, dl, "o-", label=name)
    for ax, lab in zip(axes, ("speed of peak response [rpm]", "peak half pk-pk / C_b",
                              "peak dynamic load [lbf]")):
        ax.set_xlabel("unbalance [oz in]")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return save(fig, path, dpi=110)


# ---- startup-vs-linear ---------------------------------------------------------------------------
def startup_linear_figures(result, directory) -> list[str]:
    """Write the figure into `directory`; returns its path in a list."""
    plt = pyplot()

    c = result.data                                  # startup_vs_linear.RampCurves
    names = sorted(c.curves)
    fig, axes = plt.subplots(len(names), 1, figsize=(7.5, 3.2 * len(names)), squeeze=False)
    styles = {"linear": "k-", "extrapolated": "g:"}
    for ax, name in zip(axes[:, 0], names):
        for label, values in c.curves[name].items():
            ax.plot(c.speed_rpm[name], values, styles.get(label, "--"), label=label)
        ax.set_title(f"{name}: ramp response vs linear (1 oz in, alternate bearings)", fontsize=9)
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel("half pk-pk [mil]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return [save(fig, Path(directory) / "startup_vs_linear.png", dpi=120)]
