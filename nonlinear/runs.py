"""Transient runs: the drivers of the compiled integrator, and the two runs built on them.

    run_orbit(system, y0, *, revolutions=50, min_revolutions=4, periodic_tol=1e-3,
              samples_per_rev=360, tolerance=Tolerance(), progress=True, t0=0.0)
        -> TransientResult

Bearing-only system (`system.BearingSystem`) at constant speed: the run advances one revolution
(period T = 2 pi / Omega) at a time, recording `samples_per_rev` phase-locked samples per
revolution, and stops when the recorded journal orbit changes by less than `periodic_tol`
(fraction of the set clearance, largest change of x or y between corresponding samples of
consecutive revolutions) on two consecutive revolutions after at least `min_revolutions`, or after
`revolutions`. The initial state y0 comes from the caller (e.g. the linear static equilibrium;
nonlinear/ does not import tpjb.linear).

    run_machine(system, y0, t_end, *, tolerance, dt_out, chunks, progress, checkpoint, resume)
        -> MachineResult
    propagate(system, y0, duration, *, t0=0.0, tangent=None, tolerance, problem=None)
        -> (y, Z, solver)

Machine system (`machine_system.MachineSystem`, constant speed or speed ramp): records at uniform
times and statistics per shaft revolution; optional atomic checkpoint file after every chunk.

`propagate` integrates either system over a given time with the tangent (variational equation,
`tpjb.nonlinear.tangent`) carried along: the state there, the tangent matrix (by default the
state-transition matrix: over a period, the monodromy matrix) and the solver counters, the
building block of shooting for periodic orbits and of their continuation.

A film contact (h <= 0) or a NaN state stops a run with `SimulationError` naming the bearing, the
pad, the time and h_min; `.partial` holds the result up to the last accepted step. With an
asperity contact model (`Bearing.contact`) a touching pad is no stop: every contact event is
recorded (`step_stats.contact_step`; the result's `contact_events` and metadata["contact"]),
and the run stops only at the damage limit (a pad's peak asperity pressure above its flow
pressure: `DamageLimitError`, naming bearing, pad, time, speed and pressures), at a non-finite
state, or at the integrator's minimum step, each with its own message. Progress
(revolutions or chunks, speed and simulated time): `progress` True draws a tqdm bar when stderr
is a terminal; a callable progress(total=, unit=, desc=) supplies the caller's own display.

Drivers (scipy's OdeSolver pattern): `Integrator` keeps what every run has, the loop state
(`counters`, `integrate.C_*`), the linear-algebra work arrays, the status ("running" until a
stop: "stopped"), wall time (in the result's `timing`, never in its metadata: the result files
are functions of the inputs alone), the result's common metadata, the failure message and
checkpoint / restore; `BearingIntegrator` and `MachineIntegrator` supply only their problem
(`tpjb.nonlinear.problems`), its control values, result type and failure location.
"""

from __future__ import annotations

import math
import os
import time

import numpy as np

from tpjb.nonlinear.errors import DamageLimitError, InputError, SimulationError
from tpjb.nonlinear.film import OUT_HMIN
from tpjb.nonlinear.integrate import (C_FAIL_HMIN, C_FAIL_PAD, C_FEV, C_H, C_JAC, C_NREC,
                                      C_REJECT, C_STEPS, C_T, C_TOUT, CTL_SIZE,
                                      FAST_MACHINE_CAP_FACTOR, METHOD_DESCRIPTIONS, N_COUNTERS,
                                      N_PAD_STATS, N_VEC, RUN_CONTACT, RUN_DAMAGE, RUN_DONE,
                                      RUN_MESSAGES, Tolerance, check_integrator, path_control,
                                      rosenbrock, state_scales)
from tpjb.nonlinear.problems import CONTACT_BEARING_STRIDE, bearing_problem, machine_problem
from tpjb.nonlinear.results import (STATUS_FINISHED, STATUS_RUNNING, STATUS_STOPPED,
                                    MachineResult, TransientResult, normalize_status, periodicity,
                                    software_version)
from tpjb.nonlinear.step_stats import (CP_BEARING, CP_PAD, DMG_COLUMN, DMG_FLAG, DMG_FLOW, DMG_PMAX, DMG_SPEED, DMG_T,
                                       EPISODE_LOADED, EV_FRICTION_ENERGY, EV_HSIG_MIN,
                                       EV_IMPULSE, EV_PA_MAX, RF_ON, BearingRecords,
                                       MachineRecords,
                                       bearing_stats, contact_events, contact_stats,
                                       contact_step, has_contact, machine_stats, records)
from tpjb.nonlinear.system import FORCE_FX, FORCE_FY

METHOD = METHOD_DESCRIPTIONS["reference"]


