"""What the two stages of a sweep are asked to compute, as the space file gives it: the settings
that every design of a sweep shares (part of each record's key, `cache.record_key`).

    ScreenSettings     stage 1, the linear screen (`linear_stage`)
    StartupSettings    stage 2, the startups (`nonlinear_stage`)

The space parser (`space.load_space`) builds them; the stages read them. They live apart from both
so that the parser does not import the stages (which import the design-to-case builder, which
imports the parser's parameter table).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field


@dataclass(frozen=True)
class ScreenSettings:
    """Speeds [rad/s] of the stability and response evaluations, the rated speed [rad/s] of the
    dynamic load and power loss, the study unbalance [kg m] at `station`, and the number of rotor
    modes per speed for the least log decrement."""

    stability_speeds: tuple[float, ...]
    response_speeds: tuple[float, ...]
    rated_speed: float
    unbalance: float
    station: str = "impeller"
    modes: int = 8

    def identity(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class StartupSettings:
    """Ramp start, end [rad/s] and rate [rad/s^2] (> 0), unbalance amounts [kg m] at `station`,
    film cells per pad (None: the case's), longest settle to the start equilibrium [s], the
    integrator path (`tpjb.nonlinear.integrate.INTEGRATORS`; part of the identity only when not
    the default "reference", so that records computed before keep their keys); run options:
    checkpoint folder and whether to continue checkpointed runs."""

    start: float
    end: float
    rate: float
    amounts: tuple[float, ...]
    station: str = "impeller"
    cells: int | None = None
    settle_time: float = 3.0
    integrator: str = "reference"
    checkpoint_dir: str | None = field(default=None, compare=False)
    resume: bool = field(default=False, compare=False)

    def identity(self) -> dict:
        d = asdict(self)
        d.pop("checkpoint_dir")
        d.pop("resume")
        if self.integrator == "reference":
            d.pop("integrator")
        return d
