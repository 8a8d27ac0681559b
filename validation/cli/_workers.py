"""Worker processes of the commands that run many transients (`tpjb startup`).

    pool(jobs) -> ProcessPoolExecutor (context manager)

Every run goes to a worker process, also with --jobs 1, so that a result file does not depend on
the number of processes or on this process's thread settings:

* workers are started with "spawn" (fresh interpreters) and the environment of
  `tpjb.validation.sweep.engine.SINGLE_THREAD_ENV` (one BLAS / OpenMP / numba thread each): a
  multi-threaded BLAS may sum in another order from one thread count to another, and this process
  fixed its own thread count when it loaded NumPy, before any option was read; every run then
  computes with the same one-thread libraries whatever --jobs is;
* a worker ends itself when the process that started it is gone (a `kill -9` of the command
  orphans its workers, which would otherwise finish their runs and write into the output folder
  while a `--resume` writes there too): a daemon thread polls the parent pid every
  PARENT_POLL_S seconds and calls os._exit. The files a worker writes are atomic
  (`tpjb.nonlinear.results.write_atomic`), so ending it at any instant leaves no partial file
  under a final name.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import threading
import time

PARENT_POLL_S = 0.2
EXIT_ORPHANED = 3


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(PARENT_POLL_S)
    os._exit(EXIT_ORPHANED)


def _start_worker(parent: int, env: dict) -> None:
    """Worker initializer: the single-thread settings (for libraries loaded after this) and the
    parent watch."""
    os.environ.update(env)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True,
                     name="tpjb-parent-watch").start()


@contextlib.contextmanager
def pool(jobs: int):
    """A spawn-started ProcessPoolExecutor of `jobs` single-threaded workers that end with this
    process (module docstring); shut down (pending work cancelled) on leaving."""
    from concurrent.futures import ProcessPoolExecutor

    from tpjb.validation.sweep.engine import SINGLE_THREAD_ENV, environment

    with environment(SINGLE_THREAD_ENV):     # inherited by the spawned interpreters at start
        executor = ProcessPoolExecutor(max_workers=max(1, int(jobs)),
                                       mp_context=multiprocessing.get_context("spawn"),
                                       initializer=_start_worker,
                                       initargs=(os.getpid(), dict(SINGLE_THREAD_ENV)))
        try:
            yield executor
        finally:
            executor.shutdown(wait=True, cancel_futures=True)