class Integrator:
    """One integration of a system, advanced in chunks (base of the drivers).

    Contract (what a subclass provides, what the base keeps):

    1. The subclass constructor calls `Integrator.__init__(system, y0, tolerance)` (checks y0 and
       tolerance, allocates counters, linear-algebra arrays, scales), then builds `self.stats`
       (`step_stats` statistics), `self.records` (record buffers named like the result fields)
       and `self.problem`, and calls `_start(t0, pivot_loads)` after writing record 0.
    2. `advance(t_end)` (public) runs `integrate.rosenbrock` from the current state to t_end,
       keeps wall time and `status`, and returns its RUN_* code; the subclass gives the control
       values (`_control(t_end)`) and may limit t_end (`_end(t_end)`).
    3. `result(status, message, extra)` assembles the common metadata (kind, version, input,
       tolerance, method, status, message, solver counters) around the subclass's
       (`_metadata()`, `_result(meta, recs)`) and sets its `timing` (wall time, not a result);
       `failure(code)` the SimulationError from the subclass's `_reason(code)`;
       `resume_state()` / `restore(path)` checkpoints.
    """

    kind = ""
    result_type = None

    def __init__(self, system, y0, tolerance: Tolerance, integrator: str = "reference"):
        self.integrator = check_integrator(integrator)
        ny = system.layout.size
        y0 = np.array(y0, dtype=float)
        if y0.shape != (ny,) or not np.all(np.isfinite(y0)):
            raise InputError("y0", y0.shape, f"a finite state of shape ({ny},)")
        if not isinstance(tolerance, Tolerance):
            raise InputError("tolerance", tolerance, "an integrate.Tolerance")
        self.system = system
        self.tolerance = tolerance
        self.y = y0
        self.counters = np.zeros(N_COUNTERS)
        self.counters[C_H] = tolerance.h_first
        self.counters[C_TOUT] = 1.0   # index of the next output time t_origin + k dt_out
        self.linalg = (np.zeros((ny, ny)), np.zeros((ny, ny)), np.zeros(ny, dtype=np.int64),
                       np.zeros((N_VEC, ny)), np.zeros((ny, 0)))
        self.scale = state_scales(system)
        self.wall = 0.0
        self.resumed_at = None      # t [s] of the checkpoint this run continued from
        self.status = STATUS_RUNNING
        self.message = ""

    def _start(self, t0: float, pivot_loads: np.ndarray, speed: float = 0.0) -> None:
        """Loop state at the start time t0 [s], record 0 written: a pivot loaded at the start is
        not a closure (episode state EPISODE_LOADED); a pad in asperity contact at the start
        opens its contact event there (speed [rad/s] at t0; the evaluation at (t0, y0) is in the
        film work arrays)."""
        self.counters[C_T] = t0
        self.stats.pads.episode[:] = (pivot_loads > 0).astype(np.int64) * EPISODE_LOADED
        self.counters[C_NREC] = 1
        if has_contact(self.stats.contact):
            kk = 0
            for blk in self._blocks():
                contact_step.py_func(float(t0), 0.0, float(speed), kk, blk.film.out,
                                     self.stats.contact)
                kk += blk.n_pads

    def _blocks(self) -> list:
        """The bearing blocks of the system, in the order of the pad columns."""
        return [self.system.block] if hasattr(self.system, "block") else list(self.system.blocks)

    @property
    def damaged(self) -> bool:
        """True once a pad has reached the damage limit (`step_stats.contact_step`)."""
        return bool(self.stats.contact.damage[DMG_FLAG] != 0.0)

    # ---- state ----------------------------------------------------------------------------------
    @property
    def t(self) -> float:
        return float(self.counters[C_T])

    @property
    def jac(self) -> np.ndarray:
        return self.linalg[0]

    @property
    def tangent(self) -> np.ndarray:
        """The tangent matrix Z (n_y, n_t) advanced with the state (`tpjb.nonlinear.tangent`);
        n_t = 0 (off) unless `set_tangent` was called."""
        return self.linalg[4]

    def set_tangent(self, z0) -> None:
        """Switch the tangent on from Z = z0 (n_y, n_t) at the current time (n_t = 0: off). Not
        part of a checkpoint: a run with a tangent is not resumed."""
        ny = self.y.size
        z = np.array(z0, dtype=float, order="C")
        if z.ndim != 2 or z.shape[0] != ny or not np.all(np.isfinite(z)):
            raise InputError("tangent", np.shape(z0), f"a finite matrix of shape ({ny}, n_t)")
        self.linalg = (*self.linalg[:4], z)

    def solver_stats(self) -> dict:
        """Counters of the run so far (plain types): steps, rejected, rhs_evaluations, jacobians,
        t_end_s. All deterministic (the wall time is in `timing()`)."""
        c = self.counters
        return {"steps": int(c[C_STEPS]), "rejected": int(c[C_REJECT]),
                "rhs_evaluations": int(c[C_FEV]), "jacobians": int(c[C_JAC]),
                "t_end_s": float(c[C_T])}

    def timing(self) -> dict:
        """Wall-clock measurements (not results): wall_s [s] spent integrating in this process,
        and, for a run continued from a checkpoint, resumed_at_s, the simulated time [s] it
        continued from (wall_s then counts from there)."""
        out = {"wall_s": self.wall}
        if self.resumed_at is not None:
            out["resumed_at_s"] = self.resumed_at
        return out

    # ---- stepping -------------------------------------------------------------------------------
    def _end(self, t_end: float) -> float:
        return float(t_end)

    def _control(self, t_end: float) -> np.ndarray:
        raise NotImplementedError

    def advance(self, t_end: float) -> int:
        """Integrate to t_end [s]; returns the RUN_* code of `integrate.rosenbrock`."""
        t_end = self._end(t_end)
        control = path_control(self._control(t_end), self.integrator)
        assert control.shape == (CTL_SIZE,)
        if self.damaged:                # at the start already: nothing to integrate
            self.status, self.message = STATUS_STOPPED, RUN_MESSAGES[RUN_DAMAGE]
            return RUN_DAMAGE
        w0 = time.perf_counter()
        code = int(rosenbrock(self.problem, self.y, t_end, control, self.scale, self.counters,
                              self.linalg))
        self.wall += time.perf_counter() - w0
        if code != RUN_DONE:
            self.status, self.message = STATUS_STOPPED, RUN_MESSAGES.get(code, f"code {code}")
        return code

    # ---- results --------------------------------------------------------------------------------
    def _metadata(self) -> dict:
        return {}

    def _result(self, meta: dict, recs: dict):
        raise NotImplementedError

    def result(self, status: str, message: str, extra: dict | None = None):
        """Everything recorded so far as the subclass's result object (copies); status one of
        results.STATUSES (the old names "ok" / "failed" are accepted)."""
        meta = {"kind": self.kind, "software_version": software_version(),
                "input": self.system.to_dict(), "tolerance": self.tolerance.to_dict(),
                "method": METHOD_DESCRIPTIONS[self.integrator], **self._metadata(),
                "status": normalize_status(status),
                "message": message, "solver": self.solver_stats()}
        if self.integrator != "reference":        # not recorded for the path of before
            meta["integrator"] = self.integrator
        if extra:
            meta.update(extra)
        nrec = int(self.counters[C_NREC])
        recs = {f: getattr(self.records, f)[:nrec].copy() for f in self.records._fields}
        if has_contact(self.stats.contact):     # only with a contact model: files as before
            recs["contact_events"] = contact_events(self.stats.contact)
            meta["contact"] = self.contact_summary(recs["contact_events"])
        res = self._result(meta, recs)
        res.timing = self.timing()
        return res

    def _reason(self, code: int) -> str:
        raise NotImplementedError

    def damage(self) -> dict | None:
        """Where and when the damage limit was reached (JSON types: bearing, pad, t_s,
        speed_rad_s, speed_rpm, peak_asperity_pressure_Pa, flow_pressure_Pa), or None."""
        if not self.damaged:
            return None
        cst = self.stats.contact
        d = cst.damage
        kk = int(d[DMG_COLUMN])
        b, k = int(cst.params[CP_BEARING, kk]), int(cst.params[CP_PAD, kk])
        return {"bearing": self._blocks()[b].bearing.name, "pad": k, "t_s": float(d[DMG_T]),
                "speed_rad_s": float(d[DMG_SPEED]), "speed_rpm": float(d[DMG_SPEED]) * 30 / math.pi,
                "peak_asperity_pressure_Pa": float(d[DMG_PMAX]),
                "flow_pressure_Pa": float(d[DMG_FLOW])}

    def _damage_reason(self) -> str:
        d = self.damage()
        return (f"bearing {d['bearing']!r} pad {d['pad']}: damage limit reached: peak asperity "
                f"pressure {d['peak_asperity_pressure_Pa'] / 1e6:.4g} MPa above the babbitt flow "
                f"pressure {d['flow_pressure_Pa'] / 1e6:.4g} MPa (a wiped pad) at "
                f"t = {d['t_s']:.6g} s, {d['speed_rpm']:.0f} rpm")

    def contact_summary(self, events: np.ndarray) -> dict:
        """metadata["contact"] of a run with a contact model: events (completed, counted also
        beyond the stored rows), stored, open (in contact at the end), columns (the names of
        the contact_events columns), totals (impulse [N s], friction energy [J]) and extremes
        (peak asperity pressure [Pa], least h / sigma) over the events, damage (`damage()`)."""
        from tpjb.nonlinear.step_stats import EVENT_COLUMNS, EV_OPEN

        cst = self.stats.contact
        n_open = int(np.sum(events[:, EV_OPEN] != 0)) if events.size else 0
        any_ev = events.shape[0] > 0
        return {"events": int(cst.count[0]) + n_open, "stored": int(events.shape[0]),
                "open": n_open, "columns": list(EVENT_COLUMNS),
                "impulse_N_s": float(np.sum(events[:, EV_IMPULSE])) if any_ev else 0.0,
                "friction_energy_J": float(np.sum(events[:, EV_FRICTION_ENERGY])) if any_ev else 0.0,
                "peak_asperity_pressure_Pa": float(np.max(events[:, EV_PA_MAX])) if any_ev else 0.0,
                "least_h_over_sigma": float(np.min(events[:, EV_HSIG_MIN])) if any_ev else None,
                "damage": self.damage()}

    def failure(self, code: int) -> SimulationError:
        """SimulationError naming where and when the run stopped, with the partial result
        (DamageLimitError at the damage limit)."""
        reason = self._damage_reason() if code == RUN_DAMAGE else self._reason(code)
        msg = f"{reason}; results up to that time are kept in .partial"
        self.status, self.message = STATUS_STOPPED, reason
        partial = self.result(STATUS_STOPPED, msg)
        if code == RUN_DAMAGE:
            return DamageLimitError(msg, partial=partial, reason=reason, damage=self.damage())
        return SimulationError(msg, partial=partial, reason=reason)

    # ---- checkpoints ----------------------------------------------------------------------------
    def _run_identity(self) -> dict:
        """Values a checkpoint must share with this run (JSON types)."""
        return {}

    def _stats_tail(self) -> dict:
        """Statistics the result does not carry but a continuation needs (JSON types)."""
        return {}

    def resume_state(self) -> dict:
        """Internal state needed to continue exactly (JSON types)."""
        pads = self.stats.pads
        state = {"counters": self.counters.tolist(), "in_episode": pads.episode.tolist(),
                 "episode_max": pads.episode_max.tolist(), **self._run_identity(),
                 **self._stats_tail(), "n_y": int(self.y.size)}
        cst = self.stats.contact
        if has_contact(cst):            # only with a contact model: checkpoints as before
            state["contact"] = {"open": cst.open.tolist(), "count": cst.count.tolist(),
                                "damage": cst.damage.tolist()}
        if self.integrator != "reference":        # a checkpoint of the path of before has none
            state["integrator"] = self.integrator
        return state

    def _restore_stats(self, ck, state: dict) -> None:
        raise NotImplementedError

    def restore(self, path) -> None:
        """Continue from a checkpoint: a result with `resume_state()` in metadata["resume"],
        written during the same run (same system, state size and run identity)."""
        ck = self.result_type.load(path)
        if not ck.metadata.get("checksum_verified"):
            raise InputError("checkpoint", os.fspath(path),
                             "a checkpoint carrying its sha256 checksum (written by this version)")
        st = ck.metadata.get("resume")
        same = st is not None and st["n_y"] == self.y.size and st.get(
            "integrator", "reference") == self.integrator and all(
            k in st and abs(st[k] - v) <= 1e-12 * max(1.0, abs(v))
            for k, v in self._run_identity().items())
        if not same:
            names = ", ".join(["state size", "integrator", *self._run_identity()])
            raise InputError("checkpoint", os.fspath(path),
                             f"a checkpoint of the same {self.kind} run ({names})")
        n = ck.t.shape[0]
        for f in self.records._fields:
            getattr(self.records, f)[:n] = getattr(ck, f)
        self._restore_stats(ck, st)
        if "contact" in st:
            cst = self.stats.contact
            c = st["contact"]
            cst.open[:] = np.array(c["open"], dtype=float).reshape(cst.open.shape)
            cst.count[:] = c["count"]
            cst.damage[:] = c["damage"]
            stored = int(cst.count[1])
            cst.events[:stored] = ck.contact_events[:stored]
        self.counters[:] = st["counters"]
        self.stats.pads.episode[:] = st["in_episode"]
        self.stats.pads.episode_max[:] = st["episode_max"]
        self.resumed_at = self.t
        self.y = ck.state[-1].copy()
        self.system.rhs(self.t, self.y)


