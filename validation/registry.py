"""The validation-study contract: one function per study, returning a `StudyResult`.

A study module below `tpjb.validation.studies` registers its function with
`@study(name, summary, plot=None)`. The function takes `quick: bool` (a fast version for the default
test run and `tpjb validate --quick`), optionally `output_dir` and `jobs` (see `run_study`), and
returns a StudyResult. `passed` must be decided by
comparing every metric against its tolerance inside the study (`check`), and the reasons for each
tolerance stated in the study's docstring. `available()` imports every module below `studies/`
(and nothing else) and lists what registered; `run_study` runs one, turning a crash into a failed
result with status "error".
"""

from __future__ import annotations

import importlib
import inspect
import math
import pkgutil
import time
import traceback
from dataclasses import dataclass, field
from typing import Callable

STATUSES = ("passed", "failed", "error")


@dataclass
class StudyResult:
    """Outcome of one validation study.

    metrics: name -> value (SI or dimensionless); tolerances: name -> the bound the matching metric
    is held to: |metric - target| <= tolerance, with targets: name -> target value (absent: 0, i.e.
    the metric is an error); a metric without a tolerance is reported, not judged. table: rows
    (dicts) for the report; figures: paths of saved plots; message: a one-line verdict or failure
    reason; status: "passed", "failed" (a metric outside its tolerance) or "error" (the study
    raised; message holds the traceback), derived from `passed` unless given; seconds: wall time;
    data: the study's own typed result (a dataclass of the study module) that its figures are drawn
    from, None for studies whose figures read `table`; checks: a study's judgements of published
    qualitative statements (dicts {name, statement, verdict, numbers, reason}), which do not
    decide `passed`. `to_dict()` is the JSON form (`tpjb validate --json`); `data` is not part of
    it (the table carries the same numbers).
    """

    name: str
    passed: bool
    metrics: dict[str, float] = field(default_factory=dict)
    tolerances: dict[str, float] = field(default_factory=dict)
    table: list[dict] = field(default_factory=list)
    figures: list[str] = field(default_factory=list)
    message: str = ""
    seconds: float = 0.0
    targets: dict[str, float] = field(default_factory=dict)
    status: str = ""
    data: object = field(default=None, repr=False, compare=False)
    checks: list = field(default_factory=list)

    def __post_init__(self):
        if not self.status:
            self.status = "passed" if self.passed else "failed"
        if self.status not in STATUSES:
            raise ValueError(f"status {self.status!r} is not one of {STATUSES}")

    def to_dict(self) -> dict:
        """Plain JSON types; non-finite numbers (a rigid pivot's infinite stiffness, a NaN metric
        of a failed case) become None, since standard JSON has no inf or NaN."""
        return _json_safe({
            "name": self.name,
            "passed": bool(self.passed),
            "metrics": {k: float(v) for k, v in self.metrics.items()},
            "tolerances": {k: float(v) for k, v in self.tolerances.items()},
            "targets": {k: float(v) for k, v in self.targets.items()},
            "seconds": float(self.seconds),
            "message": self.message,
            "table": self.table,
            "figures": list(self.figures),
            "checks": list(self.checks),
        })


def _json_safe(obj):
    """Recursively convert NumPy scalars/arrays to Python types and non-finite floats to None."""
    if isinstance(obj, dict):
        return {str(k): _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if hasattr(obj, "tolist"):            # NumPy scalar or array
        return _json_safe(obj.tolist())
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


@dataclass(frozen=True)
class Study:
    """A registered study: `func(quick) -> StudyResult`; optional `plot(result, directory) -> paths`
    draws its figures for the report (kept apart from the computation)."""

    name: str
    summary: str
    func: Callable[..., StudyResult]
    plot: Callable[..., list] | None = None


_REGISTRY: dict[str, Study] = {}


def study(name: str, summary: str, plot: Callable[..., list] | None = None):
    """Register a study function `f(quick: bool) -> StudyResult` under `name`; `plot(result,
    directory) -> list of paths`, if given, draws the study's figures for the report."""

    def register(func):
        if name in _REGISTRY and _REGISTRY[name].func is not func:
            raise ValueError(f"study {name!r} registered twice")
        _REGISTRY[name] = Study(name, summary, func, plot)
        return func

    return register


def _discover() -> None:
    """Import every module below `tpjb.validation.studies` (each registers its studies)."""
    import tpjb.validation.studies as pkg

    for info in pkgutil.walk_packages(pkg.__path__, prefix=f"{pkg.__name__}."):
        importlib.import_module(info.name)


def available() -> dict[str, Study]:
    """All registered studies, by name (sorted)."""
    _discover()
    return dict(sorted(_REGISTRY.items()))


def run_study(name: str, quick: bool = False, **options) -> StudyResult:
    """Run one study; an exception becomes a failed result carrying the error text. `options`
    (e.g. output_dir: a folder the study may keep its run files in; jobs: parallel processes) go
    to the studies whose function takes them by name, and are left out for the others."""
    studies = available()
    if name not in studies:
        raise KeyError(f"unknown study {name!r}; known: {', '.join(studies)}")
    params = inspect.signature(studies[name].func).parameters
    given = {k: v for k, v in options.items() if k in params}
    t0 = time.perf_counter()
    try:
        result = studies[name].func(quick=quick, **given)
    except Exception as exc:  # a crash is an honest FAIL, reported with its reason
        result = StudyResult(name=name, passed=False, status="error",
                             message=f"error: {type(exc).__name__}: {exc}\n{traceback.format_exc()}")
    result.seconds = time.perf_counter() - t0
    return result


def check(metrics: dict[str, float], tolerances: dict[str, float],
          targets: dict[str, float] | None = None) -> tuple[bool, str]:
    """Judge each metric that has a tolerance: |metric - target| <= tolerance (target default 0).

    Returns (all passed, message listing the failures). A NaN metric fails.
    """
    targets = targets or {}

    def off(k):
        return abs(metrics[k] - targets.get(k, 0.0))

    failures = [f"{k} = {metrics[k]:.4g} (target {targets.get(k, 0.0):.4g}, tolerance {tol:.4g})"
                for k, tol in tolerances.items() if not (off(k) <= tol)]
    return (not failures, "; ".join(failures) if failures else "all metrics within tolerance")
