"""Why a machine run stopped on a film contact: the touching pad's film over the run and at its stop.

A transient stops when a film thickness reaches zero (`tpjb.nonlinear.runs`). Two different kinds
of physics end that way, and a reader of a stopped run needs to know which one it was:

* film collapse of a loaded pad: the film carries load up to the stop, its pressure rising as the
  journal squeezes it out (an overload, or a whirl orbit as large as the clearance);
* closure of a pressureless pad. With the cavitation pressure at the edges' supply pressure
  (p_cav = 0) a film cannot pull, and a pad whose film thickness nowhere decreases in the
  direction of the surface speed U carries no pressure at all: each cell's Couette source
  -(U/2) dh/ds is then a sink that the squeeze of an approaching journal, -dh/dt, does not
  outweigh, so P = 0 solves the film problem (the dry-pad condition of
  `tpjb.linear.bearing_model.BearingForceModel.dry_tilt`). Such a pad has neither tilt stiffness
  nor tilt damping: nothing acts on its tilt, which stays where the film last left it (for a
  centrally pivoted pad that the journal has moved away from, at the edge of its pressureless
  range, where the film diverges from its leading edge), and a journal moving toward it closes
  the gap at its nearest edge without ever meeting a pressure.

`contact_anatomy(path, machine, reason)` reads a stopped run file (`MachineResult`) and the
machine (`tpjb.nonlinear.rotor.Machine`: its bearings, by name) and returns a `ContactAnatomy` of
the pad named in the stop reason ("bearing 'NAME' pad K"), the film solved again with
`tpjb.nonlinear.film.FilmModel` at every record of the run (positions and the pad's rates from
the state; the journal velocity by central differences of the recorded journal positions, whose
error for a harmonic motion of frequency w sampled every dt is (w dt)^2 / 6 of the velocity: 0.8 %
at 1900 rpm and the runs' 1.08 ms records) and the edge films from the film-thickness formula of
`tpjb.nonlinear.film_numpy.film_thickness`. The last record with both neighbours (one record,
about a millisecond, before the stop) is the "stop" record.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from tpjb.nonlinear.errors import SimulationError
from tpjb.nonlinear.film import FilmModel
from tpjb.nonlinear.film_numpy import film_thickness
from tpjb.nonlinear.results import MachineResult

LEADING_CLOSURE = "pressureless pad, leading-edge closure"
TRAILING_CLOSURE = "pressureless pad, trailing-edge closure"
COLLAPSE = "loaded pad, film squeezed out"
KINDS = (LEADING_CLOSURE, TRAILING_CLOSURE, COLLAPSE)

_WHERE = re.compile(r"bearing '([^']+)' pad (\d+)")


@dataclass(frozen=True)
class ContactAnatomy:
    """The touching pad of a stopped run. bearing, pad (index), kind (one of KINDS); at the stop
    record: speed [rad/s], t [s], film_load (radial film force on the pad, outward) [N],
    leading_film / trailing_film (film thickness at the pad's leading / trailing edge) [m],
    journal_offset (journal centre displacement toward the pad's pivot, positive toward it) [m],
    approach (mean -dh/dt over the pad, positive closing) [m/s], couette_divergence ((U/2) times
    the mean dh/ds over the pad along the surface speed, positive diverging) [m/s]; over the whole
    run: pressureless_fraction (of the records with a film load of exactly zero), tilt_range (largest
    minus smallest tilt of the pad) [rad]; clearance C_b [m]."""

    bearing: str
    pad: int
    kind: str
    speed: float
    t: float
    film_load: float
    leading_film: float
    trailing_film: float
    journal_offset: float
    approach: float
    couette_divergence: float
    pressureless_fraction: float
    tilt_range: float
    clearance: float

    def summary(self) -> str:
        """One line for tables: kind, edge films and motion in mil and per cent of C_b."""
        mil = 2.54e-5
        return (f"{self.kind}: {self.bearing} pad {self.pad}, film load {self.film_load:.3g} N, "
                f"leading/trailing edge film {self.leading_film / mil:.2f}/"
                f"{self.trailing_film / mil:.2f} mil, pressureless "
                f"{100 * self.pressureless_fraction:.0f} % of the run, tilt range "
                f"{1e6 * self.tilt_range:.0f} urad")


def touching_pad(reason: str) -> tuple[str, int] | None:
    """(bearing name, pad index) named by a film-contact stop reason; None if it names none."""
    m = _WHERE.search(reason or "")
    return (m.group(1), int(m.group(2))) if m else None


def _pad_columns(result: MachineResult, b: int, k: int) -> int:
    """State column of pad k of bearing b: the pads follow the modal and support states."""
    counts = result.metadata["pad_counts"]
    first_pad = result.state.shape[1] - 4 * sum(counts)
    return first_pad + 4 * (sum(counts[:b]) + k)


def _edges(bearing, k: int) -> tuple[float, float]:
    """(leading, trailing) edge angles [rad] of pad k: the surface moves from leading to trailing."""
    start, end = bearing.pad_edges(k)
    return (start, end) if bearing.rotation == 1 else (end, start)


def contact_anatomy(path, machine, reason: str) -> ContactAnatomy | None:
    """ContactAnatomy of the pad named in `reason` (module docstring); None when the reason names
    no pad or the file has fewer than three records."""
    where = touching_pad(reason)
    if where is None:
        return None
    name, k = where
    r = MachineResult.load(path)
    if r.t.shape[0] < 3 or name not in r.bearings:
        return None
    b = r.bearings.index(name)
    bearing = next(s.bearing for s in machine.bearings if s.name == name)
    first = _pad_columns(r, b, 0)
    col = first + 4 * k
    pads_all = r.state[:, first:first + 4 * bearing.n_pads]
    xy = r.journal[:, 2 * b:2 * b + 2]
    v = np.zeros_like(xy)
    v[1:-1] = (xy[2:] - xy[:-2]) / (r.t[2:] - r.t[:-2])[:, None]
    model = FilmModel(bearing, cells=int(r.metadata["input"]["cells"][b]))
    loads = np.full(r.t.shape[0], np.nan)
    for i in range(1, r.t.shape[0] - 1):
        try:
            f = model.evaluate(float(r.speed[i]), np.r_[xy[i], v[i]],
                               pads_all[i].reshape(bearing.n_pads, 4))
        except SimulationError:
            continue
        loads[i] = f.radial_force[k]
    i = r.t.shape[0] - 2
    journal = np.r_[xy[i], v[i]]
    pad = r.state[i, col:col + 4]
    lead, trail = _edges(bearing, k)
    h_lead = float(film_thickness(bearing, k, np.array([lead]), journal, pad)[0][0])
    h_trail = float(film_thickness(bearing, k, np.array([trail]), journal, pad)[0][0])
    _, hdot = film_thickness(bearing, k, np.linspace(lead, trail, 201), journal, pad)
    U = abs(float(r.speed[i])) * bearing.radius
    arc_length = bearing.radius * abs(trail - lead)
    phi = bearing.pivot_angles_rad[k]
    load = float(loads[i])
    if load > 0.0:
        kind = COLLAPSE
    else:
        kind = LEADING_CLOSURE if h_lead <= h_trail else TRAILING_CLOSURE
    known = loads[np.isfinite(loads)]
    return ContactAnatomy(
        bearing=name, pad=k, kind=kind, speed=float(r.speed[i]), t=float(r.t[i]), film_load=load,
        leading_film=h_lead, trailing_film=h_trail,
        journal_offset=float(xy[i, 0] * math.cos(phi) + xy[i, 1] * math.sin(phi)),
        approach=float(-np.mean(hdot)),
        couette_divergence=float(0.5 * U * (h_trail - h_lead) / arc_length),
        pressureless_fraction=float(np.mean(known == 0.0)) if known.size else math.nan,
        tilt_range=float(np.ptp(r.state[:, col + 1])),
        clearance=float(r.metadata["clearances_m"][b]))


__all__ = ["ContactAnatomy", "contact_anatomy", "touching_pad", "KINDS", "LEADING_CLOSURE",
           "TRAILING_CLOSURE", "COLLAPSE"]
