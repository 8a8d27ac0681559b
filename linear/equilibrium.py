"""Static equilibrium of a journal and its pads under a static load.

Equations (`tpjb.linear.bearing_model` for the DOF vector q and the generalised forces Q)
---------------------------------------------------------------------------------------
For a bearing at speed Omega [rad/s] and a static load W = (W_x, W_y) [N] applied TO the journal
(bearing frame of `tpjb.nonlinear.bearing`: a downward load W is (0, -W)), find q with

    R(q) = Q(q, 0) + (W_x, W_y, 0, ..., 0) = 0,   i.e.
    sum_k F_x,k + W_x = 0,  sum_k F_y,k + W_y = 0    the film carries the load,
    F_r,k(q) = f(xi_k)                              each pad's radial film force = its pivot load,
    M_k(q) = 0                                      each pad's film moment about its pivot vanishes,

f the pivot law (Hertz K a^{3/2} for a > 0, exactly 0 when separated). Rigid pivots lock xi_k = 0
(pivot load = F_r,k, bilateral), fixed pads lock xi and delta, a plain bearing has only (x, y).

Newton's method on the full set: J = dR/dq = -K(q) with K the central-difference stiffness of the
same film backend plus the analytic pivot stiffness (`BearingForceModel.derivative_matrices`, journal
and pad columns at 2 x 4 film evaluations per Jacobian). Steps are capped at `max_step` natural
scales (C_b for lengths, C_b/(R+t) for tilts) and globalised by backtracking on the scaled residual
norm; a trial position where a film touches (h <= 0) counts as a failed trial.

Start: the journal 0.3 C_b from the centre along the load (or `start`), the pads first solved
alone at fixed journal (second try: from the centre)
(2 unknowns per pad), then the full Newton. If that fails, continuation in the load: lambda W
with lambda rising from 0 to 1 in adaptive steps (halved on failure, down to 1/256). A warm start
(pad states given: `start`, or the previous load step) keeps its loaded pads and its parked pads
(the quasi-static history picks between a dry pad and a loaded tilt where both exist) and only
searches the tilts of pressureless pads; if it fails, the pads are started afresh.

Convergence: |sum F + W| <= tol * W_s (the Euclidean norm of the journal rows, the quantity of
the contract -- not its largest component), |F_r,k - f(xi_k)| <= tol * W_s,
|M_k| <= tol * W_s (R + t), with the load scale W_s = |W|, or for |W| below 1e-6 W_ref the
reference load W_ref = mu N L D (R/C_b)^2 (the load at Sommerfeld number 1, N = Omega / 2 pi)
times 1e-6 -- a zero load has no scale of its own.

Pad lift-off: a pad whose radial film force at zero approach is <= 0 (possible with suction,
p_cav < 0) separates from its pivot (xi_k < 0, f = 0) and floats where F_r,k = 0; the Hertz law is
C^1 at contact so Newton crosses a = 0 without special treatment; `lifted` flags those pads. A flexure
pivot carries tension (xi < 0, f < 0). A pad whose film carries no pressure at all (dF_r/dxi = 0:
an indeterminate position) is held where it is by a Levenberg term (1e-9 of the largest scaled
Jacobian diagonal entry, added to every diagonal entry), which changes no residual and slows
Newton's quadratic convergence only for DOFs a million times softer than the stiffest.

Unloaded pads (p_cav = 0). A film that cannot pull has F_r >= 0, so an equilibrium pad is either
loaded (F_r = f(xi) > 0, M = 0) or carries nothing, and a pad carries nothing only where its film
has no converging wedge at all (`BearingForceModel.dry_tilt`). Every pressureless (xi, delta) with
xi <= 0 is then an equilibrium of that pad -- its position is indeterminate -- and the end of its
loaded branch (as its load -> 0) is, for a centrally pivoted pad, the pad concentric with the
journal: a parallel film, on the edge of cavitation in every cell at once, where the film forces
have a kink (pressure on one side, none on the other). Newton left to itself converges towards
that kink (slowly: residuals of 1e-9 of the load take many steps), with the pad floated off its
pivot (xi < 0) although nothing pulls it there, and finite differences across the kink give
coefficients that depend on the step. So an unloaded pad is *parked*: seated on its pivot (xi =
0, where a pad that nothing pulls off stays) with its tilt 0.1 C_b/(R+t) inside its pressureless
range, where its equations hold identically (F_r = M = f = 0) and its film contributes exactly
nothing to K and C under any perturbation smaller than that margin; its DOFs leave Newton. A pad
is declared unloaded when its film load is below 100 tol W_s (or it sits off its pivot) and, at
zero approach just outside its pressureless range, its film moment turns it back in (the dry edge
is the stable end of its motion); parked pads that the settled journal wets again, and pressureless
pads whose dry edge is unstable, get their loaded tilt searched and are re-converged.
An offset pivot's loaded tilt can end in a fold as the journal moves away (the loaded tilt and an
unstable one merge at a finite load): Newton then stalls and the pads with a stable dry edge are
parked, lightest first (`snap`). With one loaded, centrally pivoted pad and all others parked, the
journal displacement tangential to that pad and the pad tilt enter its film only as e_t + (R+t)
delta, an exact null vector of K and C: a load with a component along it has no equilibrium with
that set of loaded pads, and the solver follows the sliding motion until another pad acquires a
loaded tilt (`slide`). With the load exactly through that pad's pivot there is no unique, smooth
equilibrium: the journal may sit anywhere on a segment of that tangent line (3 pads without
preload), or the neighbouring pads are exactly at the onset of load (4 pads LOP without preload:
the side pads concentric) and the force has a kink; an EquilibriumError says so.

Failure (`EquilibriumError`, a SimulationError): minimum film below `min_film_floor` (default 1 %
of C_b), load beyond capacity (continuation stalls) or no convergence; the message names the
bearing, speed, load, and what was reached (load fraction, residual, minimum film).

Reported quantities (`EquilibriumResult.to_dict`): eccentricity ratio e/C_b, attitude angle (from
the load direction to the journal displacement, positive in the direction of rotation), minimum
film, film and pivot loads per pad, pivot approaches and contact stiffness, peak pressure, power
loss (journal shear of the film backend), Sommerfeld number S = (R/C_b)^2 mu N L D / |W|.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from tpjb.linear.bearing_model import BearingForceModel
from tpjb.nonlinear import film
from tpjb.nonlinear.bearing import Bearing
from tpjb.nonlinear.errors import InputError, SimulationError


class EquilibriumError(SimulationError):
    """No static equilibrium: `partial` is a dict of what was reached (load fraction, q, residual)."""


@dataclass(frozen=True)
class EquilibriumResult:
    """Static equilibrium of one bearing (SI, bearing frame of `tpjb.nonlinear.bearing`).

    bearing: name; speed Omega [rad/s]; load: W applied to the journal (2,) [N]; q: DOF vector
    (n_dof,) of `BearingForceModel` (dof_names); journal: (x, y) [m]; xi, delta: pad translation [m]
    (= pivot approach) and tilt [rad] (n_pads,); film_load: F_r,k radial film force (outward on
    the pad) [N]; pivot_load: compressive pivot load [N] (the film load for rigid pivots);
    pivot_stiffness: df/da at the static load [N/m] (inf for rigid pivots); lifted: pads separated
    from the pivot; h_min: per pad [m]; peak_pressure: per pad [Pa]; power_loss: per pad [W];
    residual: the largest scaled residual (|R_i| / tolerance scale); load_residual: |sum F + W| [N];
    load_scale W_s [N]; iterations: Newton iterations (all stages); evaluations: bearing-film
    calls (all stages, Jacobians included); continuation_steps: load steps used (1 = direct;
    the suction continuation of `solve_equilibrium` adds its p_cav steps);
    film: backend name.
    """

    bearing: str
    speed: float
    load: np.ndarray
    q: np.ndarray
    dof_names: tuple
    journal: np.ndarray
    xi: np.ndarray
    delta: np.ndarray
    film_load: np.ndarray
    pivot_load: np.ndarray
    pivot_stiffness: np.ndarray
    lifted: np.ndarray
    h_min: np.ndarray
    peak_pressure: np.ndarray
    power_loss: np.ndarray
    clearance: float
    sommerfeld: float
    residual: float
    load_residual: float
    load_scale: float
    iterations: int
    evaluations: int
    continuation_steps: int
    rotation: int
    film: str

    @property
    def eccentricity(self) -> float:
        """|journal| [m]."""
        return float(math.hypot(*self.journal))

    @property
    def eccentricity_ratio(self) -> float:
        """e / C_b (set clearance)."""
        return self.eccentricity / self.clearance

    @property
    def attitude_angle(self) -> float:
        """Angle [rad] from the load direction W/|W| to the journal displacement, positive in the
        direction of rotation; NaN at zero load or zero displacement."""
        w = self.load
        if math.hypot(*w) == 0.0 or self.eccentricity == 0.0:
            return math.nan
        cross = w[0] * self.journal[1] - w[1] * self.journal[0]
        dot = w[0] * self.journal[0] + w[1] * self.journal[1]
        return float(self.rotation * math.atan2(cross, dot))

    @property
    def min_film(self) -> float:
        """Smallest film thickness over all pads [m]."""
        return float(np.min(self.h_min))

    @property
    def total_power_loss(self) -> float:
        return float(np.sum(self.power_loss))

    def to_dict(self) -> dict:
        """Plain types for JSON (NaN/inf -> None), SI units named in the keys' docstring."""
        def clean(v):
            if isinstance(v, np.ndarray):
                return [clean(x) for x in v.tolist()]
            if isinstance(v, (list, tuple)):
                return [clean(x) for x in v]
            if isinstance(v, (float, np.floating)):
                return float(v) if math.isfinite(v) else None
            if isinstance(v, (np.bool_,)):
                return bool(v)
            return v
        d = {name: clean(getattr(self, name)) for name in self.__dataclass_fields__}
        d.update(eccentricity=clean(self.eccentricity),
                 eccentricity_ratio=clean(self.eccentricity_ratio),
                 attitude_angle=clean(self.attitude_angle), min_film=clean(self.min_film),
                 total_power_loss=clean(self.total_power_loss),
                 units={"speed": "rad/s", "load": "N", "journal": "m", "xi": "m", "delta": "rad",
                        "film_load": "N", "pivot_load": "N", "pivot_stiffness": "N/m",
                        "h_min": "m", "min_film": "m", "peak_pressure": "Pa", "power_loss": "W",
                        "attitude_angle": "rad", "eccentricity": "m"})
        return d


