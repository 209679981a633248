"""Sweeps and Monte Carlo studies of an exported closed loop on Dask: a study file read and
checked (`Study`), its runs on a Dask client (`run_study`), their results (`read_results`) and
pictures (`plot`). scripts/sweep.py is its command line.

A study file (TOML) names the system, the parameters to vary and the run settings; every chunk of
runs is one `robofmu simulate SYSTEM --batch -` (native: no Python in the inner loop; the system
loaded once, each run's summary a JSON line), and the chunks go to
`dask.distributed`, by default a LocalCluster with one worker per core, or an existing cluster
(`--scheduler tcp://HOST:PORT`). Runs travel in chunks (one Dask task per chunk), keyed by their
parameters: results stream into a Parquet dataset (a folder of part files, one per chunk) as
chunks finish, a study that was interrupted resumes where it stopped, and a finished study
computes nothing new. A failed or diverged run is a row with its reason.

Study file:

    # the system: an SSP from `robofmu export` (relative to the study file), or how to export it
    system = "fmus/cicese_2dof_planar_xz_System.ssp"
    # export = ["--robot", "robots/cicese_2dof.urdf", "--task", "planar-xz"]   # and plant = "System"
    # params = "design.json"          # a design for the system's units (robofmu simulate --params)
    stop = 8.0                        # s [default: the system's]
    step = 1e-3                       # s [default: the system's]
    master = "gauss-seidel"           # or "jacobi"
    settle = 4.0                      # the ultimate metrics are taken from this time [default: last quarter]
    # certificate = ["--robot", ..., "--K", "5", "--alpha", "2", "--kp", "8.8", "--z0", "0.001"]
    #                                 # `robofmu certificate` arguments: the certified ultimate bound c_x
    #                                 # for every value of a one-parameter gamma grid (column c_certified)

    [set]                             # fixed values for every run (NAME[*] as in the grid)
    "Rmrc.K[*]" = 5.0

    [grid]                            # every combination; NAME[*] sets every element of a vector
    "PiDrive.kp[*]" = [20.0, 50.0, 100.0]
    "Rmrc.K[*]" = [2.0, 5.0]

    [random]                          # samples draws (per grid point), reproducible from seed
    samples = 500
    seed = 1
    "Manipulator.payload_mass" = {uniform = [0.0, 2.0]}
    "Manipulator.payload_com[3]" = {normal = [0.05, 0.01]}
    "Manipulator.viscous[*]" = {lognormal = [0.0, 0.2]}    # mean and sigma of the log

Metrics per run: diverged (and the reason: the failing call and the FMU's last error line, and the master's warning when the drive gains are past the step limit), max
and ultimate |z| (z = (x~, xi, v~)), max, ultimate and final task position (and orientation)
error, peak drive torque (largest over the joints, and per joint), the guarantee's sigma and c
when the system or design has one (they hold for the design's own gains), c_certified with a
`certificate`, and the run's wall time. Ultimate metrics of a run that stopped before `settle`
are NaN.
"""

import collections
import difflib
import hashlib
import itertools
import json
import math
import os
import subprocess
import sys
import threading
import time
import tomllib
import xml.etree.ElementTree as ElementTree
import zipfile
from pathlib import Path

import numpy as np

from robofmu_scripts import ROBOFMU

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
DISTRIBUTIONS = {
    "uniform": lambda rng, low, high: rng.uniform(low, high),
    "normal": lambda rng, mean, std: rng.normal(mean, std),
    "lognormal": lambda rng, mean, sigma: rng.lognormal(mean, sigma),
}
STUDY_KEYS = {"system", "export", "plant", "params", "stop", "step", "master", "settle", "certificate", "set", "grid",
              "random"}


class StudyError(Exception):
    """A study file that cannot be run, with what is wrong in it."""


# --- the study -------------------------------------------------------------------------------


def system_variables(ssp):
    """{component: [variable names]} of the system's FMUs, from their modelDescription.xml."""
    out = {}
    with zipfile.ZipFile(ssp) as archive:
        root = ElementTree.fromstring(archive.read("SystemStructure.ssd"))
        for component in root.iter(f"{SSD}Component"):
            with zipfile.ZipFile(archive.open(component.get("source"))) as fmu:
                description = ElementTree.fromstring(fmu.read("modelDescription.xml"))
            out[component.get("name")] = [v.get("name") for v in description.iter("ScalarVariable")]
    return out


