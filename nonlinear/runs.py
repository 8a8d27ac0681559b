"""Transient runs of the bearing-only system: constant speed until periodic, with records.

    run_orbit(system, y0, *, revolutions=50, min_revolutions=4, periodic_tol=1e-3,
              samples_per_rev=360, tolerance=Tolerance(), progress=True, t0=0.0)
        -> TransientResult

The run advances one revolution (period T = 2 pi / Omega) at a time with the compiled
`integrate.ode23s_bearing`, recording `samples_per_rev` phase-locked samples per revolution, and
stops when the recorded journal orbit changes by less than `periodic_tol` (fraction of the set
clearance, largest change of x or y between corresponding samples of consecutive revolutions) on
two consecutive revolutions after at least `min_revolutions`, or after `revolutions`.
The initial state y0 comes from the caller (e.g. the linear static equilibrium; nonlinear/ does
not import tpjb.linear).

A film contact (h <= 0) or a NaN state stops the run with `SimulationError` naming the bearing,
the pad, the time and h_min; `.partial` holds the `TransientResult` up to the last accepted step.
Progress (revolutions, speed and simulated time): `progress` True draws a tqdm bar when stderr
is a terminal; a callable progress(total=, unit=, desc=) supplies the caller's own display.

    run_machine(system, y0, t_end, *, tolerance, dt_out, chunks, progress, checkpoint)
        -> MachineResult
Machine system (`machine_system.MachineSystem`, constant speed or speed ramp): records at uniform
times and statistics per shaft revolution; optional atomic checkpoint file after every chunk.
"""

from __future__ import annotations

import math
import os
import time

import numpy as np

from tpjb.nonlinear.errors import InputError, SimulationError
from tpjb.nonlinear.integrate import (C_FAIL_HMIN, C_FAIL_PAD, C_FEV, C_H, C_JAC, C_NREC,
                                      C_REJECT, C_STEPS, C_T, C_TOUT, N_COUNTERS, N_PAD_STATS,
                                      P_HMIN, P_MIN, RUN_CONTACT, RUN_DONE, RUN_MESSAGES,
                                      Tolerance, ode23s_bearing, ode23s_machine, state_scales)
from tpjb.nonlinear.results import TransientResult, periodicity, software_version


