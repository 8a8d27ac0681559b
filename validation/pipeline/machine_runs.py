"""Machine transient runs: machine case -> modal system -> static equilibrium -> run.

The start of every run is the machine's static equilibrium at the start speed without unbalance:
Newton on the transient's own statics (`tpjb.linear.machine_statics`) from the linear statics
(`machine_linear_start`), with a damped settle of the transient only where Newton fails
(`machine_equilibrium`). A ramp (`startup_run`) applies the unbalance at the start speed; a
constant-speed run (`steady_run`) starts on the linear synchronous orbit about the equilibrium, or
at rest.

Every function takes a run request (`request.RunRequest`: the case and its changes, e.g. another
film cavitation pressure or leading-edge inlet, parsed and applied once) or a case name or path,
which becomes a request at the boundary (`request.as_request`); a run passes its request down
whole, so the case is loaded once per request. The keywords `cavitation_pressure` [Pa, gauge] and
`inlet` (`tpjb.nonlinear.bearing.Inlet`) remain as shorthands: they append a `CavitationPressure`
/ `InletOverride` change.

    machine_case(case, cavitation_pressure=None, inlet=None) -> MachineCase
    machine_system(case, speed, unbalances=(), cells=None, cutoff_factor=..., cavitation_pressure=None,
                   inlet=None)
    machine_linear_start(ms, speed) -> y or None
    machine_equilibrium(case, speed, ...) -> (y, info)
    startup_run(case, unbalance, start, end, rate, ...) -> MachineResult
    steady_run(case, unbalance, speed, revolutions=40, ...) -> MachineResult
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.linear.machine_statics import solve_machine_statics
from tpjb.linear.statespace import unbalance_at
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.integrate import Tolerance
from tpjb.validation.pipeline.request import RunRequest, as_request

MACHINE_TOLERANCE = Tolerance(rtol=1e-4, h_max_fraction=1.0 / 100.0)
# Modal cut-off of the validation-side machine runs (startup, simulate), as a multiple of the top
# speed. The model's own default (`machine_system.DEFAULT_CUTOFF_FACTOR` = 80 x, 30 modes) keeps
# the linear synchronous response at the journals within 1 % of the full FE model; 40 x (18
# modes) is chosen here for the long ramps, ~30 % cheaper per step, at a measured 1.3-1.7 %
# journal-response error at 6300 rpm on the three compressor cases (3 x: 53-131 %). The
# linear-vs-nonlinear study uses 80 x.
MACHINE_CUTOFF_FACTOR = 40.0
_MEQ_CACHE: dict = {}


def machine_case(case: str | RunRequest, cavitation_pressure: float | None = None, inlet=None):
    """The MachineCase of a machine case (kind = 'machine') with the request's changes applied
    (`RunRequest.changed`); `cavitation_pressure` [Pa, gauge, <= 0], if given, replaces every
    bearing's p_cav (a what-if on the case's oil film: e.g. pad edges at ambient pressure and
    cavitation at absolute zero, -101325 Pa); `inlet` (`tpjb.nonlinear.bearing.Inlet`), if given,
    replaces every bearing's leading-edge inlet (e.g. Inlet(): every pad edge at gauge 0)."""
    req = as_request(case, cavitation_pressure, inlet)
    c = req.changed
    if not hasattr(c, "machine"):
        raise InputError("case", req.name, "a machine case (kind = 'machine'), e.g. "
                         "compressor_original")
    return c


def machine_system(case: str | RunRequest, speed, unbalances=(), cells: int | None = None,
                   cutoff_factor: float = MACHINE_CUTOFF_FACTOR,
                   cavitation_pressure: float | None = None, inlet=None):
    """MachineSystem of a machine case or run request; speed [rad/s] or a ramp (omega_0, omega_1,
    alpha); modes kept up to cutoff_factor x the top speed; cavitation_pressure, inlet: see
    `machine_case`."""
    from tpjb.nonlinear.machine_system import MachineSystem

    top = float(np.max(np.atleast_1d(speed)[:2]))
    return MachineSystem(machine_case(case, cavitation_pressure, inlet).machine, speed,
                         unbalances=unbalances, cells=cells, cutoff=cutoff_factor * top)


