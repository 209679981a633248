"""Shared fixtures: the release binary, an `inspect` runner, and robot directories."""

import json
import os
import re
import subprocess
import zipfile
from importlib.metadata import distribution
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

from robofmu_scripts import REPO_ROOT, ROBOFMU, ROBOTS_DIR
from robofmu_scripts.fmpy_master import logger_callbacks
# example-robot-data ships no Python module, only a cmeel prefix inside site-packages.
ERD_ROBOTS_DIR = Path(
    distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data/robots")
)
IMPORTERS_DIR = REPO_ROOT / "target" / "third_party" / "bin"


def format_vector(values):
    # repr keeps every digit, so the CLI sees exactly the state the oracle uses.
    return ",".join(repr(float(v)) for v in values)


def checked_run(args, allowed=(0,), env=None):
    """The finished process of `args`; an AssertionError naming the command when its exit code is not allowed."""
    args = [str(arg) for arg in args]
    result = subprocess.run(args, capture_output=True, text=True, env=env)
    if result.returncode not in allowed:
        # Third-party tools (fmusim) print the FMU's log messages on stdout.
        stdout = f"\nstdout:\n{result.stdout}" if result.stdout else ""
        raise AssertionError(f"`{' '.join(args)}` exited with {result.returncode}:\n{result.stderr}{stdout}")
    return result


class Once:
    """Results by key, each computed once per session. A failure (AssertionError) is kept: it fails
    every test that asks for the result, without running it again."""

    def __init__(self):
        self.results = {}

    def __call__(self, key, compute):
        if key not in self.results:
            try:
                self.results[key] = compute()
            except AssertionError as error:
                self.results[key] = error
        if isinstance(self.results[key], AssertionError):
            raise self.results[key]
        return self.results[key]


def rewritten(archive, target, member, edit):
    """Writes the zip `target`: `archive` (an .fmu or .ssp) with the bytes of `member` replaced by
    edit(bytes); returns `target`."""
    with zipfile.ZipFile(archive) as source, zipfile.ZipFile(target, "w") as out:
        for item in source.infolist():
            content = source.read(item)
            out.writestr(item, edit(content) if item.filename == member else content)
    return target


def run_inspect(binary, robot, q, qd=None, qdd=None, tau=None, tip=None, task=None, gravity=None):
    args = [str(binary), "inspect", "--robot", str(robot)]
    if tip is not None:
        args.append(f"--tip={tip}")
    if task is not None:
        args.append(f"--task={task}")
    # The `--flag=value` form keeps a leading minus sign from reading as an option.
    for flag, values in (("q", q), ("qd", qd), ("qdd", qdd), ("tau", tau), ("gravity", gravity)):
        if values is not None:
            args.append(f"--{flag}={format_vector(values)}")
    return json.loads(checked_run(args).stdout)


@pytest.fixture(scope="session")
def robofmu():
    """Path of the release binary, built once per session."""
    build = subprocess.run(
        # The whole package: the binary and librobofmu.so, which `export` packages into every FMU.
        ["cargo", "build", "--release"],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
    )
    if build.returncode != 0:
        pytest.fail(f"cargo build --release failed:\n{build.stderr}", pytrace=False)
    return ROBOFMU


@pytest.fixture(scope="session")
def inspect(robofmu):
    """`inspect(robot, q, qd=None, qdd=None, tau=None, tip=None, task=None, gravity=None)` -> parsed JSON."""

    def inspect(robot, q, qd=None, qdd=None, tau=None, tip=None, task=None, gravity=None):
        return run_inspect(robofmu, robot, q, qd, qdd, tau, tip, task, gravity)

    return inspect


@pytest.fixture(scope="session")
def robots_dir():
    return ROBOTS_DIR


@pytest.fixture(scope="session")
def importers():
    """{"fmusim": path, "fmuCheck": path}: the third-party importers `scripts/setup importers` builds
    from third_party/ (Reference-FMUs' fmusim, FMI 1/2/3; the FMU Compliance Checker, FMI 1/2)."""
    paths = {"fmusim": IMPORTERS_DIR / "fmusim", "fmuCheck": IMPORTERS_DIR / "fmuCheck.linux64"}
    missing = [str(path) for path in paths.values() if not os.access(path, os.X_OK)]
    if missing:
        pytest.fail(f"{', '.join(missing)} not built: run `scripts/setup importers`", pytrace=False)
    return paths


