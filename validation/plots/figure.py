"""Shared plumbing of the plotting modules (`plots_*.py`): matplotlib on the file-only Agg backend,
and writing a finished figure.

Kept apart from the figures themselves so that every study plot is written the same way: laid
out, saved at the given resolution, and closed (a report draws dozens of figures in one process;
open figures would pile up in pyplot's registry).
"""

from __future__ import annotations


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path, dpi: int = 110) -> str:
    """Lay out `fig`, write it to `path`, close it; returns the path as a string."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)
    return str(path)
