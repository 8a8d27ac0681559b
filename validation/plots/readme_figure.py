"""The README's figure of study `paper-compressor`: the impeller-end journal response against speed
in the startups, the unbalances overlaid, one panel per configuration (matplotlib, SVG).

    readme_figure(data, path, note="") -> str(path)

`data` is the study's typed result (`paper_compressor_results.PaperCompressorResult`, as the other
figures of the study take it); nothing is computed here. Per panel: every startup of the
configuration, half the peak-to-peak journal motion per revolution (the larger of x and y,
relative to the housing) [mil] against the revolution's speed [rpm]; the linear model's response
to the same unbalance dashed in the same colour; a run that stopped is drawn up to its stop and
marked x, its label naming the stop speed. The panels have the same y scale (from 0) so that the three
configurations compare at a glance. `note` (e.g. the tpjb version and source hash the runs were
made with) is written under the panels.

The file is meant for a repository: text stays text (``svg.fonttype: none``, no glyph outlines),
the element ids are fixed (``svg.hashsalt``) and no date is written, so a redrawn figure of the
same runs is byte for byte the same file and a changed one diffs as text. The command that
redraws it from a report folder is
``python -m tpjb.validation.studies.compressor.paper_compressor_readme DIR``.
"""

from __future__ import annotations

from tpjb.reference.units import MIL, RPM
from tpjb.validation.plots.figure import new_figure, save
from tpjb.validation.plots.paper_compressor import _label, _legend, _level_colors

SVG_STYLE = {"svg.fonttype": "none", "svg.hashsalt": "tpjb-readme-figure", "font.size": 9}
PANEL_SIZE = (4.3, 3.5)          # inches per configuration


def readme_figure(data, path, note: str = "") -> str:
    """Write the figure (module docstring) to `path` (its suffix gives the format: .svg)."""
    import matplotlib

    roles = list(data.roles)
    with matplotlib.rc_context(SVG_STYLE):
        fig, axes = new_figure(1, len(roles), size=(PANEL_SIZE[0] * len(roles), PANEL_SIZE[1]))
        axes = axes[0]
        for ax, role in zip(axes, roles):
            case = data.roles[role]
            colors = _level_colors(data.levels[case])
            lin = data.linear.get(case)
            j = lin.bearings.index(data.judged) if lin is not None and \
                data.judged in lin.bearings else None
            for s in (s for s in data.startups if s.config == case):
                c = colors.get(s.amount, "k")
                b = s.bearing(data.judged)
                if b is not None and b.speed.size:
                    ax.plot(b.speed / RPM, b.half_pp / MIL, color=c, lw=1.0, label=_label(s))
                    if not s.completed:
                        ax.plot(b.speed[-1] / RPM, b.half_pp[-1] / MIL, "x", color=c, ms=8)
                else:
                    ax.plot([], [], "x", color=c, label=_label(s) + ", nothing recorded")
                if j is not None:
                    ax.plot(lin.speeds / RPM, s.amount * lin.response[:, j] / MIL, "--", color=c,
                            lw=0.6)
            ax.set_title(f"{role} ({case})")
            ax.set_xlabel("speed [rpm]")
            ax.grid(alpha=0.3)
            _legend(ax, fontsize=7, title="unbalance; dashed: linear", title_fontsize=7)
        axes[0].set_ylabel(f"{data.judged}: half peak-to-peak [mil]")
        top = max(ax.get_ylim()[1] for ax in axes)
        for ax in axes:
            ax.set_ylim(0.0, top)
        if note:
            fig.text(0.5, 0.0, note, ha="center", va="bottom", fontsize=6, color="0.35")
            fig.get_layout_engine().set(rect=(0, 0.04, 1, 0.96))
        return save(fig, path, metadata={"Date": None})


__all__ = ["readme_figure", "SVG_STYLE"]
