"""Design spaces: a TOML file naming a base machine, the bearings to vary and one axis per varied
input; the designs are the full grid of the axes' levels.

    load_space(name_or_path, machine=None) -> Space     (a built-in space name or a path)
    Space.designs() -> (Design, ...)                    base design first, then the grid in order
    Space.restrict({axis: [level, ...]}) -> Space        a sub-grid (the quick study)
    Design.value(bearing, parameter, base_bearing)       the design's input, else the base value
    bearing_input(bearing, parameter) -> value           a built Bearing's value of an input
    available_spaces() -> [(name, summary)]             the built-in spaces

File layout (values with units as in case files; every error names the file, the key and the value)::

    [space]    name, summary, machine (base machine case: built-in name or path relative to this
               file), bearings (the bearings a plain value applies to; default every bearing of
               the machine that has a bearing model)
    [[axis]]   name (default: the parameter), and either
                 parameter = "<parameter>", values = [v, ...]   one input, one value per level
               or
                 levels = [{ <parameter> = v, ... }, ...]       several inputs per level
               A value v is a quantity ("6 mil"), a number (preload, pad_count, pivot_offset), a
               pivot kind, the string "base" (keep the base case's value), or a table naming
               bearings ({ impeller_end = "5.0 in", coupling_end = "4.0 in" }: per bearing, the
               others keep the base value). `values` may be a range
               { from = "4 mil", to = "6 mil", step = "0.5 mil" } or { from, to, count }.
    [screen]   the linear stage (`settings.ScreenSettings`) and its gates (`ranking.Rules`):
               stability_speeds, response_speeds (lists or ranges), rated_speed (default the
               case's), unbalance (e.g. "20 oz*in"), station (default "impeller"), modes (8),
               min_film, min_log_dec, top (designs passed to the startup stage)
    [startup]  the nonlinear stage (`settings.StartupSettings`): from, to (default the
               case's startup range), rate, unbalance (list; default the largest amount of the
               case's "startup" unbalance set), station, cells (default the case's), settle,
               integrator ("reference", the default, or "fast": the integrator path of the
               startups), min_film (the ranking's film gate over the startups)

Parameters (`PARAMETERS`: the [bearing.<n>] key each one sets in the case file): pad_count, pad_arc,
pivot_offset, length, set_clearance, preload, leading_taper_arc, leading_taper_depth,
trailing_taper_arc, trailing_taper_depth, taper_arc and taper_depth (both edges at once),
pivot_kind (a kind of the pivot law table, `tpjb.nonlinear.pivot_laws`), and pivot_<key> for every
key of that table: pivot_radius, pivot_socket_radius, pivot_modulus, pivot_poisson,
pivot_housing_modulus, pivot_housing_poisson, pivot_length, pivot_stiffness.

The grid is the product of the axes' levels in file order (the last axis varies fastest); design
ids are "d0001", "d0002", ... in that order, and "base" is the unchanged base machine. Two axes may
not set the same input of the same bearing. Whether a design is physically possible (pads that do
not overlap, a taper shorter than half the pad, a socket larger than its ball) is decided by the
case-file parser when the design's case is built (`variant.check_design`), not here.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from tpjb.nonlinear.pivot_laws import pivot_fields, pivot_kinds
from tpjb.nonlinear.errors import InputError
from tpjb.reference.cases.schema import Table
from tpjb.reference.units import to_si
from tpjb.validation.sweep.settings import ScreenSettings, StartupSettings


@dataclass(frozen=True)
class Parameter:
    """A design input: the key path inside [bearing.<n>] (`keys`, one or more), its dimension
    ("count", "choice" or a `tpjb.reference.units` dimension), the display unit of tables and
    figures, and the Bearing attribute path its base value is read from."""

    name: str
    keys: tuple[tuple[str, ...], ...]
    dimension: str
    unit: str
    attribute: str


def _p(name, keys, dimension, unit, attribute):
    return Parameter(name, tuple(tuple(k.split(".")) for k in keys), dimension, unit, attribute)


PARAMETERS = {p.name: p for p in (
    _p("pad_count", ["pads.count"], "count", "", "n_pads"),
    _p("pad_arc", ["pads.arc"], "angle", "deg", "pad_arc"),
    _p("pivot_offset", ["pads.pivot_offset"], "dimensionless", "", "pivot_offset"),
    _p("length", ["geometry.length"], "length", "in", "length"),
    _p("set_clearance", ["geometry.set_clearance"], "length", "mil", "set_clearance"),
    _p("preload", ["geometry.preload"], "dimensionless", "", "preload"),
    _p("leading_taper_arc", ["pads.leading_taper.arc"], "angle", "deg", "leading_taper.arc"),
    _p("leading_taper_depth", ["pads.leading_taper.depth"], "length", "mil", "leading_taper.depth"),
    _p("trailing_taper_arc", ["pads.trailing_taper.arc"], "angle", "deg", "trailing_taper.arc"),
    _p("trailing_taper_depth", ["pads.trailing_taper.depth"], "length", "mil",
       "trailing_taper.depth"),
    _p("pivot_kind", ["pivot.kind"], "choice", "", "pivot.kind"),
)}
# one axis per pivot key of the law table (`tpjb.nonlinear.pivot_laws`): pivot_radius,
# pivot_socket_radius, pivot_length, pivot_stiffness, pivot_modulus, ... (its dimension and unit)
PARAMETERS.update({f"pivot_{k.name}": _p(f"pivot_{k.name}", [f"pivot.{k.name}"], k.dimension,
                                          k.unit, f"pivot.{k.name}")
                   for k in pivot_fields().values()})
# Shorthands that set both edges of the pad at once.
SHORTHANDS = {"taper_arc": ("leading_taper_arc", "trailing_taper_arc"),
              "taper_depth": ("leading_taper_depth", "trailing_taper_depth")}
BASE = "base"


def bearing_input(bearing, parameter: str):
    """The value of design input `parameter` on a built `tpjb.nonlinear.bearing.Bearing`, in the
    SI units `Design.si` gives: the Bearing attribute path `PARAMETERS[parameter].attribute`
    ("pivot.radius", "leading_taper.depth", ...) read part by part. None where the bearing holds
    None (the socket radius of a sphere-on-flat pivot, the stiffness of a non-flexure pivot). An
    unknown parameter is an InputError; a path the Bearing lacks is an AttributeError (a wrong
    `PARAMETERS` entry, not an input)."""
    if parameter not in PARAMETERS:
        raise InputError("parameter", parameter, "one of " + ", ".join(PARAMETERS))
    obj = bearing
    for part in PARAMETERS[parameter].attribute.split("."):
        obj = getattr(obj, part)
    return obj


@dataclass(frozen=True)
class Design:
    """One candidate: `id`, the axis level indices (`levels`, empty for the base design), and the
    inputs it changes, `overrides`: sorted (bearing, parameter, value as written, SI value)."""

    id: str
    levels: tuple[int, ...]
    overrides: tuple[tuple[str, str, object, object], ...]

    def changes(self) -> dict:
        """{bearing: {parameter: value as written}}."""
        out: dict = {}
        for b, p, v, _ in self.overrides:
            out.setdefault(b, {})[p] = v
        return out

    def si(self, bearing: str, parameter: str):
        """The SI value this design gives `parameter` of `bearing`, or None (base value)."""
        for b, p, _, s in self.overrides:
            if b == bearing and p == parameter:
                return s
        return None

    def value(self, bearing: str, parameter: str, base_bearing):
        """The SI value of `parameter` of `bearing` in this design: its own (`si`) where it
        changes it, else the base case's built `base_bearing`'s (`bearing_input`)."""
        v = self.si(bearing, parameter)
        return bearing_input(base_bearing, parameter) if v is None else v

    def identity(self) -> list:
        """JSON form of what the design changes (its id is a label, not part of it)."""
        return [[b, p, v] for b, p, v, _ in self.overrides]


@dataclass(frozen=True)
class Axis:
    """One axis of the grid: `name`, per level the (bearing, parameter, value, SI value) entries it
    sets (`levels`), and a short text per level (`labels`)."""

    name: str
    levels: tuple[tuple[tuple[str, str, object, object], ...], ...]
    labels: tuple[str, ...]

    def touches(self) -> set:
        return {(b, p) for level in self.levels for b, p, _, _ in level}


@dataclass(frozen=True)
class Space:
    """A parsed design space: name, summary, source file, base machine case (name or absolute
    path), varied bearings, axes, and the stage settings and ranking rules of [screen] and
    [startup] (`settings`: ScreenSettings, StartupSettings, Rules)."""

    name: str
    summary: str
    source: str
    machine: str
    bearings: tuple[str, ...]
    axes: tuple[Axis, ...]
    screen: object
    startup: object
    rules: object

    @property
    def size(self) -> int:
        """Designs in the grid (the base design not counted)."""
        return math.prod(len(a.levels) for a in self.axes) if self.axes else 0

    def designs(self) -> tuple[Design, ...]:
        """The base design, then every grid point in order (module docstring)."""
        width = max(4, len(str(self.size)))
        out = [Design(BASE, (), ())]
        for i, combo in enumerate(itertools.product(*(range(len(a.levels)) for a in self.axes))):
            entries = [e for a, k in zip(self.axes, combo) for e in a.levels[k]]
            out.append(Design(f"d{i + 1:0{width}d}", tuple(combo), tuple(sorted(entries, key=_order))))
        return tuple(out)

    def level_labels(self, design: Design) -> dict:
        """{axis name: label of the design's level} (empty for the base design)."""
        return {a.name: a.labels[k] for a, k in zip(self.axes, design.levels)}

    def restrict(self, keep: dict) -> "Space":
        """The same space with only the listed level indices of some axes ({axis name: [k, ...]})."""
        names = {a.name for a in self.axes}
        unknown = sorted(set(keep) - names)
        if unknown:
            raise InputError("axis", unknown[0], f"one of {sorted(names)}")
        axes = []
        for a in self.axes:
            if a.name not in keep:
                axes.append(a)
                continue
            idx = list(keep[a.name])
            if not idx or any(not 0 <= k < len(a.levels) for k in idx):
                raise InputError(f"levels of axis {a.name}", idx, f"indices in [0, {len(a.levels)})")
            axes.append(Axis(a.name, tuple(a.levels[k] for k in idx), tuple(a.labels[k] for k in idx)))
        return dataclasses.replace(self, axes=tuple(axes))


def _order(entry):
    b, p, _, _ = entry
    return b, p


# ---- reading ----------------------------------------------------------------------------------
def _builtin_spaces() -> dict:
    folder = resources.files("tpjb.reference.cases").joinpath("spaces")
    if not folder.is_dir():
        return {}
    return {f.name[:-5]: f for f in folder.iterdir() if f.name.endswith(".toml") and f.is_file()}


def available_spaces() -> list[tuple[str, str]]:
    """(name, summary) of the built-in design spaces."""
    out = []
    for name, res in sorted(_builtin_spaces().items()):
        space = tomllib.loads(res.read_text(encoding="utf-8")).get("space", {})
        out.append((name, " ".join(str(space.get("summary", "")).split())))
    return out


def _read(name_or_path) -> tuple[dict, str]:
    text = str(name_or_path)
    builtins = _builtin_spaces()
    if text in builtins:
        res = builtins[text]
        source = str(res)
        body = res.read_text(encoding="utf-8")
    else:
        path = Path(text).expanduser()
        if not path.is_file():
            raise InputError("SPACE", text, f"a built-in space ({', '.join(sorted(builtins))}) "
                             "or a path to a space TOML file")
        source = str(path.resolve())
        body = path.read_text(encoding="utf-8")
    try:
        return tomllib.loads(body), source
    except tomllib.TOMLDecodeError as exc:
        raise InputError("<file>", str(exc), "valid TOML", source, "file") from None


def _convert(parameter: str, value, field: str, source: str):
    """SI value of one axis value (the count as int, the pivot kind as text)."""
    p = PARAMETERS[parameter]
    if p.dimension == "count":
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(field, value, "an integer", source)
        return value
    if p.dimension == "choice":
        if not isinstance(value, str) or value not in pivot_kinds():
            raise InputError(field, value, f"one of {', '.join(pivot_kinds())}", source)
        return value
    if p.dimension == "dimensionless" and (isinstance(value, bool) or not isinstance(value, (int, float))):
        raise InputError(field, value, "a plain number", source)
    try:
        return to_si(value, p.dimension, field)
    except InputError as exc:
        raise InputError(field, value, exc.allowed, source) from None


def _entries(parameter: str, value, bearings, all_bearings, field: str, source: str) -> list:
    """(bearing, parameter, value, SI) entries of one value of `parameter` (module docstring)."""
    names = SHORTHANDS.get(parameter, (parameter,))
    if parameter not in PARAMETERS and parameter not in SHORTHANDS:
        allowed = sorted(PARAMETERS) + sorted(SHORTHANDS)
        raise InputError(field, parameter, f"a design parameter, one of {', '.join(allowed)}", source)
    if isinstance(value, str) and value == BASE:
        return []
    if isinstance(value, dict):
        out = []
        for b, v in value.items():
            if b not in all_bearings:
                raise InputError(f"{field}.{b}", v, f"a bearing of the machine ({', '.join(all_bearings)})",
                                 source)
            out += _entries(parameter, v, (b,), all_bearings, f"{field}.{b}", source)
        return out
    return [(b, n, value, _convert(n, value, field, source)) for b in bearings for n in names]


def _label(value) -> str:
    """Short text of a level as written: '6.0 mil', 'impeller_end=5.0 in, coupling_end=4.0 in',
    'taper_arc=5.0 deg, taper_depth=5.0 mil', 'base'."""
    if isinstance(value, dict):
        return ", ".join(f"{k}={_label(v)}" for k, v in value.items()) or BASE
    return str(value)


def _values(axis: Table, parameter: str):
    """The `values` of a single-parameter axis: a list, or a range table."""
    raw = axis.raw_value("values")
    if isinstance(raw, list):
        axis.raw_value("values")
        return raw
    if not isinstance(raw, dict):
        raise axis.error("values", raw, "an array of values or a range { from, to, step | count }")
    rng = Table(raw, axis.source, axis.key_path("values"))
    dim = PARAMETERS[parameter].dimension if parameter in PARAMETERS else \
        PARAMETERS[SHORTHANDS[parameter][0]].dimension
    if dim in ("count", "choice"):
        raise axis.error("values", raw, f"an array (a range needs a continuous parameter, not {parameter})")
    lo = rng.quantity("from", dim) if dim != "dimensionless" else rng.number("from")
    hi = rng.quantity("to", dim) if dim != "dimensionless" else rng.number("to")
    if rng.has("step") == rng.has("count"):
        raise rng.error("step", raw, "exactly one of 'step' or 'count'")
    if rng.has("count"):
        n = rng.integer("count", minimum=1)
        vals = [lo] if n == 1 else [lo + (hi - lo) * k / (n - 1) for k in range(n)]
    else:
        step = rng.quantity("step", dim) if dim != "dimensionless" else rng.number("step")
        if not step > 0 or not hi >= lo:
            raise rng.error("step", raw, "step > 0 and to >= from")
        n = int(math.floor((hi - lo) / step * (1 + 1e-12))) + 1
        vals = [lo + k * step for k in range(n)]
    rng.finish()
    unit = {"length": "m", "angle": "rad", "stiffness": "N/m"}.get(dim)
    return [v if unit is None else f"{v!r} {unit}" for v in vals]


def _axes(root: Table, bearings, all_bearings) -> tuple[Axis, ...]:
    raw = root.raw_value("axis", [])
    if not isinstance(raw, list) or not all(isinstance(a, dict) for a in raw):
        raise root.error("axis", raw, "an array of [[axis]] tables")
    axes, touched, names = [], {}, set()
    for i, a_raw in enumerate(raw):
        a = Table(a_raw, root.source, f"axis[{i}]")
        has_p, has_l = a.has("parameter"), a.has("levels")
        if has_p == has_l:
            raise a.error("parameter", a_raw, "either parameter + values, or levels")
        if has_p:
            param = a.string("parameter")
            if param not in PARAMETERS and param not in SHORTHANDS:
                raise a.error("parameter", param, "a design parameter, one of "
                              + ", ".join(sorted(PARAMETERS) + sorted(SHORTHANDS)))
            name = a.string("name", param)
            vals = _values(a, param)
            levels = [_entries(param, v, bearings, all_bearings, f"{a.key_path('values')}[{k}]",
                               root.source) for k, v in enumerate(vals)]
            labels = [_label(v) for v in vals]
        else:
            name = a.string("name")
            lv = a.raw_value("levels")
            if not isinstance(lv, list) or not lv:
                raise a.error("levels", lv, "a non-empty array of tables { parameter = value, ... } or 'base'")
            levels, labels = [], [_label(v) for v in lv]
            for k, level in enumerate(lv):
                field = f"{a.key_path('levels')}[{k}]"
                if isinstance(level, str) and level == BASE:
                    levels.append([])
                    continue
                if not isinstance(level, dict):
                    raise InputError(field, level, "a table { parameter = value, ... } or 'base'", root.source)
                levels.append([e for p, v in level.items()
                               for e in _entries(p, v, bearings, all_bearings, f"{field}.{p}", root.source)])
        a.finish()
        if not levels:
            raise a.error("values", [], "at least one level")
        if name in names:
            raise a.error("name", name, "a name no other axis has")
        names.add(name)
        ax = Axis(name, tuple(tuple(sorted(level, key=_order)) for level in levels),
                  tuple(labels))
        for key in ax.touches():
            if key in touched:
                raise a.error("parameter", f"{key[1]} of {key[0]}",
                              f"an input no other axis sets (axis {touched[key]!r} sets it too)")
            touched[key] = name
        axes.append(ax)
    return tuple(axes)


def _speed_list(t: Table, key: str, default):
    """Speeds [rad/s] from an array of quantities or a range { from, to, step | count }."""
    raw = t.raw_value(key)
    if raw is None:
        return default
    if isinstance(raw, list):
        vals = t.quantities(key, "speed", minimum=0.0, exclusive_minimum=True)
    else:
        rng = t.table(key)
        lo, hi = rng.quantity("from", "speed"), rng.quantity("to", "speed")
        n = rng.integer("count", minimum=1)
        rng.finish()
        if not 0 < lo <= hi:
            raise t.error(key, raw, "0 < from <= to")
        vals = tuple([lo] if n == 1 else [lo + (hi - lo) * k / (n - 1) for k in range(n)])
    if not vals:
        raise t.error(key, raw, "at least one speed")
    return tuple(sorted(set(vals)))


def _resolve_machine(text: str, source: str) -> str:
    """A built-in case name as is; a path relative to the space file made absolute."""
    if text.endswith(".toml") or "/" in text:
        p = Path(text).expanduser()
        return str(p if p.is_absolute() else (Path(source).parent / p).resolve())
    return text


def load_space(name_or_path, machine: str | None = None) -> Space:
    """Parse a design space (module docstring); `machine` replaces the file's base machine."""
    from tpjb.reference import cases
    from tpjb.validation.sweep.ranking import Rules

    raw, source = _read(name_or_path)
    root = Table(raw, source)
    head = root.table("space")
    name = head.string("name")
    summary = head.string("summary", "")
    base = machine if machine is not None else _resolve_machine(head.string("machine"), source)
    case = cases.load(base)
    if getattr(case, "kind", "") != "machine":
        raise InputError("space.machine", base, "a machine case (kind = 'machine')", source)
    all_bearings = tuple(s.name for s in case.machine.bearings if s.bearing is not None)
    bearings = tuple(head.raw_value("bearings", list(all_bearings)))
    for b in bearings:
        if b not in all_bearings:
            raise head.error("bearings", list(bearings), f"bearings of the machine with a model ({', '.join(all_bearings)})")
    head.finish()
    axes = _axes(root, bearings, all_bearings)

    op = case.operating
    sc = root.table("screen", required=False) or Table({}, source, "screen")
    rated = sc.quantity("rated_speed", "speed", op.rated_speed, minimum=0.0, exclusive_minimum=True)
    lo, hi = op.startup if op.startup else (0.1 * rated, 1.1 * rated)
    screen = ScreenSettings(
        stability_speeds=_speed_list(sc, "stability_speeds", (rated,)),
        response_speeds=_speed_list(sc, "response_speeds", tuple(lo + (hi - lo) * k / 12 for k in range(13))),
        rated_speed=rated,
        unbalance=sc.quantity("unbalance", "unbalance", minimum=0.0, exclusive_minimum=True,
                              default=_largest_startup(case)),
        station=sc.string("station", "impeller"),
        modes=sc.integer("modes", 8, minimum=1, maximum=40))
    rules = Rules(min_film=sc.quantity("min_film", "length", 0.0, minimum=0.0),
                  min_log_dec=sc.number("min_log_dec", 0.0),
                  top=sc.integer("top", 8, minimum=0))
    sc.finish()
    st = root.table("startup", required=False) or Table({}, source, "startup")
    amounts = st.quantities("unbalance", "unbalance", (_largest_startup(case),), minimum=0.0)
    startup = StartupSettings(
        start=st.quantity("from", "speed", lo, minimum=0.0, exclusive_minimum=True),
        end=st.quantity("to", "speed", hi, minimum=0.0, exclusive_minimum=True),
        rate=st.quantity("rate", "angular_acceleration", 300.0 * math.pi / 30.0, minimum=0.0,
                         exclusive_minimum=True),
        amounts=tuple(amounts), station=st.string("station", "impeller"),
        cells=st.integer("cells", 0, minimum=0, maximum=4096) or None,
        settle_time=st.quantity("settle", "time", 3.0, minimum=0.0, exclusive_minimum=True),
        integrator=st.string("integrator", "reference", choices=("fast", "reference")))
    rules = dataclasses.replace(rules, min_film_startup=st.quantity("min_film", "length", 0.0, minimum=0.0))
    st.finish()
    root.finish()
    return Space(name=name, summary=summary, source=source, machine=base, bearings=bearings,
                 axes=axes, screen=screen, startup=startup, rules=rules)


def _largest_startup(case) -> float:
    """The largest amount of the case's 'startup' unbalance set (else of any set) [kg m]."""
    sets = case.operating.unbalances
    chosen = sets.get("startup") or next(iter(sets.values()), None)
    if chosen is None:
        raise InputError("operating.unbalance", "<missing>", "an unbalance set in the machine case, "
                         "or [screen] unbalance in the space file", case.source)
    return max(chosen.amounts)