def reference_load(bearing: Bearing, speed: float) -> float:
    """W_ref = mu N L D (R/C_b)^2 [N], the load at Sommerfeld number 1 (N = Omega/2 pi rev/s)."""
    b = bearing
    return (b.lubricant.viscosity * abs(speed) / (2 * math.pi) * b.length * b.diameter
            * (b.radius / b.set_clearance) ** 2)


def sommerfeld_number(bearing: Bearing, speed: float, load: float) -> float:
    """S = (R/C_b)^2 mu N / P, P = |W| / (L D); inf at zero load."""
    return reference_load(bearing, speed) / load if load > 0 else math.inf


# ---- Newton --------------------------------------------------------------------------------------
class _Solver:
    """Newton iterations on R(q) = Q(q) + W over a subset of the DOFs."""

    def __init__(self, system: BearingForceModel, speed: float, tol: float, max_iter: int,
                 max_step: float, jac_step: float):
        self.s = system
        self.speed = speed
        self.tol = tol
        self.max_iter = max_iter
        self.max_step = max_step
        self.jac_step = jac_step
        self.iterations = 0
        self.evaluations = 0
        n = system.n_dof
        self.rscale = np.ones(n)
        self.rscale[system.delta_index[system.delta_index >= 0]] = system.arm

    @staticmethod
    def measure(r, free):
        """Convergence measure of a scaled residual: the larger of the journal load residual's
        Euclidean norm |sum F + W| / W_s (the quantity of the contract, not its largest component)
        and the largest pad residual, over the free DOFs."""
        journal = math.hypot(r[0] if free[0] else 0.0, r[1] if free[1] else 0.0)
        pads = r[2:][free[2:]]
        return max(journal, float(np.max(np.abs(pads))) if pads.size else 0.0)

    def residual(self, q, load, w_s):
        """(scaled residual R_i / (W_s rscale_i), per-pad film output) or (None, out) at contact."""
        Q, out, status = self.s.generalized_forces(self.speed, q)
        self.evaluations += 1
        if status == film.STATUS_CONTACT or not np.all(np.isfinite(Q)):
            return None, out
        Q[0] += load[0]
        Q[1] += load[1]
        return Q / (w_s * self.rscale), out

    def settle(self, q, load, w_s, free):
        """Pure Newton first; if it fails, the pseudo-transient start (dt0 = 0) from the same q.
        Returns (q, converged, max scaled residual) as `newton`."""
        q1, ok, norm = self.newton(q, load, w_s, free)
        if not ok:
            q1, ok, norm = self.newton(q, load, w_s, free, 0.0)
        return q1, ok, norm

    def newton(self, q, load, w_s, free, dt0=None):
        """Pseudo-transient Newton on the DOFs where `free` (bool mask).

        Each step solves (C / dt + K) dq = R(q) (implicit Euler of the zero-mass motion
        C qdot = Q + W, whose rest points are the equilibria; C, K the damping and stiffness of
        the film plus pivots). dt grows by switched evolution relaxation, dt <- dt |R_old| / |R_new|,
        so the iteration follows the physical motion into the stable equilibrium (a tilting pad
        has, besides its loaded tilt, an unloaded tilt with a diverging film and no pressure; a
        plain Newton start can fall into it) and becomes Newton's method (dt -> inf, quadratic
        convergence) near it. dt0 = None: pure Newton (dt = inf) with backtracking; dt0 = 0: first
        dt = 0.1 min_i C_ii / |K_ii| (the fastest relaxation time of the free DOFs / 10), so the first
        steps follow the motion even where K is indefinite.
        Returns (q, converged, max scaled residual)."""
        q = q.copy()
        r, _ = self.residual(q, load, w_s)
        if r is None:
            return q, False, math.inf
        sc = self.s.scale
        rs = self.rscale[free]
        dt = math.inf if dt0 is None else dt0
        fails = 0
        for _ in range(self.max_iter):
            worst = self.measure(r, free)
            if worst <= self.tol:
                return q, True, worst
            self.iterations += 1
            try:
                K, C = self.s.derivative_matrices(self.speed, q, rel_step=self.jac_step,
                                                  velocity=math.isfinite(dt))
            except SimulationError:                # a perturbation touched: no Jacobian here
                return q, False, worst
            self.evaluations += (4 if math.isfinite(dt) else 2) * len(self.s._groups())
            A = K[np.ix_(free, free)]
            if dt == 0.0:                          # automatic first step: C/dt dominates K
                ck = np.abs(np.diag(C)[free]) / np.maximum(np.abs(np.diag(K)[free]), 1e-300)
                ck = ck[ck > 0]
                dt = 0.1 * float(np.min(ck)) if ck.size else 1.0 / self.speed
            if math.isfinite(dt):
                A = A + C[np.ix_(free, free)] / dt
            A = A * (sc[free][None, :] / (w_s * rs[:, None]))       # scaled: dR/dz
            d = np.abs(np.diag(A))
            A[np.diag_indices_from(A)] += np.where(np.diag(A) < 0, -1.0, 1.0) * 1e-9 * max(
                float(d.max()), 1e-300)               # Levenberg guard for pressureless pads
            try:
                dz = np.linalg.solve(A, r[free])
            except np.linalg.LinAlgError:
                return q, False, worst
            if not np.all(np.isfinite(dz)):
                return q, False, worst
            big = float(np.max(np.abs(dz)))
            if big > self.max_step:
                dz *= self.max_step / big
            norm = float(np.linalg.norm(r[free]))
            alpha = 1.0
            accepted = False
            while alpha >= 1.0 / 1024:
                trial = q.copy()
                trial[free] += alpha * dz * sc[free]
                rt, _ = self.residual(trial, load, w_s)
                if rt is not None:
                    nt = float(np.linalg.norm(rt[free]))
                    ok = nt < (1 - 1e-4 * alpha) * norm if not math.isfinite(dt) else nt < 2 * norm
                    if ok:
                        accepted = True
                        break
                if math.isfinite(dt):
                    break
                alpha *= 0.5
            if not accepted:
                fails += 1
                if not math.isfinite(dt) or fails > 8:
                    return q, False, worst
                dt *= 0.25
                continue
            if math.isfinite(dt):
                dt = dt * min(max(norm / max(nt, 1e-300), 0.2), 10.0)
                if dt * self.speed > 1e10:
                    dt = math.inf
            q, r = trial, rt
        worst = self.measure(r, free)
        return q, worst <= self.tol, worst


