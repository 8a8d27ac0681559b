"""A tiny design space on the reduced compressor for the engine, stage and command tests: the
paper's alternate bearings, an impossible design (5 pads of 80 deg) and a 6 mil clearance, with a
one-speed stability screen, two response speeds and a 0.3 s startup ramp on 12 cells."""

import pytest

TINY = '''
[space]
name = "tiny"
summary = "three designs and the base"
machine = "compressor_reduced"

[[axis]]
name = "design"
levels = [
  { pad_count = 4, pad_arc = "80 deg", set_clearance = "6 mil", preload = 0.0, taper_arc = "5 deg", taper_depth = "5 mil", length = { impeller_end = "5.0 in", coupling_end = "4.0 in" } },
  { pad_count = 5, pad_arc = "80 deg" },
  { set_clearance = "6 mil" },
]

[screen]
stability_speeds = ["6300 rpm"]
response_speeds = ["3000 rpm"]
min_log_dec = 0.1
top = 1

[startup]
from = "3000 rpm"
to = "3090 rpm"
rate = "300 rpm/s"
cells = 12
settle = "0.2 s"
'''


@pytest.fixture(scope="session")
def tiny_space_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("spaces") / "tiny.toml"
    path.write_text(TINY)
    return str(path)


@pytest.fixture(scope="session")
def tiny_space(tiny_space_file):
    from tpjb.validation.sweep.space import load_space

    return load_space(tiny_space_file)
