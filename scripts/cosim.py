#!/usr/bin/env python3
"""Runs an SSP system on fmpy (robofmu_scripts.fmpy_master): the independent cross-check of
`robofmu simulate`, with the masters it describes; it does not call robofmu's code.

    .venv/bin/python scripts/cosim.py SYSTEM.ssp [--stop T] [--step H] [--master gauss-seidel|jacobi] \\
        [--set COMPONENT.VARIABLE=VALUE ...] [--csv FILE]

Prints the sweep order and the algebraic loops broken; --csv writes the time and every recorded
variable as component.variable (all digits), also when the run stopped early. Exit code 0: the run
completed; 1: it stopped early (a failed call, an output that is not finite) or could not start.
"""

import argparse
import sys
from pathlib import Path

try:
    import numpy as np

    from robofmu_scripts.fmpy_master import MASTERS, SimulationError, run
except ImportError as missing:
    sys.exit(f"{missing}: install the scripts' packages with `scripts/setup python requirements-user.txt` "
             "and run this with .venv/bin/python")


def setting(text):
    """COMPONENT.VARIABLE=VALUE -> (COMPONENT.VARIABLE, a number or true/false)."""
    name, equals, value = text.partition("=")
    if not equals or "." not in name:
        raise argparse.ArgumentTypeError(f"{text}: expected COMPONENT.VARIABLE=VALUE, e.g. Rmrc.K[1]=5")
    value = value.strip()
    if value in ("true", "false"):
        return name.strip(), value == "true"
    try:
        return name.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: '{value}' is not a number or true/false") from None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("system", type=Path, help="the system (.ssp)")
    parser.add_argument("--stop", type=float, help="stop time (s) [default: the system's stopTime]")
    parser.add_argument("--step", type=float, help="communication step (s) [default: the system's step]")
    parser.add_argument("--master", choices=MASTERS, default="gauss-seidel")
    parser.add_argument("--set", type=setting, action="append", default=[], metavar="COMPONENT.VARIABLE=VALUE",
                        help="set a value before initialization, after the .ssv files (repeatable)")
    parser.add_argument("--csv", type=Path, help="write every recorded point")
    args = parser.parse_args(argv)
    for name in ("step", "stop"):
        if getattr(args, name) is not None and not getattr(args, name) > 0:
            parser.error(f"--{name} {getattr(args, name)} must be a number > 0")
    try:
        result = run(args.system, args.step, args.stop, args.master, dict(args.set))
    except (OSError, KeyError, ValueError, SimulationError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    print(f"{args.system.name}: {args.master} over {' -> '.join(result.order)}, {len(result.t) - 1} steps recorded")
    for source, target in result.delayed:
        print(f"  an algebraic loop broken by a one-step delay on {source} -> {target}")
    if args.csv:
        np.savetxt(args.csv, result.data, delimiter=",", header=",".join(result.columns), comments="", fmt="%.17g")
        print(f"wrote {args.csv}")
    if result.failure:
        print(f"error: the run stopped: {result.failure}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
