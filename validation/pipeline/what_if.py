"""What-if changes of a case's machine: the same machine with some bearing models changed.

A change is a function Bearing -> Bearing (a `dataclasses.replace` of the inputs it alters);
`with_bearings` applies one to the bearing models of chosen supports. The run request's changes
(`request.CavitationPressure`, `request.InletOverride`: what the machine runs' `cavitation_pressure`
and `inlet` keywords become) and the stability studies use them.

    with_bearings(machine, change, names=None) -> Machine
    cavitation_change(p_cav) -> change        film cavitation pressure p_cav [Pa, gauge]
    inlet_change(inlet) -> change             leading-edge inlet (`tpjb.nonlinear.bearing.Inlet`)
"""

from __future__ import annotations

import dataclasses


def with_bearings(machine, change, names=None):
    """Machine whose bearing models (support names in `names`, default all) are `change(bearing)`."""
    sups = []
    for s in machine.bearings:
        if s.bearing is not None and (names is None or s.name in names):
            s = dataclasses.replace(s, bearing=change(s.bearing))
        sups.append(s)
    return dataclasses.replace(machine, bearings=tuple(sups))


def cavitation_change(p_cav: float):
    """A `with_bearings` change: the bearing with film cavitation pressure p_cav [Pa, gauge]."""
    def change(b):
        return dataclasses.replace(b, lubricant=dataclasses.replace(b.lubricant,
                                                                    cavitation_pressure=p_cav))

    return change


def inlet_change(inlet):
    """A `with_bearings` change: the bearing with the leading-edge inlet `inlet`
    (`tpjb.nonlinear.bearing.Inlet`; Inlet() = every pad edge at gauge 0)."""
    def change(b):
        return dataclasses.replace(b, inlet=inlet)

    return change
