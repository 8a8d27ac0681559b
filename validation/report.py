"""The validation report (Markdown + figures), written atomically.

`write_report(results, directory)` writes `directory/report.md`: a summary table (verdict, time,
one-line message per study), then per study its metrics with targets and tolerances, its table
(the first rows) and its figures, drawn by the study's registered `plot` function into
`directory/figures/`. A study whose plot function fails keeps its numbers in the report and says so.
"""

from __future__ import annotations

import datetime
import math
import os
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from tpjb.nonlinear.results import write_atomic

MAX_TABLE_ROWS = 40


def _fmt(v) -> str:
    if isinstance(v, bool) or v is None:
        return str(v)
    if isinstance(v, (int, float)):
        if isinstance(v, float) and not math.isfinite(v):
            return str(v)
        return f"{v:.5g}"
    return str(v).replace("|", "/")


def _metrics_table(r) -> list[str]:
    lines = ["| metric | value | target | tolerance | judged |", "|---|---|---|---|---|"]
    for k, v in r.metrics.items():
        tol = r.tolerances.get(k)
        target = r.targets.get(k, 0.0) if tol is not None else None
        verdict = "" if tol is None else ("ok" if abs(v - target) <= tol else "**FAIL**")
        lines.append(f"| `{k}` | {_fmt(v)} | {_fmt(target) if tol is not None else ''} | "
                     f"{_fmt(tol) if tol is not None else 'reported'} | {verdict} |")
    return lines


def _rows_table(rows: list[dict]) -> list[str]:
    if not rows:
        return []
    keys = list(dict.fromkeys(k for row in rows for k in row))
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for row in rows[:MAX_TABLE_ROWS]:
        lines.append("| " + " | ".join(_fmt(row.get(k, "")) for k in keys) + " |")
    if len(rows) > MAX_TABLE_ROWS:
        lines.append(f"\n({len(rows) - MAX_TABLE_ROWS} more rows in the JSON output)")
    return lines


def write_report(results, directory, *, quick: bool = False) -> Path:
    """Write the Markdown report of `results` (StudyResults) with figures into `directory`."""
    from tpjb.validation.registry import available

    directory = Path(directory)
    fig_dir = directory / "figures"
    studies = available()
    try:
        ver = version("tpjb")
    except PackageNotFoundError:
        ver = "unknown"
    n_fail = sum(not r.passed for r in results)
    out = ["# tpjb validation report",
           "",
           f"tpjb {ver}, {datetime.datetime.now().isoformat(timespec='seconds')}, "
           f"{'quick' if quick else 'full'} versions of the studies: "
           f"**{len(results) - n_fail} passed, {n_fail} failed**.",
           "",
           "| study | verdict | seconds | message |", "|---|---|---|---|"]
    for r in results:
        first = r.message.splitlines()[0] if r.message else ""
        out.append(f"| [{r.name}](#{r.name}) | {'PASS' if r.passed else '**FAIL**'} | "
                   f"{r.seconds:.1f} | {_fmt(first)} |")
    for r in results:
        s = studies.get(r.name)
        out += ["", f"## {r.name}", "", s.summary if s else "", "",
                f"Verdict: {'PASS' if r.passed else '**FAIL**'} ({r.seconds:.1f} s). {r.message}", ""]
        out += _metrics_table(r)
        figures = list(r.figures)
        if s is not None and s.plot is not None:
            try:
                fig_dir.mkdir(parents=True, exist_ok=True)
                figures += [str(p) for p in s.plot(r, fig_dir)]
            except Exception as exc:  # the numbers stay in the report even if a plot fails
                out += ["", f"(figure not drawn: {type(exc).__name__}: {exc})"]
        for p in figures:
            rel = os.path.relpath(p, directory)
            out += ["", f"![{r.name}]({rel})"]
        if r.table:
            out += [""] + _rows_table(r.table)
    return Path(write_atomic(directory / "report.md", "\n".join(out) + "\n"))
