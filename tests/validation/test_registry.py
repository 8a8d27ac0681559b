"""The study registry: discovery of studies/ only, the StudyResult contract (status, message,
to_dict, the paper-check and calibration extras), run_study's handling of a crash, and check's
verdicts."""

import math
import re

import pytest

from tpjb.nonlinear.errors import InputError
from tpjb.validation.registry import (STATUSES, VERDICTS, CalibrationRow, PaperCheck, Study,
                                      StudyResult, _REGISTRY, available, check, run_study)


def test_every_registered_study_lives_below_studies():
    """Every module below studies/ that declares a study (`@study(`) registers exactly one, from
    below studies/ (counted from the files, so a new study needs no edit here); helper modules of
    the studies register none."""
    import importlib.util
    import pkgutil
    from pathlib import Path

    import tpjb.validation.studies as pkg

    declaring = sorted(m.name for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + ".")
                       if not m.ispkg and "@study(" in Path(importlib.util.find_spec(m.name).origin).read_text())
    studies = available()
    assert sorted(s.func.__module__ for s in studies.values()) == declaring


def test_status_follows_passed_unless_given():
    assert StudyResult("a", True).status == "passed"
    assert StudyResult("a", False).status == "failed"
    assert StudyResult("a", False, status="error").status == "error"
    with pytest.raises(ValueError, match="status"):
        StudyResult("a", True, status="fine")
    assert STATUSES == ("passed", "failed", "error")


def test_a_crash_is_an_error_result_with_its_traceback(monkeypatch):
    def crashing(quick=False):
        raise ZeroDivisionError("boom")

    monkeypatch.setitem(_REGISTRY, "crashes", Study("crashes", "test", crashing))
    r = run_study("crashes")
    assert (r.passed, r.status) == (False, "error")
    assert r.message.startswith("error: ZeroDivisionError: boom") and "Traceback" in r.message
    assert r.seconds >= 0.0


def test_to_dict_keeps_the_json_schema():
    # `tpjb validate --json` writes exactly these keys (status is not part of the schema yet);
    # the paper checks, calibration rows and cases read are empty unless a study gives them
    d = StudyResult("a", True, {"x": 1.0}, {"x": 2.0}, message="ok").to_dict()
    assert set(d) == {"name", "passed", "metrics", "tolerances", "targets", "seconds", "message",
                      "table", "figures", "checks", "calibration", "cases"}
    assert (d["checks"], d["calibration"], d["cases"]) == ([], [], [])


def test_paper_checks_and_calibration_rows_are_typed_frozen_and_json_ready():
    import dataclasses
    import json

    import numpy as np

    c = PaperCheck("jump", "the response jumps down at 20 oz in", "disagrees",
                   {"drop_mil": np.float64(0.4), "n_jumps": np.int64(0), "stop_rpm": math.nan})
    assert c.numbers == {"drop_mil": 0.4, "n_jumps": 0.0, "stop_rpm": c.numbers["stop_rpm"]}
    assert all(type(v) is float for v in c.numbers.values())
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.verdict = "agrees"
    row = CalibrationRow("C5 reduced peak [rpm]", "about 2600 rpm", "about 2600",
                         {"calibrated": 2710.0, "before": 3375}, {"calibrated": 110.0}, "agrees")
    r = StudyResult("s", True, checks=[c, {"name": "b", "statement": "s", "verdict": "agrees"}],
                    calibration=[row], cases=["table1_bearing"])
    assert isinstance(r.checks[1], PaperCheck)                   # a mapping of the fields converts
    d = json.loads(json.dumps(r.to_dict(), allow_nan=False))     # standard JSON: NaN -> null
    assert d["checks"][0] == {"name": "jump", "statement": "the response jumps down at 20 oz in",
                              "verdict": "disagrees", "reason": "",
                              "numbers": {"drop_mil": 0.4, "n_jumps": 0.0, "stop_rpm": None}}
    assert d["calibration"][0]["model"] == {"calibrated": 2710.0, "before": 3375.0}
    assert d["calibration"][0]["residual"] == {"calibrated": 110.0}
    assert d["checks"][1]["numbers"] == {} and d["cases"] == ["table1_bearing"]


@pytest.mark.parametrize("make, field", [
    (lambda: PaperCheck("n", "s", "agree"), "verdict"),
    (lambda: PaperCheck("n", "", "agrees"), "statement"),
    (lambda: PaperCheck("n", "s", "agrees", {"x_mm": "3 mm"}), "numbers['x_mm']"),
    (lambda: PaperCheck("n", "s", "agrees", [1.0]), "numbers"),
    (lambda: CalibrationRow("i", "s", 1.0, {}), "model"),
    (lambda: CalibrationRow("i", "s", 1.0, {"a": 1.0}, {"b": 0.0}), "residual key"),
    (lambda: CalibrationRow("i", "s", None, {"a": 1.0}), "paper"),
    (lambda: CalibrationRow("i", "s", 1.0, {"a": 1.0}, verdict="fine"), "verdict"),
    (lambda: StudyResult("s", True, checks=["agrees"]), "checks"),
    (lambda: StudyResult("s", True, checks=[{"name": "n", "verdict": "agrees"}]), "checks"),
])
def test_bad_extras_are_input_errors_naming_the_field(make, field):
    with pytest.raises(InputError, match=re.escape(field)):
        make()
    assert VERDICTS == ("agrees", "disagrees", "not evaluable")


def test_check_judges_each_toleranced_metric_against_its_target():
    ok, msg = check({"a": 0.3, "b": 5.0, "c": 3.0}, {"a": 0.5, "b": 0.1}, {"b": 5.05})
    assert ok and msg == "all metrics within tolerance"            # c is reported, not judged
    ok, msg = check({"a": 1.0}, {"a": 0.5})
    assert not ok and msg.startswith("a = 1 ")
    ok, _ = check({"a": math.nan}, {"a": 1.0})                     # a NaN metric fails
    assert not ok


def test_run_study_passes_only_the_options_a_study_takes(monkeypatch):
    seen = {}

    def plain(quick=False):
        return StudyResult("plain", True)

    def with_folder(quick=False, output_dir=None):
        seen["output_dir"] = output_dir
        return StudyResult("with-folder", True)

    monkeypatch.setitem(_REGISTRY, "plain", Study("plain", "test", plain))
    monkeypatch.setitem(_REGISTRY, "with-folder", Study("with-folder", "test", with_folder))
    assert run_study("plain", output_dir="/x", jobs=2).status == "passed"
    assert run_study("with-folder", output_dir="/x", jobs=2).status == "passed"
    assert seen == {"output_dir": "/x"}
