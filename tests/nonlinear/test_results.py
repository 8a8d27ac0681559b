"""Result files round-trip with their metadata, are written atomically, and the orbit measures
reproduce analytic orbits."""

import json
import math
import os

import numpy as np
import pytest

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.integrate import N_PAD_STATS
from tpjb.nonlinear.results import FORMAT, TransientResult, half_peak_to_peak


def fake_result(n_rec=37, n_pads=3, n_rev=2):
    rng = np.random.default_rng(0)
    return TransientResult(
        t=np.linspace(0, 1, n_rec), state=rng.normal(size=(n_rec, 4 + 4 * n_pads)),
        pivot_load=rng.uniform(size=(n_rec, n_pads)), h_min=rng.uniform(size=(n_rec, n_pads)),
        film_force=rng.normal(size=(n_rec, 2)), rev_start=np.arange(n_rev) * 0.5,
        rev_journal=rng.normal(size=(n_rev, 5)), rev_pads=rng.normal(size=(N_PAD_STATS, n_rev, n_pads)),
        state_names=[f"s{i}" for i in range(4 + 4 * n_pads)],
        metadata={"kind": "bearing-orbit", "revolution_period_s": 0.5, "clearance_m": 1e-4,
                  "input": {"speed_rad_s": 377.0, "nested": {"a": [1, 2]}}})


def test_save_load_round_trip(tmp_path):
    r = fake_result()
    path = r.save(tmp_path / "run")
    assert path.endswith(".npz") and os.path.isfile(path)
    assert [f for f in os.listdir(tmp_path) if f.startswith(".tmp-")] == []   # atomic: no leftovers
    back = TransientResult.load(path)
    for k in ("t", "state", "pivot_load", "h_min", "film_force", "rev_start", "rev_journal",
              "rev_pads"):
        assert np.array_equal(getattr(back, k), getattr(r, k)), k
    assert back.metadata["input"] == r.metadata["input"]
    assert back.metadata["format"] == FORMAT and "software_version" in back.metadata
    assert back.metadata["units"]["pivot_load"] == "N"
    assert back.state_names == r.state_names
    json.dumps(back.to_dict())


def test_load_rejects_other_files(tmp_path):
    p = tmp_path / "x.npz"
    np.savez(p, a=np.zeros(2))
    with pytest.raises(InputError):
        TransientResult.load(p)
    with pytest.raises(InputError):
        TransientResult.load(tmp_path / "missing.npz")


def test_half_peak_to_peak_of_circle_and_ellipse():
    th = np.linspace(0, 2 * math.pi, 721)
    h, _ = half_peak_to_peak(2.0 * np.cos(th) + 5, 2.0 * np.sin(th) - 1)
    assert h == pytest.approx(2.0, rel=1e-4)        # radius, independent of the offset
    a, b, rot = 3.0, 1.0, math.radians(30)
    x = a * np.cos(th) * math.cos(rot) - b * np.sin(th) * math.sin(rot)
    y = a * np.cos(th) * math.sin(rot) + b * np.sin(th) * math.cos(rot)
    h, ang = half_peak_to_peak(x, y)
    # semi-major axis along 30 deg; 360 directions (0.5 deg apart): error ~ (0.25 deg)^2 terms
    assert h == pytest.approx(a, rel=1e-4) and math.degrees(ang) == pytest.approx(30, abs=0.5)


