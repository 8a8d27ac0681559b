"""Figures of study `jump-map` (drawn from its `JumpMapData`, nothing computed here).

    jump_map_figures(data, directory) -> [paths]
        jump_map_duffing.png        the Duffing reference: amplitude against frequency, stable
                                    solid, unstable dashed, folds, the harmonic balance dotted
        jump_map_<config>.png       per compressor configuration: impeller- and coupling-end
                                    half peak-to-peak / C_b against speed, one curve per
                                    unbalance, stable solid / unstable dashed, folds (o), the
                                    end of a branch that stopped (x)
        jump_map_fold.png           the jump case: its branch in the unbalance at one speed,
                                    stable solid, unstable dashed, the fold marked
                                    (`plots.branch.branch_figure`)
        jump_map_hysteresis.png     the jump case's loop in speed at the fold's unbalance: the
                                    run-downs and the run-up (half peak-to-peak / C_b against
                                    speed, both bearings), the fold speed as a vertical line
        jump_map_folds.png          the fold map: fold speed against unbalance
The backbone (K_eff, film and pivot parts against orbit size) is study `backbone`'s figure
(`plots.backbone.backbone_figures`); this study does not compute it.
"""

from __future__ import annotations

import os

import numpy as np

from tpjb.reference.units import OZ_IN
from tpjb.validation.plots.branch import RPM, branch_figure, stability_segments
from tpjb.validation.plots.figure import new_figure, save


def _curves(ax, branch, b, color, label):
    C = branch.metadata["clearances_m"][b]
    x = branch.p * RPM
    y = branch.measures["half_pp"][:, b] / C
    for k, (i0, i1, st) in enumerate(stability_segments(branch.stable)):
        ax.plot(x[i0:i1 + 1], y[i0:i1 + 1], "-" if st else "--", color=color, lw=1.3,
                label=label if k == 0 else None)
    for f in branch.folds():
        ax.plot(x[f["index"]], y[f["index"]], "o", color=color, ms=5)
    if branch.status == "stopped":
        ax.plot(x[-1], y[-1], "x", color=color, ms=8, mew=2)


def duffing_figure(cont, path) -> str:
    fig, axes = new_figure(1, 1, size=(6.5, 4.5))
    ax = axes[0, 0]
    p = np.array([pt.p for pt in cont.points])
    a = np.array([pt.measures["amplitude"] for pt in cont.points])
    st = [pt.stable for pt in cont.points]
    for k, (i0, i1, s) in enumerate(stability_segments(st)):
        ax.plot(p[i0:i1 + 1], a[i0:i1 + 1], "-" if s else "--", color="tab:blue",
                label=("stable" if s else "unstable") if k < 2 else None)
    d = cont.problem.duffing
    ws = np.linspace(p.min(), p.max(), 400)
    for w in ws:
        for A in d.harmonic_balance(w):
            ax.plot(w, A, ".", color="0.5", ms=1.5)
    for pt in cont.points:
        if pt.kind == "fold":
            ax.plot(pt.p, pt.measures["amplitude"], "o", color="tab:red")
    ax.set_xlabel("forcing frequency w (1 = natural)")
    ax.set_ylabel("first-harmonic amplitude")
    ax.set_title(f"Duffing reference: zeta {d.zeta}, gamma {d.gamma}, F {d.force} "
                 "(grey: harmonic balance)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return save(fig, path)


def configuration_figure(branches: dict, name: str, path) -> str | None:
    mine = {k: v for k, v in branches.items() if k.startswith(f"{name}_")}
    if not mine:
        return None
    first = next(iter(mine.values()))
    names = first.metadata["bearings"]
    fig, axes = new_figure(1, len(names), size=(6.2 * len(names), 4.5))
    colors = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]
    for k, (label, br) in enumerate(sorted(mine.items(), key=lambda kv: kv[1].metadata[
            "identity"]["unbalance_kg_m"])):
        u = br.metadata["identity"]["unbalance_kg_m"] / OZ_IN
        for b in range(len(names)):
            _curves(axes[0, b], br, b, colors[k % len(colors)], f"{u:g} oz in")
    for b, n in enumerate(names):
        ax = axes[0, b]
        ax.set_title(f"{name}: {n} (o fold, x branch stopped; dashed unstable)", fontsize=9)
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel("half peak-to-peak / C_b")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return save(fig, path)