def _seat_pads(sysm: BearingForceModel, speed: float, q: np.ndarray, out=None) -> np.ndarray:
    """Pad translations xi_k = f^-1(F_r,k): the approach each pivot takes under its pad's current
    film load (Hertz: (F_r/K)^(2/3); flexure: F_r/k); pads with F_r <= 0 keep xi. Newton on
    F_r(xi) - f(xi), a decreasing concave function for a Hertz pivot, then converges monotonically
    instead of overshooting from the zero-stiffness contact point."""
    q = q.copy()
    if sysm.law_code == 2 or not np.any(sysm.xi_index >= 0):
        return q
    if out is None:
        out, status = sysm.film(speed, q)
        if status == film.STATUS_CONTACT:
            return q
    for k, i in enumerate(sysm.xi_index):
        fr = out[k, film.OUT_FR]
        if i < 0 or not fr > 0:
            continue
        q[i] = (fr / sysm.law_coeff) ** (2.0 / 3.0) if sysm.law_code == 0 else fr / sysm.law_coeff
    return q


# ---- unloaded pads -------------------------------------------------------------------------------
PARK_MARGIN = 0.1      # tilt margin inside the pressureless range, in units of C_b / (R + t)
EDGE_PROBE = 1e-3      # tilt probe just outside it (stability of the dry edge), same units


