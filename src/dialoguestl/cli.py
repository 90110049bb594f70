"""The ``dialoguestl`` command: a thin interface over the layers; every error is one line."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from dialoguestl import __version__, stl


class UsageError(Exception):
    """Bad input named for the user: a file, a field, a value."""


def _read_json(path: str, what: str):
    try:
        return json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise UsageError(f"{what} file {path!r} does not exist") from None
    except json.JSONDecodeError as error:
        raise UsageError(f"{what} file {path!r} is not valid JSON: {error.msg} at line {error.lineno}") from None


def _formula_command(args: argparse.Namespace) -> int:
    formula = stl.parse(args.formula)
    report: dict = {"formula": str(formula), "canonical": str(stl.canonical(formula))}
    report["parameters"] = [p.name for p in stl.parameters(formula)]
    phrases: dict = {}
    signals = None
    if args.signals:
        data = _read_json(args.signals, "signals")
        if not isinstance(data, dict) or not isinstance(data.get("signals"), dict):
            raise UsageError(f"signals file {args.signals!r} needs an object field 'signals' (atom -> samples)")
        signals = data["signals"]
        phrases = data.get("phrases", {})
    report["english"] = stl.to_english(formula, phrases)
    rho = None
    if signals is not None:
        rho = stl.robustness(formula, signals)
        report["robustness"] = [None if not np.isfinite(v) else float(v) for v in rho]
        report["robustness_at_0"] = float(rho[0])
        report["satisfied"] = stl.satisfies(formula, signals)
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"formula     {report['formula']}")
    print(f"canonical   {report['canonical']}")
    if report["parameters"]:
        print(f"parameters  {', '.join(report['parameters'])}")
    print(f"english     {report['english']}")
    if rho is not None:
        steps = " ".join(f"{v:g}" for v in rho)
        print(f"robustness  {steps}")
        print(f"satisfied   {'yes' if report['satisfied'] else 'no'} (robustness {report['robustness_at_0']:g} at t=0)")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="dialoguestl", description=__doc__)
    parser.add_argument("--version", action="version", version=f"dialoguestl {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    formula = commands.add_parser("formula", help="parse a formula; print it, its canonical form, English, robustness")
    formula.add_argument("formula", help='STL text, e.g. "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"')
    formula.add_argument("--signals", help="JSON file: {'signals': {atom: [samples]}, 'phrases': {atom: English}}")
    formula.add_argument("--json", action="store_true", help="print the report as JSON")
    formula.set_defaults(run=_formula_command)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except stl.ParseError as error:
        caret = "\n".join("  " + line for line in error.caret().splitlines())
        print(f"dialoguestl: formula: {error}\n{caret}", file=sys.stderr)
    except (stl.SignalError, UsageError) as error:
        print(f"dialoguestl: {error}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