def did_you_mean(name, candidates):
    """" (did you mean 'a'?)" for the candidates closest to a misspelt name, or ""."""
    close = difflib.get_close_matches(name, candidates, n=3, cutoff=0.6)
    return f" (did you mean {' or '.join(repr(c) for c in close)}?)" if close else ""


def expand(name, variables):
    """COMPONENT.VAR[*] -> every COMPONENT.VAR[i]; a plain name is checked to exist."""
    component, _, variable = name.partition(".")
    if component not in variables:
        raise StudyError(f"'{name}': the system has no component '{component}'{did_you_mean(component, variables)}; "
                         f"it has {', '.join(variables)}")
    names = variables[component]
    if variable.endswith("[*]"):
        base = variable[:-3]
        found = [f"{component}.{v}" for v in names if v.startswith(base + "[") and v[len(base) + 1:-1].isdigit()]
        if not found:
            vectors = sorted({v.split("[")[0] for v in names if "[" in v})
            raise StudyError(f"'{name}': {component} has no vector '{base}'{did_you_mean(base, vectors)}")
        return found
    if variable not in names:
        same_vector = [v for v in names if v.split("[")[0] == variable.split("[")[0]][:6]
        hint = f" (it has {', '.join(same_vector)})" if same_vector else did_you_mean(variable, names)
        raise StudyError(f"'{name}': {component} has no variable '{variable}'{hint}")
    return [name]


class Study:
    """A study file read and checked: the system, the runs (their settings) and how to run them."""

    def __init__(self, path, robofmu, work_dir):
        self.path = Path(path)
        try:
            spec = tomllib.loads(self.path.read_text())
        except (OSError, tomllib.TOMLDecodeError) as error:
            raise StudyError(f"{self.path}: {error}") from error
        unknown = set(spec) - STUDY_KEYS
        if unknown:
            raise StudyError(f"{self.path}: unknown key(s) {', '.join(sorted(unknown))}; a study has "
                             f"{', '.join(sorted(STUDY_KEYS))}")
        self.system = self._system(spec, robofmu, work_dir)
        self.params = str(self._relative(spec["params"])) if "params" in spec else None
        self.stop, self.step, self.settle = spec.get("stop"), spec.get("step"), spec.get("settle")
        self.master = spec.get("master", "gauss-seidel")
        if self.master not in ("gauss-seidel", "jacobi"):
            raise StudyError(f"{self.path}: master '{self.master}' is not gauss-seidel or jacobi")
        variables = system_variables(self.system)
        self.fixed = {name: float(value) for name, value in spec.get("set", {}).items()}
        self.grid = {name: [float(v) for v in values] for name, values in spec.get("grid", {}).items()}
        for name, values in self.grid.items():
            if not values:
                raise StudyError(f"{self.path}: grid '{name}' has no values")
        random = dict(spec.get("random", {}))
        self.samples = int(random.pop("samples", 1 if not random else 0))
        self.seed = int(random.pop("seed", 0))
        if random and self.samples < 1:
            raise StudyError(f"{self.path}: [random] needs samples >= 1")
        self.random = {}
        for name, law in random.items():
            if not (isinstance(law, dict) and len(law) == 1 and next(iter(law)) in DISTRIBUTIONS):
                raise StudyError(f"{self.path}: random '{name}' must be one of "
                                 f"{{uniform = [low, high]}}, {{normal = [mean, std]}}, {{lognormal = [mu, sigma]}}")
            self.random[name] = next(iter(law.items()))
        self.targets = {name: expand(name, variables) for name in [*self.fixed, *self.grid, *self.random]}
        self.certificate = [str(a) for a in spec.get("certificate", [])]
        if self.certificate and (len(self.grid) != 1 or "gamma" not in next(iter(self.grid))):
            raise StudyError(f"{self.path}: a certificate needs a grid over one gamma parameter "
                             f"(e.g. \"DrivenManipulator.gamma[*]\"); the grid has {', '.join(self.grid) or 'none'}")

    def _relative(self, value):
        path = Path(value)
        return path if path.is_absolute() else self.path.parent / path

    def _system(self, spec, robofmu, work_dir):
        if ("system" in spec) == ("export" in spec):
            raise StudyError(f"{self.path}: give either system = \"X.ssp\" or export = [robofmu export arguments]")
        if "system" in spec:
            system = self._relative(spec["system"])
            if not system.is_file():
                raise StudyError(f"{self.path}: the system {system} does not exist (export it first, or give export = [...])")
            return system
        arguments = [str(a) for a in spec["export"]]
        digest = hashlib.sha256(json.dumps(arguments).encode()).hexdigest()[:12]
        # Absolute: the export runs from the study file's folder, the runs from the caller's.
        out = Path(work_dir).resolve() / f"export-{digest}"
        command = [str(robofmu), "export", *arguments, "--out", str(out), "--name", "study"]
        if not out.is_dir():
            result = subprocess.run(command, capture_output=True, text=True, cwd=self.path.parent)
            if result.returncode != 0:
                raise StudyError(f"{self.path}: `{' '.join(command)}` failed: {result.stderr.strip()}")
        return out / f"study_{spec.get('plant', 'System')}.ssp"

    def runs(self):
        """[(key, {target: value})], grid points times random draws, in a fixed order."""
        rng = np.random.default_rng(self.seed)
        grid_names = list(self.grid)
        # A run is what is simulated: the system's bytes, the settings and every value set.
        system = hashlib.sha256(Path(self.system).read_bytes()).hexdigest()
        common = [system, self.base_arguments(), sorted(self.fixed.items())]
        out = []
        for point in itertools.product(*(self.grid[n] for n in grid_names)) if grid_names else [()]:
            for _ in range(max(self.samples, 1)):
                values = dict(zip(grid_names, point))
                for name, (law, arguments) in self.random.items():
                    values[name] = float(DISTRIBUTIONS[law](rng, *arguments))
                out.append((run_key(common, values), values))
        return out

    def base_arguments(self):
        arguments = ["--json", "--master", self.master]
        for flag, value in (("--stop", self.stop), ("--step", self.step), ("--settle", self.settle),
                            ("--params", self.params)):
            if value is not None:
                arguments += [flag, str(value)]
        return arguments

    def settings(self, values):
        """The `--set` arguments of a run: the fixed values, then the run's own."""
        out = []
        for name, value in {**self.fixed, **values}.items():
            for target in self.targets[name]:
                out += ["--set", f"{target}={value!r}"]
        return out


