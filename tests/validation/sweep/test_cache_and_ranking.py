"""Record keys (stable, and changed by every input), records read back bit for bit, the screen
gates, the linear score, Pareto layers and the final order."""

import math

from tpjb.validation.sweep.cache import RecordCache, code_version, record_key
from tpjb.validation.sweep.linear_stage import LinearRecord
from tpjb.validation.sweep.nonlinear_stage import RunRecord, StartupRecord, summarise
from tpjb.validation.sweep.ranking import (Rules, linear_score, pareto_layers, rank,
                                           screen_verdict, select_for_startup)


def test_keys_are_stable_and_change_with_every_input():
    args = ("linear", "design text", {"speeds": [1.0, 2.0]}, "base text", "code")
    k = record_key(*args)
    assert k == record_key(*args) and len(k) == 64
    for i in range(5):
        changed = list(args)
        changed[i] = {"speeds": [1.0, 2.0000000000000004]} if i == 2 else args[i] + "x"
        assert record_key(*changed) != k
    assert code_version() == code_version() and "+src." in code_version()


def _lin(design, **kw):
    base = dict(status="ok", bearings=("a", "b"), static_load=(100.0, 50.0), static_pivot_load=(80.0, 40.0),
                min_film=2e-5, min_film_bearing="a", min_film_speed=100.0, power_loss=1e3,
                least_log_dec=0.3, least_log_dec_speed=600.0, least_log_dec_frequency=200.0,
                log_dec=(0.5, 0.3), peak_response=(1e-5, 2e-5), peak_response_speed=(300.0, 300.0),
                peak_dynamic_load=(50.0, 60.0), rated_dynamic_load=(40.0, 45.0))
    base.update(kw)
    return LinearRecord(design=design, **base)


def _run(pk, unl, film=2e-5, jumps=((), ()), status="ok"):
    two = lambda v: (v, v)  # noqa: E731
    return RunRecord(amount=0.01, status=status, reason="" if status == "ok" else "contact",
                     stop_speed=math.nan, peak_pivot_load=two(pk), peak_pivot_speed=two(300.0),
                     min_pivot_load=two(0.0), unloaded_fraction=two(unl), jump_speeds=jumps,
                     peak_half_pp=two(1e-5), peak_speed=two(400.0), peak_dynamic_load=two(1.0),
                     min_film=two(film), curve_speed=(1.0, 2.0), curve_pivot_max=((1.0, math.nan),) * 2,
                     curve_pivot_min=((0.0, 0.0),) * 2, curve_half_pp=((1e-6, 2e-6),) * 2)


def test_records_read_back_bit_for_bit(tmp_path):
    cache = RecordCache(tmp_path)
    lin = _lin("", least_log_dec=-0.1234567890123456789, min_film=math.nan, log_dec=(0.1, math.nan))
    cache.put("linear", "ab" * 32, lin.to_dict())
    back = LinearRecord.from_dict(cache.get("linear", "ab" * 32))
    assert back.to_dict().keys() == lin.to_dict().keys()
    assert repr(back) == repr(lin)          # NaN included, every digit
    st = summarise("", ("a", "b"), (_run(1000.0, 0.25, jumps=((300.5,), ())), _run(900.0, 0.5)))
    cache.put("startup", "cd" * 32, st.to_dict())
    assert repr(StartupRecord.from_dict(cache.get("startup", "cd" * 32))) == repr(st)
    assert st.peak_pivot_load == 1000.0 and st.unloaded_fraction == 0.5 and st.jumps == 1
    assert cache.get("linear", "ef" * 32) is None and cache.count("linear") == 1


def test_screen_gates_and_linear_score():
    rules = Rules(min_film=1e-5, min_log_dec=0.1, top=2)
    assert screen_verdict(_lin("x"), rules) == (True, "")
    ok, why = screen_verdict(_lin("x", least_log_dec=0.05, min_film=5e-6), rules)
    assert not ok and "log dec" in why and "min film" in why
    assert not screen_verdict(LinearRecord(design="x", status="invalid", reason="overlap"), rules)[0]
    assert linear_score(_lin("x")) == 60.0 / 50.0
    recs = {"base": _lin("base", least_log_dec=-0.2), "d1": _lin("d1", peak_dynamic_load=(10.0, 10.0)),
            "d2": _lin("d2"), "d3": _lin("d3", peak_dynamic_load=(500.0, 5.0)),
            "d4": _lin("d4", min_film=1e-6)}
    # base fails the screen but is always started; d1, d2 are the two best passing
    assert select_for_startup(recs, rules) == ["base", "d1", "d2"]
    # top N: the N best passing by score (d1 10/50 = 0.2, d2 60/50 = 1.2, d3 500/100 = 5; d4 fails
    # the film gate); more than pass gives every passing design; 0 only those always started
    assert select_for_startup(recs, Rules(min_film=1e-5, min_log_dec=0.1, top=1)) == ["base", "d1"]
    assert select_for_startup(recs, Rules(min_film=1e-5, min_log_dec=0.1, top=9)) == \
        ["base", "d1", "d2", "d3"]
    assert select_for_startup(recs, Rules(min_film=1e-5, min_log_dec=0.1, top=0)) == ["base"]
    assert select_for_startup(recs, Rules(min_film=1e-5, min_log_dec=0.1, top=0), always=()) == []


def test_pareto_layers_by_hand():
    pts = {"a": (1.0, 5.0), "b": (2.0, 2.0), "c": (5.0, 1.0), "d": (3.0, 3.0), "e": (6.0, 6.0),
           "f": (2.0, 2.0), "g": (math.nan, 1.0)}
    assert pareto_layers(pts) == {"a": 1, "b": 1, "c": 1, "f": 1, "d": 2, "e": 3, "g": 4}


def test_final_order_acceptable_first_then_layers_then_linear():
    rules = Rules(min_film=0.0, min_log_dec=0.1, top=3, min_film_startup=1e-5)
    lin = {k: _lin(k) for k in ("base", "d1", "d2", "d3", "d4", "d5")}
    lin["d5"] = LinearRecord(design="d5", status="invalid", reason="overlap")
    st = {"base": summarise("base", ("a", "b"), (_run(500.0, 0.1, status="stopped"),)),
          "d1": summarise("d1", ("a", "b"), (_run(2000.0, 0.0),)),
          "d2": summarise("d2", ("a", "b"), (_run(1000.0, 0.3),)),
          "d3": summarise("d3", ("a", "b"), (_run(1500.0, 0.4),))}
    r = rank(lin, st, rules)
    order = sorted(r, key=lambda k: r[k].rank)
    # d1, d2 on the front, d3 dominated by d2; the stopped base after them; d4 only screened
    assert order == ["d2", "d1", "d3", "base", "d4"]
    assert r["d3"].pareto_layer == 2 and r["base"].acceptable is False and r["d4"].stage == "linear"
    assert "d5" not in r