def fold_map_figure(rows, path) -> str | None:
    if not rows:
        return None
    fig, axes = new_figure(1, 1, size=(6.0, 4.5))
    ax = axes[0, 0]
    for way, mark in (("max", "v"), ("min", "^")):
        pts = [(r["unbalance_ozin"], r["speed_rpm"]) for r in rows if r["direction"] == way]
        if pts:
            u, w = zip(*sorted(pts))
            ax.plot(u, w, mark, ls="", ms=7,
                    label="fold where a run-up jumps" if way == "max" else
                    "fold where a run-down jumps")
    ax.set_xlabel("unbalance [oz in]")
    ax.set_ylabel("fold speed [rpm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, path)


def _ramps_panel(ax, ramps: dict, branch, b: int, fold_label: str) -> None:
    """Half peak-to-peak / C_b of bearing b of every ramp {label: MachineResult} against speed,
    and the fold speed of `branch` (a branch in the unbalance at one speed) as a vertical line."""
    from tpjb.nonlinear.results import speed_response

    C = branch.metadata["clearances_m"][b]
    for label, r in ramps.items():
        s = speed_response(r, b)
        ax.plot(s["speed"] * RPM, s["half_pp"] / C, lw=0.9, label=label)
    ax.axvline(float(branch.metadata["identity"]["speed_rad_s"]) * RPM, color="tab:red", ls=":",
               lw=1.2, label=fold_label)
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("half peak-to-peak / C_b")


def hysteresis_figure(ramps: dict, branch, path) -> str:
    """Ramps {label: MachineResult} of the jump case, half peak-to-peak / C_b of each bearing
    against speed, with the fold speed of `branch` (a branch in the unbalance at one speed)."""
    names = branch.metadata["bearings"]
    w_fold = float(branch.metadata["identity"]["speed_rad_s"]) * RPM
    ups = [f["p"] for f in branch.folds() if f["direction"] == "max"]
    label = f"fold: {w_fold:.0f} rpm" + (f" at {ups[0] / OZ_IN:.2f} oz in" if ups else "")
    fig, axes = new_figure(1, len(names), size=(6.2 * len(names), 4.6))
    for b, name in enumerate(names):
        ax = axes[0, b]
        _ramps_panel(ax, ramps, branch, b, label)
        ax.set_title(name, fontsize=10)
        ax.legend(fontsize=7)
    fig.suptitle("jump case: run-downs jump up at the fold, the run-up stays on the large orbit",
                 fontsize=10)
    return save(fig, path)


def jump_case_figure(branch, ramps: dict, path, bearing: int = -1) -> str:
    """The README figure of the jump case, one bearing (default the last: the impeller end of the
    compressor cases): left, the branch in the unbalance at one speed (half peak-to-peak / C_b,
    stable solid, unstable dashed, the fold marked); right, the ramps {label: MachineResult} at
    the fold's unbalance against speed, with the fold speed."""
    names = branch.metadata["bearings"]
    b = bearing % len(names)
    C = branch.metadata["clearances_m"][b]
    w_fold = float(branch.metadata["identity"]["speed_rad_s"]) * RPM
    fig, axes = new_figure(1, 2, size=(12.0, 4.6))
    ax = axes[0, 0]
    x = branch.p / OZ_IN
    y = branch.measures["half_pp"][:, b] / C
    for k, (i0, i1, st) in enumerate(stability_segments(branch.stable)):
        ax.plot(x[i0:i1 + 1], y[i0:i1 + 1], "-" if st else "--", color="tab:blue",
                lw=1.8 if st else 1.3, label=("stable" if st else "unstable") if k < 2 else None)
    ups = []
    for f in branch.folds():
        i = f["index"]
        ups.append(x[i])
        ax.plot(x[i], y[i], "o", color="tab:red", ms=6, zorder=5)
        ax.annotate(f"fold {x[i]:.2f} oz in", (x[i], y[i]), textcoords="offset points",
                    xytext=(-80, 6), fontsize=8, color="tab:red")
    ax.set_xlabel("unbalance [oz in]")
    ax.set_ylabel("half peak-to-peak / C_b")
    ax.set_title(f"{names[b]}: periodic orbits at {w_fold:.0f} rpm", fontsize=10)
    ax.legend(fontsize=8)
    ax = axes[0, 1]
    _ramps_panel(ax, ramps, branch, b, f"fold speed {w_fold:.0f} rpm")
    ax.set_title(f"{names[b]}: ramps at {ups[0]:.2f} oz in" if ups else names[b], fontsize=10)
    ax.legend(fontsize=8)
    return save(fig, path, metadata={"Date": None} if str(path).endswith(".svg") else None)


def jump_map_figures(data, directory) -> list:
    out = []
    os.makedirs(directory, exist_ok=True)
    if data.duffing is not None:
        out.append(duffing_figure(data.duffing, os.path.join(directory, "jump_map_duffing.png")))
    for name in ("original", "reduced", "alternate", "quick"):
        p = configuration_figure(data.branches, name, os.path.join(directory,
                                                                   f"jump_map_{name}.png"))
        if p:
            out.append(p)
    if data.jump_label:
        br = data.branches[data.jump_label]
        out.append(branch_figure(br, os.path.join(directory, "jump_map_fold.png"),
                                 title=f"jump case {data.jump_label}: branch in the unbalance"))
        if data.ramps:
            out.append(hysteresis_figure(data.ramps, br, os.path.join(directory,
                                                                      "jump_map_hysteresis.png")))
    p = fold_map_figure(data.fold_map, os.path.join(directory, "jump_map_folds.png"))
    if p:
        out.append(p)
    return out

