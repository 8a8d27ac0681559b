"""`tpjb validate`: run the registered studies (`tpjb.validation.registry`), print each verdict
and its metrics with targets and tolerances, and optionally write the results as JSON and the
Markdown report (`tpjb.validation.report`). The report folder and `--jobs` are passed to the
studies that take them (`run_study` options: a study keeps its run files below the report folder). Exit code 1 when a study fails, 2 for an unknown study.
"""

from __future__ import annotations

import json
import sys


def _fmt(v: float) -> str:
    return f"{v:.4g}"


def _cmd_validate(args) -> int:
    from tpjb.validation import registry

    known = registry.available()
    names = args.studies or list(known)
    unknown = [n for n in names if n not in known]
    if unknown:
        print(f"tpjb validate: unknown study {', '.join(unknown)}; known: {', '.join(known)}",
              file=sys.stderr)
        return 2
    results = []
    to_stdout_json = args.json == "-"
    log = sys.stderr if to_stdout_json else sys.stdout
    for name in names:
        r = registry.run_study(name, quick=args.quick, output_dir=args.report, jobs=args.jobs)
        results.append(r)
        verdict = "PASS" if r.passed else "FAIL"
        print(f"{verdict}  {name:26s} {r.seconds:7.1f} s  {r.message.splitlines()[0] if r.message else ''}",
              file=log)
        for k, v in r.metrics.items():
            tol = r.tolerances.get(k)
            target = r.targets.get(k)
            tol_text = "" if tol is None else (
                f"  (tolerance {_fmt(tol)})" if target is None
                else f"  (target {_fmt(target)} +- {_fmt(tol)})")
            print(f"        {k:40s} {_fmt(v):>12s}{tol_text}", file=log)
    doc = {"studies": [r.to_dict() for r in results]}
    if args.json:
        text = json.dumps(doc, indent=2, allow_nan=False)
        if to_stdout_json:
            print(text)
        else:
            from tpjb.nonlinear.results import write_atomic

            write_atomic(args.json, text)
    if args.report:
        from tpjb.validation.report import write_report

        path = write_report(results, args.report, quick=args.quick)
        print(f"report written to {path}", file=log)
    n_fail = sum(not r.passed for r in results)
    print(f"{len(results) - n_fail} passed, {n_fail} failed", file=log)
    return 1 if n_fail else 0


def register(subparsers) -> None:
    p = subparsers.add_parser("validate", help="run validation studies and print a table")
    p.add_argument("studies", nargs="*", metavar="STUDY", help="studies to run (default: all)")
    p.add_argument("--quick", action="store_true", help="fast versions of the studies")
    p.add_argument("--json", metavar="PATH|-", help="write results as JSON ('-' for stdout)")
    p.add_argument("--report", metavar="DIR",
                   help="write a Markdown report with figures to DIR/report.md")
    p.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="parallel processes for studies that run many transients "
                        "(default: the cores)")
    p.set_defaults(func=_cmd_validate)