class BearingIntegrator:
    """Buffers and state of one integration of a `system.BearingSystem` (advance in chunks).

    BearingIntegrator(system, y0, t0=0.0, tolerance=Tolerance(), samples_per_rev=360,
    max_revolutions=50). `advance(t_end)` -> RUN_* code; `result(status, message)` ->
    TransientResult of everything so far.
    """

    def __init__(self, system, y0, t0: float = 0.0, tolerance: Tolerance = Tolerance(),
                 samples_per_rev: int = 360, max_revolutions: int = 50):
        ny = system.layout.size
        y0 = np.array(y0, dtype=float)
        if y0.shape != (ny,) or not np.all(np.isfinite(y0)):
            raise InputError("y0", y0.shape, f"a finite state of shape ({ny},)")
        if not (isinstance(samples_per_rev, int) and 4 <= samples_per_rev <= 100000):
            raise InputError("samples_per_rev", samples_per_rev, "an integer in [4, 100000]")
        if not isinstance(tolerance, Tolerance):
            raise InputError("tolerance", tolerance, "an integrate.Tolerance")
        self.system = system
        self.tolerance = tolerance
        self.samples = samples_per_rev
        self.T = 2.0 * math.pi / system.speed
        self.t0 = float(t0)
        self.y = y0
        n = system.layout.n_pads
        n_rev = int(max_revolutions)
        n_rec = n_rev * samples_per_rev + 1
        self.rec_t = np.zeros(n_rec)
        self.rec_y = np.zeros((n_rec, ny))
        self.rec_piv = np.zeros((n_rec, n))
        self.rec_hmin = np.zeros((n_rec, n))
        self.rec_ff = np.zeros((n_rec, 2))
        self.jst = np.zeros((n_rev, 5))
        self.jst[:, [1, 3]] = np.inf
        self.jst[:, [2, 4]] = -np.inf
        self.pst = np.zeros((N_PAD_STATS, n_rev, n))
        self.pst[0] = -np.inf
        self.pst[P_MIN] = np.inf
        self.pst[P_HMIN] = np.inf
        self.in_episode = np.zeros(n, dtype=np.int64)
        self.episode_max = np.zeros((2, n))
        self.counters = np.zeros(N_COUNTERS)
        self.counters[C_T] = self.t0
        self.counters[C_H] = tolerance.h_first
        self.counters[C_TOUT] = 1.0   # index of the next output time t0 + k T / samples
        self.jac = np.zeros((ny, ny))
        self.wmat = np.zeros((ny, ny))
        self.piv = np.zeros(ny, dtype=np.int64)
        self.vec = np.zeros((12, ny))
        self.pscr = np.zeros((3, n))
        self.scale = state_scales(system)
        self.wall = 0.0
        # record the initial point (and the initial contact state: a loaded pivot is not a closure)
        system.rhs(self.t0, self.y)
        blk = system.block
        self.in_episode[:] = (blk.pivot_f > 0).astype(np.int64) * 2   # 2: loaded, not a closure
        self.rec_t[0] = self.t0
        self.rec_y[0] = self.y
        self.rec_piv[0] = blk.pivot_f
        self.rec_hmin[0] = blk.film.out[:, 5]
        self.rec_ff[0] = blk.force[:2]
        self.counters[C_NREC] = 1

    @property
    def t(self) -> float:
        return float(self.counters[C_T])

    @property
    def revolutions_done(self) -> int:
        return int(math.floor((self.t - self.t0) / self.T + 1e-9))

    def advance(self, t_end: float) -> int:
        """Integrate to t_end [s]; returns the RUN_* code of `integrate.ode23s_bearing`."""
        tol = self.tolerance
        s = self.system
        w0 = time.perf_counter()
        code = ode23s_bearing(self.y, float(t_end), tol.rtol, self.scale,
                              tol.h_max_fraction * self.T, tol.h_min, self.T / self.samples,
                              self.rec_t, self.rec_y, self.rec_piv, self.rec_hmin, self.rec_ff,
                              self.t0, self.T, self.jst, self.pst, self.in_episode,
                              self.episode_max, self.counters, self.jac, self.wmat, self.piv,
                              self.vec, self.pscr, *s.kernel_args())
        self.wall += time.perf_counter() - w0
        return int(code)

    def result(self, status: str, message: str, extra: dict | None = None) -> TransientResult:
        """Everything recorded so far as a TransientResult (copies)."""
        nrec = int(self.counters[C_NREC])
        n_rev = max(1, min(self.revolutions_done, self.jst.shape[0]))
        c = self.counters
        meta = {
            "kind": "bearing-orbit", "software_version": software_version(),
            "input": self.system.to_dict(), "tolerance": self.tolerance.to_dict(),
            "method": "ode23s (Rosenbrock 2(3), L-stable, error control)",
            "samples_per_rev": self.samples, "revolution_period_s": self.T,
            "clearance_m": self.system.block.clearance, "t0_s": self.t0,
            "status": status, "message": message,
            "solver": {"steps": int(c[C_STEPS]), "rejected": int(c[C_REJECT]),
                       "rhs_evaluations": int(c[C_FEV]), "jacobians": int(c[C_JAC]),
                       "wall_s": self.wall, "t_end_s": float(c[C_T])},
        }
        if extra:
            meta.update(extra)
        return TransientResult(
            t=self.rec_t[:nrec].copy(), state=self.rec_y[:nrec].copy(),
            pivot_load=self.rec_piv[:nrec].copy(), h_min=self.rec_hmin[:nrec].copy(),
            film_force=self.rec_ff[:nrec].copy(),
            rev_start=self.t0 + self.T * np.arange(n_rev), rev_journal=self.jst[:n_rev].copy(),
            rev_pads=self.pst[:, :n_rev].copy(), state_names=self.system.layout.names(),
            metadata=meta)

    def failure(self, code: int) -> SimulationError:
        """SimulationError naming bearing, pad, time and h_min, with the partial result."""
        c = self.counters
        pad = int(c[C_FAIL_PAD])
        name = self.system.bearing.name
        if code == RUN_CONTACT:
            hm = c[C_FAIL_HMIN]
            if pad < 0:
                where = "non-finite (NaN) state"
            elif math.isfinite(hm):
                where = f"pad {pad}: film thickness h_min = {hm:.4g} m, at or below contact (h <= 0)"
            else:
                where = f"pad {pad}: film contact (h <= 0), non-finite film thickness"
        else:
            where = RUN_MESSAGES.get(code, f"code {code}")
        reason = (f"bearing {name!r} {where} at t = {c[C_T]:.6g} s "
                  f"(revolution {self.revolutions_done + 1})")
        msg = f"{reason}; results up to that time are kept in .partial"
        return SimulationError(msg, partial=self.result("failed", msg), reason=reason)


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
              t0: float = 0.0) -> TransientResult:
    """Constant-speed run of a `BearingSystem` until periodic (module docstring).

    Returns a TransientResult whose metadata carries "periodic" (bool), "periodicity" (last change,
    fraction of C_b), "revolutions" run. Raises SimulationError (with .partial) if unphysical.
    """
    if not (isinstance(revolutions, int) and revolutions >= 1):
        raise InputError("revolutions", revolutions, "an integer >= 1")
    if not (isinstance(min_revolutions, int) and 1 <= min_revolutions):
        raise InputError("min_revolutions", min_revolutions, "an integer >= 1")
    if not (math.isfinite(periodic_tol) and periodic_tol > 0):
        raise InputError("periodic_tol", periodic_tol, "a fraction of the clearance > 0")
    integ = BearingIntegrator(system, y0, t0, tolerance, samples_per_rev, revolutions)
    bar = _progress_bar(progress, revolutions, "rev", f"orbit {system.bearing.name}")
    rpm = system.speed * 60.0 / (2.0 * math.pi)
    changes = []
    periodic = False
    try:
        for i in range(revolutions):
            code = integ.advance(t0 + (i + 1) * integ.T)
            if code != RUN_DONE:
                raise integ.failure(code)
            partial = integ.result("running", "")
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
    return integ.result("ok", msg, {"periodic": periodic, "periodicity": changes[-1],
                                    "periodicity_history": changes,
                                    "revolutions": integ.revolutions_done,
                                    "periodic_tol": periodic_tol})


