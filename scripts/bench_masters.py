#!/usr/bin/env python3
"""robofmu simulate against libcosim and fmpy on the same systems, in one run.

For the CICESE 2-DoF arm (planar-xz), the PUMA 560 and the UR5 (pose), `robofmu export` writes
<name>_System.ssp (Trajectory, Rmrc, PiDrive, Manipulator); each master runs it unchanged for
--stop seconds at its 1 ms step:

- robofmu simulate (the fmi crate; its own figures: steps/s, share of the loop inside the FMUs,
  heap allocations in the loop),
- libcosim (libcosimpy `CosimExecution.from_ssp_file`, `simulate_until`),
- fmpy (`fmpy.ssp.simulation.simulate_ssp`, parameters through `parameter_set`).

Every figure is the median of --repeat runs (fmpy: one run, it is slow); the table goes to stdout
as Markdown, the ratios are simulate's steps/s over the others'.

    .venv/bin/python scripts/bench_masters.py [--stop 10] [--repeat 5] [--robofmu target/release/robofmu]
"""

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from robofmu_scripts import ROBOFMU, ROBOTS_DIR

ROBOTS = [("cicese_2dof", "planar-xz"), ("puma560", "pose"), ("ur5", "pose")]


def export(robofmu, robot, task, out_dir):
    command = [str(robofmu), "export", "--robot", str(ROBOTS_DIR / f"{robot}.urdf"), "--task", task,
               "--out", str(out_dir), "--name", robot, "--fmi", "2"]
    subprocess.run(command, check=True, capture_output=True)
    return out_dir / f"{robot}_System.ssp"


def run_simulate(robofmu, system, stop):
    done = subprocess.run([str(robofmu), "simulate", str(system), "--stop", repr(stop), "--json"],
                          check=True, capture_output=True, text=True)
    summary = json.loads(done.stdout)
    return summary["steps_per_second"], summary["inside_fmus_share"], summary["allocations_in_loop"]


def run_libcosim(system, stop):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp_path=str(system))
    started = time.perf_counter()
    execution.simulate_until(target_time=round(stop * 1e9))
    return round(stop / 1e-3) / (time.perf_counter() - started)


def run_fmpy(system, stop):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import ParameterSet, read_ssd, read_ssv

    parameters = ParameterSet()
    for component in read_ssd(str(system)).system.elements:
        for binding in component.parameterBindings:
            for p in read_ssv(str(system), resource=binding.source).parameters:
                p.name = f"{component.name}.{p.name}"
                if p.type == "Boolean":
                    p.value = 1.0 if p.value in ("true", "1") else 0.0
                parameters.parameters.append(p)
    started = time.perf_counter()
    simulate_ssp(str(system), stop_time=stop, step_size=1e-3, parameter_set=parameters)
    # simulate_ssp also extracts and instantiates: time it all, as a user sees it.
    return round(stop / 1e-3) / (time.perf_counter() - started)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--stop", type=float, default=10.0, help="simulated seconds per run (default 10)")
    parser.add_argument("--repeat", type=int, default=5, help="runs per master and robot (default 5)")
    parser.add_argument("--robofmu", type=Path, default=ROBOFMU,
                        help="the robofmu program (default target/release/robofmu)")
    args = parser.parse_args(argv)
    if not args.robofmu.is_file():
        parser.error(f"{args.robofmu} does not exist: build it with `cargo build --release`")
    print("| system | robofmu simulate steps/s | master overhead | allocations per step | libcosim steps/s "
          "| fmpy steps/s | simulate / libcosim | simulate / fmpy |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    with tempfile.TemporaryDirectory() as folder:
        for robot, task in ROBOTS:
            system = export(args.robofmu, robot, task, Path(folder) / robot)
            native = [run_simulate(args.robofmu, system, args.stop) for _ in range(args.repeat)]
            rate = statistics.median(r for r, _, _ in native)
            overhead = 1 - statistics.median(s for _, s, _ in native)
            allocations = max(a for _, _, a in native)
            libcosim = statistics.median(run_libcosim(system, args.stop) for _ in range(args.repeat))
            fmpy_rate = run_fmpy(system, args.stop)
            print(f"| {system.stem} | {rate:,.0f} | {100 * overhead:.1f} % | {allocations / (args.stop / 1e-3):g} "
                  f"| {libcosim:,.0f} | {fmpy_rate:,.0f} | {rate / libcosim:.1f} | {rate / fmpy_rate:.0f} |",
                  flush=True)


if __name__ == "__main__":
    sys.exit(main())