def synthetic_machine_result(n_rev=10):
    """Two bearings (2 and 3 pads); revolution i at speed 100 + 10 i rad/s, 0.1 s long; journal 0
    half pk-pk rises linearly to 6 at revolution 5, then drops to 3 and stays there (a jump);
    pad 0 of bearing 0 unloaded for 0.02 s in revolutions 3 and 4."""
    from tpjb.nonlinear.results import MachineResult

    nb, npad = 2, 5
    rj = np.zeros((n_rev, nb, 9))
    amp = np.array([1.0 + i for i in range(n_rev)])
    amp[6:] = 3.0
    rj[:, :, 0] = amp[:, None]
    rj[:, :, 1], rj[:, :, 2] = -amp[:, None], amp[:, None]            # x min/max
    rj[:, :, 3], rj[:, :, 4] = -0.5 * amp[:, None], 0.5 * amp[:, None]
    rj[:, :, 5], rj[:, :, 6] = -3.0, 5.0                               # F_x min/max
    rj[:, :, 7], rj[:, :, 8] = 0.0, 2.0
    rp = np.ones((N_PAD_STATS, n_rev, npad))
    rp[2] = 0.0
    rp[2, 3:5, 0] = 0.02
    t = np.linspace(0, 0.1 * n_rev, 11)
    return MachineResult(
        t=t, speed=np.zeros(11), state=np.zeros((11, 3)), journal=np.zeros((11, 4)),
        pivot_load=np.zeros((11, npad)), h_min=np.zeros((11, npad)),
        film_force=np.zeros((11, 4)), rev_time=0.1 * np.arange(n_rev),
        rev_speed=100.0 + 10.0 * np.arange(n_rev), rev_journal=rj, rev_pads=rp,
        metadata={"bearings": ["a", "b"], "pad_counts": [2, 3], "clearances_m": [1.0, 1.0]})


def test_speed_response_summary_of_a_known_history():
    from tpjb.nonlinear.results import speed_response

    r = synthetic_machine_result()
    s = speed_response(r, 0, jump_drop=0.3)
    # the last revolution is dropped (cut by the end of the run): 9 revolutions remain
    assert s["speed"].tolist() == (100.0 + 10.0 * np.arange(9)).tolist()
    assert np.allclose(s["half_pp"], np.r_[1.0 + np.arange(6), 3.0, 3.0, 3.0])
    assert s["peak_speed"] == 150.0 and s["peak_half_pp"] == 6.0
    assert s["peak_dynamic_load"] == pytest.approx(4.0)             # (5 - (-3)) / 2
    assert s["jumps"] == [(160.0, 6.0, 3.0)]
    # pad 0 unloaded in 2 of 9 revolutions of 0.1 s: time fraction 0.2/0.9; speed range: those
    # revolutions sweep 2 x 10 of the 80 rad/s range
    assert s["unloaded_time_fraction"] == pytest.approx(0.2 / 0.9)
    assert s["unloaded_speed_fraction"] == pytest.approx(20.0 / 80.0)
    assert np.allclose(s["unloaded"][3:5, 0], 0.2)
    assert speed_response(r, 1)["unloaded_time_fraction"] == 0.0


def test_machine_result_round_trip(tmp_path):
    from tpjb.nonlinear.results import MachineResult

    r = synthetic_machine_result()
    back = MachineResult.load(r.save(tmp_path / "m"))
    assert np.array_equal(back.rev_journal, r.rev_journal) and back.bearings == ["a", "b"]
    assert back.pad_slice(1) == slice(2, 5)


def test_beating_at_a_steady_level_is_not_a_jump():
    """A sub-synchronous whirl on top of the synchronous orbit makes half pk-pk alternate between
    two levels 40 % apart from one revolution to the next: no jump (the level does not drop), while
    the same swing followed by a lasting drop is one."""
    from tpjb.nonlinear.results import speed_response

    r = synthetic_machine_result(n_rev=21)
    beat = np.where(np.arange(21) % 2 == 0, 1.0, 0.6)
    rj = r.rev_journal
    rj[:, :, 1], rj[:, :, 2] = -beat[:, None], beat[:, None]
    rj[:, :, 3], rj[:, :, 4] = -0.5 * beat[:, None], 0.5 * beat[:, None]
    assert speed_response(r, 0, jump_drop=0.3)["jumps"] == []
    beat[12:] *= 0.4
    rj[:, :, 1], rj[:, :, 2] = -beat[:, None], beat[:, None]
    jumps = speed_response(r, 0, jump_drop=0.3)["jumps"]
    # the level falls between revolutions 10 and 12; in a beating signal the first low
    # revolution (11 or 12) marks it, and one level drop is reported once
    assert len(jumps) == 1 and jumps[0][0] in (100.0 + 10.0 * 11, 100.0 + 10.0 * 12)
