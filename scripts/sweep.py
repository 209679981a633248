#!/usr/bin/env python3
"""Sweeps and Monte Carlo studies of an exported closed loop, run on Dask (robofmu_scripts.study).

    .venv/bin/python scripts/sweep.py STUDY.toml [--out RESULTS] [--workers N | --scheduler tcp://HOST:PORT]
                     [--chunk K] [--plot DIR] [--robofmu PATH]

--help shows the study file.
"""

import argparse
import contextlib
import difflib
import os
import sys
from pathlib import Path

try:
    import robofmu_scripts.study
    from robofmu_scripts import ROBOFMU
    from robofmu_scripts.study import Study, StudyError, plot, read_results, run_study
except ImportError as missing:
    sys.exit(f"{missing}: install the scripts' packages with `scripts/setup python requirements-user.txt` "
             "and run this with .venv/bin/python")


def sibling_hint(study):
    """" (did you mean ...)" naming the study files beside a missing one that are closest to it."""
    siblings = [p.stem for p in study.parent.glob("*.toml")] if study.parent.is_dir() else []
    close = difflib.get_close_matches(study.stem, siblings, n=3, cutoff=0.6)
    return f" (did you mean {' or '.join(str(study.with_name(c + '.toml')) for c in close)}?)" if close else ""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     epilog=robofmu_scripts.study.__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", type=Path, help="the study file (TOML)")
    parser.add_argument("--out", type=Path, help="the results folder (Parquet parts) [default: STUDY.parquet beside it]")
    parser.add_argument("--scheduler", help="an existing Dask scheduler, tcp://HOST:PORT [default: a LocalCluster]")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster workers [default: one per core]")
    parser.add_argument("--chunk", type=int, help="runs per Dask task [default: about 20 tasks per worker]")
    parser.add_argument("--plot", type=Path, metavar="DIR", help="write the pictures into DIR")
    parser.add_argument("--robofmu", type=Path, default=ROBOFMU, help="the robofmu binary [default: %(default)s]")
    args = parser.parse_args(argv)
    if not args.study.is_file():
        parser.error(f"{args.study} does not exist{sibling_hint(args.study)}")
    if args.workers < 1 or (args.chunk is not None and args.chunk < 1):
        parser.error("--workers and --chunk must be >= 1")
    if not args.robofmu.is_file():
        parser.error(f"{args.robofmu} does not exist: build it with `cargo build --release` or pass --robofmu")
    out = (args.out or args.study.with_suffix(".parquet")).resolve()
    try:
        study = Study(args.study, args.robofmu.resolve(), out.parent / (out.name + ".exports"))
    except StudyError as error:
        parser.error(str(error))
    from dask.distributed import Client, LocalCluster

    # Closed here, the client and then the cluster, whose workers then stop in order; left to the
    # interpreter's exit, they are killed with a warning each.
    with contextlib.ExitStack() as stack:
        if args.scheduler:
            client = stack.enter_context(Client(args.scheduler))
        else:
            cluster = stack.enter_context(LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                                       dashboard_address=":0"))
            client = stack.enter_context(Client(cluster))
        try:
            computed, total = run_study(study, out, client, args.robofmu.resolve(), args.chunk)
        except StudyError as error:
            parser.exit(2, f"sweep.py: error: {error}\n")
    results = read_results(out)
    print(f"{study.path.name}: {computed} runs computed, {total} in {out}; "
          f"{int(results['diverged'].sum())} diverged or failed")
    if args.plot:
        for path in plot(results, study, args.plot):
            print(f"wrote {path}")


if __name__ == "__main__":
    main()
