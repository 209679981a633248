#!/usr/bin/env python3
"""Observed ultimate error against the guaranteed one, for gamma below the guaranteed value.

`robofmu tune --params-out FILE` gives a design (kp, ki, gamma, K, the trajectory, the start
state) and its guarantee: |z(t)| <= sigma for all t and |z(t)| <= c after T, z = (x~, xi, v~).
The guaranteed gamma is enormous, while the observed ultimate error scales like 1/gamma and
reaches c with a far smaller gamma. This script measures that: for gamma = factor x the
guaranteed gamma (default factors 1, 1e-1, .., 1e-5) it runs the design in the robot's
DrivenSystem (`robofmu simulate SYSTEM --params FILE --set DrivenManipulator.gamma[i]=...`)
and takes the observed ultimate |z| as the largest |z| over the last period of the trajectory.

    robofmu tune --robot robots/cicese_2dof.urdf --task planar-xz --q0 0.3,1.6 --tube 0.05 \\
        --trajectory "shape=circle;x0=-0.56,-0.28;radius=0.05;period=4;axes=1,2" --z0 0.005 --search \\
        --params-out design.json
    robofmu export --robot robots/cicese_2dof.urdf --task planar-xz --out fmus
    .venv/bin/python scripts/gamma_sweep.py fmus/cicese_2dof_planar_xz_DrivenSystem.ssp --params design.json --plot sweep.png

Prints one row per gamma: gamma, factor, observed ultimate |z|, guaranteed c, their ratio, the
largest |z| of the run against sigma, "settled" = the ultimate |z| over the one of the period
before (near 1 when the run is long enough: slow designs, e.g. K ~ 0.1 1/s or a small ki / kp,
need more --periods), and "hold floor" = the largest |vd(t_k) - vd(t_k-1)| over the last period:
vd is held over each communication step, so v~ = vd - qd at the communication points cannot go
below about that however large gamma is (it scales with --step).
"""

import argparse
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from robofmu_scripts import ROBOFMU
DEFAULT_FACTORS = [1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5]
COLUMNS = ["gamma", "factor", "ultimate", "c", "ratio", "max", "sigma", "settled", "hold_floor"]


def design_period(design, stop=None):
    """The trajectory's period (a circle), else the run length."""
    trajectory = design["Trajectory"]
    if trajectory.get("shape") == 1:
        return float(trajectory["period"])
    if stop is None:
        raise ValueError("the design's trajectory is not a circle: give --stop (the last second is measured)")
    return min(1.0, stop)


def run(robofmu, system, params, settings, step, stop):
    """robofmu simulate with a CSV; returns (columns by name as arrays, the summary)."""
    with tempfile.TemporaryDirectory() as folder:
        table = Path(folder) / "run.csv"
        command = [str(robofmu), "simulate", str(system), "--params", str(params), "--step", repr(step),
                   "--stop", repr(stop), "--csv", str(table), "--json"]
        for key, value in settings.items():
            command += ["--set", f"{key}={value!r}"]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"`{' '.join(command)}` failed:\n{done.stderr}")
        data = np.genfromtxt(table, delimiter=",", names=True, deletechars="")
    return data, json.loads(done.stdout)


def sweep(system, params, factors=None, step=1e-3, periods=3, stop=None, log=None, robofmu=ROBOFMU):
    """One row (a dict with COLUMNS) per factor: gamma = factor x the design's gamma.

    The run lasts `periods` periods of the circle (or `stop` seconds); the ultimate |z| is the
    largest |z| over the last period.
    """
    design = json.loads(Path(params).read_text())
    guarantee = design.get("guarantee")
    if not guarantee:
        raise ValueError("the design has no guarantee (write it with `robofmu tune --params-out`)")
    gammas = {k: v for k, v in design["DrivenManipulator"].items() if k.startswith("gamma[")}
    guaranteed_gamma = max(gammas.values())
    period = design_period(design, stop)
    stop = periods * period if stop is None else stop
    stop = step * round(stop / step)
    rows = []
    for factor in factors or DEFAULT_FACTORS:
        gamma = factor * guaranteed_gamma
        data, _ = run(robofmu, system, params, {f"DrivenManipulator.{k}": gamma for k in gammas}, step, stop)
        names = data.dtype.names
        columns = [n for n in names if n.startswith(("Rmrc.x_err[", "DrivenManipulator.xi[", "DrivenManipulator.v_err["))]
        norm = np.sqrt(sum(data[n] ** 2 for n in columns))
        vd = np.column_stack([data[n] for n in names if n.startswith("Rmrc.vd[")])
        t = data["time"]
        last = t >= t[-1] - period
        before = (t >= t[-1] - 2 * period) & ~last
        ultimate = norm[last].max()
        rows.append(
            {
                "gamma": gamma,
                "factor": factor,
                "ultimate": ultimate,
                "c": float(guarantee["c"]),
                "ratio": ultimate / float(guarantee["c"]),
                "max": norm.max(),
                "sigma": float(guarantee["sigma"]),
                "settled": ultimate / norm[before].max() if before.any() else float("nan"),
                # vd is held over each step: v~(t_k) = vd(t_k) - qd(t_k) >= about |vd(t_k) - vd(t_k-1)|.
                "hold_floor": np.linalg.norm(np.diff(vd, axis=0), axis=1)[last[1:]].max(),
            }
        )
        if log:
            log(format_row(rows[-1]))
    return rows


