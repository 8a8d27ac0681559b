"""The 2-D Reynolds reference (`reynolds2d`) behind the film-backend contract of
`tpjb.linear.bearing_model` (evaluate / details), so that the same equilibrium and coefficient code
runs on the fast 1-D film and on this reference (study `coeff-vs-2d`). The contract is duck-typed:
this module imports nothing of tpjb.linear. Output layout and status codes: those of
`tpjb.nonlinear.film` (OUT_*, STATUS_*)."""

from __future__ import annotations

import math

import numpy as np

from tpjb.nonlinear import film
from tpjb.nonlinear.bearing import Bearing
from tpjb.nonlinear.errors import SimulationError
from tpjb.reference import reynolds2d


class Reynolds2DFilm:
    """Film backend on the 2-D finite-volume reference (`tpjb.reference.reynolds2d`), pad by pad.

    n_theta: cells per pad arc (or per 360 degrees for a plain bearing); n_z: cells over the length.
    Slow (a sparse solve per pad and call): for validation only.
    """

    name = "2-D reference film"

    def __init__(self, bearing: Bearing, n_theta: int = 60, n_z: int = 16):
        self._r2 = reynolds2d
        self.bearing = bearing
        self.n_pads = bearing.n_pads
        self.n_theta, self.n_z = n_theta, n_z
        self.out = np.zeros((self.n_pads, film.OUT_SIZE))
        self._last = [None] * self.n_pads

    def _solve(self, k, omega, journal, pads):
        x, y, vx, vy = (float(v) for v in journal)
        xi, delta, vxi, vdelta = (float(v) for v in pads[k])
        return self._r2.solve_bearing_pad(self.bearing, k, omega=omega, x=x, y=y, xi=xi,
                                          delta=delta, vx=vx, vy=vy, vxi=vxi, vdelta=vdelta,
                                          n_theta=self.n_theta, n_z=self.n_z)

    def evaluate(self, U: float, journal: np.ndarray, pads: np.ndarray):
        omega = abs(U) / self.bearing.radius
        for k in range(self.n_pads):
            try:
                r = self._solve(k, omega, journal, pads)
            except SimulationError:
                self.out[k, :film.OUT_HMIN] = math.nan
                self.out[k, film.OUT_HMIN] = 0.0
                return self.out, film.STATUS_CONTACT
            self._last[k] = r
            self.out[k, film.OUT_FR] = r.f_radial
            self.out[k, film.OUT_FT] = r.f_tangential
            self.out[k, film.OUT_M] = r.moment
            self.out[k, film.OUT_FX] = r.fx
            self.out[k, film.OUT_FY] = r.fy
            self.out[k, film.OUT_HMIN] = r.h_min
        return self.out, film.STATUS_OK

    def details(self, speed: float, journal: np.ndarray, pads: np.ndarray) -> dict:
        """Peak pressure, and power loss from the journal shear integrated over the 2-D grid:
        P = int (mu U^2 / h + (U h / 2) dp/ds) dA (Couette + Poiseuille shear on the journal)."""
        b = self.bearing
        U = b.rotation * speed * b.radius
        peak, power = np.zeros(self.n_pads), np.zeros(self.n_pads)
        for k in range(self.n_pads):
            r = self._solve(k, speed, journal, pads)
            x, y = float(journal[0]), float(journal[1])
            xi, delta = float(pads[k, 0]), float(pads[k, 1])
            h_fun, _ = self._r2.pad_film(
                pad_clearance=b.pad_clearance, set_clearance=b.set_clearance,
                pivot_angle=b.pivot_angles_rad[k], radius=b.radius, pad_thickness=b.pad_thickness,
                x=x, y=y, xi=xi, delta=delta) if b.kind != "plain" else self._r2.plain_film(
                clearance=b.set_clearance, x=x, y=y)
            th = r.theta
            h = h_fun(th)
            ds = b.radius * (th[1] - th[0])
            dz = r.z[1] - r.z[0]
            dpds = np.gradient(r.pressure, ds, axis=0)
            wz = np.full(r.z.size, dz)
            wz[[0, -1]] = 0.5 * dz
            wth = np.full(th.size, ds)
            if not r.periodic:
                wth[[0, -1]] = 0.5 * ds
            dens = b.lubricant.viscosity * U * U / h[:, None] + 0.5 * U * h[:, None] * dpds
            peak[k] = r.p_max
            power[k] = float(wth @ dens @ wz)
        return {"peak_pressure": peak, "power_loss": power}
