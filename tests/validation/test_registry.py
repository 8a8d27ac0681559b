"""The study registry: discovery of studies/ only, the StudyResult contract (status, message,
to_dict), run_study's handling of a crash, and check's verdicts."""

import math

import pytest

from tpjb.validation.registry import STATUSES, Study, StudyResult, _REGISTRY, available, check, run_study


def test_every_registered_study_lives_below_studies():
    studies = available()
    assert len(studies) == 27
    for name, s in studies.items():
        assert s.func.__module__.startswith("tpjb.validation.studies."), (name, s.func.__module__)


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
    # `tpjb validate --json` writes exactly these keys (status is not part of the schema yet)
    d = StudyResult("a", True, {"x": 1.0}, {"x": 2.0}, message="ok").to_dict()
    assert set(d) == {"name", "passed", "metrics", "tolerances", "targets", "seconds", "message",
                      "table", "figures", "checks"}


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
