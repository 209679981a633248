#!/usr/bin/env python3
"""Throughput of scripts/sweep.py on a LocalCluster, and what a Dask task costs beside a run.

For 1 and 2 workers: runs per second of a random payload study of the planar arm's System
(`--runs` runs, `--stop` s each, fresh results folder every time). Beside it, per run: the wall
time of one `robofmu simulate` process (start, unzip, instantiate, simulate, JSON), the part of
it inside the simulation loop (simulate's own wall_seconds), and per task the Dask overhead:
the round trip of an empty task (scheduling, two messages) and the pickle size and time of a
chunk of result rows.

    cargo build --release
    .venv/bin/python scripts/bench_sweep.py [--runs 400] [--stop 2] [--chunk 20]

Prints a markdown table for BENCHMARKS.md.
"""

import argparse
import json
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from robofmu_scripts import REPO_ROOT, ROBOFMU
from robofmu_scripts.study import Study, read_results, run_study

STUDY = """
system = "{system}"
stop = {stop}

[random]
samples = {runs}
seed = {seed}
"Manipulator.payload_mass" = {{uniform = [0.0, 2.0]}}
"Manipulator.payload_com[3]" = {{normal = [0.05, 0.01]}}
"""


def nothing():
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=400, help="runs per throughput measurement [default: 400]")
    parser.add_argument("--stop", type=float, default=2.0, help="simulated time per run (s) [default: 2]")
    parser.add_argument("--chunk", type=int, default=20, help="runs per Dask task [default: 20]")
    parser.add_argument("--robofmu", type=Path, default=ROBOFMU)
    args = parser.parse_args(argv)
    from dask.distributed import Client, LocalCluster

    with tempfile.TemporaryDirectory() as work:
        work = Path(work)
        export = subprocess.run([str(args.robofmu), "export", "--robot", str(REPO_ROOT / "robots/cicese_2dof.urdf"),
                                 "--task", "planar-xz", "--out", str(work / "fmus"), "--name", "planar"],
                                capture_output=True, text=True)
        if export.returncode != 0:
            sys.exit(export.stderr)
        system = work / "fmus" / "planar_System.ssp"

        one = subprocess.run([str(args.robofmu), "simulate", str(system), "--json", "--stop", str(args.stop)],
                             capture_output=True, text=True)
        loop_seconds = json.loads(one.stdout)["wall_seconds"]

        rows = {}
        for workers in (1, 2):
            study_file = work / f"study{workers}.toml"
            study_file.write_text(STUDY.format(system=system, stop=args.stop, runs=args.runs, seed=workers))
            study = Study(study_file, args.robofmu, work)
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0")
            with Client(cluster) as client:
                client.run(nothing)  # workers up before the clock starts
                started = time.perf_counter()
                run_study(study, work / f"out{workers}", client, args.robofmu, args.chunk, progress=False)
                elapsed = time.perf_counter() - started
                if workers == 1:
                    trips = []
                    for _ in range(200):
                        t = time.perf_counter()
                        client.submit(nothing, pure=False).result()
                        trips.append(time.perf_counter() - t)
                    task_overhead = statistics.median(trips)
            cluster.close()
            results = read_results(work / f"out{workers}")
            rows[workers] = (args.runs / elapsed, statistics.median(results["run_seconds"]))
            if workers == 1:
                chunk_rows = results.head(args.chunk).to_dict("records")
                t = time.perf_counter()
                payload = pickle.dumps(chunk_rows)
                pickle.loads(payload)
                pickle_seconds = time.perf_counter() - t

    print(f"planar arm System, {args.stop:g} s per run ({args.stop / 1e-3:.0f} steps), {args.runs} runs, "
          f"{args.chunk} runs per task\n")
    print("| workers | runs/s | median wall time of one run | speed-up |")
    print("| ---: | ---: | ---: | ---: |")
    for workers, (rate, run) in rows.items():
        print(f"| {workers} | {rate:.1f} | {run * 1e3:.0f} ms | {rate / rows[1][0]:.2f} |")
    print(f"\nsimulation loop inside one run: {loop_seconds * 1e3:.1f} ms; "
          f"empty Dask task round trip: {task_overhead * 1e3:.2f} ms; "
          f"a chunk's rows: {len(payload) / 1024:.1f} KiB pickled, {pickle_seconds * 1e3:.2f} ms to pickle and unpickle; "
          f"overhead per run at {args.chunk} runs per task: "
          f"{(task_overhead + pickle_seconds) / args.chunk * 1e3:.3f} ms")


if __name__ == "__main__":
    main()
