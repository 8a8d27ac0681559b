"""Result files: checksum stored with the content, corrupted or truncated files refused, the
provenance (versions, git revision) recorded."""

import json
import os

import numpy as np
import pytest

from tpjb.nonlinear import results as res
from tpjb.nonlinear.errors import InputError

NAMES = ("t", "state")


def _write(tmp_path):
    arrays = {"t": np.linspace(0.0, 1.0, 50), "state": np.arange(200.0).reshape(50, 4)}
    path = res.save_arrays(tmp_path / "run.npz", arrays, {"kind": "test"}, {"t": "s"})
    return path, arrays


def test_round_trip_keeps_arrays_and_records_provenance(tmp_path):
    path, arrays = _write(tmp_path)
    got, meta = res.load_arrays(path, NAMES)
    for k in NAMES:
        np.testing.assert_array_equal(got[k], arrays[k])
    prov = meta["provenance"]
    assert prov["numpy"] == np.__version__ and prov["python"] and prov["git_revision"]
    assert meta["format"] == res.FORMAT and meta["kind"] == "test"


def test_checksum_is_over_content_not_file_bytes():
    # The same arrays and metadata give the same checksum; one changed element changes it.
    a = {"t": np.arange(5.0)}
    c0 = res.content_checksum(a, json.dumps({"k": 1}))
    assert c0 == res.content_checksum({"t": np.arange(5.0)}, json.dumps({"k": 1}))
    b = {"t": np.arange(5.0)}
    b["t"][3] = np.nextafter(b["t"][3], 10.0)       # one ulp
    assert res.content_checksum(b, json.dumps({"k": 1})) != c0
    assert res.content_checksum(a, json.dumps({"k": 2})) != c0


@pytest.mark.parametrize("where", [0.3, 0.5, 0.7, 0.9])
def test_a_flipped_byte_is_refused(tmp_path, where):
    path, _ = _write(tmp_path)
    data = bytearray(open(path, "rb").read())
    i = int(where * len(data))
    data[i] ^= 0xFF
    open(path, "wb").write(bytes(data))
    with pytest.raises(InputError, match="corrupted|truncated|checksum"):
        res.load_arrays(path, NAMES)


@pytest.mark.parametrize("keep", [0.0, 0.2, 0.6, 0.99])
def test_a_truncated_file_is_refused(tmp_path, keep):
    path, _ = _write(tmp_path)
    data = open(path, "rb").read()
    open(path, "wb").write(data[:int(keep * len(data))])
    with pytest.raises(InputError, match="corrupted|truncated|checksum"):
        res.load_arrays(path, NAMES)


def test_a_file_without_checksum_loads_unverified(tmp_path):
    # Results written before checksums were stored stay readable, marked unverified (a checkpoint
    # restore refuses them: tests/nonlinear/test_runs.py).
    path = os.path.join(tmp_path, "old.npz")
    np.savez(path, metadata=np.array(json.dumps({"format": res.FORMAT})), t=np.zeros(3),
             state=np.zeros((3, 2)))
    _, meta = res.load_arrays(path, NAMES)
    assert meta["checksum_verified"] is False
    path2, _ = _write(tmp_path)
    assert res.load_arrays(path2, NAMES)[1]["checksum_verified"] is True
