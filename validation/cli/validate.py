"""`tpjb validate [STUDY..] [--quick] [--report DIR] [--json PATH|-]`: run the registered studies
(`tpjb.validation.registry`) and print a short table, one line per study, failures first: verdict,
name, seconds, the first line of its message, cut to the terminal width (100 characters when the
output is not a terminal); then the totals and the path of the report.

--report DIR writes DIR/report.html (one self-contained file), DIR/results.json, DIR/timing.json
and a CSV per study table (`tpjb.validation.report`); the full metrics are there and in the JSON,
not on the console. --json PATH writes the JSON alone (without the wall times: they go to the
sidecar PATH-without-.json + ".timing.json", so that the same studies give the same file); with
"-" it goes to stdout, wall times included, and the table to stderr. Progress
(which study runs) goes to stderr: a bar on a terminal, one line per finished study in a log. The
built-in case files each study reads are recorded for the report's provenance
(`tpjb.validation.provenance`). The report folder and `--jobs N` are passed to the studies that
take them (`registry.run_study` options: a study may keep its run files below the report folder,
and run its transients in N processes). Exit code 1 when a study fails, 2 for an unknown study.
"""

from __future__ import annotations

import os
import shlex
import sys
import time

DEFAULT_WIDTH = 100
_ORDER = {"error": 0, "failed": 1, "passed": 2}


def console_width(stream) -> int:
    """Columns of the terminal behind `stream` (the COLUMNS variable first, as `shutil` reads it;
    at least 40); DEFAULT_WIDTH when it is not a terminal or does not say."""
    try:
        if not stream.isatty():
            return DEFAULT_WIDTH
        columns = int(os.environ.get("COLUMNS", "0") or 0) or os.get_terminal_size(stream.fileno()).columns
    except (AttributeError, ValueError, OSError):
        return DEFAULT_WIDTH
    return max(40, columns) if columns > 0 else DEFAULT_WIDTH


def summary_lines(results, width: int = DEFAULT_WIDTH) -> list[str]:
    """One line per study, failures (errors, then failed metrics) first, each cut to `width`."""
    lines = []
    for r in sorted(results, key=lambda r: _ORDER.get(r.status, 1)):
        first = r.message.splitlines()[0] if r.message else ""
        line = f"{'PASS' if r.passed else 'FAIL'}  {r.name:26s} {r.seconds:7.1f} s  {first}"
        lines.append(line if len(line) <= width else line[:width - 3] + "...")
    return lines


def _cases_of(names: set[str]) -> list[str]:
    """The built-in cases a study read (opened while it ran, or listed by the study) and the ones
    those read in turn."""
    from tpjb.validation import provenance

    try:
        return provenance.case_closure(names)
    except Exception:      # a broken case file: list what is known, the report says the rest
        return sorted(names)


def _size(path) -> str:
    n = os.path.getsize(path)
    return f"{n / 1e6:.1f} MB" if n >= 1e6 else f"{n / 1e3:.0f} kB"


def _cmd_validate(args) -> int:
    from tpjb.nonlinear.results import write_atomic
    from tpjb.validation import progress, provenance, registry
    from tpjb.validation.report import results_json, timing_json, write_report

    t0 = time.perf_counter()
    known = registry.available()
    names = args.studies or list(known)
    unknown = [n for n in names if n not in known]
    if unknown:
        print(f"tpjb validate: unknown study {', '.join(unknown)}; known: {', '.join(known)}",
              file=sys.stderr)
        return 2
    to_stdout_json = args.json == "-"
    log = sys.stderr if to_stdout_json else sys.stdout
    results = []
    with progress.bar(len(names), desc="validate", unit="studies") as bar:
        for name in names:
            bar.set_postfix_str(name)
            with provenance.CaseReads() as reads:
                r = registry.run_study(name, quick=args.quick, output_dir=args.report, jobs=args.jobs)
            r.cases = _cases_of(set(r.cases) | reads.names)
            results.append(r)
            if not bar.on_terminal:
                bar.write(f"[{len(results)}/{len(names)}] {'PASS' if r.passed else 'FAIL'} "
                          f"{name} ({r.seconds:.1f} s)")
            bar.update(1)
        bar.set_postfix_str("")
    wall = time.perf_counter() - t0
    if args.json:
        if to_stdout_json:              # a stream, not a result file: with the wall times
            print(results_json(results, timing=True))
        else:                           # the results; the wall times in the sidecar beside it
            write_atomic(args.json, results_json(results))
            stem = args.json[:-5] if args.json.endswith(".json") else args.json
            write_atomic(f"{stem}.timing.json", timing_json(results, wall))
    report = None
    if args.report:
        command = shlex.join(["tpjb", *getattr(args, "argv", ["validate"])])
        report = write_report(results, args.report, quick=args.quick, command=command,
                              wall_seconds=wall)
    for line in summary_lines(results, console_width(log)):
        print(line, file=log)
    n_fail = sum(not r.passed for r in results)
    n_err = sum(r.status == "error" for r in results)
    errors = f" ({n_err} with an error)" if n_err else ""
    print(f"{len(results) - n_fail} passed, {n_fail} failed{errors} in {wall:.1f} s", file=log)
    if report is not None:
        n_csv = sum(bool(r.table) for r in results)
        print(f"report: {report} ({_size(report)}; results.json and {n_csv} CSV tables beside it)",
              file=log)
    return 1 if n_fail else 0


def register(subparsers) -> None:
    p = subparsers.add_parser("validate", help="run validation studies and print a short table")
    p.add_argument("studies", nargs="*", metavar="STUDY", help="studies to run (default: all)")
    p.add_argument("--quick", action="store_true", help="fast versions of the studies")
    p.add_argument("--json", metavar="PATH|-", help="write results as JSON ('-' for stdout)")
    p.add_argument("--report", metavar="DIR",
                   help="write DIR/report.html (self-contained: figures, metrics, tables, "
                        "provenance), DIR/results.json and a CSV per study table")
    p.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="parallel processes for studies that run many transients "
                        "(default: the cores)")
    p.set_defaults(func=_cmd_validate)