def format_header():
    return (
        f"{'gamma':>12} {'factor':>8} {'ultimate |z|':>13} {'c':>11} {'ratio':>10} {'max |z|':>11} "
        f"{'sigma':>11} {'settled':>8} {'hold floor':>11}"
    )


def format_row(row):
    return (
        f"{row['gamma']:12.4e} {row['factor']:8.0e} {row['ultimate']:13.4e} {row['c']:11.4e} {row['ratio']:10.3e} "
        f"{row['max']:11.4e} {row['sigma']:11.4e} {row['settled']:8.3f} {row['hold_floor']:11.4e}"
    )


def write_csv(path, rows):
    with open(path, "w", newline="") as file:
        writer = csv.DictWriter(file, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({key: repr(float(row[key])) for key in COLUMNS})


def plot(path, rows, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gamma = np.array([row["gamma"] for row in rows])
    ultimate = np.array([row["ultimate"] for row in rows])
    figure, axes = plt.subplots(figsize=(7, 5), constrained_layout=True)
    axes.loglog(gamma, ultimate, "o-", color="black", label="observed ultimate |z| (max over the last period)")
    axes.axhline(rows[0]["c"], color="tab:blue", linestyle="-.", label=f"guaranteed c = {rows[0]['c']:.3g}")
    axes.axhline(rows[0]["sigma"], color="tab:red", linestyle="--", label=f"guaranteed sigma = {rows[0]['sigma']:.3g}")
    guaranteed = gamma[np.argmax([row["factor"] for row in rows])] / max(row["factor"] for row in rows)
    axes.axvline(guaranteed, color="gray", linestyle=":", label=f"guaranteed gamma = {guaranteed:.3g}")
    # Through the point nearest to c (in log scale): where the cheaper design matches the guarantee.
    anchor = np.argmin(np.abs(np.log(ultimate / rows[0]["c"])))
    axes.loglog(gamma, ultimate[anchor] * gamma[anchor] / gamma, color="gray", linewidth=0.8, label="slope 1/gamma")
    floor = np.array([row["hold_floor"] for row in rows])
    axes.loglog(
        gamma, floor, color="tab:green", linewidth=0.8, linestyle="--", label="|vd(t_k) - vd(t_k-1)| (hold of vd)"
    )
    axes.set_xlabel("gamma (N m s/rad)")
    axes.set_ylabel("|z| = |(x~, xi, v~)|")
    axes.set_title(title)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize="small")
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0] + " See the module docstring (or below) for the workflow.",
        epilog=__doc__.split("\n\n", 1)[1],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("system", type=Path, help="the robot's <name>_DrivenSystem.ssp from `robofmu export`")
    parser.add_argument("--params", type=Path, required=True, help="the design: `robofmu tune --params-out` JSON")
    parser.add_argument(
        "--factors", default=",".join(f"{factor:g}" for factor in DEFAULT_FACTORS),
        help="gamma / guaranteed gamma, comma-separated (default 1,0.1,..,1e-05)",
    )
    parser.add_argument("--step", type=float, default=1e-3, help="communication step (s, default 1e-3)")
    parser.add_argument("--periods", type=int, default=3, help="run length in trajectory periods (default 3)")
    parser.add_argument("--stop", type=float, help="run length (s) instead of --periods")
    parser.add_argument("--robofmu", type=Path, default=ROBOFMU, help=f"the program (default {ROBOFMU})")
    parser.add_argument("--csv", type=Path, help="write the table here")
    parser.add_argument("--plot", type=Path, help="write the log-log plot (PNG) here")
    args = parser.parse_args(argv)
    try:
        factors = [float(value) for value in args.factors.split(",")]
    except ValueError:
        parser.error(f"--factors {args.factors}: not a comma-separated list of numbers")
    if not all(f > 0 for f in factors):
        parser.error("--factors must all be > 0")
    if not (args.step > 0 and np.isfinite(args.step)):
        parser.error(f"--step {args.step} must be a finite number > 0")
    print(format_header())
    try:
        rows = sweep(args.system, args.params, factors, step=args.step, periods=args.periods, stop=args.stop,
                     log=print, robofmu=args.robofmu)
    except (RuntimeError, FileNotFoundError, KeyError, ValueError, json.JSONDecodeError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    if args.csv:
        write_csv(args.csv, rows)
        print(f"wrote {args.csv}")
    if args.plot:
        plot(args.plot, rows, f"{args.system.stem}: observed against guaranteed ultimate error")
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