@pytest.fixture(scope="session")
def erd_robots_dir():
    assert ERD_ROBOTS_DIR.is_dir(), f"example-robot-data robots not found at {ERD_ROBOTS_DIR}"
    return ERD_ROBOTS_DIR


# --- FMUs and systems --------------------------------------------------------------

FMU_KINDS = ("Rmrc", "PiDrive", "Manipulator", "DrivenManipulator", "Trajectory")
SYSTEM_KINDS = ("System", "DrivenSystem")

# Arms from example-robot-data the systems are tested on: (URDF under ERD_ROBOTS_DIR, tip).
ERD_ARMS = {
    "panda": ("panda_description/urdf/panda.urdf", "panda_link8"),
    "kinova": ("kinova_description/robots/kinova.urdf", "j2s6s200_end_effector"),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "tool0"),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "link_eef"),
    "z1": ("z1_description/urdf/z1.urdf", "link06"),
}


def robot_urdf(robot):
    """robots/<robot>.urdf for the shipped robots, the example-robot-data file for ERD_ARMS."""
    if robot in ERD_ARMS:
        return ERD_ROBOTS_DIR / ERD_ARMS[robot][0]
    return ROBOTS_DIR / f"{robot}.urdf"


class Export:
    """What one `robofmu export` wrote: {kind: .fmu path} (FMI 2.0), {kind: _fmi3.fmu path} (FMI 3.0)
    and {System|DrivenSystem: .ssp path}."""

    def __init__(self, out_dir, name):
        self.dir, self.name = Path(out_dir), name
        self.fmus = {kind: self.dir / f"{name}_{kind}.fmu" for kind in FMU_KINDS}
        self.fmi3_fmus = {kind: self.dir / f"{name}_{kind}_fmi3.fmu" for kind in FMU_KINDS}
        self.systems = {kind: self.dir / f"{name}_{kind}.ssp" for kind in SYSTEM_KINDS}
        written = [*self.fmus.values(), *self.fmi3_fmus.values(), *self.systems.values()]
        missing = [p.name for p in written if not p.is_file()]
        if missing:
            raise AssertionError(f"robofmu export did not write {missing}; wrote {sorted(p.name for p in self.dir.iterdir())}")

    def __getitem__(self, kind):
        return self.fmus[kind]


def export(binary, robot, task, out_dir, extra=()):
    """Runs `robofmu export` of `robot` (see robot_urdf) with --name robot; returns the Export."""
    args = [str(binary), "export", "--robot", str(robot_urdf(robot)), "--task", task, "--out", str(out_dir),
            "--name", robot]
    if robot in ERD_ARMS:
        args += ["--tip", ERD_ARMS[robot][1]]
    checked_run([*args, *extra])
    return Export(out_dir, robot)


@pytest.fixture(scope="session")
def exported(robofmu, tmp_path_factory):
    """`exported(robot="puma560", task="pose", extra=())` -> Export; each export runs once per session."""
    once = Once()

    def exported_once(robot="puma560", task="pose", extra=()):
        return once((robot, task, tuple(extra)),
                    lambda: export(robofmu, robot, task, tmp_path_factory.mktemp(f"export_{robot}_{task}"), extra))

    return exported_once


@pytest.fixture(scope="session")
def exported_fmus(exported):
    """`exported_fmus(robot="puma560", task="pose")` -> {kind: .fmu path}."""

    def fmus(robot="puma560", task="pose"):
        return exported(robot, task).fmus

    return fmus


@pytest.fixture(scope="session")
def extracted_fmu(tmp_path_factory):
    """`extracted_fmu(fmu_path)` -> directory holding the unzipped FMU, extracted once per session."""
    directories = {}

    def extracted(fmu_path):
        fmu_path = Path(fmu_path)
        if fmu_path not in directories:
            directories[fmu_path] = fmpy.extract(fmu_path, tmp_path_factory.mktemp(fmu_path.stem))
        return Path(directories[fmu_path])

    return extracted


