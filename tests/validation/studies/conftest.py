"""The study tests' check of a study's judged metrics against expected values and bounds written in
the test, not taken from the study's own `tolerances` and `targets` (which could drift with it)."""

import fnmatch
import math

import pytest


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
