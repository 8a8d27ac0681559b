"""`tpjb modes | critical-map | campbell | unbalance-response` through tpjb.validation.cli.main.

Expected values come from the library API called directly (the CLI must only parse and pass on),
from physical invariants (criticals rise with bearing stiffness), and from the quasi-static lever
rule (bearing loads of an unbalance far below the first critical).
"""

import csv
import json
import math

import numpy as np
import pytest

from tpjb.linear.rotordynamics import critical_speeds
from tpjb.reference import cases
from tpjb.reference.units import INCH as IN, LBF, OZ
from tpjb.validation import cli
from tpjb.validation.studies.compressor.linear_1987 import response

STIFF = "impeller_end=450000 lbf/in, coupling_end=350000 lbf/in"


def test_modes_prints_writes_json_and_plot(tmp_path, capsys):
    js, png = tmp_path / "modes.json", tmp_path / "modes.png"
    assert cli.main(["modes", "compressor_original", "--bearing-stiffness", STIFF, "--modes", "3",
                     "--json", str(js), "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "impeller_end" in out and "mode" in out
    doc = json.loads(js.read_text())
    mach = cases.load("compressor_original").machine
    k = [350000 * LBF / IN, 450000 * LBF / IN]
    expect = critical_speeds(mach, k, n=3) * 30 / math.pi
    # the CLI passes the stiffness through unchanged: same eigenproblem, round-off only
    assert [m["rpm"] for m in doc["modes"]] == pytest.approx(expect, rel=1e-9)
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"


def test_critical_map_is_monotone_in_stiffness(tmp_path):
    path, png = tmp_path / "map.csv", tmp_path / "map.png"
    assert cli.main(["critical-map", "compressor_reduced", "--points", "7", "--modes", "3",
                     "--csv", str(path), "--plot", str(png)]) == 0
    rows = list(csv.reader(path.open()))
    assert rows[0][0] == "stiffness_lbf/in" and len(rows) == 8
    crit = np.array([[float(v) for v in r[1:]] for r in rows[1:]])
    # Rayleigh: adding stiffness never lowers an undamped natural frequency
    assert np.all(np.diff(crit, axis=0) >= -1e-9 * crit[1:])
    assert png.exists()


def test_campbell_writes_csv_and_plot(tmp_path, capsys):
    path, png = tmp_path / "c.csv", tmp_path / "c.png"
    assert cli.main(["campbell", "compressor_original", "--speed", "0:6000:3000", "--modes", "4",
                     "--csv", str(path), "--plot", str(png)]) == 0
    assert "synchronous crossings" in capsys.readouterr().out
    rows = list(csv.reader(path.open()))
    assert len(rows) == 4 and [float(r[0]) for r in rows[1:]] == pytest.approx([0, 3000, 6000])
    assert png.exists()


def test_unbalance_response_matches_the_api_and_writes_files(tmp_path):
    c, j, p = tmp_path / "u.csv", tmp_path / "u.json", tmp_path / "u.png"
    assert cli.main(["unbalance-response", "compressor_original", "--unbalance", "4.5 oz*in @ impeller",
                     "--speed", "500:6500:1500", "--csv", str(c), "--json", str(j), "--plot", str(p)]) == 0
    rows = list(csv.reader(c.open()))
    head = rows[0]
    speeds = [float(r[0]) for r in rows[1:]]
    assert speeds == pytest.approx([500, 2000, 3500, 5000, 6500])
    col = head.index("impeller_end_load_lbf")
    api = response(cases.load("compressor_original"), speeds)
    expect = api.load_amplitude("impeller_end") / LBF
    # CSV carries 8 significant digits
    assert [float(r[col]) for r in rows[1:]] == pytest.approx(expect, rel=1e-7)
    doc = json.loads(j.read_text())
    assert set(doc["summary"]) == {"coupling_end", "impeller_end"}
    assert p.exists()


def test_unbalance_response_quasi_static_lever_rule(tmp_path):
    # at 30 rpm inertia is (30/2400)^2 ~ 2e-4 of the load: bearing loads follow the lever rule (0.1 %)
    c = tmp_path / "u.csv"
    assert cli.main(["unbalance-response", "compressor_reduced", "--unbalance", "10 oz*in @ impeller @ 45 deg",
                     "--speed", "30", "--csv", str(c)]) == 0
    row = dict(zip(*list(csv.reader(c.open()))))
    case = cases.load("compressor_reduced")
    z = case.machine.rotor.station_z
    zc, zi, zu = (z[case.station(n)] for n in ("coupling_end", "impeller_end", "impeller"))
    f = 10 * OZ * IN * (30 * math.pi / 30) ** 2 / LBF
    assert float(row["impeller_end_load_lbf"]) == pytest.approx(f * (zu - zc) / (zi - zc), rel=1e-3)
    assert float(row["coupling_end_load_lbf"]) == pytest.approx(f * (zu - zi) / (zi - zc), rel=1e-3)


@pytest.mark.parametrize("argv, needle", [
    (["unbalance-response", "compressor_original", "--unbalance", "4.5 oz*in @ nowhere", "--speed", "500"],
     "nowhere"),
    (["unbalance-response", "compressor_original", "--unbalance", "4.5 lbf", "--speed", "500"], "--unbalance"),
    (["unbalance-response", "compressor_original", "--unbalance", "4.5 oz*in @ impeller", "--speed", "7000:500:50"],
     "--speed"),
    (["modes", "compressor_original", "--bearing-stiffness", "thrust=1 lbf/in"], "thrust"),
    (["modes", "compressor_original_bearings"], "machine case"),
    (["critical-map", "compressor_original", "--stiffness", "1e6:1e4 lbf/in"], "LOW < HIGH"),
])
def test_bad_input_is_a_usage_error(argv, needle, capsys):
    assert cli.main(argv) == 2
    assert needle in capsys.readouterr().err


def test_modes_forward_synchronous_passes_the_option_through(tmp_path):
    js = tmp_path / "f.json"
    assert cli.main(["modes", "compressor_reduced", "--synchronous", "forward", "--modes", "2",
                     "--json", str(js)]) == 0
    mach = cases.load("compressor_reduced").machine
    expect = critical_speeds(mach, None, n=2, synchronous="forward") * 30 / math.pi
    assert [m["rpm"] for m in json.loads(js.read_text())["modes"]] == pytest.approx(expect, rel=1e-9)


def test_speed_specs():
    from tpjb.validation.cli.rotor import parse_speeds

    assert parse_speeds("50:100:25 rad/s") == pytest.approx([50.0, 75.0, 100.0], rel=1e-12)
    assert parse_speeds("1000,2000") == pytest.approx([1000 * math.pi / 30, 2000 * math.pi / 30], rel=1e-12)
    assert parse_speeds("500:7000:50").size == 131          # stop included when on the grid


@pytest.mark.parametrize("model", ["synchronous", pytest.param("frequency", marks=pytest.mark.slow),
                                   "pad-dofs"])
def test_campbell_bearing_models_match_the_api(model, tmp_path, capsys):
    """--bearing-model passes through to the API: the CSV equals a direct call (same computation:
    round-off of the printed 8 significant digits). The frequency route (Newton per mode, ~10 s
    on a loaded machine) is slow-marked; its API is covered by tests/linear/test_padded_system.py."""
    from tpjb.linear.padded_system import BearingModels, campbell_pad_dofs
    from tpjb.linear.rotordynamics import campbell, campbell_frequency

    path = tmp_path / "c.csv"
    assert cli.main(["campbell", "compressor_original", "--speed", "6300", "--modes", "3",
                     "--bearing-model", model, "--csv", str(path)]) == 0
    assert f"bearings: {model}" in capsys.readouterr().out
    rows = list(csv.reader(path.open()))
    got = np.array([float(v) for v in rows[1][1::3]])
    mach = cases.load("compressor_original").machine
    w, bm = [6300 * math.pi / 30], BearingModels(mach)
    ref = {"synchronous": lambda: campbell(mach, w, bm.synchronous, n_modes=3),
           "frequency": lambda: campbell_frequency(mach, w, bm.impedance, n_modes=3),
           "pad-dofs": lambda: campbell_pad_dofs(mach, w, bm, n_modes=3)}[model]()
    np.testing.assert_allclose(got, ref.frequencies[0] * 30 / math.pi, rtol=1e-7)


def test_unbalance_response_pad_dofs_and_synchronous_models(tmp_path):
    """pad-dofs vs synchronous bearing models: with the casing, the two differ only by the pad
    inertia under casing acceleration (absolute vs housing-relative pad DOFs, see
    tpjb.linear.padded_system): relative difference of the peak load below 1e-3."""
    out = {}
    for model in ("synchronous", "pad-dofs"):
        js = tmp_path / f"{model}.json"
        assert cli.main(["unbalance-response", "compressor_original", "--unbalance", "4.5 oz*in @ impeller",
                         "--speed", "3000,6300", "--bearing-model", model, "--json", str(js)]) == 0
        out[model] = json.loads(js.read_text())["response_si"]["bearings"]
    for b in out["synchronous"]:
        a = np.array(out["pad-dofs"][b]["load_amplitude_N"])
        s = np.array(out["synchronous"][b]["load_amplitude_N"])
        assert np.all(np.abs(a / s - 1) <= 1e-3)
    assert cli.main(["unbalance-response", "compressor_original", "--unbalance", "4.5 oz*in @ impeller",
                     "--speed", "6300", "--bearing-model", "pad-dofs", "--bearing-stiffness", "1e5 lbf/in"]) == 2