# ---- machine runs -----------------------------------------------------------------------------
def machine_scales(system) -> np.ndarray:
    """Characteristic magnitudes s_i of the machine state: positions C (the smallest set
    clearance; modal coordinates scaled by 1 / max |Phi| of the journal rows, so that C of journal
    motion is one unit), tilts C / (R + t), velocities those times the top speed."""
    from tpjb.nonlinear.machine_system import MP_OMEGA0, MP_OMEGA1

    lay = system.layout
    C = min(b.clearance for b in system.blocks)
    w = max(system.mp[MP_OMEGA0], system.mp[MP_OMEGA1])
    m, ns = lay.n_modes, lay.n_support
    s = np.empty(lay.size)
    phimax = np.max(np.abs(system.phij), axis=(0, 1))
    s[:m] = C / np.maximum(phimax, 1e-12)
    s[m:2 * m] = s[:m] * w
    s[2 * m:2 * m + ns] = C
    s[2 * m + ns:2 * m + 2 * ns] = C * w
    for blk, off, n in zip(system.blocks, lay.pad_offsets, lay.pad_counts):
        c = blk.clearance
        arm = blk.film.arm
        s[off:off + 4 * n].reshape(n, 4)[:] = [c, c / arm, c * w, c / arm * w]
    return s


class MachineIntegrator:
    """Buffers and state of one integration of a `machine_system.MachineSystem` (chunks).

    MachineIntegrator(system, y0, t_end, tolerance=Tolerance(rtol=1e-4), dt_out=None,
    max_records=200000). dt_out default: 1/32 of the top-speed period. `advance(t)` -> RUN_*;
    `result(status, message)` -> MachineResult; `state()` / `restore(state)` for checkpoints.
    """

    def __init__(self, system, y0, t_end: float, tolerance: Tolerance = Tolerance(),
                 dt_out: float | None = None, max_records: int = 200000):
        from tpjb.nonlinear.machine_system import MP_OMEGA0, MP_OMEGA1, speed_at

        ny = system.layout.size
        y0 = np.array(y0, dtype=float)
        if y0.shape != (ny,) or not np.all(np.isfinite(y0)):
            raise InputError("y0", y0.shape, f"a finite state of shape ({ny},)")
        if not (math.isfinite(t_end) and t_end > 0):
            raise InputError("t_end", t_end, "a finite end time > 0 s")
        self.system = system
        self.tolerance = tolerance
        w_top = max(system.mp[MP_OMEGA0], system.mp[MP_OMEGA1])
        self.T_top = 2 * math.pi / w_top
        self.dt_out = self.T_top / 32 if dt_out is None else float(dt_out)
        self.t_end = float(t_end)
        n_rev = int(speed_at(self.t_end, system.mp)[2] / (2 * math.pi)) + 2
        n_rec = min(int(self.t_end / self.dt_out) + 2, max_records)
        npad = sum(system.layout.pad_counts)
        nb = len(system.blocks)
        self.y = y0
        self.rec_t = np.zeros(n_rec)
        self.rec_w = np.zeros(n_rec)
        self.rec_y = np.zeros((n_rec, ny))
        self.rec_piv = np.zeros((n_rec, npad))
        self.rec_hmin = np.zeros((n_rec, npad))
        self.rec_ff = np.zeros((n_rec, 2 * nb))
        self.rev_speed = np.zeros(n_rev)
        self.rev_time = np.full(n_rev, -1.0)
        self.mjst = np.zeros((n_rev, nb, 9))
        self.mjst[:, :, [0, 2, 4, 6, 8]] = -np.inf
        self.mjst[:, :, [1, 3, 5, 7]] = np.inf
        self.pst = np.zeros((N_PAD_STATS, n_rev, npad))
        self.pst[0] = -np.inf
        self.pst[P_MIN] = np.inf
        self.pst[P_HMIN] = np.inf
        self.in_episode = np.zeros(npad, dtype=np.int64)
        self.episode_max = np.zeros((2, npad))
        self.counters = np.zeros(N_COUNTERS)
        self.counters[C_H] = tolerance.h_first
        self.counters[C_TOUT] = 1.0
        self.jac = np.zeros((ny, ny))
        self.wmat = np.zeros((ny, ny))
        self.piv = np.zeros(ny, dtype=np.int64)
        self.vec = np.zeros((12, ny))
        self.scale = machine_scales(system)
        self.wall = 0.0
        system.rhs(0.0, self.y)
        piv0 = np.concatenate([b.pivot_f for b in system.blocks])
        self.in_episode[:] = (piv0 > 0).astype(np.int64) * 2
        self.rec_t[0] = 0.0
        self.rec_w[0] = speed_at(0.0, system.mp)[0]
        self.rec_y[0] = self.y
        self.rec_piv[0] = piv0
        self.rec_hmin[0] = np.concatenate([b.film.out[:, 5] for b in system.blocks])
        self.rec_ff[0] = np.concatenate([b.force[:2] for b in system.blocks])
        self.counters[C_NREC] = 1

    @property
    def t(self) -> float:
        return float(self.counters[C_T])

    def advance(self, t_stop: float) -> int:
        s = self.system
        tol = self.tolerance
        w0 = time.perf_counter()
        code = ode23s_machine(self.y, float(min(t_stop, self.t_end)), tol.rtol, self.scale,
                              tol.h_max_fraction * self.T_top, tol.h_min, self.dt_out, 0.0,
                              self.rec_t, self.rec_w, self.rec_y, self.rec_piv, self.rec_hmin,
                              self.rec_ff, self.rev_speed, self.rev_time, self.mjst, self.pst,
                              self.in_episode, self.episode_max, self.counters, self.jac,
                              self.wmat, self.piv, self.vec, *s.kernel_args(),
                              *s.jacobian_args()[-4:])
        self.wall += time.perf_counter() - w0
        return int(code)

    def result(self, status: str, message: str, extra: dict | None = None):
        from tpjb.nonlinear.results import MachineResult

        nrec = int(self.counters[C_NREC])
        n_rev = int(np.sum(self.rev_time >= 0))
        c = self.counters
        s = self.system
        meta = {"kind": "machine", "software_version": software_version(),
                "input": s.to_dict(), "tolerance": self.tolerance.to_dict(),
                "method": "ode23s (Rosenbrock 2(3), L-stable, error control)",
                "bearings": [b.bearing.name for b in s.blocks],
                "pad_counts": list(s.layout.pad_counts),
                "clearances_m": [b.clearance for b in s.blocks], "dt_out_s": self.dt_out,
                "status": status, "message": message,
                "solver": {"steps": int(c[C_STEPS]), "rejected": int(c[C_REJECT]),
                           "rhs_evaluations": int(c[C_FEV]), "jacobians": int(c[C_JAC]),
                           "wall_s": self.wall, "t_end_s": float(c[C_T])}}
        if extra:
            meta.update(extra)
        states = self.rec_y[:nrec]
        m, ns = s.layout.n_modes, s.layout.n_support
        jr = (np.einsum("brm,km->kbr", s.phij, states[:, :m])
              - np.einsum("brs,ks->kbr", s.hmat, states[:, 2 * m:2 * m + ns]))
        return MachineResult(t=self.rec_t[:nrec].copy(), speed=self.rec_w[:nrec].copy(),
                             state=states.copy(), journal=jr.reshape(nrec, -1),
                             pivot_load=self.rec_piv[:nrec].copy(),
                             h_min=self.rec_hmin[:nrec].copy(), film_force=self.rec_ff[:nrec].copy(),
                             rev_time=self.rev_time[:n_rev].copy(),
                             rev_speed=self.rev_speed[:n_rev].copy(),
                             rev_journal=self.mjst[:n_rev].copy(),
                             rev_pads=self.pst[:, :n_rev].copy(), metadata=meta)

    def resume_state(self) -> dict:
        """Internal state needed to continue exactly (JSON types)."""
        return {"counters": self.counters.tolist(), "in_episode": self.in_episode.tolist(),
                "episode_max": self.episode_max.tolist(), "t_end_s": self.t_end,
                "dt_out_s": self.dt_out, "wall_s": self.wall, "n_y": int(self.y.size)}

    def restore(self, path) -> None:
        """Continue from a checkpoint written by `run_machine` (same system and run)."""
        from tpjb.nonlinear.results import MachineResult

        ck = MachineResult.load(path)
        st = ck.metadata.get("resume")
        if (st is None or st["n_y"] != self.y.size or abs(st["t_end_s"] - self.t_end) > 1e-12
                or abs(st["dt_out_s"] - self.dt_out) > 1e-15):
            raise InputError("checkpoint", os.fspath(path),
                             "a checkpoint of the same machine run (state size, t_end, dt_out)")
        n = ck.t.shape[0]
        nr = ck.rev_time.shape[0]
        self.rec_t[:n] = ck.t
        self.rec_w[:n] = ck.speed
        self.rec_y[:n] = ck.state
        self.rec_piv[:n] = ck.pivot_load
        self.rec_hmin[:n] = ck.h_min
        self.rec_ff[:n] = ck.film_force
        self.rev_time[:nr] = ck.rev_time
        self.rev_speed[:nr] = ck.rev_speed
        self.mjst[:nr] = ck.rev_journal
        self.pst[:, :nr] = ck.rev_pads
        self.counters[:] = st["counters"]
        self.in_episode[:] = st["in_episode"]
        self.episode_max[:] = st["episode_max"]
        self.wall = float(st["wall_s"])
        self.y = ck.state[-1].copy()
        self.system.rhs(self.t, self.y)

    def failure(self, code: int) -> SimulationError:
        c = self.counters
        code_pad = int(c[C_FAIL_PAD])
        b, pad = divmod(code_pad, 1000) if code_pad >= 0 else (-1, -1)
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
        reason = f"{where} at t = {c[C_T]:.6g} s"
        msg = f"{reason}; results up to that time are kept in .partial"
        return SimulationError(msg, partial=self.result("failed", msg), reason=reason)


