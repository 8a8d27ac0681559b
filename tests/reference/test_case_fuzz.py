"""Fuzzed case files: mutations of the built-in TOML cases end in an InputError or load and run.

Contract checked on every mutation (the case loader's, `tpjb.reference.cases`): loading either
raises the project's `InputError` whose one-line message names the file (an existing file: the
mutant or one of its bases), the key, the value and what is allowed; or it succeeds, and then a
cheap operation on the case (the static equilibrium of every bearing of a bearing case at its
operating point; the undamped modes of a machine case) either works or stops with a one-line
`SimulationError` (no equilibrium, film contact) -- never another exception type, never longer than
the time budget (`BUDGET_S`). Through the command line (`tpjb coefficients MUTANT --speed
3600:3600:1`, in-process) the same mutations give exit status 0 or 2 with one line on stderr.

The strategies (below) mutate one built-in case file at a time.

A mutation starts from one built-in case file, parsed, and changes it the ways a hand-written file
goes wrong: a value of the wrong type, a quantity of the wrong dimension, a magnitude scaled to
zero, negative, NaN, infinite or absurd (1e7 cells, 500 pads, a 1e-12 in clearance, a 1 km
journal), a missing or unknown key, an empty table, overlapping pads, a bad [model] value, the
leading-edge inlet keys (supply_pressure, ram_fraction) good or bad, a bad
``extends`` chain (missing base, a cycle), an asperity contact table ([bearing.<n>.contact])
with good, bad, missing or unknown keys; or the file's bytes are damaged (non-UTF-8 bytes, cut
short). `write_mutant(tmp, mutant)` writes the result and returns the path to load.

The writer is the sweep's (`tpjb.validation.pipeline.toml_text.dumps`, whose round trip
tomllib.loads(dumps(d)) == d for every document of TOML values has its own hypothesis test), so the
mutated document is exactly the dict the strategy built. The wall-time budget and the in-process
command line come from the tests' shared fixtures (`tests/conftest.py`: `wall_budget_cm`,
`cli_outcome`).
"""

from __future__ import annotations

import copy
import math
import re
import tomllib
from importlib import resources
from pathlib import Path

from hypothesis import strategies as st

from tpjb.validation.pipeline.toml_text import dumps

CASES_DIR = Path(str(resources.files("tpjb.reference.cases")))
CASE_FILES = sorted(p.name for p in CASES_DIR.glob("*.toml"))
# Keys whose values are paths relative to the file that writes them (made absolute before a mutant
# is written elsewhere).
_PATH_KEYS = (("machine", "bearing_file"),)


def original(name: str) -> dict:
    """The parsed built-in file `name`, its relative file references made absolute."""
    raw = tomllib.loads((CASES_DIR / name).read_text(encoding="utf-8"))
    for table, key in _PATH_KEYS:
        t = raw.get(table)
        if isinstance(t, dict) and isinstance(t.get(key), str):
            t[key] = str(CASES_DIR / t[key])
    return raw


def _cited(v) -> bool:
    return isinstance(v, dict) and "value" in v


def leaves(doc, prefix=()) -> list[tuple]:
    """Key paths of every value (a cited value ``{value, source}`` counts as one value)."""
    out = []
    if isinstance(doc, dict) and not _cited(doc):
        for k, v in doc.items():
            out += leaves(v, prefix + (k,))
    elif isinstance(doc, list) and doc and all(isinstance(x, dict) for x in doc):
        for i, v in enumerate(doc):
            out += leaves(v, prefix + (i,))
    else:
        out.append(prefix)
    return out


