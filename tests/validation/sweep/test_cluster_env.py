"""The sweep's LocalCluster workers run one BLAS thread whatever this process's setting: a
distributed nanny takes its pre-spawn environment from its own process's variables ahead of its
one-thread default, so with OPENBLAS_NUM_THREADS=2 here the workers would compute with two threads
and the Dask table would differ from the local pool's (found on a clean-clone run with
OPENBLAS_NUM_THREADS=2: 13 rows differed)."""

import logging
import os

import pytest

pytest.importorskip("distributed")
if not os.path.exists("/proc/self/environ"):
    pytest.skip("needs /proc/self/environ (Linux)", allow_module_level=True)


def _thread_settings():
    """The BLAS thread variables the worker process *started* with (/proc/self/environ: the
    environment at exec, before numpy was imported; later os.environ updates do not show there)."""
    with open("/proc/self/environ", "rb") as fh:
        env = dict(item.split(b"=", 1) for item in fh.read().split(b"\0") if b"=" in item)
    return {k: env.get(k.encode(), b"").decode() or None
            for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")}


def test_local_cluster_workers_are_single_threaded_under_a_multithreaded_parent(monkeypatch):
    from distributed import Client

    from tpjb.validation.sweep.engine import local_cluster

    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "2")
    monkeypatch.setenv("OMP_NUM_THREADS", "2")
    with local_cluster(1, dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        seen = client.submit(_thread_settings).result()
    assert seen == {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    assert os.environ["OPENBLAS_NUM_THREADS"] == "2"          # this process's setting is restored
