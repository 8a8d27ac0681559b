"""Figures of the film studies (drawn from their StudyResult tables; matplotlib, Agg backend)."""

from __future__ import annotations

from pathlib import Path

from tpjb.validation.plots.figure import pyplot, save


def film_2d_figure(result, directory) -> list[str]:
    """Load ratio (1-D / 2-D) against L/D, one curve per eccentricity, plain journal and pad."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.0), sharey=True)
    for ax, config, title in zip(axes, ("plain", "pad"),
                                 ("plain 360 deg journal", "centrally pivoted tilting pad")):
        rows = [r for r in result.table if r["config"] == config]
        for eps in sorted({r["eps"] for r in rows}):
            sel = sorted((r["L/D"], r["load_ratio"]) for r in rows if r["eps"] == eps)
            ax.plot([s[0] for s in sel], [s[1] for s in sel], "o-", label=f"eps = {eps:g}")
        tol = result.tolerances.get("load_ratio_LD0.5_e0.5", 0.15)
        ax.axhspan(1.0 - tol, 1.0 + tol, color="tab:green", alpha=0.08, label="tolerance")
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_xlabel("L/D")
        ax.set_title(title)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("load, 1-D parabolic / 2-D Reynolds")
    axes[0].legend(fontsize=8)
    return [save(fig, Path(directory) / "film-2d.png", dpi=110)]


def film_convergence_figure(result, directory) -> list[str]:
    """Relative force error against cell count on log-log axes, with an N^-2 guide."""
    plt = pyplot()
    n = [r["cells"] for r in result.table]
    fig, ax = plt.subplots(figsize=(5.5, 4.0))
    ax.loglog(n, [r["rel_error"] for r in result.table], "o-", label="cavitation off")
    ax.loglog(n, [r["rel_error_cavitated"] for r in result.table], "s--", label="p_cav = 0")
    e0 = result.table[0]["rel_error"]
    ax.loglog(n, [e0 * (n[0] / m) ** 2 for m in n], "k:", label="slope -2")
    ax.set_xlabel("cells per pad")
    ax.set_ylabel("relative error of the radial force")
    ax.set_title(f"observed order {result.metrics['observed_order']:.3f}")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return [save(fig, Path(directory) / "film-convergence.png", dpi=110)]