def tables(doc, prefix=()) -> list[tuple]:
    """Key paths of every table (the root included)."""
    out = [prefix] if isinstance(doc, dict) and not _cited(doc) else []
    if isinstance(doc, dict) and not _cited(doc):
        for k, v in doc.items():
            out += tables(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out += tables(v, prefix + (i,))
    return out


def _get(doc, path):
    for k in path:
        doc = doc[k]
    return doc


def _set(doc, path, value):
    holder = _get(doc, path[:-1])
    old = holder[path[-1]]
    if _cited(old):
        old["value"] = value
    else:
        holder[path[-1]] = value


def _delete(doc, path):
    holder = _get(doc, path[:-1])
    del holder[path[-1]]


# ---- values -------------------------------------------------------------------------------------
NUMBERS = (0, -1, 1, 2, 3, 500, 10**7, 10**19, -(10**7), 0.0, -0.0, 1e-300, -2.5, 1e300,
           math.nan, math.inf, -math.inf, 0.5, 1.0)
TEXTS = ("", " ", "abc", "4", "4 lbf", "4 in", "4.0 mil", "1 km", "1e-12 in", "-3 mil", "0 in",
         "nan in", "inf mil", "3600 Hz", "3600 1/s", "3600 rpm", "0 rpm", "1e9 rpm", "75 deg",
         "400 deg", "-75 deg", "1e30 lbf", "-1000 lbf", "nan lbf", "1 kg", "1e-30 kg", "1 Pa*s",
         "1e-30 reyn", "1e9 reyn", "150 SSU", "10 SSU", "abc SSU", "32 cSt", "-400 degF",
         "150 degF", "1e20 psi", "-1 psi", "0 psi", "7850 kg/m**3", "1 kg/m**3", "1e12 kg/m**3",
         "2000 in", "5 in", "1e-9 in", "LBP", "LOP", "tilting", "fixed", "plain", "rigid",
         "sphere", "ball_socket", "flexure", "rocker", "ccw", "cw", "literal", "parabolic", "none",
         "bounded", "contact", "machine", "bearing", "4 in +", "in", "4 in in", "4 lbf*in",
         "1e4 lbf/in", "1e-20 lbf/in", "20 oz*in", "3s", "\u00e9\u00e8", "4\u00a0in")
OTHERS = (True, False, [], [1, 2], ["4 in", "5 in"], ["a"], {}, {"value": "4 in", "sorce": "x"},
          {"value": [], "source": "x"}, {"x": 1})
UNIT = re.compile(r"^\s*([-+0-9.eE]+)\s*(.*)$")
SCALES = (0.0, -1.0, 1e-12, 1e-6, 1e-3, 10.0, 1e3, 1e7, 1e12, math.nan, math.inf)


def _scaled(value, factor):
    """`value` (a number or "<number> <unit>") with its magnitude times `factor`."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, (int, float)):
        r = value * factor
        return int(r) if isinstance(value, int) and math.isfinite(r) and abs(r) < 2**63 else r
    if isinstance(value, str):
        m = UNIT.match(value)
        if m:
            try:
                mag = float(m.group(1)) * factor
            except ValueError:
                return value + "x"
            return f"{mag!r} {m.group(2)}".strip()
    return value


bad_values = st.one_of(st.sampled_from(NUMBERS), st.sampled_from(TEXTS), st.sampled_from(OTHERS),
                       st.integers(-10**9, 10**9),
                       st.floats(allow_nan=True, allow_infinity=True)).map(copy.deepcopy)


# ---- mutations ----------------------------------------------------------------------------------
@st.composite
def _mutate_doc(draw, doc: dict) -> dict:
    """One structural or value mutation of the parsed document `doc` (changed in place)."""
    kind = draw(st.sampled_from(("replace", "scale", "delete", "unknown", "empty", "pads",
                                 "model", "extends", "swap", "inlet", "contact")))
    all_leaves = [p for p in leaves(doc) if p]
    if not all_leaves:                            # an emptied document: only new keys
        doc[draw(st.sampled_from(("case", "bearing", "x")))] = draw(bad_values)
        return doc
    if kind == "replace":
        _set(doc, draw(st.sampled_from(all_leaves)), draw(bad_values))
    elif kind == "scale":
        path = draw(st.sampled_from(all_leaves))
        _set(doc, path, _scaled(_value(doc, path), draw(st.sampled_from(SCALES))))
    elif kind == "delete":
        path = draw(st.sampled_from(all_leaves + [t for t in tables(doc) if t]))
        if isinstance(path[-1], int):            # an entry of an array of tables
            holder = _get(doc, path[:-1])
            holder.pop(path[-1])
        else:
            _delete(doc, path)
    elif kind == "unknown":
        t = draw(st.sampled_from(tables(doc)))
        key = draw(st.sampled_from(("diametre", "x", "value", "sources", "cells", "kind", "notes",
                                    "arc", "\u00fcber", "1", "extends")))
        _get(doc, t)[key] = draw(bad_values)
    elif kind == "empty":
        path = draw(st.sampled_from([t for t in tables(doc) if t] or [()]))
        if path:
            holder = _get(doc, path[:-1])
            holder[path[-1]] = {}
        else:
            doc.clear()
    elif kind == "pads":
        _pads(draw, doc)
    elif kind == "inlet":
        _inlet(draw, doc)
    elif kind == "model":
        doc["model"] = draw(st.one_of(
            st.fixed_dictionaries({}, optional={
                "film": st.sampled_from(("literal", "parabolic", "bogus", 3, "")),
                "cavitation": st.sampled_from(("none", "bounded", "gumbel", True)),
                "pad_inertia": st.sampled_from(("contact", "literal", "x", [])),
                "filmm": st.just("literal")}),
            st.sampled_from(("literal", 1, []))))
    elif kind == "extends":
        case = doc.setdefault("case", {})
        case["extends"] = draw(st.sampled_from(
            ("no_such_case", "missing/base.toml", "", 3, ["table1_bearing"],
             "table1_bearing", "compressor_original", "compressor_original_bearings",
             "@self", "@cycle")))
    elif kind == "swap":                          # a whole value from another key
        a, b = draw(st.sampled_from(all_leaves)), draw(st.sampled_from(all_leaves))
        _set(doc, a, copy.deepcopy(_value(doc, b)))
    elif kind == "contact":
        _contact(draw, doc)
    return doc


# [bearing.<n>.contact] (`tpjb.reference.cases.bearings.parse_contact`): a good table, and per key
# values outside its range, of the wrong dimension or type
GOOD_CONTACT = {"roughness": "0.5 um", "eta_beta_sigma": 0.04, "sigma_over_beta": 1e-3,
                "friction": 0.1, "flow_pressure": "100 MPa", "pad_modulus": "52 GPa",
                "pad_poisson": 0.33, "journal_modulus": "207 GPa", "journal_poisson": 0.3}
BAD_CONTACT = {"roughness": ("0 um", "50 um", "-1 um", "1 psi", "nan um", 3, "1e-3 m"),
               "eta_beta_sigma": (0, 0.9, -0.1, "x", math.nan, True),
               "sigma_over_beta": (0.5, 0, 1e-9, "1e-3 m"),
               "friction": (-0.1, 1.5, math.inf, "0.1", [0.1]),
               "flow_pressure": ("0 MPa", "1e20 psi", "100 mm", -5, "100"),
               "pad_modulus": ("1 Pa", "1e15 psi", "52", "52 GPa*m"),
               "pad_poisson": (0.5, -0.1, 0.7, "0.3"),
               "journal_modulus": ("0 GPa", 2e11), "journal_poisson": (0.6, math.nan)}


def _contact(draw, doc):
    """Give one bearing table a [contact] table: each key good, bad, or absent."""
    bearings = [b for b in (doc.get("bearing") or {}).values() if isinstance(b, dict)]
    if not bearings:
        return
    b = draw(st.sampled_from(bearings))
    table = {}
    for key, good in GOOD_CONTACT.items():
        how = draw(st.sampled_from(("good", "good", "good", "bad", "absent")))
        if how == "good":
            table[key] = {"value": good, "source": "test"} if draw(st.booleans()) else good
        elif how == "bad":
            table[key] = draw(st.sampled_from(BAD_CONTACT[key]))
    if draw(st.integers(0, 5)) == 0:
        table[draw(st.sampled_from(("roughnes", "mu", "sigma")))] = 1.0
    b["contact"] = table if draw(st.integers(0, 9)) else draw(st.sampled_from((3, "x", [])))


def _value(doc, path):
    v = _get(doc, path)
    return v["value"] if _cited(v) else v


INLET_VALUES = {
    "supply_pressure": ("20 psi", "0 psi", "1.4e5 Pa", "2.4 bar", "35 psi", "145 psi", "-1 psi",
                        "1e9 psi", "20 in", "nan psi", "20", 20, "", "inf Pa"),
    "ram_fraction": (0.1, 0.0, 0.25, 1.0, 1.5, -0.1, math.nan, "0.1", "0.1 psi", True, 1e300),
}


def _inlet(draw, doc):
    """The leading-edge inlet keys of one bearing table: good values and bad ones (negative, above
    the hard limit, wrong dimension or type, NaN), one or both keys."""
    bearings = [b for b in (doc.get("bearing") or {}).values() if isinstance(b, dict)]
    if not bearings:
        return
    b = draw(st.sampled_from(bearings))
    for key in draw(st.sampled_from((("supply_pressure",), ("ram_fraction",),
                                     ("supply_pressure", "ram_fraction")))):
        b[key] = draw(st.sampled_from(INLET_VALUES[key]))


def _pads(draw, doc):
    """Overlapping or absurd pads in one bearing table: count x arc >= 360 deg, 500 pads, 1e7
    cells, explicit pivot angles closer than a pad arc."""
    bearings = [b for b in (doc.get("bearing") or {}).values() if isinstance(b, dict)]
    if not bearings:
        return
    b = draw(st.sampled_from(bearings))
    pads = b.setdefault("pads", {})
    what = draw(st.sampled_from(("arc", "count", "cells", "angles", "tiny")))
    if what == "arc":
        pads["arc"] = draw(st.sampled_from(("95 deg", "120 deg", "360 deg", "1e-9 deg")))
    elif what == "count":
        pads["count"] = draw(st.sampled_from((500, 1, 0, 13, 64)))
    elif what == "cells":
        b["cells"] = draw(st.sampled_from((10**7, 3, 4096, 0)))
    elif what == "angles":
        for k in ("orientation", "first_pivot_angle"):
            pads.pop(k, None)
        n = pads.get("count", 4)
        n = n.get("value", 4) if isinstance(n, dict) else n
        n = n if isinstance(n, int) and 0 < n < 50 else 4
        step = draw(st.sampled_from((1.0, 30.0, 360.0 / n)))
        pads["pivot_angles"] = [f"{k * step} deg" for k in range(n)]
    else:
        pads["count"], pads["arc"] = 500, "0.5 deg"


@st.composite
def mutants(draw, files=CASE_FILES):
    """(file name, document or bytes, base documents) of one mutated built-in case file.

    The document is a dict (written by `dumps`) or bytes (damaged text). "@self" and "@cycle" in
    [case].extends are replaced on writing by the mutant's own path and by a second file that
    extends the mutant."""
    name = draw(st.sampled_from(files))
    if draw(st.integers(0, 9)) == 0:             # damaged bytes: 1 in 10
        data = (CASES_DIR / name).read_bytes()
        at = draw(st.integers(0, len(data)))
        how = draw(st.sampled_from(("insert", "cut", "latin1")))
        if how == "insert":
            data = data[:at] + draw(st.sampled_from((b"\xff", b"\xfe\xff", b"\xc3", b"\x00",
                                                      b"\x80abc", b"\xed\xa0\x80"))) + data[at:]
        elif how == "cut":
            data = data[:at]
        else:
            data = data.replace(b"Armentrout", "Armentr\u00f6ut".encode("latin-1"))
        if (CASES_DIR / name).read_text(encoding="utf-8").count('bearing_file = "'):
            # keep the relative bearing file findable from the temporary folder
            data = re.sub(rb'bearing_file = "([^"/]+)"',
                          lambda m: b'bearing_file = "' + str(CASES_DIR).encode() + b"/"
                          + m.group(1) + b'"', data)
        return name, data
    doc = original(name)
    for _ in range(draw(st.integers(1, 3))):
        draw(_mutate_doc(doc))
    return name, doc


# ---- writing ------------------------------------------------------------------------------------
def write_mutant(folder: Path, mutant) -> Path:
    """Write `mutant` (from `mutants`) into `folder`; returns the path to load."""
    name, doc = mutant
    path = folder / f"mutant_{name}"
    if isinstance(doc, bytes):
        path.write_bytes(doc)
        return path
    doc = copy.deepcopy(doc)
    case = doc.get("case")
    if isinstance(case, dict) and case.get("extends") == "@self":
        case["extends"] = path.name
    elif isinstance(case, dict) and case.get("extends") == "@cycle":
        other = folder / "cycle_partner.toml"
        other.write_text(dumps({"case": {"name": "partner", "summary": "extends the mutant",
                                         "extends": path.name}}), encoding="utf-8")
        case["extends"] = other.name
    path.write_text(dumps(doc), encoding="utf-8")
    return path


# ---- the tests ----------------------------------------------------------------------------------
import tempfile            # noqa: E402

import pytest              # noqa: E402
from hypothesis import HealthCheck, given, settings  # noqa: E402

from tpjb.nonlinear.errors import InputError, SimulationError  # noqa: E402
from tpjb.reference import cases  # noqa: E402

# Wall-time budget of one example [s]. The slowest legitimate load-and-solve is 16 pads (the
# loader's bound) of 4096 cells (its bound on cells) per bearing, about 16 / 4 x 0.6 s per
# equilibrium on an idle development machine (0.6 s measured for 4 such pads); 60 s leaves room
# for a shared machine under load (load average 11 on 2 cores was seen), and a hang (a solver that
# does not stop) exceeds any budget.
BUDGET_S = 60.0
DEFAULT = settings(max_examples=250, deadline=None, derandomize=False,
                   suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
SLOW = settings(DEFAULT, max_examples=2500)
BEARING_FILES = [n for n in CASE_FILES
                 if tomllib.loads((CASES_DIR / n).read_text(encoding="utf-8"))["case"].get(
                     "kind", "bearing") == "bearing" or "bearings" in n or n.startswith("table1")]


def check_input_error(exc: InputError, path: Path) -> None:
    """The loader's error contract: one sentence naming an existing file, a key, the value (or
    that it is missing) and the rule (`InputError`'s four kinds)."""
    text = str(exc)
    assert "\n" not in text and text.endswith("."), text
    assert exc.source is not None and Path(exc.source).is_file(), text
    assert exc.field and exc.allowed and exc.allowed in text, text
    if exc.kind == "file":
        assert text.startswith(f"{exc.source} is not "), text
    elif exc.kind == "missing":
        assert text.startswith(f"{exc.source}: {exc.field} is missing: add it ("), text
    else:
        assert text.startswith(f"{exc.source}: {exc.field} = "), text
        assert (" is not allowed: it must be " if exc.kind == "value"
                else " is not a key of this table (") in text, text


def cheap_run(case) -> None:
    """A short computation on a loaded case: equilibrium per bearing, or undamped modes."""
    if case.kind == "machine":
        from tpjb.linear.rotordynamics import undamped_modes

        has_k = all(b.stiffness is not None for b in case.machine.bearings)
        res = undamped_modes(case.machine, None if has_k else [1e8] * len(case.machine.bearings),
                             n_modes=4)
        assert np.all(np.isfinite(res.frequencies))
        return
    from tpjb.linear.equilibrium import solve_equilibrium

    for name, bearing in case.bearings.items():
        res = solve_equilibrium(bearing, case.operating.speed, case.operating.static_loads[name])
        # with an asperity contact model a pad may rest on the journal (h <= 0 is allowed)
        assert res.min_film > 0.0 or (bearing.contact is not None and np.isfinite(res.min_film))


def load_and_run(path: Path, budget) -> str:
    """'input error' / 'loaded' / 'stopped' outcome of one mutant; anything else fails the test.
    budget: the `wall_budget_cm` fixture (a hang fails the test after BUDGET_S)."""
    with budget(BUDGET_S, "no answer"):
        try:
            case = cases.load(path)
        except InputError as exc:
            check_input_error(exc, path)
            return "input error"
        try:
            cheap_run(case)
        except SimulationError as exc:
            assert str(exc).strip(), "a physical stop says why"
            return "stopped"
        return "loaded"


import numpy as np  # noqa: E402


def _fuzz_load(mutant, budget):
    with tempfile.TemporaryDirectory() as folder:
        load_and_run(write_mutant(Path(folder), mutant), budget)


@DEFAULT
@given(mutants())
def test_mutated_case_files_end_in_input_error_or_load_and_run(wall_budget_cm, mutant):
    _fuzz_load(mutant, wall_budget_cm)


@pytest.mark.slow
@SLOW
@given(mutants())
def test_mutated_case_files_end_in_input_error_or_load_and_run_many(wall_budget_cm, mutant):
    _fuzz_load(mutant, wall_budget_cm)


def _fuzz_cli(mutant, cli_outcome):
    """Exit 0 with nothing on stderr, or 2 with one line (`CliOutcome.check`)."""
    with tempfile.TemporaryDirectory() as folder:
        path = write_mutant(Path(folder), mutant)
        outcome = cli_outcome(["coefficients", str(path), "--speed", "3600:3600:1"], BUDGET_S,
                              "no answer")
    outcome.check(allowed=(0, 2), prefix="tpjb coefficients: ")


CLI = settings(DEFAULT, max_examples=60)


@CLI
@given(mutants(BEARING_FILES))
def test_mutated_bearing_case_through_the_command_line_exits_0_or_2_with_one_line(cli_outcome, mutant):
    _fuzz_cli(mutant, cli_outcome)


@pytest.mark.slow
@settings(CLI, max_examples=600)
@given(mutants(BEARING_FILES))
def test_mutated_bearing_case_through_the_command_line_many(cli_outcome, mutant):
    _fuzz_cli(mutant, cli_outcome)


@pytest.mark.parametrize("name", CASE_FILES)
def test_unmutated_round_trip_loads_like_the_builtin(name, tmp_path):
    """The writer is faithful: an unmutated document written by `dumps` loads to the same case."""
    path = write_mutant(tmp_path, (name, original(name)))
    a, b = cases.load(path), cases.load(name[:-5])
    if a.kind == "machine":
        assert a.machine == b.machine
    else:
        assert a.bearings == b.bearings and a.operating == b.operating


# Each physically absurd input (1e7 cells, 500 pads, a 1e-12 in clearance, a 1 km journal, an inlet
# pressure below 0 or above 1 MPa or of the wrong dimension, a ram fraction above 1) is an input error naming its key (not a computation); the
# bearing file's text is edited at one key. (file, key path in the message, old text, new text)
ABSURD = [
    ("table1_bearing", "bearing.example.cells", "value = 40,", "value = 10000000,"),
    ("table1_bearing", "bearing.example.pads.count", "value = 4,", "value = 500,"),
    ("table1_bearing", "bearing.example.pads.arc", 'value = "75 deg"', 'value = "0.5 deg"'),
    ("table1_bearing", "bearing.example.pads.arc", 'value = "75 deg"', 'value = "95 deg"'),
    ("table1_bearing", "bearing.example.geometry.set_clearance", 'value = "4.0 mil"',
     'value = "1e-12 in"'),
    ("table1_bearing", "bearing.example.geometry.diameter", 'value = "5.0 in"', 'value = "1 km"'),
    ("table1_bearing", "bearing.example.geometry.length", 'value = "4.0 in"', 'value = "4 m"'),
    ("table1_bearing", "operating.speed", 'value = "3600 rpm"', 'value = "3.6e10 rpm"'),
    ("compressor_original_bearings", "lubricant.kinematic_viscosity", '"150 SSU"', '"1.5e8 SSU"'),
    ("compressor_original_bearings", "lubricant.temperature", '"150 degF"', '4460'),
    ("table1_bearing", "bearing.example.lubricant.viscosity", 'value = "3.0e-6 reyn"',
     'value = "1e-30 reyn"'),
    ("table1_bearing", "case.name", 'name = "table1_bearing"', 'name = " "'),
    ("table1_bearing", "bearing.example.supply_pressure", 'cells = { value = 40,',
     'supply_pressure = "-2 psi"\ncells = { value = 40,'),
    ("table1_bearing", "bearing.example.supply_pressure", 'cells = { value = 40,',
     'supply_pressure = "2000 psi"\ncells = { value = 40,'),
    ("table1_bearing", "bearing.example.supply_pressure", 'cells = { value = 40,',
     'supply_pressure = "20 in"\ncells = { value = 40,'),
    ("table1_bearing", "bearing.example.ram_fraction", 'cells = { value = 40,',
     'ram_fraction = 1.2\ncells = { value = 40,'),
    ("table1_bearing", "bearing.example.ram_fraction", 'cells = { value = 40,',
     'ram_fraction = "0.1"\ncells = { value = 40,'),
]


@pytest.mark.parametrize("key", sorted(BAD_CONTACT))
def test_bad_contact_values_are_one_line_errors_naming_key_value_and_range(key, tmp_path):
    for bad in BAD_CONTACT[key]:
        raw = original("table1_bearing.toml")
        raw["bearing"]["example"]["contact"] = {**GOOD_CONTACT, key: bad}
        path = write_mutant(tmp_path, ("table1_bearing.toml", raw))
        with pytest.raises(InputError) as info:
            cases.load(path)
        check_input_error(info.value, path)
        assert info.value.field == f"bearing.example.contact.{key}", (key, bad, str(info.value))


def test_a_good_contact_table_loads_and_its_absence_is_no_contact(tmp_path):
    from tpjb.nonlinear.bearing import AsperityContact

    raw = original("table1_bearing.toml")
    raw["bearing"]["example"]["contact"] = dict(GOOD_CONTACT)
    b = cases.load(write_mutant(tmp_path, ("table1_bearing.toml", raw))).bearing()
    assert b.contact == AsperityContact(roughness=0.5e-6, eta_beta_sigma=0.04,
                                        sigma_over_beta=1e-3, friction=0.1, flow_pressure=1e8,
                                        pad_modulus=5.2e10, pad_poisson=0.33)
    assert cases.load("table1_bearing").bearing().contact is None
    for key in ("roughness", "flow_pressure", "pad_poisson"):
        raw["bearing"]["example"]["contact"] = {k: v for k, v in GOOD_CONTACT.items() if k != key}
        with pytest.raises(InputError, match=f"contact.{key}.*required"):
            cases.load(write_mutant(tmp_path, ("table1_bearing.toml", raw)))


@pytest.mark.parametrize("name, key, old, new", ABSURD, ids=[f"{a[1]}={a[3]}" for a in ABSURD])
def test_absurd_sizes_are_input_errors(name, key, old, new, tmp_path):
    text = (CASES_DIR / f"{name}.toml").read_text(encoding="utf-8")
    assert text.count(old) == 1, f"test setup: {old!r} must occur once in {name}.toml"
    path = tmp_path / f"{name}.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    with pytest.raises(InputError) as info:
        cases.load(path)
    check_input_error(info.value, path)
    assert info.value.field == key and str(path) == info.value.source


def test_thin_shaft_is_an_input_error(tmp_path):
    raw = original("compressor_original.toml")
    raw["rotor"]["shaft"][3]["outer_diameter"] = "4.5e-24 in"
    path = write_mutant(tmp_path, ("compressor_original.toml", raw))
    with pytest.raises(InputError) as info:
        cases.load(path)
    check_input_error(info.value, path)
    assert info.value.field == "rotor.shaft[3].outer_diameter"


@pytest.mark.parametrize("table, key, value", [
    ("machine", "bearing_file", "x" * 5000 + ".toml"),      # a name the file system refuses
    ("case", "extends", "y" * 5000 + ".toml"),
    ("case", "extends", "missing/base.toml"),
])
def test_unusable_file_references_are_input_errors(table, key, value, tmp_path):
    raw = original("compressor_reduced.toml")
    raw[table][key] = value
    path = write_mutant(tmp_path, ("compressor_reduced.toml", raw))
    with pytest.raises(InputError) as info:
        cases.load(path)
    check_input_error(info.value, path)
    assert info.value.field == f"{table}.{key}"
