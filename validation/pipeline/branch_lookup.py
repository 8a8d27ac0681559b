"""Finding a computed branch of periodic orbits for a run: the branch files a folder holds (those
`branch_runs.machine_branch` writes, e.g. study `jump-map`'s) matched to a machine, an unbalance
and a speed range by the identity each file records, so that a study judging jumps can take them
from folds of the branch where one exists instead of from a ramp.

    finished_branches(folder) -> [BranchResult]      every finished branch file, read once
    find_branch(branches, case, unbalance, station, start, end) -> BranchResult or None

A file matches when it is a branch in speed of the same case (path or name: compared by the file
stem, as the result store canonicalises case paths), at the same unbalance [kg m] (to 1e-9
relative) and station index, with no what-if cavitation pressure and no run-request changes
(`request.RunRequest`: the case file as it is), its status "finished" and its
range covering [start, end] [rad/s] (to 1e-9 relative). Unreadable files are skipped.
"""

from __future__ import annotations

import math
import os
from pathlib import Path


def _stem(case) -> str:
    return Path(str(case)).stem


def _matches(identity: dict, case, unbalance: float, station: int, start: float,
             end: float) -> bool:
    u = identity.get("unbalance_kg_m")
    lo, hi = identity.get("start"), identity.get("end")
    return (identity.get("parameter") == "speed" and _stem(identity.get("case")) == _stem(case)
            and u is not None and math.isclose(float(u), unbalance, rel_tol=1e-9)
            and int(identity.get("station", -1)) == int(station)
            and identity.get("cavitation_pressure_pa") is None and not identity.get("changes")
            and lo is not None and hi is not None
            and float(lo) <= start * (1 + 1e-9) and float(hi) >= end * (1 - 1e-9))


def finished_branches(folder) -> list:
    """Every finished branch file in `folder` (a BranchResult each, read once; files that are not
    branch results, or are damaged, are skipped); [] when folder is None or not a folder."""
    from tpjb.nonlinear.branch_results import BranchResult
    from tpjb.nonlinear.errors import InputError

    if folder is None or not os.path.isdir(folder):
        return []
    out = []
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".npz"):
            continue
        try:
            r = BranchResult.load(os.path.join(folder, name))
        except (InputError, OSError):            # not a branch file, or a damaged one
            continue
        if r.status == "finished":
            out.append(r)
    return out


def find_branch(branches, case, unbalance: float, station: int, start: float, end: float):
    """The branch among `branches` (`finished_branches`) of machine `case` at `unbalance` [kg m]
    on rotor station index `station` covering speeds [start, end] [rad/s] (module docstring), or
    None."""
    return next((r for r in branches if _matches(r.metadata.get("identity", {}), case, unbalance,
                                                 station, start, end)), None)