# ---- bearing-only system ----------------------------------------------------------------------
class BearingIntegrator(Integrator):
    """One integration of a `system.BearingSystem` (advance in chunks).

    BearingIntegrator(system, y0, t0=0.0, tolerance=Tolerance(), samples_per_rev=360,
    max_revolutions=50). `advance(t_end)` -> RUN_* code; `result(status, message)` ->
    TransientResult of everything so far; statistics per revolution of period T = 2 pi / Omega
    from t0, records at t0 + k T / samples_per_rev.
    """

    kind = "bearing-orbit"
    result_type = TransientResult

    def __init__(self, system, y0, t0: float = 0.0, tolerance: Tolerance = Tolerance(),
                 samples_per_rev: int = 360, max_revolutions: int = 50,
                 integrator: str = "reference"):
        if not (isinstance(samples_per_rev, int) and 4 <= samples_per_rev <= 100000):
            raise InputError("samples_per_rev", samples_per_rev, "an integer in [4, 100000]")
        super().__init__(system, y0, tolerance, integrator)
        self.samples = samples_per_rev
        self.T = 2.0 * math.pi / system.speed
        self.t0 = float(t0)
        n = system.layout.n_pads
        n_rev = int(max_revolutions)
        self.stats = bearing_stats(self.t0, self.T, n_rev, n, contact_stats([system.block]))
        self.records = records(BearingRecords, n_rev * samples_per_rev + 1,
                               state=system.layout.size, pivot_load=n, h_min=n, film_force=2)
        self.problem = bearing_problem(system, self.stats, self.records)
        # record the initial point
        system.rhs(self.t0, self.y)
        blk = system.block
        rec = self.records
        rec.t[0] = self.t0
        rec.state[0] = self.y
        rec.pivot_load[0] = blk.pivot_f
        rec.h_min[0] = blk.film.out[:, OUT_HMIN]
        rec.film_force[0] = blk.force[[FORCE_FX, FORCE_FY]]
        self._start(self.t0, blk.pivot_f, system.speed)

    @property
    def revolutions_done(self) -> int:
        return int(math.floor((self.t - self.t0) / self.T + 1e-9))

    def _control(self, t_end: float) -> np.ndarray:
        tol = self.tolerance
        return np.array([tol.rtol, tol.h_max_fraction * self.T, tol.h_min, self.T / self.samples,
                         self.t0, 1e-12 * self.T, 0.0, 0.0, 0.0, 0.0])

    def _metadata(self) -> dict:
        return {"samples_per_rev": self.samples, "revolution_period_s": self.T,
                "clearance_m": self.system.block.clearance, "t0_s": self.t0}

    def _n_rev_result(self) -> int:
        return max(1, min(self.revolutions_done, self.stats.journal.shape[0]))

    def _result(self, meta: dict, recs: dict) -> TransientResult:
        n_rev = self._n_rev_result()
        return TransientResult(**recs, rev_start=self.t0 + self.T * np.arange(n_rev),
                               rev_journal=self.stats.journal[:n_rev].copy(),
                               rev_pads=self.stats.pads.pads[:, :n_rev].copy(),
                               state_names=self.system.layout.names(), metadata=meta)

    def _reason(self, code: int) -> str:
        c = self.counters
        pad = int(c[C_FAIL_PAD])
        if code == RUN_CONTACT:
            hm = c[C_FAIL_HMIN]
            if pad < 0:
                where = "non-finite (NaN) state"
            elif math.isfinite(hm):
                where = f"pad {pad}: film thickness h_min = {hm:.4g} m, at or below contact (h <= 0)"
            elif self.system.bearing.contact is not None:
                where = f"pad {pad}: non-finite film thickness (NaN state)"
            else:
                where = f"pad {pad}: film contact (h <= 0), non-finite film thickness"
        else:
            where = RUN_MESSAGES.get(code, f"code {code}")
        return (f"bearing {self.system.bearing.name!r} {where} at t = {c[C_T]:.6g} s "
                f"(revolution {self.revolutions_done + 1})")

    def _run_identity(self) -> dict:
        return {"t0_s": self.t0, "revolution_period_s": self.T,
                "samples_per_rev": self.samples}

    def _stats_tail(self) -> dict:
        # the result keeps the complete revolutions; the last step may have opened the next one
        first = self._n_rev_result()
        last = min(self.revolutions_done + 1, self.stats.journal.shape[0])
        return {"open_revolutions": {
            "first": first, "journal": self.stats.journal[first:last].tolist(),
            "pads": self.stats.pads.pads[:, first:last].tolist()}}

    def _restore_stats(self, ck, state: dict) -> None:
        nr = ck.rev_start.shape[0]
        self.stats.journal[:nr] = ck.rev_journal
        self.stats.pads.pads[:, :nr] = ck.rev_pads
        tail = state["open_revolutions"]
        first = int(tail["first"])
        j = np.array(tail["journal"], dtype=float).reshape(-1, self.stats.journal.shape[1])
        pads = self.stats.pads.pads
        pads[:, first:first + j.shape[0]] = np.array(tail["pads"], dtype=float).reshape(
            N_PAD_STATS, j.shape[0], pads.shape[2])
        self.stats.journal[first:first + j.shape[0]] = j


