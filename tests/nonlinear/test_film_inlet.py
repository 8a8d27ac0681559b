"""The leading-edge inlet pressure of the pad film (tpjb.nonlinear.film, `Bearing.inlet`).

Checked against: the NumPy oracle (tpjb.nonlinear.film_numpy, which forms p_in from the bearing's
fields and puts it on the leading-edge face itself), closed-form pressures of a parallel film
(derived below), the mirror symmetry of the two rotation directions, and mass conservation.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tpjb.nonlinear import film
from tpjb.nonlinear.bearing import Bearing, Inlet, Lubricant, ModelOptions, Taper
from tpjb.nonlinear.errors import InputError
from tpjb.reference.units import MIL

C = 4 * MIL
PADS = np.array([[0.1 * C, 1e-4, 0.01, 0.2], [-0.1 * C, -2e-4, -0.01, 0.1],
                 [0.0, 0.0, 0.0, 0.0], [0.05 * C, 3e-4, 0.0, -0.03]])
INLET = Inlet(supply_pressure=1.4e5, ram_fraction=0.2)       # 20 psi and a fifth of rho U^2 / 2


def bearing(**kw) -> Bearing:
    """Table-1-like 4-pad bearing (Armentrout 2022, Table 1) with the inlet INLET, 32 cells."""
    args = dict(name="ex", n_pads=4, diameter=0.127, length=0.1016, pad_arc=math.radians(75),
                set_clearance=C, lubricant=Lubricant(0.0207), preload=0.2, cells=32,
                inlet=INLET)
    args.update(kw)
    return Bearing(**args)


def test_inlet_pressure_formula_and_edges():
    b = bearing(rotation=1)
    speed = 377.0
    U = speed * b.radius
    p_in = 1.4e5 + 0.2 * b.lubricant.density * U**2 / 2
    assert b.inlet_pressure(speed) == pytest.approx(p_in, rel=1e-15)
    assert b.edge_pressures(speed) == (pytest.approx(p_in, rel=1e-15), 0.0)
    assert bearing(rotation=-1).edge_pressures(speed) == (0.0, pytest.approx(p_in, rel=1e-15))
    m = film.FilmModel(bearing(rotation=-1))
    assert m.edge_pressures(-U) == (0.0, pytest.approx(p_in, rel=1e-15))   # U^2: either sign


@pytest.mark.parametrize("model", [ModelOptions(), ModelOptions(film="literal"),
                                   ModelOptions(cavitation="none")],
                         ids=lambda m: f"{m.film}-{m.cavitation}")
@pytest.mark.parametrize("p_cav", [0.0, -5e4])
@pytest.mark.parametrize("rotation", [1, -1])
def test_kernel_matches_oracle_with_inlet(rotation, p_cav, model, film_matches_oracle):
    b = bearing(rotation=rotation, model=model, lubricant=Lubricant(0.0207, cavitation_pressure=p_cav),
                leading_taper=Taper(math.radians(5), 2 * MIL))
    # the oracle forms p_in from the bearing's fields itself (tolerance: tests/nonlinear/conftest.py)
    film_matches_oracle(b, 377.0, (0.2 * C, -0.5 * C, 1e-3, -2e-3), PADS)


def parallel_pad(ld: float, film_model: str = "parabolic", rotation: int = 1, cells: int = 64,
                 p_in: float = 1e5) -> Bearing:
    """Zero-preload pad: with the journal centred and no tilt the film is parallel, h = C_b."""
    return Bearing("par", 4, 0.1, ld * 0.1, math.radians(70), C, Lubricant(0.03),
                   preload=0.0, cells=cells, rotation=rotation, orientation="LOP",
                   model=ModelOptions(film=film_model), inlet=Inlet(supply_pressure=p_in))


def _distance_from_leading_edge(b: Bearing, res, k: int = 0) -> np.ndarray:
    start, end = b.pad_edges(k)
    th = res.theta[k]
    return b.radius * ((th - start) if b.rotation == 1 else (end - th))


@pytest.mark.parametrize("rotation", [1, -1])
@pytest.mark.parametrize("speed", [0.0, 300.0])
def test_parallel_long_film_has_the_exact_linear_pressure(rotation, speed):
    # Long-bearing limit (the literal cell balance, c_l = 0: no side leakage, i.e. L -> inf) of a
    # parallel film h = C: Reynolds reads d/ds(h^3/(12 mu) dP/ds) = (U/2) dh/ds = 0, so P is linear
    # in s; with P = p_in at the leading edge (s = 0) and 0 at the trailing edge (s = B):
    #     P(s) = p_in (1 - s / B),
    # whatever the surface speed (a parallel film has no Couette source). The finite-volume scheme
    # carries a linear P exactly (every face flux of a linear function is exact, the edge faces
    # half a cell away included), so the cell-centre values are exact to rounding.
    b = parallel_pad(1.0, "literal", rotation, cells=40)
    res = film.FilmModel(b).evaluate(speed, (0.0, 0.0, 0.0, 0.0), np.zeros((4, 4)))
    s = _distance_from_leading_edge(b, res)
    B = b.radius * b.pad_arc
    exact = 1e5 * (1.0 - s / B)
    assert np.max(np.abs(res.pressure[0] - exact)) <= 1e-12 * 1e5
    # its moment tilts the leading edge away from the journal (ccw for rotation +1: bearing.py)
    assert rotation * res.moment[0] > 0.0


def test_parallel_film_with_side_leakage_and_its_long_limit():
    # The parabolic profile adds the leakage: (2/3) P'' = 8 P / L^2, i.e. P'' = kappa^2 P with
    # kappa = sqrt(12) / L, so with P(0) = p_in, P(B) = 0:
    #     P(s) = p_in sinh(kappa (B - s)) / sinh(kappa B).
    # The cell balance is second order (film-convergence), so the error falls by 4 per halving.
    # As L -> inf, kappa B -> 0 and P -> p_in (1 - s/B): with x = 1 - s/B, sinh(k x)/sinh(k)
    # = x + k^2 x (x^2 - 1) / 6 + O(k^4), whose largest deviation is k^2 / (9 sqrt 3) = 0.0642 k^2;
    # the O(k^4) term and the discretisation (O(k^2 ds^2)) are below 1e-4 k^2 here: bound 0.065 k^2.
    errs = []
    for cells in (32, 64, 128):
        b = parallel_pad(0.5, "parabolic", 1, cells)
        res = film.FilmModel(b).evaluate(300.0, (0.0, 0.0, 0.0, 0.0), np.zeros((4, 4)))
        s = _distance_from_leading_edge(b, res)
        B, kappa = b.radius * b.pad_arc, math.sqrt(12.0) / b.length
        exact = 1e5 * np.sinh(kappa * (B - s)) / math.sinh(kappa * B)
        errs.append(np.max(np.abs(res.pressure[0] - exact)) / 1e5)
    order = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(order - 2.0) < 0.1)
    b = parallel_pad(200.0, "parabolic", 1, 64)
    res = film.FilmModel(b).evaluate(300.0, (0.0, 0.0, 0.0, 0.0), np.zeros((4, 4)))
    s = _distance_from_leading_edge(b, res)
    k = math.sqrt(12.0) / b.length * b.radius * b.pad_arc
    dev = np.max(np.abs(res.pressure[0] / 1e5 - (1.0 - s / (b.radius * b.pad_arc))))
    assert dev <= 0.065 * k**2 and k < 0.02


def test_rotation_reversal_mirrors_the_inlet():
    # Zero preload, centred journal, centre pivot: reversing the rotation mirrors the pad about its
    # pivot (theta - phi -> -(theta - phi)), and the leading edge moves to the other face with it:
    # P_-(j) = P_+(N-1-j) for tilt -delta, moments opposite.
    ref = parallel_pad(0.7, "parabolic", 1, 32)
    rev = dataclasses.replace(ref, rotation=-1)
    tilt = 2e-4
    pp = np.zeros((4, 4))
    pp[0, 1] = tilt
    pm = np.zeros((4, 4))
    pm[0, 1] = -tilt
    a = film.FilmModel(ref).evaluate(300.0, (0.0, 0.0, 0.0, 0.0), pp)
    r = film.FilmModel(rev).evaluate(300.0, (0.0, 0.0, 0.0, 0.0), pm)
    np.testing.assert_allclose(r.pressure[0], a.pressure[0][::-1], rtol=1e-12, atol=1e-9)
    assert r.moment[0] == pytest.approx(-a.moment[0], rel=1e-12)
    assert r.radial_force[0] == pytest.approx(a.radial_force[0], rel=1e-12)


def test_flow_enters_at_the_inlet_and_is_conserved():
    # Whole pad, full film (no cavitation), steady: leading-edge inflow = trailing outflow + side
    # leakage (`FilmModel` details, the edge flows carrying the edge pressures).
    b = bearing(model=ModelOptions(cavitation="none"))
    res = film.FilmModel(b).evaluate(300.0, (0.1 * C, -0.3 * C, 0.0, 0.0), None, details=True)
    bal = res.leading_flow - res.trailing_flow - res.side_flow
    assert np.max(np.abs(bal)) <= 1e-10 * np.max(np.abs(res.leading_flow))
    base = film.FilmModel(dataclasses.replace(b, inlet=Inlet())).evaluate(
        300.0, (0.1 * C, -0.3 * C, 0.0, 0.0), None, details=True)
    assert np.all(res.leading_flow > base.leading_flow)       # the supply pushes more oil in


def test_zero_inlet_is_the_film_without_one():
    b = bearing(inlet=Inlet(0.0, 0.0))
    a = film.FilmModel(b).evaluate(377.0, (0.2 * C, -0.5 * C, 1e-3, -2e-3), PADS, details=True)
    ref = film.FilmModel(dataclasses.replace(b, inlet=Inlet())).evaluate(
        377.0, (0.2 * C, -0.5 * C, 1e-3, -2e-3), PADS, details=True)
    for name in ("pressure", "radial_force", "moment", "journal_fx", "power_loss", "leading_flow"):
        np.testing.assert_array_equal(getattr(a, name), getattr(ref, name))


@pytest.mark.parametrize("kw, field", [
    (dict(supply_pressure=-1.0), "supply_pressure"), (dict(supply_pressure=math.nan), "supply_pressure"),
    (dict(supply_pressure=2e6), "supply_pressure"), (dict(ram_fraction=1.5), "ram_fraction"),
    (dict(ram_fraction=-0.1), "ram_fraction"), (dict(ram_fraction="0.1"), "ram_fraction")])
def test_bad_inlet_inputs(kw, field):
    with pytest.raises(InputError, match=field):
        Inlet(**kw)


def test_plain_bearing_refuses_an_inlet():
    with pytest.raises(InputError, match="inlet"):
        Bearing("plain", 1, 0.1, 0.05, 2 * math.pi, 1e-4, Lubricant(0.02), kind="plain",
                inlet=Inlet(1e4))
