"""`tpjb coefficients`: speed parsing, files written, JSON in SI consistent with the API."""

import json
import math

import numpy as np
import pytest

from tpjb.linear.coefficients import bearing_coefficients
from tpjb.nonlinear.errors import InputError
from tpjb.reference import cases
from tpjb.validation import cli
from tpjb.validation.cli.coefficients import parse_speeds


def test_parse_speeds_units_and_plain_rpm():
    rpm = math.pi / 30
    np.testing.assert_allclose(parse_speeds("500rpm:7000rpm:500rpm"), np.arange(500, 7001, 500) * rpm)
    np.testing.assert_allclose(parse_speeds("500:1500:500"), np.array([500, 1000, 1500]) * rpm)
    np.testing.assert_allclose(parse_speeds("50 rad/s"), [50.0])
    for bad in ("1:2", "7000:500:500", "a:b:c", "0:10:5"):
        with pytest.raises(InputError):
            parse_speeds(bad)


def test_cli_writes_table_json_csv_plot(tmp_path, capsys):
    j, c, p = tmp_path / "c.json", tmp_path / "c.csv", tmp_path / "c.png"
    rc = cli.main(["coefficients", "table1_bearing", "compressor_original_bearings", "--speed",
                   "3000:3600:600", "--json", str(j), "--csv", str(c), "--plot", str(p)])
    assert rc == 0
    out = capsys.readouterr().out
    assert "kxx_lbf/in" in out and "min_film_mil" in out
    doc = json.loads(j.read_text())
    assert doc["units"]["k"] == "N/m" and len(doc["series"]) == 3        # 1 + 2 bearings
    pt = doc["series"][0]["points"][1]
    case = cases.load("table1_bearing")
    ref = bearing_coefficients(case.bearing(), 3600 * math.pi / 30,
                               case.operating.static_loads["example"]).reduced.as_dict()
    for k in ("kxx", "kyy", "cxx", "cyy"):
        assert math.isclose(pt[k], ref[k], rel_tol=1e-9)
    assert c.read_text().count("\n") == 1 + 3 * 2
    assert p.stat().st_size > 10000


def test_cli_bad_speed_is_usage_error(capsys):
    assert cli.main(["coefficients", "table1_bearing", "--speed", "1:2"]) == 2
    assert "--speed" in capsys.readouterr().err
