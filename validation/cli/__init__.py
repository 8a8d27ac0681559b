"""The `tpjb` command line. Thin: parse, call the pipeline and the models, print, write files,
plot (figures from `tpjb.validation.plots`). No physics here.

Every module of this package is a group of subcommands and defines `register(subparsers)`, which
adds its parsers and sets `func` to a callable taking the parsed arguments and returning an exit
code; `build_parser` discovers them (`cases` and `validate` first, the rest by name).

| module         | subcommands |
|----------------|-------------|
| `cases`        | `tpjb cases`: the built-in case files |
| `validate`     | `tpjb validate`: run studies, print metrics, write JSON and the report |
| `coefficients` | `tpjb coefficients`: reduced bearing coefficients against speed |
| `rotor`        | `tpjb modes`, `critical-map`, `campbell`, `unbalance-response` |
| `transient`    | `tpjb orbit`, `simulate`, `startup` |
| `sweep`        | `tpjb sweep`: bearing redesign search over a design space, locally or on a Dask cluster |

Bad input is an `InputError`: `main` prints it on one line and returns 2.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

_FIRST = ("cases", "validate")


def build_parser() -> argparse.ArgumentParser:
    import tpjb.validation.cli as pkg

    parser = argparse.ArgumentParser(prog="tpjb", description="Tilting-pad journal bearing models")
    sub = parser.add_subparsers(dest="command", required=True)
    names = sorted(info.name for info in pkgutil.iter_modules(pkg.__path__))
    for name in [n for n in _FIRST if n in names] + [n for n in names if n not in _FIRST]:
        importlib.import_module(f"{pkg.__name__}.{name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    from tpjb.nonlinear.errors import InputError

    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except InputError as exc:
        print(f"tpjb {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