class FmuInstance:
    """One Co-Simulation instance of an extracted FMU: variables by name, log messages captured.

    `slave` is fmpy's FMU2Slave; its `fmi2*` methods reach the raw C functions.
    """

    def __init__(self, unzip_dir, instance_name=None):
        self.unzip_dir = Path(unzip_dir)
        self.model_description = fmpy.read_model_description(str(self.unzip_dir))
        self.variables = {variable.name: variable for variable in self.model_description.modelVariables}
        self.messages = []
        self.callbacks = logger_callbacks(self.messages)
        model_identifier = self.model_description.coSimulation.modelIdentifier
        self.slave = FMU2Slave(
            guid=self.model_description.guid,
            unzipDirectory=str(self.unzip_dir),
            modelIdentifier=model_identifier,
            instanceName=instance_name or model_identifier,
        )
        self.time = None

    def instantiate(self, logging_on=True):
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        return self

    def initialize(self, start_values=None, start_time=0.0):
        """setupExperiment, start values (in initialization mode), exitInitializationMode."""
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        self.set(start_values or {})
        self.slave.exitInitializationMode()
        self.time = start_time
        return self

    def step(self, step_size):
        self.slave.doStep(self.time, step_size)
        self.time += step_size

    def vector_names(self, base):
        """`q` -> ["q[1]", ..., "q[n]"], from the model description."""
        pattern = re.compile(re.escape(base) + r"\[(\d+)\]")
        indices = sorted(int(match[1]) for name in self.variables if (match := pattern.fullmatch(name)))
        assert indices == list(range(1, len(indices) + 1)), f"{base}[i] are not numbered 1..n: {indices}"
        return [f"{base}[{index}]" for index in indices]

    def start_value(self, name):
        variable = self.variables[name]
        if variable.type == "Real":
            return float(variable.start)
        if variable.type == "Integer":
            return int(variable.start)
        return variable.start in ("true", "1")

    def start_vector(self, base):
        return np.array([self.start_value(name) for name in self.vector_names(base)])

    def _by_type(self, names):
        groups = {}
        for name in names:
            variable = self.variables[name]
            groups.setdefault(variable.type, []).append(variable.valueReference)
        return groups

    def set(self, values):
        """values: {name: value}, any mix of Real, Integer and Boolean variables."""
        setters = {"Real": self.slave.setReal, "Integer": self.slave.setInteger, "Boolean": self.slave.setBoolean}
        for value_type, references in self._by_type(values).items():
            typed = [values[name] for name in values if self.variables[name].type == value_type]
            setters[value_type](references, typed)

    def get(self, names):
        """Values of `names` (a list, or the base name of an array) as a numpy array."""
        if isinstance(names, str):
            names = self.vector_names(names) if names not in self.variables else [names]
        getters = {"Real": self.slave.getReal, "Integer": self.slave.getInteger, "Boolean": self.slave.getBoolean}
        values = {}
        for value_type, references in self._by_type(names).items():
            typed_names = [name for name in names if self.variables[name].type == value_type]
            values |= dict(zip(typed_names, getters[value_type](references)))
        return np.array([values[name] for name in names], dtype=float)

    def free(self):
        if self.slave.component is not None:
            self.slave.fmi2FreeInstance(self.slave.component)
            self.slave.component = None
        self.slave.freeLibrary()


@pytest.fixture
def open_fmu():
    """`open_fmu(unzip_dir, instance_name=None, logging_on=True)` -> an instantiated FmuInstance.

    Every instance is freed after the test.
    """
    instances = []

    def open_instance(unzip_dir, instance_name=None, logging_on=True):
        instance = FmuInstance(unzip_dir, instance_name)
        instances.append(instance)
        return instance.instantiate(logging_on)

    yield open_instance
    for instance in reversed(instances):
        instance.free()


@pytest.fixture(scope="session")
def exported_driven_manipulator(exported):
    """`exported_driven_manipulator(robot="puma560", task="pose")` -> path of <robot>_DrivenManipulator.fmu."""

    def driven(robot="puma560", task="pose"):
        return exported(robot, task).fmus["DrivenManipulator"]

    return driven


