"""Bearing-only transient runs: case -> system -> static equilibrium -> run.

tpjb.nonlinear does not import tpjb.linear, so the "start from the static equilibrium" step lives
here. The start is the linear static equilibrium (`tpjb.linear.equilibrium.solve_equilibrium`,
Newton on the same film, pivot and pad laws), mapped into the transient state vector (journal x, y;
each pad's xi, delta; velocities 0). The transient also carries each pad's own weight, which the
static solution leaves out (14 N per pad against pivot loads of kN at the Table-1 point), so a
short damped settle without the rotating load follows; it is declared converged when journal and
pad positions change by less than `settle_tol` (fraction of C_b) over one revolution. The
difference between the linear equilibrium and the settled state is reported
(`info["linear_vs_settled"]`, fraction of C_b). If the linear solve fails, the settle starts from
the journal 0.2 C_b along the load.

    table1_system(rotating_load=0.0, speed=None, cells=None, case="table1_bearing") -> BearingSystem
    static_equilibrium(system, settle_tol=1e-7, max_revolutions=60, integrator="reference")
        -> (y0, info)
    orbit_from_equilibrium(system, integrator="reference", revolutions=..., **run_orbit kwargs)
        -> TransientResult
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.integrate import Tolerance
from tpjb.nonlinear.runs import run_orbit
from tpjb.nonlinear.system import BearingSystem

_EQ_CACHE: dict = {}


def bearing_case(case="table1_bearing"):
    """(case object, bearing name, Bearing) of a bearing-only case with exactly one bearing;
    `case` a case name or path or a run request (`request.RunRequest`: its changes applied)."""
    from tpjb.validation.pipeline.request import as_request

    req = as_request(case)
    c = req.changed
    if getattr(c, "kind", None) != "bearing":
        raise InputError("case", req.name, "a bearing-only case (kind = 'bearing')")
    names = list(c.bearings)
    if len(names) != 1:
        raise InputError("case", req.name, f"a case with one bearing (has {names})")
    return c, names[0], c.bearings[names[0]]


def table1_system(rotating_load: float = 0.0, speed: float | None = None,
                  cells: int | None = None, case="table1_bearing") -> BearingSystem:
    """Bearing-only system of a bearing case (name, path or run request): its journal mass and static load, `speed` [rad/s]
    (default the case speed), rotating load amplitude [N], `cells` per pad (default the case's)."""
    c, name, bearing = bearing_case(case)
    op = c.operating
    return BearingSystem(bearing, op.journal_masses[name], op.static_loads[name],
                         op.speed if speed is None else speed, rotating_load, cells=cells)


def _initial_guess(system: BearingSystem) -> np.ndarray:
    """Journal displaced 0.2 C_b along the static load; pads at rest."""
    y = np.zeros(system.layout.size)
    w = np.asarray(system.static_load)
    norm = float(np.hypot(*w))
    if norm > 0:
        y[:2] = 0.2 * system.block.clearance * w / norm
    return y


def linear_equilibrium_state(system: BearingSystem) -> np.ndarray | None:
    """Transient state vector at the linear static equilibrium, or None if it cannot be found."""
    try:
        from tpjb.linear.equilibrium import solve_equilibrium
    except ImportError:
        return None
    try:
        eq = solve_equilibrium(system.bearing, system.speed, system.static_load)
    except Exception:  # no equilibrium (or the linear module changed): fall back to the settle
        return None
    y = np.zeros(system.layout.size)
    y[:2] = eq.journal
    pads = system.layout.pads(y)
    pads[:, 0] = eq.xi
    pads[:, 1] = eq.delta
    return y


def static_equilibrium(system: BearingSystem, settle_tol: float = 1e-7,
                       max_revolutions: int = 60,
                       integrator: str = "reference") -> tuple[np.ndarray, dict]:
    """Static equilibrium state y0 (velocities ~ 0) of `system` without its rotating load.

    Damped settle of the transient (module docstring) on the integrator path `integrator`
    (`tpjb.nonlinear.integrate.INTEGRATORS`); cached per (bearing, mass, load, speed, cells,
    pad gravity, integrator). info: revolutions, change (fraction of C_b), residual (max
    |acceleration| scaled by C_b Omega^2), method.
    """
    key = (system.bearing, system.journal_mass, system.static_load, system.speed,
           system.block.cells, system.pad_gravity, integrator)
    if key in _EQ_CACHE:
        y0, info = _EQ_CACHE[key]
        return y0.copy(), dict(info)
    quiet = system.with_loads(rotating_load=0.0)
    C = quiet.block.clearance
    T = 2 * math.pi / quiet.speed
    y_lin = linear_equilibrium_state(quiet)
    if y_lin is not None:
        y = y_lin.copy()
        info = {"method": "linear static equilibrium (tpjb.linear.equilibrium), then a damped "
                          "settle of the transient for the pad weight"}
    else:
        y = _initial_guess(quiet)
        info = {"method": "damped settle of the transient (linear equilibrium unavailable)"}
    chunk = 4
    done = 0
    change = math.inf
    while done < max_revolutions:
        r = run_orbit(quiet, y, revolutions=chunk, min_revolutions=chunk, periodic_tol=1e-300,
                      samples_per_rev=8, tolerance=Tolerance(rtol=1e-6), progress=False,
                      integrator=integrator)
        pos = [0, 1] + [quiet.layout.pad(k, w) for k in range(quiet.layout.n_pads)
                        for w in ("xi", "delta")]
        scale = np.array([C, C] + [C, C / quiet.block.film.arm] * quiet.layout.n_pads)
        change = float(np.max(np.abs(r.state[-1, pos] - r.state[-9, pos]) / scale))
        y = r.state[-1].copy()
        done += chunk
        if change < settle_tol:
            break
    dy = quiet.rhs(0.0, y)
    acc = [2, 3] + [quiet.layout.pad(k, "xidot") for k in range(quiet.layout.n_pads)]
    info.update(revolutions=done, change=change, converged=change < settle_tol,
                residual=float(np.max(np.abs(dy[acc])) / (C * quiet.speed**2)), period=T)
    if y_lin is not None:
        info["linear_vs_settled"] = float(np.max(np.abs(y_lin[:2] - y[:2])) / C)
    _EQ_CACHE[key] = (y.copy(), dict(info))
    return y, info


def orbit_from_equilibrium(system: BearingSystem, integrator: str = "reference", **kwargs):
    """`run_orbit` of `system` started at its static equilibrium (rotating load applied at t = 0),
    both on the integrator path `integrator`. The equilibrium info is added to the result
    metadata as "initial_state"."""
    y0, info = static_equilibrium(system, integrator=integrator)
    result = run_orbit(system, y0, integrator=integrator, **kwargs)
    result.metadata["initial_state"] = {k: (float(v) if isinstance(v, (float, np.floating)) else v)
                                        for k, v in info.items()}
    return result
