"""Shared by the study tests: `case_copy` (a short-ramp copy of the alternate machine case) and the
check of a study's judged metrics against expected values and bounds written in
the test, not taken from the study's own `tolerances` and `targets` (which could drift with it)."""

import fnmatch
import math
import shutil
from pathlib import Path

import pytest

CASES = Path(__file__).resolve().parents[3] / "reference" / "cases"


def _meets_pinned(result, pinned):
    """Assert every judged metric of `result` against PINNED = {fnmatch pattern: (expected, bound)}
    (bound a number, or a function of the metric's name for a bound computed in the test).

    The first matching pattern applies: |metric - expected| <= bound, and the study's own target
    must be that expected value and its tolerance no looser than the bound. Every judged metric has
    to match a pattern (a new judged metric needs its bound written in the test) and every pattern
    has to match at least one judged metric (a renamed metric cannot silently drop out)."""
    used = set()
    for k in result.tolerances:
        pat = next((p for p in pinned if fnmatch.fnmatchcase(k, p)), None)
        assert pat is not None, f"judged metric {k} has no bound in the test"
        used.add(pat)
        expected, bound = pinned[pat]
        bound = bound(k) if callable(bound) else bound
        value = result.metrics[k]
        assert math.isfinite(value) and abs(value - expected) <= bound, (k, value, expected, bound)
        assert result.targets.get(k, 0.0) == expected, (k, result.targets.get(k, 0.0), expected)
        assert result.tolerances[k] <= bound, (k, result.tolerances[k], bound)
    assert used == set(pinned), f"patterns matching no judged metric: {sorted(set(pinned) - used)}"


@pytest.fixture
def meets_pinned():
    return _meets_pinned


def _short_alternate_case(folder: Path) -> Path:
    """The alternate machine case and its bearing file, copied into `folder`, with the startup
    range cut to 3150-3400 rpm around the linear critical (about 3270 rpm): a short ramp."""
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(CASES / "compressor_alternate_bearings.toml", folder)
    text = (CASES / "compressor_alternate.toml").read_text()
    for key, value in (("startup_start", "3150 rpm"), ("startup_end", "3400 rpm")):
        start = text.index(f"{key} = {{ value = ")
        end = text.index("}", start)
        text = text[:start] + f'{key} = {{ value = "{value}", source = "test: a short ramp" ' \
            + text[end:]
    (folder / "compressor_alternate.toml").write_text(text)
    return folder / "compressor_alternate.toml"


@pytest.fixture(scope="session")
def case_copy():
    """case_copy(folder) -> path of the short-ramp alternate case written into folder."""
    return _short_alternate_case