def _progress_bar(progress, total: int, unit: str, desc: str):
    """The progress display of a run: None for progress False; for a callable,
    progress(total=, unit=, desc=) (the caller's display: any object with update(n),
    set_postfix_str(text), close()); for True a tqdm bar drawn only when stderr is a terminal
    (disable=None), so that a redirected log gets no carriage-return redraws."""
    if not progress:
        return None
    if callable(progress):
        return progress(total=total, unit=unit, desc=desc)
    from tqdm import tqdm

    return tqdm(total=total, unit=unit, desc=desc, leave=False, disable=None)


def run_orbit(system, y0, *, revolutions: int = 50, min_revolutions: int = 4,
              periodic_tol: float = 1e-3, samples_per_rev: int = 360,
              tolerance: Tolerance = Tolerance(), progress=True,
              t0: float = 0.0, integrator: str = "reference") -> TransientResult:
    """Constant-speed run of a `BearingSystem` until periodic (module docstring).

    Returns a TransientResult whose metadata carries "periodic" (bool), "periodicity" (last change,
    fraction of C_b), "revolutions" run. Raises SimulationError (with .partial) if unphysical,
    DamageLimitError (a SimulationError) at an asperity-contact damage limit.
    """
    if not (isinstance(revolutions, int) and revolutions >= 1):
        raise InputError("revolutions", revolutions, "an integer >= 1")
    if not (isinstance(min_revolutions, int) and 1 <= min_revolutions):
        raise InputError("min_revolutions", min_revolutions, "an integer >= 1")
    if not (math.isfinite(periodic_tol) and periodic_tol > 0):
        raise InputError("periodic_tol", periodic_tol, "a fraction of the clearance > 0")
    integ = BearingIntegrator(system, y0, t0, tolerance, samples_per_rev, revolutions, integrator)
    bar = _progress_bar(progress, revolutions, "rev", f"orbit {system.bearing.name}")
    rpm = system.speed * 60.0 / (2.0 * math.pi)
    changes = []
    periodic = False
    try:
        for i in range(revolutions):
            code = integ.advance(t0 + (i + 1) * integ.T)
            if code != RUN_DONE:
                raise integ.failure(code)
            partial = integ.result(STATUS_RUNNING, "")
            change = periodicity(partial, samples_per_rev)
            changes.append(change)
            if bar is not None:
                bar.set_postfix_str(f"{rpm:.0f} rpm, t = {integ.t:.4f} s, change {change:.2e}")
                bar.update(1)
            if (i + 1 >= min_revolutions and len(changes) >= 2 and changes[-1] < periodic_tol
                    and changes[-2] < periodic_tol):
                periodic = True
                break
    finally:
        if bar is not None:
            bar.close()
    msg = (f"periodic after {integ.revolutions_done} revolutions (change {changes[-1]:.2e} of C_b)"
           if periodic else f"not periodic after {integ.revolutions_done} revolutions "
           f"(last change {changes[-1]:.2e} of C_b > {periodic_tol})")
    integ.status, integ.message = STATUS_FINISHED, msg
    return integ.result(STATUS_FINISHED, msg, {"periodic": periodic, "periodicity": changes[-1],
                                               "periodicity_history": changes,
                                               "revolutions": integ.revolutions_done,
                                               "periodic_tol": periodic_tol})


