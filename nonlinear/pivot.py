"""Pivot force laws: Hertz sphere-on-flat / ball-in-socket, linear flexure, rigid.

Approach and sign convention
----------------------------
The pivot sits between the back of pad k and the housing. Its state is the *approach*

    a = xi_k - X_H    [m]

with xi_k the pad's radial position along e_r(phi_k) (outward positive, towards the housing; see
`tpjb.nonlinear.bearing`) and X_H the housing displacement along the same direction. When `xi_k` is
already measured relative to the housing (the bearing.py convention) the approach is simply
a = xi_k. a = 0 is first contact with zero load; a > 0 compresses the pivot. The pivot force
f = f(a) returned here is the *compressive* load magnitude: the pivot pushes the pad inward with
-f e_r(phi_k) and the housing outward with +f e_r(phi_k).

Laws (`LAW_*` codes, used by the compiled kernels)
--------------------------------------------------
* ``LAW_HERTZ`` (kinds "sphere" and "ball_socket"), Hertz point contact:

      f(a) = K a^{3/2}  for a > 0,    f(a) = 0 exactly for a <= 0 (separation, no tension),
      K = (4/3) E* sqrt(R_eff),       1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2,

  R_eff = R1 for a sphere on a flat and R1 R2 / (R2 - R1) for a ball of radius R1 in a conforming
  socket of radius R2 (both from `Pivot.effective_radius`). For identical bodies E1 = E2 = E,
  nu1 = nu2 = nu: E* = E / (2 (1 - nu^2)), hence

      K = (4/3) E sqrt(R) / (2 (1 - nu^2)) = [2 / (3 (1 - nu^2))] E sqrt(R),

  and for steel, nu = 0.3: 2 / (3 * 0.91) = 0.732600..., i.e. f = 0.7326 E sqrt(R) a^{1.5},
  the form "0.732 E sqrt(R) (X_P - X_H)^{1.5}" of Armentrout 2022 (whose 0.732 is the exact
  coefficient truncated to three decimals).
  Derived contact quantities at load f >= 0 (Johnson, *Contact Mechanics*, 1985, section 4.2):
  approach a = (f / K)^{2/3}; contact radius b = sqrt(R a) = (3 f R / (4 E*))^{1/3};
  contact stiffness k = df/da = (3/2) K sqrt(a) = 2 E* b = (3/2) K^{2/3} f^{1/3};
  peak contact pressure p_max = 3 f / (2 pi b^2) = (6 f E*^2 / (pi^3 R^2))^{1/3};
  stored elastic energy V(a) = (2/5) K a^{5/2}.
  The law is continuous and C^1 at a = 0 (f and df/da both vanish from both sides) but not C^2:
  d2f/da2 = (3/4) K a^{-1/2} is unbounded as a -> 0+, so fixed-step integrators lose order at
  first contact. Hertz theory treats each body as an elastic half-space and the gap as
  r^2/(2 R): it needs the contact radius b small against the radii of both bodies (b << R1, R2;
  Johnson 1985, section 4.1). A close-conforming socket has a large effective radius, hence a
  large b, and approaches that limit first; `contact_radius` and `PivotContact.radius_ratio`
  (b / R1) let the caller check it (beyond about 0.2 the law is indicative: a conformal contact
  stiffens faster than Hertz predicts).
* ``LAW_LINEAR`` (kind "flexure"): f(a) = k a for all a, tension included (a flexure is bonded
  to the pad and housing, it cannot separate); V = k a^2 / 2.
* ``LAW_RIGID`` (kind "rigid"): **no force law**. A rigid pivot is a kinematic constraint: the
  caller must lock the pad's radial DOF (xi_k = X_H, xi_ddot_k = X_H_ddot) and take the pivot
  reaction from the equilibrium of the locked pad (f = F_r, the film's radial force, for a pad of
  negligible mass, see `tpjb.nonlinear.pad`). The rigid lock is bilateral: it never separates, a
  negative reaction means the pad would lift off a real pivot. The compiled `pivot_force` returns
  NaN for this code so that a caller who forgets to lock the DOF is caught at once; the Python
  helpers return a = 0 and k = inf, and refuse Hertz-only quantities (stress, contact radius).

Kernels: `pivot_force`, `pivot_force_and_stiffness`, `pivot_potential` are `@njit(cache=True)`
scalar functions of (approach [m], law_code, coeff), coeff = K [N/m^1.5] (Hertz) or k [N/m]
(linear), callable from other compiled code; `pivot_law(pivot)` gives (law_code, coeff).
`pivot_force_reference` is the plain-NumPy oracle the tests compare them with.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from tpjb.nonlinear.bearing import Pivot
from tpjb.nonlinear.errors import InputError

LAW_HERTZ = 0
LAW_LINEAR = 1
LAW_RIGID = 2
LAW_NAMES = {LAW_HERTZ: "hertz", LAW_LINEAR: "linear", LAW_RIGID: "rigid"}

_KIND_TO_LAW = {"sphere": LAW_HERTZ, "ball_socket": LAW_HERTZ, "flexure": LAW_LINEAR,
                "rigid": LAW_RIGID}


# ---- compiled scalar kernels ----------------------------------------------------------------
@njit(cache=True)
def pivot_force(approach, law_code, coeff):
    """Compressive pivot load f(a) [N] for approach a [m] (see the module docstring).

    law_code: LAW_HERTZ (coeff = K [N/m^1.5]), LAW_LINEAR (coeff = k [N/m]) or LAW_RIGID (returns
    NaN: rigid pivots are constraints, lock the DOF instead). Hertz gives exactly 0.0 for a <= 0.
    """
    if law_code == 0:
        if approach > 0.0:
            return coeff * approach * math.sqrt(approach)
        return 0.0
    if law_code == 1:
        return coeff * approach
    return math.nan


@njit(cache=True)
def pivot_force_and_stiffness(approach, law_code, coeff):
    """(f, df/da): pivot load [N] and tangent contact stiffness [N/m] at approach a [m].

    Hertz: (K a^{3/2}, (3/2) K a^{1/2}) for a > 0, (0, 0) for a <= 0. Linear: (k a, k).
    Rigid: (NaN, NaN).
    """
    if law_code == 0:
        if approach > 0.0:
            root = math.sqrt(approach)
            return coeff * approach * root, 1.5 * coeff * root
        return 0.0, 0.0
    if law_code == 1:
        return coeff * approach, coeff
    return math.nan, math.nan


@njit(cache=True)
def pivot_potential(approach, law_code, coeff):
    """Elastic energy V(a) [J] stored in the pivot, f = dV/da: (2/5) K a^{5/2} (Hertz, a > 0; else 0),
    k a^2 / 2 (linear), NaN (rigid)."""
    if law_code == 0:
        if approach > 0.0:
            return 0.4 * coeff * approach * approach * math.sqrt(approach)
        return 0.0
    if law_code == 1:
        return 0.5 * coeff * approach * approach
    return math.nan


def pivot_force_reference(approach, law_code: int, coeff: float) -> np.ndarray:
    """Plain-NumPy oracle for `pivot_force`, vectorised over `approach` (any shape) [N]."""
    a = np.asarray(approach, dtype=np.float64)
    if law_code == LAW_HERTZ:
        return np.where(a > 0.0, coeff * np.power(np.maximum(a, 0.0), 1.5), 0.0)
    if law_code == LAW_LINEAR:
        return coeff * a
    return np.full_like(a, np.nan)


# ---- Python helpers over a Pivot ------------------------------------------------------------
def _check_pivot(pivot) -> None:
    if not isinstance(pivot, Pivot):
        raise InputError("pivot", pivot, "a tpjb.nonlinear.bearing.Pivot")


def _check_load(load) -> float:
    ok = (isinstance(load, (int, float, np.floating, np.integer)) and not isinstance(load, bool)
          and math.isfinite(load) and load >= 0)
    if not ok:
        raise InputError("load", load, "a finite compressive pivot load >= 0 N")
    return float(load)


def _require_hertz(pivot: Pivot, what: str) -> None:
    _check_pivot(pivot)
    if _KIND_TO_LAW[pivot.kind] != LAW_HERTZ:
        raise InputError("pivot.kind", pivot.kind,
                         f"'sphere' or 'ball_socket' ({what} is defined for Hertz contacts only)")


def law_code(pivot: Pivot) -> int:
    """The LAW_* code of a pivot kind."""
    _check_pivot(pivot)
    return _KIND_TO_LAW[pivot.kind]


def hertz_coefficient(pivot: Pivot) -> float:
    """K [N/m^1.5] in f = K a^{3/2}: K = (4/3) E* sqrt(R_eff). Hertz kinds only."""
    _require_hertz(pivot, "the Hertz coefficient")
    return 4.0 / 3.0 * pivot.effective_modulus * math.sqrt(pivot.effective_radius)


def pivot_law(pivot: Pivot) -> tuple[int, float]:
    """(law_code, coeff) for the compiled kernels: (LAW_HERTZ, K), (LAW_LINEAR, k) or (LAW_RIGID, 0)."""
    code = law_code(pivot)
    if code == LAW_HERTZ:
        return code, hertz_coefficient(pivot)
    if code == LAW_LINEAR:
        return code, float(pivot.stiffness)
    return code, 0.0


def approach_for_load(pivot: Pivot, load: float) -> float:
    """Approach a [m] at compressive load f [N] >= 0 (inverse of the law).

    Hertz: (f / K)^{2/3}; linear: f / k; rigid: 0.
    """
    f = _check_load(load)
    code, coeff = pivot_law(pivot)
    if code == LAW_HERTZ:
        return (f / coeff) ** (2.0 / 3.0)
    if code == LAW_LINEAR:
        return f / coeff
    return 0.0


def contact_stiffness(pivot: Pivot, load: float) -> float:
    """Tangent pivot stiffness df/da [N/m] at load f [N] >= 0.

    Hertz: (3/2) K^{2/3} f^{1/3} = 2 E* sqrt(R_eff a) (0 at f = 0); linear: k; rigid: inf.
    """
    f = _check_load(load)
    code, coeff = pivot_law(pivot)
    if code == LAW_HERTZ:
        return 1.5 * coeff ** (2.0 / 3.0) * f ** (1.0 / 3.0)
    if code == LAW_LINEAR:
        return coeff
    return math.inf


def contact_radius(pivot: Pivot, load: float) -> float:
    """Hertz contact-circle radius b = (3 f R_eff / (4 E*))^{1/3} = sqrt(R_eff a) [m]."""
    _require_hertz(pivot, "the contact radius")
    f = _check_load(load)
    return (3.0 * f * pivot.effective_radius / (4.0 * pivot.effective_modulus)) ** (1.0 / 3.0)


def peak_contact_stress(pivot: Pivot, load: float) -> float:
    """Peak Hertz contact pressure p_max = (6 f E*^2 / (pi^3 R_eff^2))^{1/3} = 3 f / (2 pi b^2) [Pa]."""
    _require_hertz(pivot, "the peak contact stress")
    f = _check_load(load)
    es, r = pivot.effective_modulus, pivot.effective_radius
    return (6.0 * f * es * es / (math.pi**3 * r * r)) ** (1.0 / 3.0)


@dataclass(frozen=True)
class PivotContact:
    """The state of one pivot at a compressive load (all SI).

    load [N]; approach [m]; stiffness: tangent df/da [N/m]; contact_radius [m] and peak_stress [Pa]
    (NaN for non-Hertz kinds); radius_ratio: contact_radius / ball radius R1 (Hertz assumes << 1).
    """

    kind: str
    load: float
    approach: float
    stiffness: float
    contact_radius: float
    peak_stress: float
    radius_ratio: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def contact_state(pivot: Pivot, load: float) -> PivotContact:
    """Approach, stiffness, contact radius and peak stress of `pivot` at compressive `load` [N]."""
    f = _check_load(load)
    a = approach_for_load(pivot, f)
    k = contact_stiffness(pivot, f)
    if law_code(pivot) == LAW_HERTZ:
        b = contact_radius(pivot, f)
        return PivotContact(pivot.kind, f, a, k, b, peak_contact_stress(pivot, f), b / pivot.radius)
    return PivotContact(pivot.kind, f, a, k, math.nan, math.nan, math.nan)