def _park(sysm: BearingForceModel, speed: float, q: np.ndarray, pads) -> tuple[np.ndarray, np.ndarray]:
    """Seat the pads `pads` (indices) on their pivots (xi = 0) with a tilt PARK_MARGIN inside their
    pressureless range (`BearingForceModel.dry_tilt`). Returns (q, parked bool[n_pads]): a pad counts
    as parked only if its film is then exactly pressureless (F_r = M = F_x = F_y = 0)."""
    q = q.copy()
    s = float(sysm.bearing.rotation)
    margin = PARK_MARGIN * sysm.clearance / sysm.arm
    for k in pads:
        if sysm.xi_index[k] >= 0:
            q[sysm.xi_index[k]] = 0.0
        q[sysm.delta_index[k]] = sysm.dry_tilt(q, k) - s * margin
    out, _ = sysm.film(speed, q)                 # per pad: a touching pad has NaN forces
    parked = np.zeros(sysm.n_pads, dtype=bool)
    idx = np.asarray(list(pads), dtype=np.int64)
    forces = out[idx][:, [film.OUT_FR, film.OUT_M, film.OUT_FX, film.OUT_FY]]
    parked[idx[np.all(forces == 0.0, axis=1)]] = True
    return q, parked


def _unloaded(sysm: BearingForceModel, speed: float, q: np.ndarray, w_s: float, tol: float,
              exclude: np.ndarray, any_load: bool = False) -> np.ndarray:
    """Pads of a converged q that carry (almost) nothing and have no loaded equilibrium on their pivot.

    Only with p_cav = 0 (a film that cannot pull): a pad whose film load is below 100 tol W_s, or
    that sits off its pivot (xi < 0, which only a zero film load allows), is tested at zero approach
    (xi = 0) just outside its pressureless range (tilt EDGE_PROBE C_b/(R+t) into the wedge): if its
    film moment there turns it back into that range (s M <= 0, s the rotation sign) or the film is
    still pressureless, the dry edge is the stable end of its motion and the pad is unloaded. A pad
    whose moment turns it into the wedge has a loaded tilt and is left to Newton. any_load: test
    every pad whatever its load (the candidates for a snap off a folded loaded tilt). Returns
    bool[n_pads].
    """
    n = sysm.n_pads
    res = np.zeros(n, dtype=bool)
    if sysm.bearing.film_cavitation_pressure != 0.0 or not np.any(sysm.delta_index >= 0):
        return res
    out, status = sysm.film(speed, q)
    if status == film.STATUS_CONTACT:
        return res
    xi, _ = sysm.pad_positions(q)
    cand = [k for k in range(n) if sysm.delta_index[k] >= 0 and not exclude[k]
            and (any_load or out[k, film.OUT_FR] <= 100.0 * tol * w_s or xi[k] < 0.0)]
    if not cand:
        return res
    s = float(sysm.bearing.rotation)
    probe = q.copy()
    for k in cand:
        if sysm.xi_index[k] >= 0:
            probe[sysm.xi_index[k]] = 0.0
        probe[sysm.delta_index[k]] = sysm.dry_tilt(probe, k) + s * EDGE_PROBE * sysm.clearance / sysm.arm
    po, _ = sysm.film(speed, probe)              # pads are independent: a pad that touches at
    for k in cand:                               # zero approach (NaN forces) is not unloaded
        res[k] = po[k, film.OUT_FR] == 0.0 or s * po[k, film.OUT_M] <= 0.0
    return res


def _free_mask(sysm: BearingForceModel, parked: np.ndarray) -> np.ndarray:
    """DOF mask of everything but the parked pads' DOFs."""
    free = np.ones(sysm.n_dof, dtype=bool)
    for k in np.flatnonzero(parked):
        for idx in (sysm.xi_index[k], sysm.delta_index[k]):
            if idx >= 0:
                free[idx] = False
    return free


