"""The machine and the bearing-only system as periodic-orbit problems (the interface of
`tpjb.nonlinear.periodic`): flows with their monodromy and parameter sensitivity from the
integrator's tangent, and the orbit measures of a converged orbit.

Flow. `variational.propagate` integrates the system over [t0, t1] with the tangent on, Z (n, n +
1) = [Phi | s], Z(t0) = [I | 0], forced by df/dp in its last column (`parameter_forcing`): Phi =
dx/dx0 (the monodromy over a period) and s = dx/dp at fixed time. Before every flow the films forget
their warm-start active sets (`BearingBlock.reset`), so that a flow is a function of (x0, t0, t1,
p) alone: a continuation resumed from a checkpoint repeats the uninterrupted one bit for bit.
Accuracy of Phi and s: second order in the step (`tpjb.nonlinear.variational`, the midpoint
Jacobian); the residual x(t1) - x_next itself has the integrator's accuracy, so a converged orbit
is as accurate as a transient run, and the tangent's error only slows Newton and shifts the
Floquet multipliers by that relative amount.

Parameters
----------
MachineOrbits(system, parameter, tolerance, samples): a `machine_system.MachineSystem` at constant
speed with at least one unbalance row for "unbalance". parameter "speed": p = Omega [rad/s],
T = 2 pi / p (the speed profile's Omega_0 = Omega_1 = p set in place before each flow);
"unbalance": p = the first row's amount [kg m] (every row scaled with it), T fixed.
BearingOrbits(system, parameter, exponent, tolerance, samples): a `system.BearingSystem` whose
rotating load is F_u = a Omega^k (k = `exponent`: 2 for an unbalance-like load that grows with
speed, 0 for a fixed one; a = F_u / Omega^k at construction); parameter "speed" (Omega) or
"unbalance" (a).

Scales: the system's `state_scales()` at construction (clearance, clearance times the speed):
for a speed branch build the system at the top speed of the range, so that the velocity scale
does not change along the branch. parameter_scale: 10 % of the speed, or the reference amount.

Measures of a converged orbit (`measures(x0, p)`): one period integrated from x0 with records at
T / samples and the per-step statistics of `step_stats`, per bearing b (arrays (n_b,)):
half_pp (half peak-to-peak journal motion relative to the housing, the larger of x and y [m]),
max_radius [m], dynamic_load (half peak-to-peak film force, the larger of x and y [N]),
pivot_max, pivot_min (over the bearing's pads [N]), h_min (least film [m]), unloaded (largest
fraction of the period a pivot of the bearing spends unloaded; the bearing-only system's
dynamic load is taken from the samples, the machine's from every step), x1_re, x1_im, y1_re, y1_im (the
first harmonic X_1 of the journal motion, x(t) ~ Re(X_1 e^{i Omega t}), [m], from a DFT of the
samples), tilt_stop (1 if a recorded pad tilt lies beyond its tilt stop: the monodromy then
misses the stop's saltation term, `periodic`); and journal (samples, 2 n_b): the sampled orbit.
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.nonlinear.errors import InputError, SimulationError
from tpjb.nonlinear.integrate import Tolerance
from tpjb.nonlinear.machine_system import MP_ALPHA, MP_OMEGA0, MP_OMEGA1, UNB_AMOUNT
from tpjb.nonlinear.periodic import FlowStep
from tpjb.nonlinear.pivot import LAW_RIGID
from tpjb.nonlinear.step_stats import (J_RMAX, J_XMAX, J_XMIN, J_YMAX, J_YMIN, MJ_FXMAX,
                                       MJ_FXMIN, MJ_FYMAX, MJ_FYMIN, MJ_RMAX, MJ_XMAX, MJ_XMIN,
                                       MJ_YMAX, MJ_YMIN, P_HMIN, P_MAX, P_MIN, P_UNLOADED)
from tpjb.nonlinear.system import BI_TILT_LOCK, BI_TRANS_LOCK, SP_FU, SP_SPEED

PARAMETERS = ("speed", "unbalance")
DEFAULT_TOLERANCE = Tolerance(rtol=1e-4, h_max_fraction=1.0 / 100.0)


def _check_parameter(parameter: str) -> None:
    if parameter not in PARAMETERS:
        raise InputError("parameter", parameter, f"one of {PARAMETERS}")


def _first_harmonic(z: np.ndarray) -> complex:
    """X_1 with z(t_k) ~ Re(X_1 e^{i 2 pi k / n}) of n uniform samples over one period."""
    n = z.shape[0]
    return complex(2.0 * np.sum(z * np.exp(-2j * np.pi * np.arange(n) / n)) / n)


def _tilt_beyond_stop(block, tilts: np.ndarray) -> bool:
    stops = block.bearing.tilt_stop_angles
    if stops is None:
        return False
    return bool(np.any(tilts < stops[0]) or np.any(tilts > stops[1]))


class _Orbits:
    """What both problems share: the parameter, the frozen states, the tangent layout, the flow,
    the period and the run over one period behind the measures (each kind gives its integrator,
    `_period_integrator`, and reads its result, `_period_measures`).

    Frozen states: a locked pad DOF (the translation of a pad on a rigid pivot, the tilt of a
    locked pad: `pad.dof_locks`) has a zero derivative and keeps its value, so its row of the
    monodromy is a row of the identity and M - I is singular. The periodic-orbit unknowns are
    therefore the `active` states only (n of the system's n_full); the frozen ones keep the
    values of `template` (set from the branch's start state, `set_template`). `full(x)` and
    `reduce(y)` map between the two."""

    parameter: str

    def _init_common(self, system, parameter: str, tolerance: Tolerance, samples: int) -> None:
        """The fields both kinds take (module docstring), samples checked (the parameter is
        checked first thing by each kind)."""
        if not (isinstance(samples, int) and 8 <= samples <= 4096):
            raise InputError("samples", samples, "an integer in [8, 4096]")
        self.system = system
        self.parameter = parameter
        self.tolerance = tolerance
        self.samples = samples

    def _init_states(self, blocks, layout_offsets, full_scale) -> None:
        nf = full_scale.size
        frozen = np.zeros(nf, dtype=bool)
        for blk, off in zip(blocks, layout_offsets):
            trans, tilt = int(blk.bi[BI_TRANS_LOCK]), int(blk.bi[BI_TILT_LOCK])
            for k in range(blk.n_pads):
                base = off + 4 * k
                if trans or blk.law == LAW_RIGID:
                    frozen[[base, base + 2]] = True
                if tilt:
                    frozen[[base + 1, base + 3]] = True
        self.n_full = nf
        self.active = np.flatnonzero(~frozen)
        self.n = int(self.active.size)
        self.scale = full_scale[self.active]
        self.template = np.zeros(nf)

    def set_template(self, y_full) -> None:
        """Values of the frozen states (the active ones are ignored): those of y_full."""
        y = np.asarray(y_full, dtype=float)
        if y.shape != (self.n_full,):
            raise InputError("y_full", y.shape, f"a state of shape ({self.n_full},)")
        self.template = y.copy()

    def full(self, x) -> np.ndarray:
        y = self.template.copy()
        y[self.active] = np.asarray(x, dtype=float)
        return y

    def reduce(self, y_full) -> np.ndarray:
        return np.asarray(y_full, dtype=float)[self.active].copy()

    def _set(self, p: float) -> None:
        raise NotImplementedError

    def _forcing_options(self) -> dict:
        raise NotImplementedError

    def _blocks(self):
        raise NotImplementedError

    def _period_integrator(self, y0, T: float):
        """The system's integrator from (0, y0) over one period T, recording `samples` states."""
        raise NotImplementedError

    def _period_measures(self, res, T: float) -> dict:
        """The measures (module docstring) from the result of one period T [s]."""
        raise NotImplementedError

    def _prepare(self, p: float) -> None:
        """Set the parameter and let the films forget their warm starts (module docstring)."""
        self._set(p)
        for blk in self._blocks():
            blk.reset()

    def speed_at(self, p: float) -> float:
        return p if self.parameter == "speed" else self.speed

    def period(self, p: float) -> tuple[float, float]:
        w = self.speed_at(p)
        T = 2.0 * math.pi / w
        return T, (-T / w if self.parameter == "speed" else 0.0)

    def measures(self, x0, p: float) -> dict:
        """Orbit measures over one period from x0 (module docstring)."""
        from tpjb.nonlinear.runs import RUN_DONE

        self._prepare(p)
        T, _ = self.period(p)
        integ = self._period_integrator(self.full(x0), T)
        code = integ.advance(T)
        if code != RUN_DONE:
            raise integ.failure(code)
        return self._period_measures(integ.result("finished", "one period"), T)

    def rhs(self, t: float, x, p: float) -> np.ndarray:
        self._set(p)
        return self.system.rhs(t, self.full(x))[self.active]

    def advance(self, x0, t0: float, t1: float, p: float) -> np.ndarray:
        """x(t1) from (t0, x0) at parameter p, without the tangent (a plain transient)."""
        from tpjb.nonlinear.runs import propagate

        self._prepare(p)
        y, _, _ = propagate(self.system, self.full(x0), t1 - t0, t0=t0,
                            tangent=np.zeros((self.n_full, 1)), tolerance=self.tolerance)
        return y[self.active].copy()

    def flow(self, x0, t0: float, t1: float, p: float) -> FlowStep:
        """x(t1) from (t0, x0) at parameter p with [Phi | s] (module docstring), in the active
        states; SimulationError on a film contact, a NaN state or a non-finite tangent."""
        from tpjb.nonlinear.variational import propagate

        self._prepare(p)
        n, act = self.n, self.active
        z0 = np.zeros((self.n_full, n + 1))
        z0[act, np.arange(n)] = 1.0
        y0 = self.full(x0)
        y, Z, stats = propagate(self.system, y0, t1 - t0, z0, t0=t0, parameter=self.parameter,
                                tolerance=self.tolerance, **self._forcing_options())
        stats = {k: v for k, v in stats.items() if k not in ("wall_s", "t_end_s")}
        Za = Z[act]
        return FlowStep(y[act].copy(), Za[:, :n].copy(), Za[:, n].copy(),
                        self.system.rhs(t0, y0)[act], self.system.rhs(t1, y)[act], stats)


class MachineOrbits(_Orbits):
    """Synchronous orbits of a constant-speed `MachineSystem` (module docstring)."""

    def __init__(self, system, parameter: str = "speed", tolerance: Tolerance = DEFAULT_TOLERANCE,
                 samples: int = 64):
        _check_parameter(parameter)
        if system.mp[MP_ALPHA] != 0.0:
            raise InputError("speed", tuple(system.mp[:3]), "a constant-speed MachineSystem")
        if parameter == "unbalance" and (system.unb.shape[0] == 0 or
                                         not system.unb[0, UNB_AMOUNT] > 0):
            raise InputError("unbalances", system.unbalance_stations,
                             "an unbalance row of amount > 0 (its station and phase) for the "
                             "unbalance parameter")
        self._init_common(system, parameter, tolerance, samples)
        self._init_states(system.blocks, system.layout.pad_offsets, system.state_scales())
        self.unb0 = system.unb[:, UNB_AMOUNT].copy()
        self.reference_amount = float(self.unb0[0]) if self.unb0.size else 0.0
        self.speed = float(system.mp[MP_OMEGA0])
        self.parameter_scale = (0.1 * self.speed if parameter == "speed"
                                else self.reference_amount)

    def _blocks(self):
        return self.system.blocks

    def _set(self, p: float) -> None:
        if self.parameter == "speed":
            self.system.mp[MP_OMEGA0] = p
            self.system.mp[MP_OMEGA1] = p
        else:
            self.system.unb[:, UNB_AMOUNT] = self.unb0 * (p / self.reference_amount)

    def _forcing_options(self) -> dict:
        # the forcing's rows are the system's present rows divided by the amount they stand for:
        # after _set(p) the first row holds p itself (unb0[0] p / reference_amount), not the
        # amount the system was built with (that gave dx/dp times p / a_built: linear Newton
        # convergence and a crawling branch in the unbalance)
        present = float(self.system.unb[0, UNB_AMOUNT]) if self.unb0.size else 0.0
        return {"reference_amount": present if present > 0 else 1.0}

    def _period_integrator(self, y0, T: float):
        from tpjb.nonlinear.runs import MachineIntegrator

        return MachineIntegrator(self.system, y0, T, self.tolerance, dt_out=T / self.samples)

    def _period_measures(self, res, T: float) -> dict:
        return machine_measures(self.system, res, self.samples)


def machine_measures(system, res, samples: int) -> dict:
    """The measures of the module docstring from the MachineResult of one period (its first
    revolution's statistics, its first `samples` records)."""
    nb = len(system.blocks)
    rj = res.rev_journal[0]
    rp = res.rev_pads[:, 0]
    T = 2.0 * math.pi / float(system.mp[MP_OMEGA0])
    out = {k: np.zeros(nb) for k in ("half_pp", "max_radius", "dynamic_load", "pivot_max",
                                     "pivot_min", "h_min", "unloaded", "x1_re", "x1_im",
                                     "y1_re", "y1_im", "tilt_stop")}
    jr = res.journal[:samples]
    off = 0
    for b, blk in enumerate(system.blocks):
        n = blk.n_pads
        sl = slice(off, off + n)
        out["half_pp"][b] = 0.5 * max(rj[b, MJ_XMAX] - rj[b, MJ_XMIN], rj[b, MJ_YMAX] - rj[b, MJ_YMIN])
        out["max_radius"][b] = rj[b, MJ_RMAX]
        out["dynamic_load"][b] = 0.5 * max(rj[b, MJ_FXMAX] - rj[b, MJ_FXMIN],
                                           rj[b, MJ_FYMAX] - rj[b, MJ_FYMIN])
        out["pivot_max"][b] = np.max(rp[P_MAX, sl])
        out["pivot_min"][b] = np.min(rp[P_MIN, sl])
        out["h_min"][b] = np.min(rp[P_HMIN, sl])
        out["unloaded"][b] = np.max(rp[P_UNLOADED, sl]) / T
        X = _first_harmonic(jr[:, 2 * b])
        Y = _first_harmonic(jr[:, 2 * b + 1])
        out["x1_re"][b], out["x1_im"][b], out["y1_re"][b], out["y1_im"][b] = X.real, X.imag, \
            Y.real, Y.imag
        p_off = system.layout.pad_offsets[b]
        tilts = res.state[:samples, p_off + 1:p_off + 4 * n:4]
        out["tilt_stop"][b] = float(_tilt_beyond_stop(blk, tilts))
        off += n
    out["journal"] = jr.copy()
    return out


class BearingOrbits(_Orbits):
    """Synchronous orbits of a `system.BearingSystem` under F_u = a Omega^k (module docstring)."""

    def __init__(self, system, parameter: str = "speed", exponent: float = 2.0,
                 tolerance: Tolerance = Tolerance(), samples: int = 64):
        _check_parameter(parameter)
        if not (math.isfinite(exponent) and exponent >= 0):
            raise InputError("exponent", exponent, "a load exponent k >= 0 (F_u = a Omega^k)")
        self._init_common(system, parameter, tolerance, samples)
        self.exponent = float(exponent)
        self._init_states((system.block,), (4,), system.state_scales())
        self.speed = float(system.speed)
        self.amount = system.rotating_load / self.speed**self.exponent
        if parameter == "unbalance" and not self.amount > 0:
            raise InputError("rotating_load", system.rotating_load, "a load > 0 for the "
                             "unbalance parameter")
        self.parameter_scale = 0.1 * self.speed if parameter == "speed" else self.amount

    def _blocks(self):
        return (self.system.block,)

    def _set(self, p: float) -> None:
        s = self.system
        if self.parameter == "speed":
            w, a = p, self.amount
        else:
            w, a = self.speed, p
        s.speed = float(w)
        s.rotating_load = float(a * w**self.exponent)
        s.sp[SP_SPEED] = s.speed
        s.sp[SP_FU] = s.rotating_load

    def _forcing_options(self) -> dict:
        return {"exponent": self.exponent}

    def _period_integrator(self, y0, T: float):
        from tpjb.nonlinear.runs import BearingIntegrator

        return BearingIntegrator(self.system, y0, 0.0, self.tolerance, self.samples, 1)

    def _period_measures(self, res, T: float) -> dict:
        """The measures of one bearing (module docstring), the dynamic load from the samples."""
        rj = res.rev_journal[0]
        rp = res.rev_pads[:, 0]
        x, y = res.state[:self.samples, 0], res.state[:self.samples, 1]
        ff = res.film_force[:self.samples]
        X, Y = _first_harmonic(x), _first_harmonic(y)
        tilts = res.state[:self.samples, 5::4]
        return {"half_pp": np.array([0.5 * max(rj[J_XMAX] - rj[J_XMIN], rj[J_YMAX] - rj[J_YMIN])]),
                "max_radius": np.array([rj[J_RMAX]]),
                "dynamic_load": np.array([0.5 * max(np.ptp(ff[:, 0]), np.ptp(ff[:, 1]))]),
                "pivot_max": np.array([np.max(rp[P_MAX])]),
                "pivot_min": np.array([np.min(rp[P_MIN])]),
                "h_min": np.array([np.min(rp[P_HMIN])]),
                "unloaded": np.array([np.max(rp[P_UNLOADED]) / T]),
                "x1_re": np.array([X.real]), "x1_im": np.array([X.imag]),
                "y1_re": np.array([Y.real]), "y1_im": np.array([Y.imag]),
                "tilt_stop": np.array([float(_tilt_beyond_stop(self.system.block, tilts))]),
                "journal": np.column_stack([x, y])}
