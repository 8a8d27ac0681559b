"""The `tpjb` command line: `cases`, `validate` (table, the JSON schema of `StudyResult.to_dict`, exit codes)."""

import json

from tpjb.validation import cli
from tpjb.validation.registry import StudyResult, _REGISTRY, Study


def test_cases_lists_every_built_in_case(capsys):
    assert cli.main(["cases"]) == 0
    out = capsys.readouterr().out
    for name in ("table1_bearing", "compressor_original_bearings", "compressor_alternate_bearings"):
        assert name in out


def test_validate_json_to_stdout_has_the_documented_schema(capsys):
    assert cli.main(["validate", "film-limits", "--quick", "--json", "-"]) == 0
    doc = json.loads(capsys.readouterr().out)
    (s,) = doc["studies"]
    assert s["name"] == "film-limits" and s["passed"] is True
    assert set(s["metrics"]) >= {"ocvirk_rel_error", "sommerfeld_rel_error"}
    assert all(isinstance(v, float) for v in s["metrics"].values())
    assert all(isinstance(v, float) for v in s["tolerances"].values())
    assert isinstance(s["seconds"], float) and s["seconds"] > 0


def test_validate_json_file_is_written(tmp_path, capsys):
    path = tmp_path / "out" / "v.json"
    assert cli.main(["validate", "film-convergence", "--json", str(path)]) == 0
    assert json.loads(path.read_text())["studies"][0]["name"] == "film-convergence"
    assert "1 passed, 0 failed" in capsys.readouterr().out


def test_unknown_study_is_a_usage_error(capsys):
    assert cli.main(["validate", "no-such-study"]) == 2
    assert "unknown study" in capsys.readouterr().err


def test_a_failing_study_makes_validate_exit_non_zero(capsys, monkeypatch):
    def failing(quick=False):
        return StudyResult("always-fails", False, {"x": 1.0}, {"x": 0.5}, message="x too large")

    monkeypatch.setitem(_REGISTRY, "always-fails", Study("always-fails", "test", failing))
    assert cli.main(["validate", "always-fails"]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and "0 passed, 1 failed" in out


def test_a_crashing_study_is_reported_as_a_failure(capsys, monkeypatch):
    def crashing(quick=False):
        raise ZeroDivisionError("boom")

    monkeypatch.setitem(_REGISTRY, "crashes", Study("crashes", "test", crashing))
    assert cli.main(["validate", "crashes"]) == 1
    assert "ZeroDivisionError: boom" in capsys.readouterr().out


def test_report_has_summary_metrics_and_figures(tmp_path, capsys):
    assert cli.main(["validate", "film-convergence", "--report", str(tmp_path)]) == 0
    text = (tmp_path / "report.md").read_text()
    assert "| [film-convergence](#film-convergence) | PASS |" in text
    assert "`observed_order`" in text
    png = tmp_path / "figures" / "film-convergence.png"
    assert png.stat().st_size > 1000 and "figures/film-convergence.png" in text


def test_json_output_is_standard_json_without_inf_or_nan(capsys, monkeypatch):
    import numpy as np

    def infinite(quick=False):
        return StudyResult("has-inf", True, {"k": float("inf")}, {},
                           table=[{"stiffness": np.float64(np.inf), "x": np.array([1.0, np.nan])}])

    monkeypatch.setitem(_REGISTRY, "has-inf", Study("has-inf", "test", infinite))
    assert cli.main(["validate", "has-inf", "--json", "-"]) == 0
    doc = json.loads(capsys.readouterr().out)       # strict parse would fail on Infinity/NaN
    (s,) = doc["studies"]
    assert s["metrics"]["k"] is None
    assert s["table"] == [{"stiffness": None, "x": [1.0, None]}]