def _start_pads(sysm: BearingForceModel, speed: float, q: np.ndarray, step: float = 0.05,
                max_steps: int = 60, refine: int = 30, pads: np.ndarray | None = None) -> np.ndarray:
    """Pads near their *stable* loaded equilibrium at fixed journal (the start of Newton).

    A pivoted pad's film moment M(delta) has, besides the loaded root where M falls through zero
    (dM/ddelta < 0: a stable tilt), an unloaded range of tilts where the film diverges everywhere
    and M = F_r = 0 identically; Newton from delta = 0 can converge there. So each pad's tilt is
    moved in the direction of its moment (the way the pad would rotate) in steps of
    `step` C_b/(R+t) until M changes sign, with xi re-seated on the pivot at every step; the
    bracket is then narrowed by regula falsi (Illinois). All pads move together (one film
    evaluation per step). pads: bool[n_pads], the pads whose tilt is searched (default: all).
    Returns the new q (pads with a locked tilt are only seated)."""
    q = _seat_pads(sysm, speed, q)
    di = sysm.delta_index
    tilt = np.flatnonzero((di >= 0) & (True if pads is None else pads))
    if tilt.size == 0:
        return q
    h0 = step * sysm.clearance / sysm.arm

    def moments(qq):
        out, status = sysm.film(speed, qq)
        return out, status

    out, status = moments(q)
    if status == film.STATUS_CONTACT:
        return q
    # Pads without any pressure: tilt towards the converging wedge (ccw for rotation +1) until the
    # film carries load; a pad that cannot be loaded stays at the edge of its pressureless range
    # (the limit of the loaded branch as its load -> 0).
    dry = np.flatnonzero(out[tilt, film.OUT_FR] == 0.0)
    if dry.size:
        dstep = sysm.bearing.rotation * h0
        for _ in range(max_steps):
            trial = q.copy()
            trial[di[tilt[dry]]] += dstep
            o2, st2 = moments(trial)
            if st2 == film.STATUS_CONTACT:
                break
            wet = o2[tilt[dry], film.OUT_FR] > 0.0
            q[di[tilt[dry[~wet]]]] = trial[di[tilt[dry[~wet]]]]
            keep = wet & (o2[tilt[dry], film.OUT_M] * sysm.bearing.rotation > 0.0)
            q[di[tilt[dry[keep]]]] = trial[di[tilt[dry[keep]]]]
            late = dry[wet & ~keep]               # stepped over a narrow loaded window?
            for frac in np.linspace(0.0625, 0.9375, 15):
                if late.size == 0:
                    break
                t2 = q.copy()
                t2[di[tilt[late]]] += frac * dstep
                o3, st3 = moments(t2)
                if st3 == film.STATUS_CONTACT:
                    break
                hit = (o3[tilt[late], film.OUT_FR] > 0.0) & (
                    o3[tilt[late], film.OUT_M] * sysm.bearing.rotation > 0.0)
                q[di[tilt[late[hit]]]] = t2[di[tilt[late[hit]]]]
                late = late[~hit]
            dry = dry[~wet]
            if dry.size == 0:
                break
        q = _seat_pads(sysm, speed, q)
        out, status = moments(q)
        if status == film.STATUS_CONTACT:
            return q
    m0 = out[tilt, film.OUT_M].copy()
    direction = np.where(m0 >= 0.0, 1.0, -1.0)
    lo = q[di[tilt]].copy()                       # last tilt with the starting sign
    m_lo = m0.copy()
    hi = lo.copy()
    m_hi = m0.copy()
    found = m0 == 0.0
    h = np.full(tilt.size, h0)
    for _ in range(max_steps):
        if np.all(found):
            break
        trial = q.copy()
        cand = np.where(found, hi, lo + direction * h)
        trial[di[tilt]] = cand
        out, status = moments(trial)
        if status == film.STATUS_CONTACT:
            h = np.where(found, h, 0.5 * h)
            continue
        m = out[tilt, film.OUT_M]
        crossed = ~found & (np.sign(m) != np.sign(m0)) & (m != 0.0)
        hi = np.where(crossed, cand, hi)
        m_hi = np.where(crossed, m, m_hi)
        dried = ~found & (m == 0.0)               # ran into the pressureless range: stop at its edge
        hi = np.where(dried, lo, hi)
        m_hi = np.where(dried, m_lo, m_hi)
        found |= dried
        moved = ~found & ~crossed
        lo = np.where(moved, cand, lo)
        m_lo = np.where(moved, m, m_lo)
        found |= crossed
        q = _seat_pads(sysm, speed, trial, out)
        q[di[tilt]] = np.where(found, lo, cand)
    if not np.all(found):
        return q
    side = np.zeros(tilt.size)
    for _ in range(refine):                       # Illinois regula falsi on every pad at once
        den = m_hi - m_lo
        mid = np.where(den != 0.0, hi - m_hi * (hi - lo) / np.where(den != 0, den, 1.0),
                       0.5 * (lo + hi))
        trial = q.copy()
        trial[di[tilt]] = mid
        out, status = moments(trial)
        if status == film.STATUS_CONTACT:
            break
        m = out[tilt, film.OUT_M]
        same_lo = np.sign(m) == np.sign(m_lo)
        lo = np.where(same_lo, mid, lo)
        m_lo = np.where(same_lo, m, np.where(side == 1, 0.5 * m_lo, m_lo))
        hi = np.where(~same_lo, mid, hi)
        m_hi = np.where(~same_lo, m, np.where(side == -1, 0.5 * m_hi, m_hi))
        side = np.where(same_lo, -1, 1)
        q = _seat_pads(sysm, speed, trial, out)
        if np.all(np.abs(hi - lo) < 1e-6 * h0):
            break
    return q