def machine_linear_start(ms, speed: float) -> np.ndarray | None:
    """Machine state at the linear statics, or None if a step fails: bearing loads of the rotor
    weight (`tpjb.linear.rotordynamics.static_loads`, statically determinate for two bearings),
    each bearing's static equilibrium under its load (`tpjb.linear.equilibrium`: journal position
    and pad xi, delta, with the pads' own weight at the system's pad gravity), the casing's static deflection under those loads (K_s q_s = sum H_b^T W_b),
    and the modal rotor's static shape with its journals held there: the stationary point of
    eta^T diag(omega^2) eta / 2 - eta^T Phi^T f_g under Phi_b eta = r_b + H_b q_s (KKT system;
    the constraints fix the rigid-body modes)."""
    from tpjb.nonlinear.machine_system import MP_PAD_G

    try:
        from tpjb.linear.equilibrium import solve_equilibrium
        from tpjb.linear.rotordynamics import static_loads

        mach = ms.machine
        loads = static_loads(mach).bearing_loads
        g_pad = float(ms.mp[MP_PAD_G])            # the pads' own weight, as the transient has it
        eqs = [solve_equilibrium(sup.bearing, speed, w, pad_gravity=g_pad)
               for sup, w in zip(mach.bearings, loads)]
    except Exception:  # no linear statics for this machine: the caller settles from the centre
        return None
    lay = ms.layout
    m, ns = lay.n_modes, lay.n_support
    y = np.zeros(lay.size)
    qs = np.zeros(ns)
    if ns:
        f = sum(ms.hmat[b].T @ loads[b] for b in range(len(eqs)))
        try:
            qs = np.linalg.solve(ms.k_s, f)
        except np.linalg.LinAlgError:
            qs = np.zeros(ns)
    # constrained minimum by the null-space method (the KKT matrix mixes omega^2 ~ 1e9 with O(1)
    # constraint rows): eta = eta_p + N z, Phi_J eta_p = r, N spanning the null space of Phi_J
    from scipy.linalg import null_space

    PhiJ = ms.phij.reshape(-1, m)
    r = np.concatenate([eq.journal + ms.hmat[b] @ qs for b, eq in enumerate(eqs)])
    eta_p = np.linalg.lstsq(PhiJ, r, rcond=None)[0]
    N = null_space(PhiJ)
    lam = np.diag(ms.omega**2)
    z = np.linalg.lstsq(N.T @ lam @ N, N.T @ (ms.grav - lam @ eta_p), rcond=None)[0]
    sol = eta_p + N @ z
    if not np.allclose(PhiJ @ sol, r, rtol=1e-6, atol=1e-9 * max(b.clearance for b in ms.blocks)):
        return None
    y[:m] = sol[:m]
    y[2 * m:2 * m + ns] = qs
    for b, (eq, off, n) in enumerate(zip(eqs, lay.pad_offsets, lay.pad_counts)):
        pads = y[off:off + 4 * n].reshape(n, 4)
        pads[:, 0] = eq.xi
        pads[:, 1] = eq.delta
    return y


