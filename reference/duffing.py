"""The forced Duffing oscillator: a reference system for periodic orbits, folds and jumps.

Equation (dimensionless: time in units of 1 / omega_n, x in any length unit)
----------------------------------------------------------------------------
    x'' + 2 zeta x' + x + gamma x^3 = F cos(w t),      state y = (x, v = x'),

zeta > 0 the damping ratio, gamma the cubic stiffness (> 0 hardening, < 0 softening), F >= 0 the
forcing amplitude, w > 0 the forcing frequency; the forced response of period T = 2 pi / w is the
synchronous orbit y(t + T) = y(t). It is the smallest system with the phenomenon of issue 18: on a
hardening spring the resonance curve leans to higher frequency and, above a forcing threshold,
folds: two stable orbits (small and large amplitude) and an unstable one between two fold
frequencies w_lower < w_upper. A slow sweep up stays on the large branch until w_upper and jumps
down; a sweep down stays on the small branch until w_lower and jumps up.

First-order harmonic balance (closed form)
------------------------------------------
x ~ a cos(w t) + b sin(w t), A^2 = a^2 + b^2, cos^3 = (3 cos + cos 3)/4 with the third harmonic
dropped:

    [(1 - w^2 + (3/4) gamma A^2)^2 + (2 zeta w)^2] A^2 = F^2,

a cubic P(u) = 0 in u = A^2 (`harmonic_balance`); the backbone (F = 0, zeta = 0) is
w_b(A) = sqrt(1 + (3/4) gamma A^2) (`backbone`); the folds are the frequencies where two roots of
the cubic merge, i.e. where its discriminant vanishes (`harmonic_balance_folds`). Validity: the
dropped third harmonic has the relative size |gamma| A^2 / 32, and against the Lindstedt-Poincare
expansion of the free oscillation, w = 1 + (3/8) eps - (15/256) eps^2 + O(eps^3) with
eps = gamma A^2 (Nayfeh and Mook, *Nonlinear Oscillations*, Wiley 1979, sec. 4.1.1), the
first-order balance sqrt(1 + (3/4) eps) = 1 + (3/8) eps - (18/256) eps^2 + O(eps^3) differs by
(3/256) eps^2: the closed form is a reference to that order only (`harmonic_balance_error`).

Library-integrator routes (scipy)
---------------------------------
* `DuffingFlow`: the flow over [t0, t1] with its variational equations, Phi' = J Phi, Phi(t0) = I,
  and the parameter sensitivity s' = J s + df/dp, s(t0) = 0, integrated together with
  `scipy.integrate.solve_ivp` (DOP853, tight tolerances). It has the period-map interface of
  `tpjb.nonlinear.periodic` (parameter "frequency" w or "force" F), so the continuation runs on it;
  as a reference it shares nothing with the tpjb integrator.
* `steady_state`, `sweep`, `jump_frequency`: brute force, no continuation: integrate period after
  period until the orbit repeats, follow the steady state in small frequency steps up or down
  (each from the previous one's end state), and locate a jump by bisection between the last
  frequency on the branch and the first one off it.

All functions take plain floats; `Duffing` validates its parameters (`InputError`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from tpjb.nonlinear.errors import InputError

PARAMETERS = ("frequency", "force")


@dataclass(frozen=True)
class Duffing:
    """x'' + 2 zeta x' + x + gamma x^3 = F cos(w t) (module docstring): zeta > 0, gamma finite,
    force F >= 0."""

    zeta: float
    gamma: float
    force: float

    def __post_init__(self):
        if not (math.isfinite(self.zeta) and 0.0 < self.zeta < 1.0):
            raise InputError("zeta", self.zeta, "a damping ratio 0 < zeta < 1")
        if not math.isfinite(self.gamma):
            raise InputError("gamma", self.gamma, "a finite cubic stiffness")
        if not (math.isfinite(self.force) and self.force >= 0.0):
            raise InputError("force", self.force, "a finite forcing amplitude F >= 0")

    # ---- the vector field ------------------------------------------------------------------
    def rhs(self, t: float, y, w: float, force: float | None = None) -> np.ndarray:
        """f(t, y) = (v, F cos(w t) - 2 zeta v - x - gamma x^3)."""
        F = self.force if force is None else force
        x, v = float(y[0]), float(y[1])
        return np.array([v, F * math.cos(w * t) - 2.0 * self.zeta * v - x - self.gamma * x**3])

    def jacobian(self, t: float, y) -> np.ndarray:
        """df/dy (2, 2) at y = (x, v)."""
        x = float(y[0])
        return np.array([[0.0, 1.0], [-1.0 - 3.0 * self.gamma * x * x, -2.0 * self.zeta]])

    def parameter_forcing(self, t: float, w: float, parameter: str,
                          force: float | None = None) -> np.ndarray:
        """df/dp (2,) at fixed t: p = "frequency" (w): (0, -F t sin(w t)); p = "force" (F):
        (0, cos(w t))."""
        F = self.force if force is None else force
        if parameter == "frequency":
            return np.array([0.0, -F * t * math.sin(w * t)])
        if parameter == "force":
            return np.array([0.0, math.cos(w * t)])
        raise InputError("parameter", parameter, f"one of {PARAMETERS}")

    # ---- first-order harmonic balance ----------------------------------------------------------
    def _cubic(self, w: float, force: float | None = None) -> tuple[float, float, float, float]:
        F = self.force if force is None else force
        d = 1.0 - w * w
        return (9.0 / 16.0 * self.gamma**2, 1.5 * self.gamma * d, d * d + 4.0 * self.zeta**2 * w * w,
                -F * F)

    def harmonic_balance(self, w: float, force: float | None = None) -> np.ndarray:
        """First-harmonic amplitudes A > 0 of the harmonic-balance solutions at frequency w
        (one or three, increasing): the real positive roots u = A^2 of the cubic."""
        a, b, c, d = self._cubic(w, force)
        if a == 0.0:
            return np.array([math.sqrt(-d / c)]) if d < 0 else np.array([0.0])
        r = np.roots([a, b, c, d])
        u = np.sort(r[(np.abs(r.imag) <= 1e-9 * np.abs(r)) & (r.real > 0)].real)
        # polish each root (np.roots is accurate to ~1e-13 relative; Newton makes it round-off)
        out = []
        for ui in u:
            for _ in range(3):
                p = ((a * ui + b) * ui + c) * ui + d
                dp = (3 * a * ui + 2 * b) * ui + c
                if dp == 0.0:
                    break
                ui -= p / dp
            out.append(math.sqrt(max(ui, 0.0)))
        return np.array(out)

    def phase(self, w: float, amplitude: float) -> float:
        """Phase lag theta of the harmonic-balance solution x = A cos(w t - theta):
        tan theta = 2 zeta w / (1 - w^2 + (3/4) gamma A^2), theta in (0, pi)."""
        return math.atan2(2.0 * self.zeta * w, 1.0 - w * w + 0.75 * self.gamma * amplitude**2)

    def backbone(self, amplitude: float) -> float:
        """Backbone frequency w_b(A) = sqrt(1 + (3/4) gamma A^2) (free undamped oscillation)."""
        return math.sqrt(1.0 + 0.75 * self.gamma * amplitude**2)

    def _discriminant(self, w: float) -> float:
        a, b, c, d = self._cubic(w)
        return 18 * a * b * c * d - 4 * b**3 * d + b * b * c * c - 4 * a * c**3 - 27 * a * a * d * d

    def harmonic_balance_folds(self, w_min: float = 0.2, w_max: float = 3.0,
                               samples: int = 4000) -> list[tuple[float, float]]:
        """(w, A) of every harmonic-balance fold in [w_min, w_max]: the frequencies where the
        cubic's discriminant changes sign (three real roots on one side, one on the other),
        located by Brent's method; A the double root there. Increasing w."""
        ws = np.linspace(w_min, w_max, samples)
        scale = max(abs(self.force)**4 * self.gamma**2, 1e-300)
        disc = np.array([self._discriminant(w) for w in ws]) / scale
        folds = []
        for i in range(samples - 1):
            if disc[i] == 0.0 or disc[i] * disc[i + 1] < 0:
                wf = brentq(lambda w: self._discriminant(w) / scale, ws[i], ws[i + 1],
                            xtol=1e-15, rtol=1e-15, maxiter=200)
                a, b, c, _ = self._cubic(wf)
                # the double root: P'(u) = 0, 3 a u^2 + 2 b u + c = 0, the root with P(u) ~ 0
                cand = np.roots([3 * a, 2 * b, c]).real
                d = self._cubic(wf)[3]
                u = min(cand, key=lambda uu: abs(((a * uu + b) * uu + c) * uu + d))
                folds.append((float(wf), math.sqrt(max(u, 0.0))))
        return folds

    def harmonic_balance_force_folds(self, w: float) -> list[tuple[float, float]]:
        """(F, A) of the harmonic-balance folds in the forcing amplitude at fixed frequency w,
        increasing F: F^2 = [(d + (3/4) gamma u)^2 + (2 zeta w)^2] u, u = A^2, d = 1 - w^2,
        is stationary in u where (d + (3/4) g u)^2 + (2 zeta w)^2 + (3/2) g u (d + (3/4) g u) = 0,
        i.e. (27/16) g^2 u^2 + 3 g d u + d^2 + 4 zeta^2 w^2 = 0 (two positive roots on the
        hardening side above the resonance: the S-shaped amplitude-force curve)."""
        d = 1.0 - w * w
        g = self.gamma
        roots = np.roots([27.0 / 16.0 * g * g, 3.0 * g * d, d * d + 4.0 * self.zeta**2 * w * w])
        out = []
        for u in roots:
            if abs(u.imag) <= 1e-12 * abs(u) and u.real > 0:
                u = u.real
                F = math.sqrt(((d + 0.75 * g * u) ** 2 + (2.0 * self.zeta * w) ** 2) * u)
                out.append((F, math.sqrt(u)))
        return sorted(out)

    def harmonic_balance_peak(self) -> tuple[float, float]:
        """(w, A) of the harmonic-balance resonance peak: where the response meets the backbone,
        A = F / (2 zeta w) at w = w_b(A)."""
        def g(A):
            return 2.0 * self.zeta * self.backbone(A) * A - self.force

        hi = self.force / (2.0 * self.zeta) * 2.0 + 1.0
        A = brentq(g, 0.0, hi, xtol=1e-15, rtol=1e-15)
        return self.backbone(A), A

    def harmonic_balance_error(self, amplitude: float) -> float:
        """The order of the first-order balance's frequency error at amplitude A, relative:
        (3/256) (gamma A^2)^2 plus the dropped third harmonic's share |gamma| A^2 / 32 squared
        (module docstring). An estimate of size, not a rigorous bound."""
        eps = abs(self.gamma) * amplitude**2
        return 3.0 / 256.0 * eps**2 + (eps / 32.0) ** 2

    def linear_state(self, w: float, t: float = 0.0) -> np.ndarray:
        """State (x, v) at t of the linear (gamma = 0) steady response X e^{i w t},
        X = F / (1 - w^2 + 2 i zeta w): the small-amplitude limit of the synchronous orbit."""
        X = self.force / complex(1.0 - w * w, 2.0 * self.zeta * w)
        z = X * complex(math.cos(w * t), math.sin(w * t))
        return np.array([z.real, (1j * w * z).real])