def run_key(common, values):
    return hashlib.sha256(json.dumps([common, sorted(values.items())]).encode()).hexdigest()[:20]


def certified_c(study, robofmu):
    """{gamma: c_x} of `robofmu certificate` at every gamma of the grid (NaN where it does not hold)."""
    if not study.certificate:
        return {}
    gammas = next(iter(study.grid.values()))
    command = [str(robofmu), "certificate", *study.certificate, "--json"]
    for gamma in gammas:
        command += ["--gamma", repr(gamma)]
    result = subprocess.run(command, capture_output=True, text=True, cwd=study.path.parent)
    if not result.stdout.strip():  # it exits 1 with its JSON when a gamma does not certify
        raise StudyError(f"{study.path}: `{' '.join(command)}` failed: {result.stderr.strip()}")
    certificates = json.loads(result.stdout)["at_gains"]
    return {gamma: (entry["certificate"]["c_x"] if entry["holds"] else math.nan)
            for gamma, entry in zip(gammas, certificates)}


# --- one run, one chunk ----------------------------------------------------------------------


def number(table, key):
    """table[key] as a float; NaN where it is missing or null (e.g. a settled error never reached)."""
    value = table.get(key)
    return math.nan if value is None else float(value)


def failure_reason(failure):
    """The failing call and the FMU's last error line."""
    errors = [line for line in failure.get("log", []) if line.startswith(("[ERROR]", "[FATAL]"))]
    detail = errors[-1] if errors else failure["what"]
    return f"{failure['component']} {failure['call']} at t = {failure['time']:.6g} s: {detail}"


def metrics(summary):
    """The row of a `robofmu simulate --json` run, finished or stopped by a failure."""
    tracking = summary.get("tracking") or {}
    position = tracking.get("position_error") or {}
    orientation = tracking.get("orientation_error") or {}
    z = tracking.get("z") or {}
    guarantee = tracking.get("guarantee") or {}
    torque = tracking.get("torque_peak") or []
    failure = summary.get("failure")
    # The failing call, and what the master warned about the start (drive gains past the step limit).
    reasons = ([] if failure is None else [failure_reason(failure)]) + summary.get("start_warnings", [])
    return {
        "diverged": failure is not None,
        "reason": "; ".join(reasons) or None,
        "max_z": number(z, "max"),
        "ultimate_z": number(z, "max_settled"),
        "max_position_error": number(position, "max"),
        "ultimate_position_error": number(position, "max_settled"),
        "final_position_error": number(position, "final"),
        "max_orientation_error": number(orientation, "max"),
        "ultimate_orientation_error": number(orientation, "max_settled"),
        "peak_torque": max(torque) if torque else math.nan,
        "peak_torques": json.dumps(torque),
        "sigma": number(guarantee, "sigma"),
        "c": number(guarantee, "c"),
        "steps": summary.get("steps", 0),
    }