def machine_equilibrium(case: str | RunRequest, speed: float, cells: int | None = None,
                        settle_tol: float = 1e-5, max_time: float = 3.0,
                        top_speed: float | None = None,
                        cutoff_factor: float = MACHINE_CUTOFF_FACTOR,
                        cavitation_pressure: float | None = None,
                        integrator: str = "reference", inlet=None) -> tuple[np.ndarray, dict]:
    """Static equilibrium of a machine case at constant `speed` [rad/s] without unbalance.

    First Newton on the transient's own statics (`tpjb.linear.machine_statics`) from the linear
    statics (`machine_linear_start`; the centred rotor if that fails): it absorbs the pad weight,
    the casing statics through the films and the modal truncation of the static shape, and it
    finds the equilibrium also where that is unstable (the original compressor above ~4130 rpm),
    so a run there starts settled and shows the whirl growing from it. Only if Newton fails, a
    damped settle of the transient in windows of 0.05 s: converged when every journal and every
    pad (xi, and the tilt times the pivot arm) moves less than `settle_tol` C_b over a window
    (a dry pad, whose film carries nothing, has no tilt stiffness and may keep drifting).
    `info["converged"]` says whether either did. `top_speed` and `cutoff_factor` set the modal
    cut-off (cutoff_factor x top speed), so that the state vector matches the run's; the settle
    runs on the integrator path `integrator`; cavitation_pressure, inlet: see `machine_case`.
    Cached per (request: case and changes, speed, cells, top_speed, cutoff_factor, max_time,
    integrator)."""
    from tpjb.nonlinear.runs import run_machine

    req = as_request(case, cavitation_pressure, inlet)
    key = (req, speed, cells, top_speed, cutoff_factor, max_time, integrator)
    if key in _MEQ_CACHE:
        y, info = _MEQ_CACHE[key]
        return y.copy(), dict(info)
    cutoff_speed = speed if top_speed is None else top_speed
    from tpjb.nonlinear.machine_system import MachineSystem

    mach = machine_case(req).machine
    ms = MachineSystem(mach, speed, cells=cells, cutoff=cutoff_factor * cutoff_speed)
    y = machine_linear_start(ms, speed)
    start = "linear statics" if y is not None else "centred rotor"
    if y is None:
        y = np.zeros(ms.layout.size)
    C = min(b.clearance for b in ms.blocks)
    window = min(0.05, max_time)
    t_done = 0.0
    change = math.inf
    while True:
        newton = solve_machine_statics(ms, y)
        if newton.converged:
            how = f"Newton on the machine statics (tpjb.linear.machine_statics) from the {start}"
            if t_done > 0:
                how += f" after a {t_done:.3g} s damped settle"
            info = {"method": how, "iterations": newton.iterations, "settle_time_s": t_done,
                    "residual_ratio": newton.residual_ratio, "converged": True,
                    "journals_m": ms.journal_positions(newton.y).tolist()}
            _MEQ_CACHE[key] = (newton.y.copy(), dict(info))
            return newton.y, info
        if t_done >= max_time - 1e-12 or change < settle_tol:
            break
        # a pad falling free (dry film, pivot separated) has no static stiffness for Newton to
        # use: let the transient carry it onto its film, then try Newton again
        r = run_machine(ms, y, window, chunks=1, progress=False, tolerance=MACHINE_TOLERANCE,
                        dt_out=window / 50, integrator=integrator)
        jp = np.array([ms.journal_positions(s) for s in r.state])
        change = float(np.max(np.ptp(jp, axis=0)) / C)
        for blk, off, n in zip(ms.blocks, ms.layout.pad_offsets, ms.layout.pad_counts):
            pads = r.state[:, off:off + 4 * n].reshape(-1, n, 4)
            change = max(change, float(np.max(np.ptp(pads[:, :, 0], axis=0)) / blk.clearance),
                         float(np.max(np.ptp(pads[:, :, 1], axis=0)) * blk.film.arm / blk.clearance))
        y = r.state[-1].copy()
        t_done += window
    info = {"method": f"damped settle of the machine transient (no unbalance) from the {start}",
            "settle_time_s": t_done, "change": change, "converged": change < settle_tol,
            "journals_m": ms.journal_positions(y).tolist()}
    _MEQ_CACHE[key] = (y.copy(), dict(info))
    return y, info


def _case_metadata(req: RunRequest) -> dict:
    """{"case": the case as given} and, for a request with changes, {"changes": their dicts}."""
    out = {"case": req.name}
    if req.changes:
        out["changes"] = req.to_dict()["changes"]
    return out


def _run_recorded(ms, y0, t_end: float, metadata: dict, **kwargs):
    """run_machine with `metadata` added to the result, also to the partial result of a run that
    stops (SimulationError), so that a stopped run's file still says how it was started."""
    from tpjb.nonlinear.errors import SimulationError
    from tpjb.nonlinear.runs import run_machine

    try:
        r = run_machine(ms, y0, t_end, **kwargs)
    except SimulationError as exc:
        if exc.partial is not None:
            exc.partial.metadata.update(metadata)
        raise
    r.metadata.update(metadata)
    return r


def startup_run(case: str | RunRequest, unbalance: float, start: float, end: float, rate: float,
                station="impeller", cells: int | None = None, progress: bool = False,
                checkpoint: str | None = None, settle_time: float = 3.0,
                resume: bool = False, cavitation_pressure: float | None = None,
                cutoff_factor: float = MACHINE_CUTOFF_FACTOR, integrator: str = "reference"):
    """Speed ramp start -> end [rad/s] at `rate` [rad/s^2] with `unbalance` [kg m] at `station`,
    from the static equilibrium at the start speed (a run-up, end > start: the unbalance applied
    at the start speed; a run-down, end < start: from the linear synchronous orbit there,
    `_run_down_start`); `checkpoint` is written as the run goes and,
    with `resume`, an existing one is continued; `case` a run request or a case (loaded once);
    cavitation_pressure: see `machine_case`; modes
    kept up to cutoff_factor x the top speed; the integrator path `integrator`
    (`tpjb.nonlinear.integrate.INTEGRATORS`). Returns a MachineResult."""
    req = as_request(case, cavitation_pressure)
    c = machine_case(req)
    unb = (unbalance_at(c.machine, station, unbalance),) if unbalance > 0 else ()
    y0, info = machine_equilibrium(req, start, cells, top_speed=max(start, end),
                                   max_time=settle_time, cutoff_factor=cutoff_factor,
                                   integrator=integrator)
    rate = math.copysign(abs(rate), end - start)      # a run-down ramps at a negative rate
    ms = machine_system(req, (start, end, rate), unb, cells, cutoff_factor)
    if end < start and unb:
        y0 = _run_down_start(req, unb, start, cells, cutoff_factor, y0, info)
    t_end = abs(end - start) / abs(rate)
    # records every 1/8 top-speed period (the per-revolution statistics see every step);
    # checkpoints after each twentieth of the ramp
    return _run_recorded(ms, y0, t_end, {"initial_state": info, **_case_metadata(req)},
                         tolerance=MACHINE_TOLERANCE, dt_out=2 * math.pi / max(start, end) / 8,
                         chunks=20, progress=progress, checkpoint=checkpoint, resume=resume,
                         integrator=integrator)