# ------------------------------------------------------------------------------------------------
# scipy flow with variational equations (the period-map interface of tpjb.nonlinear.periodic)
# ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FlowStep:
    """One flow over [t0, t1]: x1 (n,), phi (n, n) = dx1/dx0, dxdp (n,) = dx1/dp at fixed t0, t1,
    f0 = f(t0, x0), f1 = f(t1, x1), and the integrator's counters (dict)."""

    x1: np.ndarray
    phi: np.ndarray
    dxdp: np.ndarray
    f0: np.ndarray
    f1: np.ndarray
    stats: dict


class DuffingFlow:
    """The Duffing oscillator as a periodic-orbit problem on scipy's solve_ivp.

    DuffingFlow(duffing, parameter="frequency" | "force", frequency=None (for "force": the fixed
    w), rtol=1e-11, atol=1e-13). The continuation parameter p is w (period T = 2 pi / p) or F
    (T = 2 pi / w fixed). Interface (`tpjb.nonlinear.periodic`): n, scale, parameter,
    parameter_scale, period(p) -> (T, dT/dp), rhs(t, x, p), flow(x0, t0, t1, p) -> FlowStep,
    measures(x0, p) -> dict (first-harmonic amplitude and max |x| over one period).
    """

    def __init__(self, duffing: Duffing, parameter: str = "frequency",
                 frequency: float | None = None, rtol: float = 1e-11, atol: float = 1e-13):
        if parameter not in PARAMETERS:
            raise InputError("parameter", parameter, f"one of {PARAMETERS}")
        if parameter == "force" and not (frequency is not None and frequency > 0):
            raise InputError("frequency", frequency, "a forcing frequency w > 0 (fixed) for "
                             "continuation in the force")
        self.duffing = duffing
        self.parameter = parameter
        self.frequency = frequency
        self.rtol = rtol
        self.atol = atol
        self.n = 2
        self.scale = np.ones(2)
        self.parameter_scale = 1.0 if parameter == "frequency" else max(duffing.force, 1e-3)
        self.evaluations = 0

    def _wf(self, p: float) -> tuple[float, float]:
        return (p, self.duffing.force) if self.parameter == "frequency" else (self.frequency, p)

    def period(self, p: float) -> tuple[float, float]:
        w, _ = self._wf(p)
        T = 2.0 * math.pi / w
        return T, (-T / w if self.parameter == "frequency" else 0.0)

    def rhs(self, t: float, x, p: float) -> np.ndarray:
        w, F = self._wf(p)
        return self.duffing.rhs(t, x, w, F)

    def _augmented(self, p: float):
        w, F = self._wf(p)
        z2 = 2.0 * self.duffing.zeta
        g = self.duffing.gamma
        by_w = self.parameter == "frequency"

        def fun(t, z):
            x, v = z[0], z[1]
            k = -1.0 - 3.0 * g * x * x
            c = math.cos(w * t)
            out = [v, F * c - z2 * v - x - g * x * x * x,
                   # Phi (row-major 2 x 2): Phi' = J Phi
                   z[4], z[5], k * z[2] - z2 * z[4], k * z[3] - z2 * z[5],
                   # s' = J s + df/dp
                   z[7], k * z[6] - z2 * z[7] + (-F * t * math.sin(w * t) if by_w else c)]
            return out

        return fun

    def flow(self, x0, t0: float, t1: float, p: float) -> FlowStep:
        z0 = np.concatenate([np.asarray(x0, dtype=float), [1.0, 0.0, 0.0, 1.0], [0.0, 0.0]])
        sol = solve_ivp(self._augmented(p), (t0, t1), z0, method="DOP853", rtol=self.rtol,
                        atol=self.atol)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed: {sol.message}")
        z = sol.y[:, -1]
        self.evaluations += sol.nfev
        return FlowStep(z[:2].copy(), z[2:6].reshape(2, 2).copy(), z[6:8].copy(),
                        self.rhs(t0, x0, p), self.rhs(t1, z[:2], p),
                        {"rhs_evaluations": int(sol.nfev)})

    def measures(self, x0, p: float) -> dict:
        """Over one period from x0: amplitude = first-harmonic amplitude |X_1| of x(t) (a
        256-sample DFT of the dense output), peak = max |x|."""
        T, _ = self.period(p)
        xs = periodic_samples(self.duffing, x0, *self._wf(p), 256, self.rtol, self.atol)
        return {"amplitude": first_harmonic(xs), "peak": float(np.max(np.abs(xs)))}


