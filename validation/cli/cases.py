"""`tpjb cases`: the built-in case files, one line each (name and summary)."""

from __future__ import annotations


def _cmd_cases(args) -> int:
    from tpjb.reference import cases

    for name, summary in cases.available():
        print(f"{name:28s} {summary}")
    return 0


def register(subparsers) -> None:
    p = subparsers.add_parser("cases", help="list the built-in reference cases")
    p.set_defaults(func=_cmd_cases)
