"""`--model` on the commands: the paper-literal options reach the models by a variant case file,
giving what the options give when set on the bearing directly; bad options exit 2 on one line."""

import dataclasses
import json
import math

import pytest

from tpjb.linear.coefficients import bearing_coefficients
from tpjb.nonlinear.bearing import ModelOptions
from tpjb.reference import cases
from tpjb.validation.cli import main


def test_model_option_equals_the_options_set_on_the_bearing(tmp_path):
    out = tmp_path / "k.json"
    assert main(["coefficients", "table1_bearing", "--speed", "3600:3600:1", "--model",
                 "film=literal,cavitation=none", "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    c = cases.load("table1_bearing")
    name, b = next(iter(c.bearings.items()))
    b = dataclasses.replace(b, model=ModelOptions(film="literal", cavitation="none"))
    ref = bearing_coefficients(b, 3600 * math.pi / 30, c.operating.static_loads[name])
    series = doc["series"][0]
    assert "film=literal" in series["label"]      # the variant's name is what the results carry
    point = series["points"][0]
    # the same film, statics and finite differences run: equal to round-off
    assert point["kxx"] == pytest.approx(ref.reduced.K[0, 0], rel=1e-9)
    assert point["cyy"] == pytest.approx(ref.reduced.C[1, 1], rel=1e-9)
    default = bearing_coefficients(next(iter(c.bearings.values())), 3600 * math.pi / 30,
                                   c.operating.static_loads[name])
    assert abs(point["kxx"] / default.reduced.K[0, 0] - 1) > 0.01    # and the options do act


@pytest.mark.parametrize("spec, words", [("film=lit", "model.film"), ("films=literal", "--model"),
                                          ("film", "--model")])
def test_bad_model_options_exit_2_with_one_line(spec, words, capsys):
    assert main(["coefficients", "table1_bearing", "--speed", "3600:3600:1", "--model", spec]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0]


def test_startup_run_file_is_named_by_the_case_stem_in_the_output_folder(tmp_path):
    """A case given as a path -- as every --model variant is (a temporary TOML file) -- names its
    run file by its stem, directly in the output folder (not in folders named after its path)."""
    from tpjb.reference.units import OZ_IN
    from tpjb.validation.cli import _model_option
    from tpjb.validation.cli.transient import startup_file

    variant = _model_option.variant("compressor_original", {"cavitation": "none"})
    out = str(tmp_path)
    path = startup_file(out, variant, 20 * OZ_IN)
    assert path == str(tmp_path / "startup_compressor_original+cavitation=none_20ozin.npz")
    assert startup_file(out, "compressor_original", 5 * OZ_IN) == \
        str(tmp_path / "startup_compressor_original_5ozin.npz")