def periodic_samples(duffing: Duffing, x0, w: float, force: float, samples: int,
                     rtol: float = 1e-11, atol: float = 1e-13) -> np.ndarray:
    """x(t_k), t_k = k T / samples, k = 0 .. samples - 1, over one period from x0 at t = 0."""
    T = 2.0 * math.pi / w
    tk = np.arange(samples) * T / samples
    sol = solve_ivp(lambda t, y: duffing.rhs(t, y, w, force), (0.0, T), np.asarray(x0, float),
                    method="DOP853", rtol=rtol, atol=atol, t_eval=tk)
    return sol.y[0]


def first_harmonic(xs: np.ndarray) -> float:
    """|X_1|: the amplitude of the first harmonic of one period sampled uniformly (exact for a
    periodic signal whose harmonics above samples / 2 vanish)."""
    n = xs.shape[0]
    return float(2.0 * np.abs(np.fft.rfft(xs)[1]) / n)


# ------------------------------------------------------------------------------------------------
# brute force: steady states, sweeps, jumps (solve_ivp, no continuation)
# ------------------------------------------------------------------------------------------------
def steady_state(duffing: Duffing, w: float, x0, periods: int = 4000, tol: float = 1e-9,
                 chunk: int = 20, rtol: float = 1e-10, atol: float = 1e-12) -> tuple[np.ndarray, int]:
    """(state at a whole number of periods, periods run): integrate `chunk` periods at a time
    from x0 at t = 0 until the stroboscopic state changes by less than tol (max norm) over one
    period, or `periods` have run (a slow approach near a fold)."""
    T = 2.0 * math.pi / w
    x = np.asarray(x0, dtype=float)
    F = duffing.force
    fun = lambda t, y: duffing.rhs(t, y, w, F)  # noqa: E731
    done = 0
    while done < periods:
        sol = solve_ivp(fun, (0.0, chunk * T), x, method="DOP853", rtol=rtol, atol=atol,
                        t_eval=[(chunk - 1) * T, chunk * T])
        done += chunk
        prev, x = sol.y[:, 0], sol.y[:, 1].copy()
        if np.max(np.abs(x - prev)) < tol:
            break
    return x, done