def failed_row(reason):
    """The row of a run that gave no summary: every metric NaN."""
    return {**metrics({}), "diverged": True, "reason": reason}


def error_of(stderr):
    """What a `robofmu simulate` process that gave no summary said: its error, without the prefix."""
    lines = stderr.strip().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("robofmu: error: ")]
    if not starts:
        return lines[-1] if lines else "no output"
    return "\n".join(lines[starts[-1]:]).removeprefix("robofmu: error: ")


def row_of(key, values, summary, reason, seconds):
    """The results row of one run: its summary's metrics, or the reason it gave none."""
    row = metrics(summary) if summary is not None else failed_row(reason)
    return {"key": key, **{f"param:{name}": value for name, value in values.items()}, **row,
            "run_seconds": seconds}


def run_each(robofmu, system, base, runs):
    """Runs a chunk of (key, values, settings) as one `robofmu simulate` process per run."""
    rows = []
    for key, values, settings in runs:
        started = time.perf_counter()
        command = [robofmu, "simulate", system, *base, *settings]
        try:
            result = subprocess.run(command, capture_output=True, text=True, timeout=3600)
            summary = json.loads(result.stdout) if result.stdout.strip() else None
            reason = None if summary is not None else error_of(result.stderr)
        except (subprocess.TimeoutExpired, json.JSONDecodeError, OSError) as error:
            summary, reason = None, f"{type(error).__name__}: {error}"
        rows.append(row_of(key, values, summary, reason, time.perf_counter() - started))
    return rows


class BatchProcess:
    """One `robofmu simulate SYSTEM --batch -` kept running: a chunk's runs are written to it and
    their summaries read back, in order. A worker keeps one per system and thread (`batch_process`),
    so the system is loaded once per worker, not once per chunk."""

    def __init__(self, robofmu, system, base):
        # A batch prints every run's --json summary itself.
        command = [robofmu, "simulate", system, "--batch", "-", *(a for a in base if a != "--json")]
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True, bufsize=1)
        # Lines written and not yet answered: a process left with some (a chunk given up half way)
        # would answer the next chunk with the last one's runs, so it is not used again.
        self.unanswered = 0
        # Drained all along (warnings over many chunks would fill the pipe); the last lines tell
        # why the process ended, should it end early.
        self.stderr = collections.deque(maxlen=200)
        self.drain = threading.Thread(target=self.stderr.extend, args=(self.process.stderr,), daemon=True)
        self.drain.start()

    def usable(self):
        return self.process.poll() is None and self.unanswered == 0

    def answers(self, lines):
        """Writes `lines` and yields one answer per line while the process gives them."""
        # Fed from a thread, so that a long chunk never fills a pipe both ends wait on.
        def feed():
            try:
                self.process.stdin.write(lines)
                self.process.stdin.flush()
            except (BrokenPipeError, ValueError):
                pass  # the process ended; the lines it did not answer are reported
        self.unanswered += lines.count("\n")
        feeder = threading.Thread(target=feed)
        feeder.start()
        try:
            while self.unanswered:
                line = self.process.stdout.readline()
                if not line:
                    return
                self.unanswered -= 1
                yield json.loads(line)
        finally:
            feeder.join()

    def reason(self):
        """Why the process ended before answering every run."""
        self.process.stdin.close()
        self.process.wait()
        self.drain.join(timeout=10)
        return f"robofmu simulate --batch exited {self.process.returncode}: {error_of(''.join(self.stderr))}"


_processes = {}


def batch_process(robofmu, system, base):
    """This thread's running batch process of the system, started if need be."""
    key = (robofmu, system, tuple(base), threading.get_ident())
    process = _processes.get(key)
    if process is None or not process.usable():
        if process is not None:
            process.process.kill()
        process = _processes[key] = BatchProcess(robofmu, system, base)
    return process


