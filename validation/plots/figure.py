"""The one figure writer of tpjb, and matplotlib set up for files only.

Every figure of the package (study figures of the report and the figures of the `tpjb` commands)
is written by `save`: laid out, rendered into memory in the format of the file's suffix (png by
default), written atomically (a temporary file in the target folder, then `os.replace`, via
`tpjb.nonlinear.results.write_atomic`: a reader sees the old file or the whole new one) and closed
(a report draws dozens of figures in one process; open figures would pile up in pyplot's registry).

    pyplot() -> matplotlib.pyplot on the Agg backend (no display needed)
    new_figure(rows=1, cols=1, size=(8, 5)) -> (Figure, axes (rows, cols)): a figure outside pyplot
        with matplotlib's constrained layout
    save(fig, path, dpi=110, metadata=None) -> str(path)
"""

from __future__ import annotations

import io

from tpjb.nonlinear.results import write_atomic


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def new_figure(rows: int = 1, cols: int = 1, size=(8.0, 5.0)):
    """(Figure, axes array (rows, cols)) on the Agg canvas, constrained layout, not registered
    with pyplot (nothing to close)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.subplots(rows, cols, squeeze=False)


def save(fig, path, dpi: int = 110, metadata: dict | None = None) -> str:
    """Lay out `fig` (tight layout unless it has a layout engine of its own), write it atomically
    to `path` in the format of the suffix (png when there is none), close it; returns str(path).
    `metadata` goes to matplotlib's savefig (e.g. {"Date": None}: no time stamp in an SVG)."""
    if fig.get_layout_engine() is None:
        fig.tight_layout()
    name = str(path)
    fmt = name.rsplit(".", 1)[-1].lower() if "." in name.rsplit("/", 1)[-1] else "png"
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=dpi, metadata=metadata)
    write_atomic(path, buf.getvalue())
    pyplot().close(fig)
    return name
