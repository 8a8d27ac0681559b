"""Figure of the startup-vs-linear study, drawn from its StudyResult table (matplotlib, Agg): per
bearing, the journal response (half peak-to-peak, mil) against speed for the linear pad-DOF
model, the two ramp rates and their zero-rate (Richardson) extrapolation."""

from __future__ import annotations

from pathlib import Path

from tpjb.validation.plots.figure import pyplot, save


def startup_linear_figures(result, directory) -> list[str]:
    """Write the figure into `directory`; returns its path in a list."""
    plt = pyplot()

    rows = result.table
    names = sorted({r["bearing"] for r in rows})
    fig, axes = plt.subplots(len(names), 1, figsize=(7.5, 3.2 * len(names)), squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        sel = [r for r in rows if r["bearing"] == name]
        sp = [r["speed_rpm"] for r in sel]
        keys = [k for k in sel[0] if k.endswith("_mil")]
        styles = {"linear_mil": "k-", "extrapolated_mil": "g:"}
        for k in keys:
            ax.plot(sp, [r[k] for r in sel], styles.get(k, "--"), label=k.replace("_mil", ""))
        ax.set_title(f"{name}: ramp response vs linear (1 oz in, alternate bearings)", fontsize=9)
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel("half pk-pk [mil]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return [save(fig, Path(directory) / "startup_vs_linear.png", dpi=120)]