def run_batch(robofmu, system, base, runs):
    """Runs a chunk of (key, values, settings) through the worker's `robofmu simulate --batch -`
    process, which loaded the system once for every chunk. Should the process end early (a crash
    in a third-party FMU), the run it was on gets the reason and a new process goes on with the
    rest."""
    rows = []
    while len(rows) < len(runs):
        rest = runs[len(rows):]
        lines = "".join(json.dumps({"key": key, "set": settings[1::2]}) + "\n" for key, _, settings in rest)
        process = batch_process(robofmu, system, base)
        started = time.perf_counter()
        for (key, values, _), answer in zip(rest, process.answers(lines)):
            if answer.get("key") != key:
                process.process.kill()
                raise RuntimeError(f"robofmu simulate --batch answered run {answer.get('key')!r} for run {key!r}")
            summary = None if "error" in answer else answer
            now = time.perf_counter()
            rows.append(row_of(key, values, summary, answer.get("error"), now - started))
            started = now
        if len(rows) < len(runs):
            key, values, _ = runs[len(rows)]
            rows.append(row_of(key, values, None, process.reason(), time.perf_counter() - started))
    return rows


# --- the results -----------------------------------------------------------------------------


def done_keys(out):
    """The run keys already in the results folder."""
    import pyarrow.parquet as parquet

    keys = set()
    for part in sorted(Path(out).glob("part-*.parquet")):
        keys.update(parquet.read_table(part, columns=["key"]).column("key").to_pylist())
    return keys


def write_part(out, chunk_key, rows):
    import pyarrow as arrow
    import pyarrow.parquet as parquet

    columns = {}
    for row in rows:
        for name in row:
            columns.setdefault(name, [])
    for row in rows:
        for name in columns:
            columns[name].append(row.get(name))
    # One schema for every part (a part whose runs all tracked has no reason but null).
    types = {"key": arrow.string(), "reason": arrow.string(), "peak_torques": arrow.string(),
             "diverged": arrow.bool_(), "steps": arrow.int64()}
    table = arrow.table({name: arrow.array(values, type=types.get(name, arrow.float64()))
                         for name, values in columns.items()})
    final = Path(out) / f"part-{chunk_key}.parquet"
    temporary = final.with_suffix(".tmp")
    parquet.write_table(table, temporary)
    os.replace(temporary, final)  # a part is there whole, or not at all


def read_results(out):
    import pyarrow.dataset as dataset

    return dataset.dataset(str(out), format="parquet").to_table().to_pandas() if any(
        Path(out).glob("part-*.parquet")) else None


# --- running on Dask -------------------------------------------------------------------------


