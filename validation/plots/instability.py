"""Figure of the instability-growth study, drawn from its StudyResult table (matplotlib, Agg):
top, the free whirl's growth (maxima of the coupling-end journal, log scale) against the three
routes' exponential e^(sigma t); bottom, the largest journal radius per revolution (% of C_b)
while the whirl grows on to where the run ends."""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

from tpjb.validation.plots.figure import pyplot, save


def instability_growth_figures(result, directory) -> list[str]:
    """Write the figure into `directory`; returns its path in a list."""
    plt = pyplot()

    rows = result.table
    speed = 6300.0
    peaks = [r for r in rows if r["part"] == "growth peaks" and r["speed_rpm"] == speed]
    modes = {r["route"]: r for r in rows if r["part"] == "modes" and r["speed_rpm"] == speed}
    out = [r for r in rows if r["part"] == "outcome"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 7.0))
    if peaks:
        t = [r["t_s"] for r in peaks]
        a1.semilogy(t, [r["peak_pct_C"] for r in peaks], "ko", label="transient: journal maxima")
        for route, style in (("linear", "r-"), ("jacobian", "b--")):
            if route in modes:
                s = modes[route]["sigma_1_s"]
                a1.semilogy(t, [peaks[0]["peak_pct_C"] * math.exp(s * (x - t[0])) for x in t], style,
                            label=f"{route}: sigma = {s:.3f} 1/s, {modes[route]['freq_cpm']:.0f} cpm")
        a1.set_xlabel("time [s]")
        a1.set_ylabel("coupling-end journal y, maxima [% C_b]")
        a1.set_title(f"compressor_original, {speed:.0f} rpm: free growth of the least-stable mode")
        a1.legend(fontsize=8)
        a1.grid(True, which="both", alpha=0.3)
    if out:
        revs = [r["revolution"] for r in out]
        for key, color in (("max_radius_pct_coupling_end", "tab:red"),
                           ("max_radius_pct_impeller_end", "tab:blue")):
            a2.plot(revs, [r[key] for r in out], color=color,
                    label=key.replace("max_radius_pct_", ""))
        a2.set_xlabel("revolution after the fit window")
        a2.set_ylabel("largest journal radius [% C_b]")
        a2.set_title(textwrap.fill(result.message.split("; ", 1)[-1], 110), fontsize=7)
        a2.legend(fontsize=8)
        a2.grid(True, alpha=0.3)
    return [save(fig, Path(directory) / "instability_growth.png", dpi=120)]
