"""Constant-speed runs: periodic stop, records, statistics consistency, and unphysical runs stopping
with a SimulationError that names bearing, pad and time and keeps the partial results."""

import math

import numpy as np
import pytest

from tpjb.nonlinear.errors import InputError, SimulationError
from tpjb.nonlinear.integrate import P_IMPACTS, P_MAX, P_UNLOADED
from tpjb.nonlinear.machine_derivatives import jacobian_into
from tpjb.nonlinear.results import orbit_summary
from tpjb.nonlinear.runs import run_machine, run_orbit


def test_run_until_periodic_and_records_are_phase_locked(small_system, start_state):
    system = small_system(4000.0)
    r = run_orbit(system, start_state(system), revolutions=30, min_revolutions=4,
                  periodic_tol=1e-4, samples_per_rev=90, progress=False)
    assert r.metadata["periodic"], r.metadata["message"]
    n = r.metadata["revolutions"]
    assert r.t.shape[0] == 90 * n + 1
    assert np.allclose(np.diff(r.t), r.period / 90, rtol=1e-9)
    # per-step statistics bound the (decimated) records
    last = r.t > r.rev_start[-1]
    assert np.all(r.pivot_load[last] <= r.rev_pads[P_MAX, -1] * (1 + 1e-12))
    assert r.rev_journal[-1, 0] >= np.max(np.hypot(*r.state[last, :2].T)) * (1 - 1e-12)
    s = orbit_summary(r, 1)
    assert 0 < s["half_pp"] <= s["max_radius"] + 1e-12


def test_unloaded_fraction_agrees_with_records(small_system, start_state):
    system = small_system(8000.0)
    r = run_orbit(system, start_state(system), revolutions=12, min_revolutions=8,
                  periodic_tol=1e-4, samples_per_rev=720, progress=False)
    last = r.t > r.rev_start[-1] + 1e-12
    frac_rec = np.mean(r.pivot_load[last] == 0.0, axis=0)
    frac = r.rev_pads[P_UNLOADED, -1] / r.period
    # 720 samples per revolution: the sampled fraction differs from the per-step time integral
    # by at most ~2 samples per unloaded interval (2 intervals/rev here): 4/720 = 0.0056
    assert np.allclose(frac, frac_rec, atol=0.006)
    assert np.any(r.rev_pads[P_IMPACTS, -1] >= 1)   # this load does separate pivots


def test_unphysical_run_stops_with_partial_results(small_system, start_state):
    system = small_system(2.0e6)      # ~450,000 lbf: the journal goes through the film
    with pytest.raises(SimulationError) as e:
        run_orbit(system, start_state(system), revolutions=5, progress=False)
    msg = str(e.value)
    assert "bearing 't1'" in msg and "t = " in msg
    assert ("pad " in msg) or ("NaN" in msg) or ("step size" in msg)
    part = e.value.partial
    assert part is not None and part.status == "stopped" and part.t.shape[0] >= 1
    assert not part.success and part.message == msg
    assert np.all(np.isfinite(part.state))
    # the reason is the message without the note about the partial result
    assert msg.startswith(e.value.reason) and "partial" not in e.value.reason
    assert "t = " in e.value.reason


def test_bad_arguments(small_system, start_state):
    system = small_system()
    with pytest.raises(InputError):
        run_orbit(system, np.zeros(3), progress=False)
    with pytest.raises(InputError):
        run_orbit(system, start_state(system), revolutions=0, progress=False)


# ---- machine system ---------------------------------------------------------------------------
def _alternate_machine():
    from tpjb.reference import cases

    return cases.load("compressor_alternate").machine


def test_machine_jacobian_matches_central_differences(random_machine_state):
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.rotor import Unbalance

    mach = _alternate_machine()
    # a small modal basis (3 x speed) keeps the per-column reference cheap; the Jacobian's
    # structure does not depend on the mode count
    ms = MachineSystem(mach, 600.0, unbalances=(Unbalance(mach.stations["impeller"], 1e-3),),
                       cells=12, cutoff=1800.0)
    lay = ms.layout
    y = random_machine_state(lay, 5, pads_positive=True)
    jac = np.zeros((lay.size, lay.size))
    assert jacobian_into(ms, 0.1, y, jac) == 0
    ref = ms.jacobian(0.1, y)
    # structured forward differences vs plain central differences: ~1e-6 of each column's scale
    # (forward-difference truncation); checked at 1e-4
    for j in range(lay.size):
        s = max(np.abs(ref[:, j]).max(), 1e-30)
        assert np.max(np.abs(jac[:, j] - ref[:, j])) <= 1e-4 * s, j


def test_machine_settles_onto_its_weight(tmp_path):
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.results import MachineResult
    from tpjb.nonlinear.rotor import rotor_mass

    mach = _alternate_machine()
    w = 6300 * math.pi / 30
    ms = MachineSystem(mach, w, cells=16, cutoff=3.0 * w)   # settling: few modes suffice
    T = 2 * math.pi / w
    ck = tmp_path / "ck.npz"
    r = run_machine(ms, np.zeros(ms.layout.size), 40 * T, chunks=4, progress=False,
                    checkpoint=str(ck))
    assert MachineResult.load(ck).t.shape == r.t.shape          # the last checkpoint is complete
    weight = rotor_mass(mach.rotor) * mach.rotor.gravity
    last = slice(-8 * 32, None)         # 8 revolutions of records (32 per revolution)
    fy = r.film_force[last, 1::2].sum(axis=1).mean()
    # the rotor falls from the centred position at t = 0; a lightly damped rotor-casing mode
    # (period ~4 revolutions) is still ringing after 40 revolutions at ~1 % of the weight in the
    # film forces; averaged over 8 revolutions the films carry the rotor weight to 2 %
    assert fy == pytest.approx(weight, rel=0.02)
    # the coupling end (bearing 0) is loaded upward: the overhung impeller's weight, outboard of
    # the impeller-end bearing, outweighs in moment about that bearing the shaft between the
    # bearings, so the coupling-end film holds its journal down (F_y < 0) while the impeller-end
    # film carries more than the whole weight (F_y > 0)
    assert r.film_force[last, 1].mean() < 0 < r.film_force[last, 3].mean()