# ---- machine system ---------------------------------------------------------------------------
class MachineIntegrator(Integrator):
    """One integration of a `machine_system.MachineSystem` over [0, t_end] (chunks).

    MachineIntegrator(system, y0, t_end, tolerance=Tolerance(), dt_out=None,
    max_records=200000). dt_out default: 1/32 of the top-speed period. `advance(t)` -> RUN_*;
    `result(status, message)` -> MachineResult; `resume_state()` / `restore(path)` checkpoints.
    """

    kind = "machine"
    result_type = MachineResult

    def __init__(self, system, y0, t_end: float, tolerance: Tolerance = Tolerance(),
                 dt_out: float | None = None, max_records: int = 200000, t0: float = 0.0,
                 integrator: str = "reference"):
        from tpjb.nonlinear.machine_system import MP_OMEGA0, MP_OMEGA1, speed_at

        ny = system.layout.size
        y0a = np.asarray(y0, dtype=float)
        if y0a.shape != (ny,) or not np.all(np.isfinite(y0a)):
            raise InputError("y0", y0a.shape, f"a finite state of shape ({ny},)")
        if not (math.isfinite(t0) and t0 >= 0):
            raise InputError("t0", t0, "a finite start time >= 0 s")
        if not (math.isfinite(t_end) and t_end > t0):
            raise InputError("t_end", t_end, f"a finite end time > t0 = {t0} s")
        super().__init__(system, y0, tolerance, integrator)
        w_top = max(system.mp[MP_OMEGA0], system.mp[MP_OMEGA1])
        self.T_top = 2 * math.pi / w_top
        self.dt_out = self.T_top / 32 if dt_out is None else float(dt_out)
        self.t0 = float(t0)
        self.t_end = float(t_end)
        n_rev = int(speed_at(self.t_end, system.mp)[2] / (2 * math.pi)) + 2
        n_rec = min(int((self.t_end - self.t0) / self.dt_out) + 2, max_records)
        npad = sum(system.layout.pad_counts)
        nb = len(system.blocks)
        # the fast path's larger steps (FAST_MACHINE_CAP_FACTOR): its sampled extrema refined
        self.stats = machine_stats(n_rev, nb, npad, contact_stats(system.blocks),
                                   refine=self.integrator == "fast")
        self.records = records(MachineRecords, n_rec, state=ny, pivot_load=npad, h_min=npad,
                               film_force=2 * nb)
        self.problem = machine_problem(system, self.stats, self.records)
        # record the initial point
        system.rhs(self.t0, self.y)
        piv0 = np.concatenate([b.pivot_f for b in system.blocks])
        rec = self.records
        rec.t[0] = self.t0
        rec.speed[0] = speed_at(self.t0, system.mp)[0]
        rec.state[0] = self.y
        rec.pivot_load[0] = piv0
        rec.h_min[0] = np.concatenate([b.film.out[:, OUT_HMIN] for b in system.blocks])
        rec.film_force[0] = np.concatenate([b.force[[FORCE_FX, FORCE_FY]] for b in system.blocks])
        self._start(self.t0, piv0, speed_at(self.t0, system.mp)[0])

    def _end(self, t_end: float) -> float:
        return float(min(t_end, self.t_end))

    def _control(self, t_end: float) -> np.ndarray:
        tol = self.tolerance
        # the step cap follows the revolution of the moment (integrate._step_cap): no fixed cap
        from tpjb.nonlinear.machine_system import MP_ALPHA, MP_OMEGA0, MP_OMEGA1

        mp = self.system.mp
        cap = tol.h_max_fraction * (FAST_MACHINE_CAP_FACTOR if self.integrator == "fast" else 1.0)
        return np.array([tol.rtol, math.inf, tol.h_min, self.dt_out, self.t0,
                         1e-13 * max(t_end, 1e-3), cap,
                         mp[MP_OMEGA0], mp[MP_ALPHA], mp[MP_OMEGA1]])

    def _metadata(self) -> dict:
        s = self.system
        meta = {"bearings": [b.bearing.name for b in s.blocks],
                "pad_counts": list(s.layout.pad_counts),
                "clearances_m": [b.clearance for b in s.blocks], "dt_out_s": self.dt_out}
        if self.t0 != 0.0:                  # recorded only when not the default start at t = 0
            meta["t0_s"] = self.t0
        return meta

    def _result(self, meta: dict, recs: dict) -> MachineResult:
        s = self.system
        st = self.stats
        n_rev = int(np.sum(st.rev_time >= 0))
        states = recs["state"]
        m, ns = s.layout.n_modes, s.layout.n_support
        jr = (np.einsum("brm,km->kbr", s.phij, states[:, :m])
              - np.einsum("brs,ks->kbr", s.hmat, states[:, 2 * m:2 * m + ns]))
        return MachineResult(**recs, journal=jr.reshape(states.shape[0], -1),
                             rev_time=st.rev_time[:n_rev].copy(),
                             rev_speed=st.rev_speed[:n_rev].copy(),
                             rev_journal=st.journal[:n_rev].copy(),
                             rev_pads=st.pads.pads[:, :n_rev].copy(), metadata=meta)

    def _reason(self, code: int) -> str:
        c = self.counters
        code_pad = int(c[C_FAIL_PAD])
        b, pad = divmod(code_pad, CONTACT_BEARING_STRIDE) if code_pad >= 0 else (-1, -1)
        names = [blk.bearing.name for blk in self.system.blocks]
        if code == RUN_CONTACT and b >= 0:
            from tpjb.nonlinear.machine_system import speed_at

            hm = c[C_FAIL_HMIN]
            film = f"h_min = {hm:.4g} m" if math.isfinite(hm) else "h <= 0 at a film station"
            speed = speed_at(c[C_T], self.system.mp)[0] * 30.0 / math.pi
            where = (f"bearing {names[b]!r} pad {pad}: film contact ({film}, in a trial stage; "
                     f"last accepted state at {speed:.0f} rpm)")
        elif code == RUN_CONTACT:
            where = "non-finite (NaN) state in a stage (no film contact located)"
        else:
            where = RUN_MESSAGES.get(code, f"code {code}")
        return f"{where} at t = {c[C_T]:.6g} s"

    def _run_identity(self) -> dict:
        return {"t_end_s": self.t_end, "dt_out_s": self.dt_out}

    def _stats_tail(self) -> dict:
        flags, values = self.stats.refine
        if flags[RF_ON] == 0.0:           # the reference path: checkpoints as before
            return {}
        return {"refine_flags": flags.tolist(), "refine_values": values[:2].tolist()}

    def _restore_stats(self, ck, state: dict) -> None:
        nr = ck.rev_time.shape[0]   # every revolution reached so far (rev_time >= 0)
        st = self.stats
        st.rev_time[:nr] = ck.rev_time
        st.rev_speed[:nr] = ck.rev_speed
        st.journal[:nr] = ck.rev_journal
        st.pads.pads[:, :nr] = ck.rev_pads
        if "refine_flags" in state:
            flags, values = st.refine
            flags[:] = state["refine_flags"]
            values[:2] = np.array(state["refine_values"], dtype=float).reshape(2, -1)