def sweep(duffing: Duffing, frequencies, x0, **kwargs) -> tuple[np.ndarray, np.ndarray]:
    """(first-harmonic amplitudes, end states (n_w, 2)) of the steady states at each frequency
    in order, each started from the previous one's end state (a quasi-static sweep up or down)."""
    amps, states = [], []
    x = np.asarray(x0, dtype=float)
    for w in frequencies:
        x, _ = steady_state(duffing, float(w), x, **kwargs)
        amps.append(first_harmonic(periodic_samples(duffing, x, float(w), duffing.force, 128)))
        states.append(x.copy())
    return np.array(amps), np.array(states)


def jump_frequency(duffing: Duffing, w_on: float, w_off: float, x_on, amplitude_on: float,
                   amplitude_off: float, rel_tol: float = 2e-5, **kwargs) -> tuple[float, float]:
    """Bracket [w_a, w_b] of the jump of a sweep, |w_b - w_a| <= rel_tol w_a: w_on is the last
    frequency whose steady state (x_on, amplitude amplitude_on) is on the branch, w_off the first
    one where the sweep from it landed on the other branch (amplitude_off). Bisection: the
    midpoint's steady state from the latest on-branch state is on the branch when its amplitude
    is nearer amplitude_on than amplitude_off."""
    x = np.asarray(x_on, dtype=float)
    a, b = float(w_on), float(w_off)
    while abs(b - a) > rel_tol * abs(a):
        m = 0.5 * (a + b)
        xm, _ = steady_state(duffing, m, x, **kwargs)
        am = first_harmonic(periodic_samples(duffing, xm, m, duffing.force, 128))
        if abs(am - amplitude_on) < abs(am - amplitude_off):
            a, x = m, xm
        else:
            b = m
    return (a, b) if a < b else (b, a)


