"""Figures of the coeff-frequency study (drawn from its StudyResult table; matplotlib, Agg)."""

from __future__ import annotations

from pathlib import Path

from tpjb.validation.plots.figure import pyplot, save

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
    lbf_in = lbf_s_in = 0.0254 / 4.4482216152605      # N/m -> lbf/in and N s/m -> lbf s/in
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