def _as_load(load) -> np.ndarray:
    try:
        w = np.asarray(load, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InputError("load", load, "a static load vector (W_x, W_y) [N]") from None
    if w.shape != (2,) or not np.all(np.isfinite(w)):
        raise InputError("load", load, "a finite static load vector (W_x, W_y) [N]")
    return w


CAVITATION_STEPS = (0.0, 0.25, 0.5, 0.75)     # fractions of p_cav for the suction continuation
# Continuation to an unbounded film (p_cav = -inf): finite bounds a decade apart [Pa, gauge]. Each
# lets the film pull harder than the one before; once no cell of the solution reaches the bound,
# the bounded and the unbounded problems have the same solution, so the last step is the start of
# the unbounded solve (film pressures of the reference bearings stay within +-1e7 Pa).
UNBOUNDED_STEPS = (0.0, -1e4, -1e5, -1e6, -1e7)


def solve_equilibrium(bearing: Bearing, speed: float, load, *, film_backend=None,
                      system: BearingForceModel | None = None, tol: float = 1e-9,
                      min_film_floor: float | None = None, max_iter: int = 40,
                      max_step: float = 0.3, jac_step: float = 1e-5,
                      start: np.ndarray | None = None,
                      pad_gravity: float = 0.0) -> EquilibriumResult:
    """Static equilibrium of `bearing` at `speed` [rad/s, > 0] under `load` (W_x, W_y) [N] on the journal.

    film_backend: a backend of `tpjb.linear.bearing_model` (default: the compiled 1-D film), or
    system: a prepared BearingForceModel (reused between calls, e.g. in speed sweeps). tol: scaled
    residual bound (module docstring). min_film_floor [m]: default 0.01 C_b. max_step: Newton step
    cap in natural scales; jac_step: relative central-difference step of the Jacobian. start: a DOF
    vector to start from (e.g. the previous speed's q). pad_gravity [m/s^2]: include each pad's
    own weight (`tpjb.linear.bearing_model`, W_r,k; default 0 = off; a given `system` carries its
    own). Raises InputError for bad input and EquilibriumError when no equilibrium is found.

    Film suction (p_cav < 0) without a start: if the direct solve fails, continuation in
    the cavitation pressure, p_cav x (0, 0.25, 0.5, 0.75, 1), each step warm-started from the one
    before (`CAVITATION_STEPS`); for an unbounded film (p_cav = -inf) through the finite bounds
    `UNBOUNDED_STEPS`, then -inf. A cold start is hard there because a pad pulled by suction lifts
    off its pivot and floats, an equilibrium Newton cannot find from a seated pad; the p_cav = 0
    solution is a seated one next to it. The intermediate steps use `film_backend` (a given
    `system` only for the last one: they only provide its start).
    """
    kwargs = dict(film_backend=film_backend, tol=tol, min_film_floor=min_film_floor,
                  max_iter=max_iter, max_step=max_step, jac_step=jac_step, pad_gravity=pad_gravity)
    try:
        return _solve_equilibrium(bearing, speed, load, system=system, start=start, **kwargs)
    except EquilibriumError:
        p_cav = bearing.film_cavitation_pressure if isinstance(bearing, Bearing) else 0.0
        if not (start is None and p_cav < 0):
            raise
    steps = tuple(f * p_cav for f in CAVITATION_STEPS) if math.isfinite(p_cav) else UNBOUNDED_STEPS
    q = None
    bounded = dataclasses.replace(bearing.model, cavitation="bounded")   # the steps' finite bounds
    for p in steps:
        lub = dataclasses.replace(bearing.lubricant, cavitation_pressure=p)
        step = dataclasses.replace(bearing, lubricant=lub, model=bounded)
        q = _solve_equilibrium(step, speed, load, start=q, **kwargs).q
    res = _solve_equilibrium(bearing, speed, load, system=system, start=q, **kwargs)
    return dataclasses.replace(res, continuation_steps=res.continuation_steps + len(steps))


def _solve_equilibrium(bearing: Bearing, speed: float, load, *, film_backend=None,
                       system: BearingForceModel | None = None, tol: float = 1e-9,
                       min_film_floor: float | None = None, max_iter: int = 40,
                       max_step: float = 0.3, jac_step: float = 1e-5,
                       start: np.ndarray | None = None,
                       pad_gravity: float = 0.0) -> EquilibriumResult:
    """One solve of `solve_equilibrium` (same arguments), without the suction continuation."""
    if not isinstance(bearing, Bearing):
        raise InputError("bearing", bearing, "a tpjb.nonlinear.bearing.Bearing")
    if not (isinstance(speed, (int, float, np.floating)) and math.isfinite(speed) and speed > 0):
        raise InputError("speed", speed, "a finite shaft speed > 0 rad/s (a static film needs "
                         "rotation)")
    w = _as_load(load)
    if not (0 < tol < 1e-3):
        raise InputError("tol", tol, "0 < tol < 1e-3")
    sysm = system if system is not None else BearingForceModel(bearing, film_backend, pad_gravity)
    if sysm.bearing is not bearing:
        raise InputError("system", system, "a BearingForceModel of the same bearing")
    floor = 0.01 * bearing.set_clearance if min_film_floor is None else float(min_film_floor)
    w_abs = float(math.hypot(*w))
    w_ref = reference_load(bearing, speed)
    w_s = w_abs if w_abs >= 1e-6 * w_ref else 1e-6 * w_ref
    solver = _Solver(sysm, float(speed), tol, max_iter, max_step, jac_step)
    calls0 = sysm.film_calls
    n = sysm.n_dof
    pads_only = np.ones(n, dtype=bool)
    pads_only[:2] = False

    def describe():
        return (f"bearing {bearing.name!r} at {speed:.6g} rad/s ({speed / (2 * math.pi):.6g} Hz) under load "
                f"({w[0]:.6g}, {w[1]:.6g}) N")

    def attempt(q0, lam, shift=True):
        if shift and lam > 0 and w_abs > 0 and q0[0] == 0.0 and q0[1] == 0.0:
            # A centred journal can be a degenerate start (zero-preload centred pads: parallel
            # films, no pressure, K = 0): start 0.3 C_b along the load instead.
            q0 = q0.copy()
            q0[:2] = 0.3 * bearing.set_clearance * w / w_abs
        # Pads unloaded at the start (a previous load step or speed) stay parked: the quasi-static
        # history decides between a pad's dry state and a loaded tilt where both exist (an offset
        # pivot's loaded tilt can end in a fold, from which the pad snaps to its dry edge).
        # A warm start (pad states given) keeps its loaded pads as they are and searches only the
        # tilts of pressureless ones: re-seating a loaded pad on a pivot softer than its film at
        # a new tilt (`_start_pads`) can throw it far off (a fixed-point step that diverges).
        none = np.zeros(sysm.n_pads, dtype=bool)
        warm = bool(np.any(q0[2:] != 0))
        pre = _unloaded(sysm, float(speed), q0, w_s, tol, none) if warm else none
        if np.any(pre):
            q0, pre = _park(sysm, float(speed), q0, np.flatnonzero(pre))
        search = ~pre
        if warm:
            o0, st0 = sysm.film(float(speed), q0)
            if st0 != film.STATUS_CONTACT:
                search &= o0[:, film.OUT_FR] == 0.0
        qa = _start_pads(sysm, float(speed), q0, pads=search) if np.any(search) else q0.copy()
        parked = _unloaded(sysm, float(speed), qa, w_s, tol, pre)
        if np.any(parked):
            qa, parked = _park(sysm, float(speed), qa, np.flatnonzero(parked))
        parked |= pre
        free = _free_mask(sysm, parked)
        if np.any(pads_only & free):
            qp, okp, _ = solver.newton(qa, lam * w, w_s, pads_only & free)
            if okp:
                qa = qp
        qb, ok, norm = solver.settle(qa, lam * w, w_s, free)
        if not ok:
            qb, ok, norm, parked = snap(qa, lam, parked)
        if not ok:
            qb, ok, norm, parked = slide(qa, lam, parked)
        if not ok and warm:
            return attempt(np.concatenate([q0[:2], np.zeros(n - 2)]), lam, shift)
        if ok:
            qb, ok, norm = settle_unloaded(qb, lam, parked)
        return qb, ok, norm

    def slide(qa, lam, parked):
        # One loaded, centrally pivoted pad k with all the others pressureless: its film depends on
        # the journal's displacement tangential to it, e_t, and its tilt only through
        # e_t + (R + t) delta_k, so that combination is an exact null vector of the stiffness
        # AND the damping (the squeeze term has the same form), and the Jacobian is singular. A
        # load with a component along it has no equilibrium with this set of loaded pads: the
        # journal slides (the pad following) until a pressureless pad acquires a loaded tilt.
        # Follow that motion: step along the null vector, in the direction of the unbalanced force,
        # until a parked pad's dry edge turns unstable (`_unloaded`), then release it and Newton.
        free = _free_mask(sysm, parked)
        if np.all(free[2:]) and not np.any(parked):
            return qa, False, math.inf, parked
        try:
            K, _ = sysm.derivative_matrices(float(speed), qa, rel_step=jac_step, velocity=False)
        except SimulationError:
            return qa, False, math.inf, parked
        sc = sysm.scale[free]
        A = K[np.ix_(free, free)] * (sc[None, :] / solver.rscale[free][:, None])
        _, sv, vt = np.linalg.svd(A)
        if not sv[-1] <= 1e-8 * sv[0]:
            return qa, False, math.inf, parked
        r, _ = solver.residual(qa, lam * w, w_s)
        if r is None:
            return qa, False, math.inf, parked
        # Direction: along the unbalanced load on the journal (the journal rows of the null
        # vector; the pad rows may carry unconverged moments that do not drive the slide).
        v = vt[-1] * (1.0 if float(vt[-1][:2] @ r[:2]) >= 0 else -1.0)
        q = qa.copy()
        for _ in range(200):
            trial = q.copy()
            trial[free] += 0.02 * v * sc
            _, status = sysm.film(float(speed), trial)
            if status == film.STATUS_CONTACT:
                break
            still = _unloaded(sysm, float(speed), trial, w_s, tol, ~parked, any_load=True)
            q = trial
            release = parked & ~still
            if np.any(release):
                keep = parked & ~release
                q = _start_pads(sysm, float(speed), q, pads=release)
                fr = _free_mask(sysm, keep)
                q1, ok, norm = solver.settle(q, lam * w, w_s, fr)
                return (q1, True, norm, keep) if ok else (qa, False, norm, parked)
        return qa, False, math.inf, parked

    def snap(qa, lam, parked):
        # A loaded tilt of an offset-pivot pad can end in a fold as the journal moves away: the
        # pad then snaps to its dry edge and Newton, following the vanished branch, stalls. Try
        # parking the pads whose dry edge is stable, lightest film load first, one more at a time.
        out, status = sysm.film(float(speed), qa)
        if status == film.STATUS_CONTACT:
            return qa, False, math.inf, parked
        cand = _unloaded(sysm, float(speed), qa, w_s, tol, parked, any_load=True)
        order = [k for k in np.argsort(out[:, film.OUT_FR]) if cand[k]]
        trial_parked = parked.copy()
        q, ok, norm = qa, False, math.inf
        for k in order:
            qk, now = _park(sysm, float(speed), q, [k])
            if not now[k]:
                continue
            trial_parked |= now
            q = qk
            free = _free_mask(sysm, trial_parked)
            q1, ok, norm = solver.settle(q, lam * w, w_s, free)
            if ok:
                return q1, True, norm, trial_parked
        return qa, False, norm, parked

    def settle_unloaded(q, lam, parked):
        # Unloaded pads (p_cav = 0, `_unloaded`): seated on their pivots inside their pressureless
        # range and taken out of Newton (their equations then hold identically, F_r = M = f = 0),
        # the rest re-converged. A parked pad that the settled journal wets again, and a free pad
        # left without pressure whose dry edge is unstable (its moment turns it into the wedge:
        # it has a loaded tilt; pressureless pads do not feel the journal move, so Newton alone
        # never finds it), get their loaded tilt searched (`_start_pads`), once each.
        parked = parked.copy()
        tried = np.zeros(sysm.n_pads, dtype=bool)
        tilting = sysm.delta_index >= 0
        ok, norm = True, 0.0
        for _ in range(2 * sysm.n_pads + 1):
            out, status = sysm.film(float(speed), q)
            if status == film.STATUS_CONTACT:
                break
            fr = out[:, film.OUT_FR]
            wet = parked & (fr != 0.0)
            again = np.zeros(sysm.n_pads, dtype=bool)
            q_before = q
            if np.any(wet):                      # re-park where the dry edge is still stable
                stable = wet & _unloaded(sysm, float(speed), q, w_s, tol, ~wet, any_load=True)
                if np.any(stable):
                    q, again = _park(sysm, float(speed), q, np.flatnonzero(stable))
                    wet &= ~again
            new = _unloaded(sysm, float(speed), q, w_s, tol, parked)
            restart = ((tilting & (fr == 0.0) & ~parked & ~new) | wet) & ~tried
            if not np.any(new) and not np.any(restart) and not np.any(again):
                break
            if np.any(new):
                q, now = _park(sysm, float(speed), q, np.flatnonzero(new))
                parked |= now
                if not np.any(now) and not np.any(restart) and not np.any(again):
                    break
            if np.any(restart):
                parked &= ~restart
                tried |= restart
                q = _start_pads(sysm, float(speed), q, pads=restart)
            free = _free_mask(sysm, parked)
            q1, ok, norm = solver.settle(q, lam * w, w_s, free)
            if not ok and np.any(again) and not np.any(tried & again):
                # Re-parked pads the journal cannot settle without: search their loaded tilts
                # instead (once), from the state before the re-park.
                parked &= ~again
                tried |= again
                q = _start_pads(sysm, float(speed), q_before, pads=again)
                free = _free_mask(sysm, parked)
                q1, ok, norm = solver.settle(q, lam * w, w_s, free)
            if not ok:
                return q1, False, norm
            q = q1
        out, status = sysm.film(float(speed), q)
        if status == film.STATUS_CONTACT or np.any(parked & (out[:, film.OUT_FR] != 0.0)):
            return q, False, norm                # did not settle: a parked pad is wet
        return q, ok, norm

    q0 = np.zeros(n) if start is None else np.asarray(start, dtype=float).copy()
    if q0.shape != (n,):
        raise InputError("start", start, f"a DOF vector of length {n} ({sysm.dof_names})")
    q, ok, norm = attempt(q0, 1.0)
    if not ok and start is None:                 # second start: the centred journal
        q, ok, norm = attempt(q0, 1.0, shift=False)
    steps = 1
    if not ok:                                   # continuation in the load
        q_c, ok0, norm = attempt(np.zeros(n), 0.0)
        lam, dlam, steps = 0.0, 0.25, 1
        if not ok0:
            raise EquilibriumError(f"{describe()}: no equilibrium even at zero load "
                                   f"(scaled residual {norm:.3g})", partial={"fraction": 0.0})
        while lam < 1.0:
            target = min(1.0, lam + dlam)
            q_t, ok_t, norm = attempt(q_c, target)
            steps += 1
            if ok_t:
                q_c, lam = q_t, target
                dlam = min(2 * dlam, 0.5)
            else:
                dlam *= 0.5
                if dlam < 1.0 / 256:
                    _, out = solver.residual(q_c, lam * w, w_s)
                    hmin = float(np.min(out[:, film.OUT_HMIN]))
                    raise EquilibriumError(
                        f"{describe()}: no equilibrium beyond {100 * lam:.3g} % of the load "
                        f"(|W| = {lam * w_abs:.6g} N reached, e/C_b = "
                        f"{math.hypot(q_c[0], q_c[1]) / bearing.set_clearance:.4g}, h_min = "
                        f"{hmin:.4g} m): load beyond capacity or Newton failure",
                        partial={"fraction": lam, "q": q_c, "h_min": hmin})
        q, ok = q_c, True
    r, out = solver.residual(q, w, w_s)
    hmin = float(np.min(out[:, film.OUT_HMIN]))
    if hmin < floor:
        raise EquilibriumError(f"{describe()}: minimum film {hmin:.4g} m below the floor "
                               f"{floor:.4g} m (e/C_b = {math.hypot(q[0], q[1]) / bearing.set_clearance:.4g})",
                               partial={"fraction": 1.0, "q": q, "h_min": hmin})
    wet = np.any(out[:, [film.OUT_FR, film.OUT_M, film.OUT_FX, film.OUT_FY]] != 0.0, axis=1)
    if w_abs > 0 and int(np.sum(wet)) == 1 and sysm.delta_index[int(np.argmax(wet))] >= 0:
        k = int(np.argmax(wet))
        raise EquilibriumError(
            f"{describe()}: no unique, smooth equilibrium: pad {k} alone carries the load (every "
            f"other pad's film is pressureless), so the load passes through its pivot and no film "
            f"resists the journal moving along that pad's tangent (pad {k}'s film depends on that "
            f"displacement and its tilt only through e_t + (R + t) delta): either the journal "
            f"position along it is indeterminate (a segment of equilibria, e.g. 3 pads without "
            f"preload) or the neighbouring pads are exactly at the onset of load (e.g. concentric "
            f"zero-preload pads beside the loaded one) and the bearing force has a kink there, "
            f"so no stiffness exists. Add preload or move the load off the pivot.",
            partial={"fraction": 1.0, "q": q, "h_min": hmin, "pad": k})
    solver.evaluations = sysm.film_calls - calls0
    return _result(sysm, float(speed), w, w_s, q, r, out, solver, steps)


def _result(sysm, speed, w, w_s, q, r, out, solver, steps) -> EquilibriumResult:
    b = sysm.bearing
    xi, delta = sysm.pad_positions(q)
    fr = out[:, film.OUT_FR].copy()
    if sysm.law_code == 2 or b.kind != "tilting":         # rigid pivot / locked pad: reaction
        pivot_load = fr.copy()
        kp = np.full(sysm.n_pads, math.inf)
        lifted = np.zeros(sysm.n_pads, dtype=bool)
    else:
        pivot_load, kp = sysm.pivot(xi)
        lifted = xi < 0.0                    # parked unloaded pads sit at xi = 0: on the pivot
    j, p = sysm.states(q)
    det = sysm.backend.details(speed, j.copy(), p.copy())
    load_res = math.hypot(out[:, film.OUT_FX].sum() + w[0], out[:, film.OUT_FY].sum() + w[1])
    w_abs = float(math.hypot(*w))
    return EquilibriumResult(
        bearing=b.name, speed=speed, load=w.copy(), q=q.copy(), dof_names=tuple(sysm.dof_names),
        journal=q[:2].copy(), xi=xi, delta=delta, film_load=fr, pivot_load=pivot_load,
        pivot_stiffness=kp, lifted=lifted, h_min=out[:, film.OUT_HMIN].copy(),
        peak_pressure=np.asarray(det["peak_pressure"], dtype=float),
        power_loss=np.asarray(det["power_loss"], dtype=float), clearance=b.set_clearance,
        sommerfeld=sommerfeld_number(b, speed, w_abs), residual=float(np.max(np.abs(r))),
        load_residual=float(load_res), load_scale=float(w_s), iterations=solver.iterations,
        evaluations=solver.evaluations, continuation_steps=steps, rotation=b.rotation,
        film=getattr(sysm.backend, "name", type(sysm.backend).__name__))