def run_machine(system, y0, t_end: float, *, tolerance: Tolerance = Tolerance(),
                dt_out: float | None = None, chunks: int = 100, progress=True,
                checkpoint: str | None = None, resume: bool = False):
    """Integrate a MachineSystem from y0 over [0, t_end] (constant speed or the system's ramp).

    The run advances in `chunks` pieces whose ends fall on record times (progress bar with speed
    and simulated time). After each piece the result so far, with the integrator's internal state
    (step size, counters, contact-episode flags) in its metadata, is written atomically to
    `checkpoint` when given, so an interrupted run keeps what it computed; with `resume=True` and an
    existing checkpoint of the same system and run, the run continues from it (y0 is then ignored)
    and gives the same result as an uninterrupted run. Returns a MachineResult; SimulationError
    (with .partial) on film contact or NaN, naming bearing, pad and time.
    """
    from tpjb.nonlinear.machine_system import speed_at

    integ = MachineIntegrator(system, y0, t_end, tolerance, dt_out)
    if resume and checkpoint and os.path.isfile(checkpoint):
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
                    err.partial.save(checkpoint)
                raise err
            if checkpoint:
                integ.result("running", f"checkpoint at t = {integ.t:.6g} s",
                             {"resume": integ.resume_state()}).save(checkpoint)
            if bar is not None:
                w = speed_at(integ.t, system.mp)[0] * 30 / math.pi
                bar.set_postfix_str(f"{w:.0f} rpm, t = {integ.t:.4f} s")
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    return integ.result("ok", f"reached t = {integ.t:.6g} s")