def loop_settings(system_kind, q0=None, qd0=None, gravity=None, kp=None, ki=None, gamma=None, xi0=None, K=None,
                  damping=None, trajectory=None, friction=None, k0=None, q_rest=None):
    """{"COMPONENT.VARIABLE": value} that set a robofmu system's loop, for `fmpy_master.run(settings=...)` or
    `robofmu simulate --set`: joint vectors (q0, qd0, xi0, and kp, ki, gamma, scalars for every joint),
    the task gain K (a vector, or a scalar with `trajectory` giving m), Trajectory parameters
    (`trajectory`: {"x0": [...], "shape": 1, "radius": ...}), the plant's viscous and Coulomb friction
    (`friction`, e.g. 0 for none) and Rmrc's null-space term (k0, q_rest)."""
    plant = "Manipulator" if system_kind == "System" else "DrivenManipulator"
    drive = "PiDrive" if system_kind == "System" else "DrivenManipulator"
    n = len(q0) if q0 is not None else None
    out = {}

    def vector(component, name, values, length=None):
        if values is None:
            return
        values = np.broadcast_to(np.asarray(values, dtype=float), (length or n,))
        for i, value in enumerate(values, start=1):
            out[f"{component}.{name}[{i}]"] = float(value)

    vector(plant, "q0", q0)
    vector(plant, "qd0", qd0)
    vector(plant, "gravity", gravity, 3)
    vector(plant, "viscous", friction)
    vector(plant, "coulomb", friction)
    vector("Rmrc", "q_rest", q_rest)
    if k0 is not None:
        out["Rmrc.k0"] = float(k0)
    for name, values in (("kp", kp), ("ki", ki), ("gamma", gamma), ("xi0", xi0)):
        vector(drive, name, values)
    for key, value in (trajectory or {}).items():
        if np.ndim(value):
            vector("Trajectory", key, value, len(value))
        else:
            out[f"Trajectory.{key}"] = value
    m = len((trajectory or {}).get("x0", [])) or None
    vector("Rmrc", "K", K, m if np.ndim(K) == 0 else len(K))
    if damping is not None:
        out["Rmrc.damping"] = float(damping)
    return out


def simulate(binary, system, *args, env=None):
    """`robofmu simulate SYSTEM --json ARGS` -> (summary dict, completed process); the run must succeed."""
    result = checked_run([binary, "simulate", system, "--json", *args], env=env)
    return json.loads(result.stdout), result


@pytest.fixture(scope="session")
def tune(robofmu, tmp_path_factory):
    """`tune(robot, task, trajectory, tube, z0, q0=None, extra=())` -> (JSON of `robofmu tune --json`, params path).

    robot names robots/<robot>.urdf; trajectory is the --trajectory spec; extra are more flags
    (e.g. ["--search"]). The params file is what `--params-out` wrote. Each design runs once.
    """
    once = Once()

    def tuned(robot, task, trajectory, tube, z0, q0=None, extra=()):
        def design():
            params = tmp_path_factory.mktemp(f"tune_{robot}") / "params.json"
            args = [robofmu, "tune", "--robot", ROBOTS_DIR / f"{robot}.urdf", "--task", task,
                    f"--trajectory={trajectory}", f"--tube={tube!r}", f"--z0={z0!r}", "--json", "--params-out", params]
            if q0 is not None:
                args.append(f"--q0={format_vector(q0)}")
            return json.loads(checked_run([*args, *extra]).stdout), params

        return once((robot, task, trajectory, tube, z0, None if q0 is None else tuple(q0), tuple(extra)), design)

    return tuned


@pytest.fixture(scope="session")
def certificate(robofmu):
    """`certificate(robot, task, trajectory, tube, q0, K, alpha, kp, z0, extra=())` -> JSON of
    `robofmu certificate --json` (robot names robots/<robot>.urdf; extra are more flags, e.g.
    ["--drives", "none", "--gamma", "300"]). Each run happens once per session; the command may
    exit 1 (a requested certificate failed) and still print its JSON."""
    once = Once()

    def certified(robot, task, trajectory, tube, q0, K, alpha, kp, z0, extra=()):
        args = [robofmu, "certificate", "--robot", ROBOTS_DIR / f"{robot}.urdf", "--task", task,
                f"--trajectory={trajectory}", f"--tube={tube!r}", f"--q0={format_vector(q0)}", f"--K={K!r}",
                f"--alpha={alpha!r}", f"--kp={format_vector(kp) if isinstance(kp, list) else repr(kp)}",
                f"--z0={z0!r}", "--json", *extra]

        def run():
            result = checked_run(args, allowed=(0, 1))
            assert result.stdout, f"`robofmu certificate` printed no JSON:\n{result.stderr}"
            return json.loads(result.stdout)

        key_kp = tuple(kp) if isinstance(kp, list) else kp
        return once((robot, task, trajectory, tube, tuple(q0), K, alpha, key_kp, z0, tuple(extra)), run)

    return certified
