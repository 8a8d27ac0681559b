"""`tpjb sweep`: bearing redesign search over a design space (thin: parse, call
`tpjb.validation.sweep.run.run_sweep`, print, plot).

    tpjb sweep SPACE [--machine CASE] [--out DIR] [--jobs N] [--scheduler ADDRESS] [--resume]
               [--stage linear|all] [--top N] [--no-progress]

SPACE: a built-in design space (`compressor_redesign`) or a path to a space TOML file
(`tpjb.validation.sweep.space`). --machine replaces the space's base machine case. Without
--scheduler the designs run in a local pool of --jobs processes (default: the cores); with it, on
the Dask scheduler at ADDRESS (`pip install 'tpjb[cluster]'`; workers need tpjb installed and
OPENBLAS_NUM_THREADS=1, the Dask nanny's default). Finished records are cached in DIR/cache by
content (design, case, code version): a repeated or interrupted sweep into the same DIR computes
only the rest; --resume also continues interrupted startup runs from DIR/checkpoints. Writes
DIR/sweep.csv, DIR/sweep.json, the Pareto figure DIR/pareto.png (peak pivot load against pivot
unloading over the startups, coloured by minimum film, the base design marked; with --stage
linear: least log decrement against the linear score) and DIR/startup_<design>.png for the top
designs. Exit code 0 when every design was evaluated (invalid and unstable designs included:
they are results), 1 when a design's evaluation raised an unexpected error.
"""

from __future__ import annotations

import os
import sys

TOP_FIGURES = 3


def _cmd_sweep(args) -> int:
    from tpjb.validation.plots.sweep import linear_tradeoff_figure, pareto_figure, startup_curves_figure
    from tpjb.validation.sweep.run import run_sweep
    from tpjb.validation.sweep.space import load_space

    space = load_space(args.space, machine=args.machine)
    jobs = args.jobs or (os.cpu_count() or 1)
    stages = ("linear",) if args.stage == "linear" else ("linear", "startup")
    print(f"sweep {space.name}: {space.size} designs + base on {space.machine}, "
          f"{'scheduler ' + args.scheduler if args.scheduler else f'{jobs} local processes'}")
    result = run_sweep(space, args.out, jobs=jobs, scheduler=args.scheduler, stages=stages,
                       resume=args.resume, progress=not args.no_progress, top=args.top)
    counts = {}
    for r in result.linear.values():
        counts[r.status] = counts.get(r.status, 0) + 1
    print("linear screen: " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
          + f" (of {len(result.designs)}); computed {result.stages['linear']['computed']}, "
            f"cached {result.stages['linear']['cached']}")
    if "startup" in result.stages:
        s = result.stages["startup"]
        print(f"startups: {s['designs']} designs x {s['runs_per_design']} runs; computed "
              f"{s['computed']}, cached {s['cached']}")
    ranked = sorted((r for r in result.rows if r["rank"]), key=lambda r: r["rank"])
    print(f"{'rank':>4s} {'design':>8s} {'on':>7s} {'screen':>6s} {'logdec':>7s} {'S_lin':>6s} "
          f"{'peak pivot [lbf]':>16s} {'unloaded [%]':>12s} {'jumps':>5s} {'min film [mil]':>14s}  levels")
    for r in ranked[:15]:
        print(f"{r['rank']:4d} {r['design']:>8s} {r['ranked_on']:>7s} "
              f"{'pass' if r['screen_passed'] else 'fail':>6s} {r['least_log_dec']:7.3f} "
              f"{r['linear_score']:6.2f} {r['peak_pivot_load']:16.0f} {r['unloaded_fraction']:12.1f} "
              f"{r['jumps']:5d} {r['startup_min_film'] if r['ranked_on'] == 'startup' else r['min_film']:14.3f}"
              f"  {r['levels']}")
    if args.out:
        figs = []
        if result.startup:
            figs.append(pareto_figure(result.rows, os.path.join(args.out, "pareto.png"),
                                      marks={"base": "base design"}))
            for r in [r for r in ranked if r["ranked_on"] == "startup"][:TOP_FIGURES]:
                rec = result.startup[r["design"]]
                figs.append(startup_curves_figure(rec, os.path.join(args.out, f"startup_{r['design']}.png"),
                                                  title=f"{r['design']} (rank {r['rank']}): {r['levels']}"))
        else:
            figs.append(linear_tradeoff_figure(result.rows, os.path.join(args.out, "pareto.png"),
                                               marks={"base": "base design"}))
        print("written: " + ", ".join(result.files + figs))
    errors = [k for k, r in {**result.linear, **result.startup}.items() if r.status == "error"]
    for k in errors:
        rec = result.startup.get(k) or result.linear[k]
        print(f"{k}: error: {rec.reason}", file=sys.stderr)
    return 1 if errors else 0


def register(subparsers) -> None:
    p = subparsers.add_parser("sweep", help="bearing redesign search over a design space")
    p.add_argument("space", metavar="SPACE", help="built-in design space (compressor_redesign) or a space TOML file")
    p.add_argument("--machine", metavar="CASE", default=None,
                   help="base machine case (default: the space file's)")
    p.add_argument("--out", metavar="DIR", default="sweep", help="output folder (default sweep)")
    p.add_argument("--jobs", type=int, default=None, help="local worker processes (default: cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="Dask scheduler address, e.g. tcp://10.0.0.5:8786 (default: local pool)")
    p.add_argument("--resume", action="store_true",
                   help="continue interrupted startup runs from DIR/checkpoints (finished designs "
                        "are always taken from DIR/cache)")
    p.add_argument("--stage", choices=("linear", "all"), default="all",
                   help="linear: the screen only; all (default): screen, then startups of the best")
    p.add_argument("--top", type=int, default=None,
                   help="designs passed to the startups, the best N passing the screen by the "
                        "linear score (default: the space's [screen] top; the base design is "
                        "started as well)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_sweep)