def _save_checkpoint(result, path) -> None:
    """Write a checkpoint without a timing sidecar (its callers delete checkpoints they are done
    with; the wall time belongs to the final result's sidecar, written by whoever saves it)."""
    timing, result.timing = result.timing, {}
    try:
        result.save(path)
    finally:
        result.timing = timing


def run_machine(system, y0, t_end: float, *, tolerance: Tolerance = Tolerance(),
                dt_out: float | None = None, chunks: int = 100, progress=True,
                checkpoint: str | None = None, resume: bool = False, integrator: str = "reference"):
    """Integrate a MachineSystem from y0 over [0, t_end] (constant speed or the system's ramp).

    The run advances in `chunks` pieces whose ends fall on record times (progress bar with speed
    and simulated time). After each piece the result so far, with the integrator's internal state
    (step size, counters, contact-episode flags) in its metadata, is written atomically to
    `checkpoint` when given, so an interrupted run keeps what it computed; with `resume=True` and an
    existing checkpoint of the same system and run, the run continues from it (y0 is then ignored)
    and gives the same result, bit for bit, as an uninterrupted run: the checkpoint holds the
    loop's whole state between steps (time, step to try, output index, counters, statistics,
    episode flags; the state is the last record, on the chunk's end), and the wall time is kept
    out of the result (its `timing`). With a checkpoint, the returned result carries the resume
    state too, so that the same path may serve as checkpoint and result file: resuming a finished
    run returns the same result at once. A checkpoint left by a run that stopped (film contact,
    NaN: a partial result, no resume state) is not continued: the run starts again from y0 (the
    stop follows from the same inputs). Returns a MachineResult; SimulationError (with .partial)
    on film contact or NaN, naming bearing, pad and time; DamageLimitError (a SimulationError)
    when a pad reaches its asperity-contact damage limit.
    """
    from tpjb.nonlinear.machine_system import speed_at

    integ = MachineIntegrator(system, y0, t_end, tolerance, dt_out, integrator=integrator)
    if (resume and checkpoint and os.path.isfile(checkpoint)
            and MachineResult.load(checkpoint).status != STATUS_STOPPED):
        integ.restore(checkpoint)
    n_out = int(round(t_end / integ.dt_out))
    ends = [min(t_end, round(n_out * (i + 1) / chunks) * integ.dt_out) for i in range(chunks)]
    ends[-1] = t_end
    bar = _progress_bar(progress, chunks, "chunk", "machine")
    try:
        for t_stop in ends:
            if t_stop <= integ.t + 1e-12 * t_end:
                if bar is not None:
                    bar.update(1)
                continue
            code = integ.advance(t_stop)
            if code != RUN_DONE:
                err = integ.failure(code)
                if checkpoint:
                    _save_checkpoint(err.partial, checkpoint)
                raise err
            if checkpoint:
                _save_checkpoint(integ.result(STATUS_RUNNING, f"checkpoint at t = {integ.t:.6g} s",
                                              {"resume": integ.resume_state()}), checkpoint)
            if bar is not None:
                w = speed_at(integ.t, system.mp)[0] * 30 / math.pi
                bar.set_postfix_str(f"{w:.0f} rpm, t = {integ.t:.4f} s")
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    msg = f"reached t = {integ.t:.6g} s"
    integ.status, integ.message = STATUS_FINISHED, msg
    return integ.result(STATUS_FINISHED, msg,
                        {"resume": integ.resume_state()} if checkpoint else None)