@pytest.mark.parametrize("integrator", ["reference", "fast"])
def test_machine_run_resumes_from_checkpoint(tmp_path, integrator):
    """An interrupted run continued from its checkpoint ends where the uninterrupted run does
    (the fast path: also its refined extrema, whose two held samples the checkpoint carries)."""
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.rotor import Unbalance
    from tpjb.nonlinear.runs import MachineIntegrator

    mach = _alternate_machine()
    ms = MachineSystem(mach, (600.0, 660.0, 600.0),
                       unbalances=(Unbalance(mach.stations["impeller"], 5e-3),), cells=12,
                       cutoff=1980.0)           # 3 x top speed: checkpoint mechanics only
    y0 = np.zeros(ms.layout.size)
    t_end = 0.08
    full = run_machine(ms, y0, t_end, chunks=4, progress=False, integrator=integrator)
    # "interrupted" run: the first half by hand, checkpoint written as run_machine writes it
    integ = MachineIntegrator(ms, y0, t_end, integrator=integrator)
    n_out = int(round(t_end / integ.dt_out))
    # through the chunk ends run_machine uses: the fast path starts every call afresh (new
    # Jacobian, no controller memory) and a chunk end cuts a step, so its steps depend on them
    for i in (1, 2):
        integ.advance(round(n_out * i / 4) * integ.dt_out)
    ck = str(tmp_path / "ck.npz")
    integ.result("running", "", {"resume": integ.resume_state()}).save(ck)
    resumed = run_machine(ms, y0 + 1.0, t_end, chunks=4, progress=False, checkpoint=ck,
                          resume=True, integrator=integrator)   # y0 + 1 ignored: checkpoint's
    assert resumed.t.shape == full.t.shape
    # the checkpoint holds the loop's whole state between steps (time, step to try, output
    # index, counters, statistics, episode flags) and the state is the last record, at the
    # chunk's end: the same steps follow, bit for bit (the film's active sets only warm-start
    # its solve, which converges to the same set)
    for k in full.ARRAY_FIELDS:
        np.testing.assert_array_equal(getattr(resumed, k), getattr(full, k), err_msg=k)
    assert resumed.solver == full.solver and "wall_s" not in full.solver
    assert full.timing["wall_s"] > 0 and "resumed_at_s" in resumed.timing


def test_machine_contact_message_names_bearing_pad_and_speed():
    """A film contact met in a trial stage (h_min NaN there) is reported with the bearing name,
    the pad, 'h <= 0' rather than 'nan', and the speed of the last accepted state."""
    from tpjb.nonlinear.integrate import C_FAIL_HMIN, C_FAIL_PAD, RUN_CONTACT
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.runs import MachineIntegrator

    mach = _alternate_machine()
    ms = MachineSystem(mach, (600.0, 660.0, 600.0), cells=12, cutoff=1980.0)
    it = MachineIntegrator(ms, np.zeros(ms.layout.size), 0.05)
    it.counters[C_FAIL_PAD] = 1000 + 2
    it.counters[C_FAIL_HMIN] = math.nan
    msg = str(it.failure(RUN_CONTACT))
    name = ms.blocks[1].bearing.name
    assert f"bearing {name!r} pad 2" in msg and "h <= 0" in msg and "nan" not in msg
    assert "at 5730 rpm" in msg                       # t = 0: Omega_0 = 600 rad/s


def test_a_corrupted_or_unverified_checkpoint_is_refused(tmp_path):
    """A checkpoint whose bytes changed (one flipped byte in the state array) or that carries no
    checksum (written as np.savez alone) is refused with the project's InputError, never used."""
    import json

    from tpjb.nonlinear.errors import InputError
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.runs import MachineIntegrator

    mach = _alternate_machine()
    ms = MachineSystem(mach, 600.0, cells=12, cutoff=1800.0)
    y0 = np.zeros(ms.layout.size)
    integ = MachineIntegrator(ms, y0, 0.02)
    integ.advance(10 * integ.dt_out)
    ck = tmp_path / "ck.npz"
    good = integ.result("running", "", {"resume": integ.resume_state()})
    good.save(ck)
    MachineIntegrator(ms, y0, 0.02).restore(ck)           # the intact file restores
    data = bytearray(ck.read_bytes())
    needle = np.ascontiguousarray(good.state[-1]).tobytes()[:16]
    i = bytes(data).find(needle)
    assert i > 0
    data[i + 3] ^= 0x01
    ck.write_bytes(bytes(data))
    with pytest.raises(InputError, match="checksum|corrupted"):
        MachineIntegrator(ms, y0, 0.02).restore(ck)
    old = tmp_path / "old.npz"
    meta = dict(good.metadata, format="tpjb-transient-1", units={})
    np.savez(old, metadata=np.array(json.dumps(meta)),
             **{k: getattr(good, k) for k in good.ARRAY_FIELDS})
    with pytest.raises(InputError, match="checkpoint"):
        MachineIntegrator(ms, y0, 0.02).restore(old)
