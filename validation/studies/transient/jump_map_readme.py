"""The README figure of the jump case, redrawn from run files (nothing is run).

    python -m tpjb.validation.studies.transient.jump_map_readme BRANCH.npz RAMP.npz [RAMP.npz ...]
        [--labels A,B,...] [--out F.svg]

BRANCH: a branch in the unbalance at one speed (`tpjb branch CASE --param unbalance ...`), whose
fold the figure marks; RAMP: startup result files (`tpjb startup`, run-ups or run-downs) at the
fold's unbalance, overlaid against speed with the fold speed. The drawing is
`tpjb.validation.plots.jump_map.jump_case_figure`; the default output is the repository's
validation/docs/figures/jump_case.svg.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tpjb.nonlinear.errors import InputError

FIGURE = Path(__file__).resolve().parents[2] / "docs" / "figures" / "jump_case.svg"


def main(argv=None) -> int:
    from tpjb.nonlinear.branch_results import BranchResult
    from tpjb.nonlinear.results import MachineResult
    from tpjb.validation.plots.jump_map import jump_case_figure

    p = argparse.ArgumentParser(prog="python -m tpjb.validation.studies.transient.jump_map_readme",
                                description=__doc__.splitlines()[0])
    p.add_argument("branch")
    p.add_argument("ramps", nargs="+")
    p.add_argument("--labels", default="", help="comma-separated legend labels, one per ramp")
    p.add_argument("--out", default=str(FIGURE))
    a = p.parse_args(argv)
    try:
        br = BranchResult.load(a.branch)
        if br.metadata.get("parameter") != "unbalance":
            raise InputError("BRANCH", a.branch, "a branch in the unbalance at one speed "
                             "(tpjb branch CASE --param unbalance)")
        labels = [s.strip() for s in a.labels.split(",")] if a.labels else list(a.ramps)
        if len(labels) != len(a.ramps):
            raise InputError("--labels", a.labels, f"{len(a.ramps)} labels, one per ramp")
        ramps = {lab: MachineResult.load(f) for lab, f in zip(labels, a.ramps)}
    except InputError as exc:
        print(f"jump_map_readme: {exc}", file=sys.stderr)
        return 2
    print(jump_case_figure(br, ramps, a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