def run_study(study, out, client, robofmu=None, chunk=None, progress=True, batch=True):
    """Runs every run of the study not yet in `out` on `client`, each chunk in one batch process (or
    a process per run, `batch=False`); returns (computed, total)."""
    from dask.distributed import as_completed

    robofmu = str(robofmu or ROBOFMU)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runs = study.runs()
    done = done_keys(out)
    todo = [(key, values, study.settings(values)) for key, values in runs if key not in done]
    total = len(runs)
    if not todo:
        if progress:
            print(f"{study.path.name}: all {total} runs are in {out}", file=sys.stderr)
        return 0, total
    certified = certified_c(study, robofmu)
    gamma_name = f"param:{next(iter(study.grid))}" if certified else None
    workers = max(1, len(client.scheduler_info(n_workers=-1)["workers"]))
    chunk = chunk or max(1, min(200, len(todo) // (20 * workers)))
    chunks = [todo[k:k + chunk] for k in range(0, len(todo), chunk)]
    base = study.base_arguments()
    futures = [
        client.submit(run_batch if batch else run_each, robofmu, str(study.system), base, c, pure=False,
                      key="robofmu-chunk-" + hashlib.sha256("".join(r[0] for r in c).encode()).hexdigest()[:20],
                      retries=3)
        for c in chunks
    ]
    started, finished, failed = time.perf_counter(), len(done), 0
    terminal, shown = sys.stderr.isatty(), 0
    for future in as_completed(futures):
        rows = future.result()
        for row in rows:
            if certified:
                row["c_certified"] = certified[row[gamma_name]]
        write_part(out, future.key.removeprefix("robofmu-chunk-"), rows)
        finished += len(rows)
        failed += sum(1 for r in rows if r["diverged"])
        # On a terminal one line redrawn; in a log a line per tenth of the study.
        if progress and (terminal or 10 * (finished - shown) >= total or finished == total):
            shown = finished
            rate = (finished - len(done)) / max(time.perf_counter() - started, 1e-9)
            line = f"{study.path.name}: {finished}/{total} runs, {failed} failed or diverged, {rate:.1f} runs/s"
            print(f"\r{line}" if terminal else line, end="" if terminal else "\n", file=sys.stderr, flush=True)
    if progress and terminal:
        print(file=sys.stderr)
    return len(todo), total


# --- pictures --------------------------------------------------------------------------------


def plot(results, study, directory):
    """PNGs of the results: metrics along a one-parameter grid (log-log, with the guarantee's c),
    a heat map over a two-parameter grid, and histograms of the metrics of random draws."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    good = results[~results["diverged"]]
    grid = [f"param:{name}" for name in study.grid]
    if len(grid) == 1 and not study.random:
        x = grid[0]
        data = good.sort_values(x)
        figure, axis = plt.subplots(figsize=(7, 5))
        # Like against like: |x~| beside the certificate's c_x, |z| beside the design's c.
        axis.loglog(data[x], data["ultimate_position_error"], "o-", color="C0", label="observed ultimate |x~| (m)")
        if "c_certified" in data and data["c_certified"].notna().any():
            axis.loglog(data[x], data["c_certified"], "--", color="C0", label="certified c_x (robofmu certificate)")
        if data["c"].notna().any():
            axis.loglog(data[x], data["ultimate_z"], "s-", color="C1", label="observed ultimate |z|")
            axis.loglog(data[x], data["c"], ":", color="C1", label="the design's guaranteed c (at its own gamma)")
        axis.set_xlabel(x.removeprefix("param:"))
        axis.set_ylabel("ultimate error")
        axis.set_title(f"{study.path.stem}: {len(results)} runs" + (f", {len(results) - len(good)} diverged"
                                                                     if len(good) < len(results) else ""))
        axis.grid(True, which="both", alpha=0.3)
        # Beside the axes, where it covers no point.
        axis.legend(loc="upper left", bbox_to_anchor=(1.02, 1), borderaxespad=0)
        path = directory / "ultimate_error.png"
        figure.savefig(path, dpi=120, bbox_inches="tight")
        plt.close(figure)
        written.append(path)
    if len(grid) == 2:
        x, y = grid
        # Every cell of the grid; a diverged run's cell is blank and marked.
        shown = results.assign(error=results["ultimate_position_error"].where(~results["diverged"]))
        table = shown.pivot_table(index=y, columns=x, values="error", aggfunc="max", dropna=False)
        diverged = results.pivot_table(index=y, columns=x, values="diverged", aggfunc="any")
        figure, axis = plt.subplots(figsize=(7, 5))
        colours = plt.get_cmap("viridis").copy()
        colours.set_bad("white")
        image = axis.imshow(np.log10(table.values.astype(float)), origin="lower", aspect="auto", cmap=colours)
        for row, column in zip(*np.nonzero(diverged.reindex_like(table).fillna(False).values)):
            axis.text(column, row, "diverged", ha="center", va="center", fontsize=8, color="red")
        axis.set_xticks(range(len(table.columns)), [f"{v:g}" for v in table.columns])
        axis.set_yticks(range(len(table.index)), [f"{v:g}" for v in table.index])
        axis.set_xlabel(x.removeprefix("param:"))
        axis.set_ylabel(y.removeprefix("param:"))
        figure.colorbar(image, label="log10 ultimate |x~| (m)")
        count = int(results["diverged"].sum())
        axis.set_title(f"{study.path.stem}: {len(results)} runs" + (f", {count} diverged" if count else ""))
        path = directory / "gain_map.png"
        figure.savefig(path, dpi=120, bbox_inches="tight")
        plt.close(figure)
        written.append(path)
    if study.random:
        metrics_shown = [("ultimate_position_error", "ultimate |x~| (m)"), ("max_z", "max |z|"),
                         ("peak_torque", "peak torque (N m)"), ("final_position_error", "final |x~| (m)")]
        figure, axes = plt.subplots(2, 2, figsize=(10, 7))
        for axis, (metric, label) in zip(axes.flat, metrics_shown):
            values = good[metric].dropna()
            axis.hist(values, bins=40)
            axis.set_xlabel(label)
            axis.set_ylabel("runs")
        figure.suptitle(f"{study.path.stem}: {len(results)} runs, {int(results['diverged'].sum())} diverged")
        figure.tight_layout()
        path = directory / "monte_carlo.png"
        figure.savefig(path, dpi=120)
        plt.close(figure)
        written.append(path)
    return written
