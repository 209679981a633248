#!/usr/bin/env python3
"""Throughput of scripts/sweep.py on a LocalCluster, and what a Dask task costs beside a run.

For 1 and 2 workers, the study `--study` (default studies/cicese_payload.toml, 500 random payload
draws of the planar arm's System, 8 s each) three ways, side by side, each from a cold start and a
fresh results folder: a process per run unpacking its system (ROBOFMU_CACHE=off: as before the
batch runner), a process per run with the shared unpack cache, and one `robofmu simulate --batch`
process per worker that every chunk goes to. Beside it, per run: the wall time of one run (a
process per run: start, unpack, instantiate, simulate, JSON; a batch: the time between its lines),
the part of it inside the simulation loop (simulate's own wall_seconds), and per task the Dask
overhead: the round trip of an empty task (scheduling, two messages) and the pickle size and time
of a chunk of result rows.

    cargo build --release
    .venv/bin/python scripts/bench_sweep.py [--study studies/cicese_payload.toml] [--chunk 20]

Prints a markdown table for BENCHMARKS.md.
"""

import argparse
import os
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

# How chunks are run: (one batch process per worker, the shared unpack cache).
MODES = {
    "a process per run, unpacking its system": (False, False),
    "a process per run, the shared unpack cache": (False, True),
    "one batch process per worker": (True, True),
}


def nothing():
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--study", type=Path, default=REPO_ROOT / "studies" / "cicese_payload.toml",
                        help="the study file [default: studies/cicese_payload.toml]")
    parser.add_argument("--chunk", type=int, default=20, help="runs per Dask task [default: 20]")
    parser.add_argument("--robofmu", type=Path, default=ROBOFMU)
    args = parser.parse_args(argv)
    from dask.distributed import Client, LocalCluster

    with tempfile.TemporaryDirectory() as work:
        work = Path(work)
        study = Study(args.study, args.robofmu, work)
        runs = len(study.runs())
        # One batch process of the study's first runs: its wall time against the loops' own.
        lines = "".join(json.dumps({"key": key, "set": study.settings(values)[1::2]}) + "\n"
                        for key, values in study.runs()[:100])
        base = [a for a in study.base_arguments() if a != "--json"]
        started = time.perf_counter()
        one = subprocess.run([str(args.robofmu), "simulate", str(study.system), "--batch", "-", *base],
                             input=lines, capture_output=True, text=True)
        batch_seconds = time.perf_counter() - started
        loops = [json.loads(line)["wall_seconds"] for line in one.stdout.splitlines()]
        loop_seconds = statistics.median(loops)
        beside = (batch_seconds - sum(loops)) / len(loops)

        rows = {}
        for workers in (1, 2):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0")
            with Client(cluster) as client:
                client.run(nothing)  # workers up before the clock starts
                for mode, (batch, cache) in MODES.items():
                    out = work / f"out{workers}{batch}{cache}"
                    # Each mode starts cold: a process per run unpacking everything itself, as
                    # before the cache, or a new cache folder.
                    client.run(os.environ.__setitem__, "ROBOFMU_CACHE", str(work / f"cache{workers}") if cache else "off")
                    started = time.perf_counter()
                    run_study(study, out, client, args.robofmu, args.chunk, progress=False, batch=batch)
                    elapsed = time.perf_counter() - started
                    results = read_results(out)
                    rows[workers, mode] = (elapsed, runs / elapsed, statistics.median(results["run_seconds"]))
                if workers == 1:
                    trips = []
                    for _ in range(200):
                        t = time.perf_counter()
                        client.submit(nothing, pure=False).result()
                        trips.append(time.perf_counter() - t)
                    task_overhead = statistics.median(trips)
                    chunk_rows = results.head(args.chunk).to_dict("records")
                    t = time.perf_counter()
                    payload = pickle.dumps(chunk_rows)
                    pickle.loads(payload)
                    pickle_seconds = time.perf_counter() - t
            cluster.close()

    print(f"{args.study.name}: {runs} runs, {args.chunk} runs per task\n")
    print("| workers | runs made by | study wall time | runs/s | median wall time of one run | speed-up |")
    print("| ---: | --- | ---: | ---: | ---: | ---: |")
    first = next(iter(MODES))
    for (workers, mode), (elapsed, rate, run) in rows.items():
        speedup = f"{rows[workers, first][0] / elapsed:.2f}"
        print(f"| {workers} | {mode} | {elapsed:.1f} s | {rate:.1f} | {run * 1e3:.1f} ms | {speedup} |")
    print(f"\nsimulation loop inside one run: {loop_seconds * 1e3:.1f} ms (median); beside it, a run of one "
          f"batch process of {len(loops)} runs costs {beside * 1e3:.2f} ms ({beside / (beside + loop_seconds):.1%} "
          f"of the run: loading once, resets, parameters, JSON); "
          f"empty Dask task round trip: {task_overhead * 1e3:.2f} ms; "
          f"a chunk's rows: {len(payload) / 1024:.1f} KiB pickled, {pickle_seconds * 1e3:.2f} ms to pickle and unpickle; "
          f"overhead per run at {args.chunk} runs per task: "
          f"{(task_overhead + pickle_seconds) / args.chunk * 1e3:.3f} ms")


if __name__ == "__main__":
    main()