# ---- the tangent (variational) propagation ----------------------------------------------------
def propagate(system, y0, duration: float, *, t0: float = 0.0, tangent=None,
              tolerance: Tolerance = Tolerance(), problem=None, integrator: str = "reference"):
    """Integrate a `system.BearingSystem` or `machine_system.MachineSystem` from (t0, y0) over
    `duration` [s] with the tangent on (`tpjb.nonlinear.tangent`).

    tangent: the initial tangent Z(t0) (n_y, n_t); default the identity, so that the returned
    matrix is the state-transition matrix dy(t0 + duration)/dy0 (over one period of a periodic
    orbit: its monodromy matrix). problem: optional function of the driver's problem (a
    `problems.BearingProblem` / `MachineProblem`) returning the problem to integrate instead,
    e.g. a kind of the caller's that wraps the same arrays and registers a `tangent_forcing`
    hook (df/dp for a parameter sensitivity; the class must be importable: module level).
    Accuracy of the tangent: `tpjb.nonlinear.tangent` (first order in the step for a nonlinear
    problem, the method's order for a linear one).

    Returns (y, Z, solver): the state at t0 + duration (n_y,), the tangent there (n_y, n_t) and
    the solver counters (`Integrator.solver_stats`, with "wall_s"). Raises SimulationError (with
    .partial) on a film contact or a NaN state, like the runs.
    """
    if not (math.isfinite(duration) and duration > 0):
        raise InputError("duration", duration, "a finite time > 0 s")
    ny = system.layout.size
    if hasattr(system, "blocks"):
        integ = MachineIntegrator(system, y0, t0 + duration, tolerance, dt_out=duration,
                                  max_records=4, t0=t0, integrator=integrator)
    else:
        period = 2.0 * math.pi / system.speed
        integ = BearingIntegrator(system, y0, t0, tolerance, samples_per_rev=4,
                                  max_revolutions=int(math.ceil(duration / period)) + 1,
                                  integrator=integrator)
    if problem is not None:
        integ.problem = problem(integ.problem)
    integ.set_tangent(np.eye(ny) if tangent is None else tangent)
    code = integ.advance(t0 + duration)
    if code != RUN_DONE:
        raise integ.failure(code)
    return integ.y.copy(), integ.tangent.copy(), {**integ.solver_stats(), "wall_s": integ.wall}
