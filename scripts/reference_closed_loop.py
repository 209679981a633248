#!/usr/bin/env python3
"""Independent oracle: the continuous-time closed loop of an exported system, with Pinocchio's
dynamics and scipy's solve_ivp (robofmu_scripts.reference); it does not call robofmu's math.
Prints the task error; writes time, x_err[j], q[i], qd[i], xi[i], vd[i], tau[i] as CSV.

    .venv/bin/python scripts/reference_closed_loop.py SYSTEM.ssp [--stop T] [--sample-step H] \\
        [--set COMPONENT.VARIABLE=VALUE ...] [--csv FILE]
"""

import argparse
import sys
from pathlib import Path

try:
    import numpy as np

    from robofmu_scripts.reference import system_loop
except ImportError as missing:
    sys.exit(f"{missing}: install the oracle scripts' packages with `scripts/setup python requirements-oracles.txt` "
             "and run this with .venv/bin/python")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("system", type=Path, help="a system from `robofmu export` (<name>_System.ssp)")
    parser.add_argument("--stop", type=float, default=4.0, help="stop time (s, default 4)")
    parser.add_argument("--sample-step", type=float, default=1e-3, help="output sample spacing (s, default 1e-3)")
    parser.add_argument("--set", action="append", default=[], metavar="COMPONENT.VARIABLE=VALUE",
                        help="change a value of the system, as `robofmu simulate --set` (repeatable)")
    parser.add_argument("--csv", type=Path, help="write the samples to this CSV")
    args = parser.parse_args(argv)
    if not args.system.is_file():
        parser.error(f"{args.system} does not exist")
    settings = {}
    for text in args.set:
        key, _, value = text.partition("=")
        if not value:
            parser.error(f"--set {text}: expected COMPONENT.VARIABLE=VALUE")
        settings[key.strip()] = float(value)
    loop = system_loop(args.system, settings)
    t_eval = np.arange(int(round(args.stop / args.sample_step)) + 1) * args.sample_step
    result = loop.simulate(t_eval)
    norm = result.x_err_norm
    print(f"{loop.robot.name} {loop.robot.task}: |x_err| at t=0 {norm[0]:.3e}, final {norm[-1]:.3e}, "
          f"max over the last quarter {norm[3 * len(norm) // 4 :].max():.3e}; |z| max {result.z_norm.max():.3e}")
    if args.csv:
        n, m = result.q.shape[1], result.x_err.shape[1]
        header = ["time"] + [f"x_err[{j}]" for j in range(1, m + 1)]
        for name in ("q", "qd", "xi", "vd", "tau"):
            header += [f"{name}[{i}]" for i in range(1, n + 1)]
        table = np.column_stack([result.t, result.x_err, result.q, result.qd, result.xi, result.vd, result.tau])
        np.savetxt(args.csv, table, delimiter=",", header=",".join(header), comments="", fmt="%.17g")
        print(f"wrote {args.csv}")


if __name__ == "__main__":
    main()