# ------------------------------------------------------------------------------------------------
# a slow ramp of the forcing frequency through a fold (solve_ivp, no continuation)
# ------------------------------------------------------------------------------------------------
def ramp_amplitudes(duffing: Duffing, w0: float, w1: float, rate: float, x0,
                    samples: int = 32, rtol: float = 1e-10,
                    atol: float = 1e-12) -> tuple[np.ndarray, np.ndarray]:
    """(frequency at each forcing cycle's start, peak |x| over the cycle) of a linear ramp of the
    forcing frequency w(t) = w0 + s t, s = +-rate (towards w1), from the state x0 at t = 0.

    The forcing is F cos(phi(t)) with phi(t) = w0 t + s t^2 / 2, so that phi' = w(t): the
    instantaneous frequency sweeps linearly (the transient analogue of a speed ramp with the
    unbalance phase locked to the shaft angle). Cycle k spans phi in [2 pi k, 2 pi (k + 1)]."""
    if not (math.isfinite(rate) and rate > 0):
        raise InputError("rate", rate, "a sweep rate > 0 (frequency per unit time)")
    s = math.copysign(rate, w1 - w0)
    t_end = (w1 - w0) / s
    phi_end = w0 * t_end + 0.5 * s * t_end**2
    cycles = int(phi_end / (2.0 * math.pi))
    k = np.arange(cycles + 1) * 2.0 * math.pi
    # phi(t) = 2 pi k: the root of s t^2 / 2 + w0 t - 2 pi k = 0 nearer zero
    tk = 2.0 * k / (w0 + np.sqrt(w0 * w0 + 2.0 * s * k))
    F = duffing.force

    def fun(t, y):                    # the oscillator's own field, forced at the phase phi(t)
        return duffing.rhs(0.0, y, 0.0, F * math.cos(w0 * t + 0.5 * s * t * t))

    t_eval = np.concatenate([np.linspace(tk[i], tk[i + 1], samples, endpoint=False)
                             for i in range(cycles)])
    sol = solve_ivp(fun, (0.0, float(tk[-1])), np.asarray(x0, float), method="DOP853",
                    rtol=rtol, atol=atol, t_eval=t_eval)
    peaks = np.abs(sol.y[0]).reshape(cycles, samples).max(axis=1)
    return w0 + s * tk[:-1], peaks


def ramp_jump_frequency(w: np.ndarray, peaks: np.ndarray, level: float) -> float:
    """The frequency of a ramp's jump: where the cycle peaks first cross `level` (between the two
    branches' amplitudes at the fold), linearly interpolated between the two cycles; NaN when
    they never cross."""
    above = peaks > level
    i = np.flatnonzero(above[1:] != above[:-1])
    if i.size == 0:
        return math.nan
    i = int(i[0])
    f = (level - peaks[i]) / (peaks[i + 1] - peaks[i])
    return float(w[i] + f * (w[i + 1] - w[i]))
