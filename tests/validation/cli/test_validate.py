"""The `tpjb` command line: `cases`, `validate` (the short table, the JSON schema of
`StudyResult.to_dict`, exit codes, the report of a full study)."""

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
    captured = capsys.readouterr()
    doc = json.loads(captured.out)                        # stdout holds the JSON alone
    assert "PASS  film-limits" in captured.err and "1 passed, 0 failed" in captured.err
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


def test_report_of_a_full_study_has_summary_metrics_and_figures(tmp_path, capsys):
    # the full version of a study (the HTML's structure is tested in tests/validation/test_report.py)
    assert cli.main(["validate", "film-convergence", "--report", str(tmp_path)]) == 0
    text = (tmp_path / "report.html").read_text()
    assert '<a href="#study-film-convergence">film-convergence</a>' in text
    assert "<td>observed_order</td>" in text and "data:image/png;base64," in text
    png = tmp_path / "figures" / "film-convergence.png"
    assert png.stat().st_size > 1000
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["studies"][0]["figures"] == ["figures/film-convergence.png"]
    assert f"report: {tmp_path / 'report.html'}" in capsys.readouterr().out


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


def test_console_table_puts_failures_first_and_fits_the_width():
    from tpjb.validation.cli.validate import summary_lines

    results = [StudyResult("ok-1", True, message="fine"),
               StudyResult("bad", False, message="x = 3\nmore"),
               StudyResult("ok-2", True, message="y" * 300),
               StudyResult("crash", False, status="error", message="error: KeyError: 'k'\nTraceback")]
    lines = summary_lines(results, width=60)
    assert [ln.split()[:2] for ln in lines] == [["FAIL", "crash"], ["FAIL", "bad"],
                                                ["PASS", "ok-1"], ["PASS", "ok-2"]]
    assert all(len(ln) <= 60 for ln in lines) and lines[3].endswith("...")
    assert lines[1].endswith("s  x = 3")                # first line of the message
    wide = summary_lines(results, width=100)[3]
    assert len(wide) == 100 and wide.startswith(lines[3][:57]) and wide.endswith("y...")