def _run_down_start(req, unb, start, cells, cutoff_factor, y_eq, info) -> np.ndarray:
    """Start state of a falling ramp (run-down): the linear steady synchronous state about the
    static equilibrium at the start speed (`machine_statics.synchronous_state`), so that the run
    begins on the linearised machine's orbit at the top speed, as a machine running there would,
    instead of taking the whole unbalance as a step load at full speed; the equilibrium itself if
    that state puts a film at h <= 0. `info["start"]` says which."""
    from tpjb.linear.machine_statics import synchronous_state

    # at constant start speed, the top of a run-down: the same modal cut-off as the ramp's
    ms = machine_system(req, start, unb, cells, cutoff_factor)
    balanced = machine_system(req, start, (), cells, cutoff_factor)
    ys = synchronous_state(ms, balanced, y_eq)
    if ms.rhs_into(0.0, ys, np.empty_like(ys)) == 0:
        info["start"] = "linear steady synchronous state about the static equilibrium (run-down)"
        return ys
    info["start"] = "rest (static equilibrium; the linear synchronous state puts a film at h <= 0)"
    return y_eq


def steady_run(case: str | RunRequest, unbalance: float, speed: float, revolutions: int = 40,
               station="impeller", cells: int | None = None, progress: bool = False,
               cutoff_factor: float = MACHINE_CUTOFF_FACTOR, settle_time: float = 3.0,
               start: str = "synchronous", cavitation_pressure: float | None = None,
               integrator: str = "reference", inlet=None):
    """Constant-speed run with `unbalance` [kg m] at `station` at `speed` [rad/s], for
    `revolutions`. start = "synchronous": from the linear steady synchronous state about the
    static equilibrium (`tpjb.linear.machine_statics.synchronous_state`: the run begins on the
    linearised machine's periodic orbit), falling back to rest if that state puts a film at
    h <= 0; "rest": from the static equilibrium, the unbalance applied as a step at t = 0.
    cavitation_pressure, inlet: see `machine_case`; integrator: as `startup_run`. Returns a
    MachineResult; metadata["initial_state"]["start"] says which start was used."""
    from tpjb.linear.machine_statics import synchronous_state

    if start not in ("synchronous", "rest"):
        raise InputError("start", start, "'synchronous' or 'rest'")
    req = as_request(case, cavitation_pressure, inlet)
    c = machine_case(req)
    unb = (unbalance_at(c.machine, station, unbalance),) if unbalance > 0 else ()
    y0, info = machine_equilibrium(req, speed, cells, cutoff_factor=cutoff_factor,
                                   max_time=settle_time, integrator=integrator)
    ms = machine_system(req, speed, unb, cells, cutoff_factor)
    info["start"] = "rest (static equilibrium, unbalance applied at t = 0)"
    if start == "synchronous" and unb:
        balanced = machine_system(req, speed, (), cells, cutoff_factor)
        ys = synchronous_state(ms, balanced, y0)
        if ms.rhs_into(0.0, ys, np.empty_like(ys)) == 0:
            y0 = ys
            info["start"] = "linear steady synchronous state about the static equilibrium"
        else:
            info["start"] += " (the linear synchronous state puts a film at h <= 0)"
    T = 2 * math.pi / speed
    return _run_recorded(ms, y0, revolutions * T, {"initial_state": info, **_case_metadata(req)},
                         tolerance=MACHINE_TOLERANCE, dt_out=T / 64, chunks=revolutions,
                         progress=progress, integrator=integrator)
