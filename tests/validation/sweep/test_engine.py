"""The engine: an interrupted sweep keeps its finished records and the next run computes only the
rest, giving the same table as an uninterrupted run; an unexpected exception is an "error" record,
reported and not cached; invalid designs are records with the parser's message."""

from concurrent.futures import ThreadPoolExecutor

import pytest

from tpjb.validation.sweep import engine
from tpjb.validation.sweep.cache import RecordCache
from tpjb.validation.sweep.run import run_sweep, sweep_case
from tpjb.validation.sweep.table import csv_text, same_rows


class Interrupt(Exception):
    pass


def test_interrupted_sweep_resumes_with_only_the_rest(tiny_space, tmp_path, monkeypatch):
    # the local pool replaced by one thread of this process (same run_task, no process start-up)
    def pool(jobs):
        return ThreadPoolExecutor(max_workers=1)

    monkeypatch.setattr(engine, "local_pool", pool)
    seen = []

    def stop_after_first(rec):
        seen.append(rec.design)
        raise Interrupt

    with pytest.raises(Interrupt):
        run_sweep(tiny_space, tmp_path / "a", jobs=1, stages=("linear",), progress=False,
                  on_record=stop_after_first)
    assert len(seen) == 1 and RecordCache(tmp_path / "a" / "cache").count("linear") == 1
    resumed = run_sweep(tiny_space, tmp_path / "a", jobs=1, stages=("linear",), progress=False)
    n = len(tiny_space.designs())
    assert resumed.stages["linear"]["cached"] == 1 and resumed.stages["linear"]["computed"] == n - 1
    fresh = run_sweep(tiny_space, tmp_path / "b", jobs=1, stages=("linear",), progress=False)
    assert fresh.stages["linear"]["computed"] == n
    assert same_rows(resumed.rows, fresh.rows)
    assert csv_text(resumed.rows, resumed.units) == csv_text(fresh.rows, fresh.units)
    again = run_sweep(tiny_space, tmp_path / "a", jobs=1, stages=("linear",), progress=False)
    assert again.stages["linear"]["computed"] == 0 and same_rows(again.rows, fresh.rows)
    bad = fresh.linear["d0002"]
    assert bad.status == "invalid" and "pads do not overlap" in bad.reason and fresh.row("d0002")["rank"] == 0
    assert (tmp_path / "b" / "sweep.csv").read_text() == csv_text(fresh.rows, fresh.units)


def test_an_unexpected_exception_is_an_error_record_and_not_cached(tiny_space, tmp_path, monkeypatch):
    def broken(design, case):
        raise ZeroDivisionError("a bug")

    from tpjb.validation.sweep import linear_stage

    monkeypatch.setattr(linear_stage, "linear_screen", broken)
    case = sweep_case(tiny_space)
    cache = RecordCache(tmp_path)
    with ThreadPoolExecutor(1) as pool:
        ev = engine.evaluate("linear", tiny_space.designs()[:2], case, executor=pool, cache=cache,
                             progress=False)
    assert {r.status for r in ev.records.values()} == {"error"}
    assert "ZeroDivisionError: a bug" in ev.records["base"].reason
    assert cache.count("linear") == 0
