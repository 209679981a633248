"""The systems `robofmu export` writes run as they come, in every importer, and track.

For the shipped robots and five arms from example-robot-data, both systems (<name>_System.ssp:
Trajectory, Rmrc, PiDrive, Manipulator; <name>_DrivenSystem.ssp: Trajectory, Rmrc,
DrivenManipulator) run with their default start values in `robofmu simulate`, in libcosim
(`CosimExecution.from_ssp_file`, its parallel Jacobi-style stepping) and in fmpy's
`simulate_ssp` (parameters through `parameter_set`, since it ignores ParameterBindings), and the
tip follows the default circle once its radius has grown. The units agree on the start state
(q0 inside the limits, Rmrc's q = q0, the trajectory's x0 = x(q0)), the SSD validates against
the SSP 1.0 schemas fmpy ships, and robofmu simulate gives exactly what the independent fmpy master
(robofmu_scripts.fmpy_master) gives on the same system.
"""

import xml.etree.ElementTree as ElementTree
import zipfile

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import ParameterSet, read_ssd, read_ssv
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from conftest import ERD_ARMS, simulate
from robofmu_scripts import fmpy_master, reference

ROBOTS = {"cicese_2dof": "planar-xz", "puma560": "pose", "ur5": "pose"} | {arm: "pose" for arm in ERD_ARMS}
# The default circle's radius (m) grows over the first turn (4 s); the tracking is judged after it.
RAMP = 4.0
# Past the ramp the tip stays this close to the 5 cm circle: 5 % of the radius, and in orientation
# (pose task) 10 mrad.
POSITION_BOUND = 2.5e-3
ORIENTATION_BOUND = 1e-2
# The systems' default experiment: the ramp and two turns (fmpy's simulate_ssp ignores it).
STOP = 12.0


def task_error_columns(names):
    return [n for n in names if n.startswith("Rmrc.x_err[")]


def assert_tracks(robot, importer, t, x_err):
    assert np.all(np.isfinite(x_err)), f"{robot} in {importer}: the loop diverged"
    settled = t >= RAMP
    position = np.linalg.norm(x_err[settled, :3] if ROBOTS[robot] == "pose" else x_err[settled], axis=1)
    assert position.max() < POSITION_BOUND, (
        f"{robot} in {importer}: max position error after the ramp {position.max():.3e} m >= {POSITION_BOUND}"
    )
    if ROBOTS[robot] == "pose":
        orientation = np.linalg.norm(x_err[settled, 3:], axis=1)
        assert orientation.max() < ORIENTATION_BOUND, (
            f"{robot} in {importer}: max orientation error after the ramp {orientation.max():.3e} rad"
        )


@pytest.fixture(scope="module", params=list(ROBOTS))
def robot(request):
    return request.param


@pytest.fixture(scope="module", params=["System", "DrivenSystem"])
def system_kind(request):
    return request.param


@pytest.fixture(scope="module")
def system(exported, robot, system_kind):
    return exported(robot, ROBOTS[robot]).systems[system_kind]


def test_ssd_validates_against_the_ssp_schemas(system):
    ssd = read_ssd(str(system))  # raises on a schema violation
    with zipfile.ZipFile(system) as archive:
        for component in ssd.system.elements:
            assert component.source in archive.namelist(), f"{system.name}: {component.source} is not in the archive"
            for binding in component.parameterBindings:
                read_ssv(str(system), resource=binding.source)  # validates too


def test_units_agree_on_the_start_state(exported, robot, open_fmu, extracted_fmu):
    """q0 inside the joint limits, Rmrc's q start value = q0, and Rmrc's x(q0) = the trajectory's x0."""
    fmus = exported(robot, ROBOTS[robot]).fmus
    plant = open_fmu(extracted_fmu(fmus["Manipulator"]))
    driven = open_fmu(extracted_fmu(fmus["DrivenManipulator"]))
    rmrc = open_fmu(extracted_fmu(fmus["Rmrc"]))
    trajectory = open_fmu(extracted_fmu(fmus["Trajectory"]))
    q0 = plant.start_vector("q0")
    np.testing.assert_array_equal(driven.start_vector("q0"), q0)
    np.testing.assert_array_equal(rmrc.start_vector("q"), q0)
    x0 = trajectory.start_vector("x0")
    np.testing.assert_array_equal(rmrc.start_vector("xd"), x0)
    rmrc.initialize()
    # No warning at initialization: the start configuration is not singular.
    assert not [m for m in rmrc.messages if m[0] != 0], f"{robot}: Rmrc logged {rmrc.messages}"
    np.testing.assert_allclose(rmrc.get("x"), x0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rmrc.get("x_err"), 0.0, atol=1e-12)


def test_simulate_tracks(robofmu, robot, system, tmp_path):
    csv = tmp_path / "run.csv"
    summary, _ = simulate(robofmu, system, "--csv", csv, "--record-every", 10)
    assert summary["failure"] is None
    assert summary["allocations_in_loop"] == 0
    data = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
    columns = task_error_columns(data.dtype.names)
    assert_tracks(robot, "robofmu simulate", data["time"], np.column_stack([data[c] for c in columns]))


def test_libcosim_runs_the_ssp_unchanged_and_tracks(robot, system):
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp_path=str(system))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    # libcosim's slave indices do not follow the document order: look them up by name.
    index = {info.name.decode(): info.index for info in execution.slave_infos()}["Rmrc"]
    references = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    errors = [references[n.removeprefix("Rmrc.")] for n in sorted(task_error_columns(f"Rmrc.{n}" for n in references))]
    times, samples = [], []
    for k in range(1, round(STOP / 0.01) + 1):  # in 10 ms slices, times in integer nanoseconds
        assert execution.simulate_until(target_time=k * 10_000_000), f"{system.name}: libcosim stopped at {k * 0.01} s"
        times.append(k * 0.01)
        samples.append(observer.last_real_values(slave_index=index, variable_references=errors))
    assert_tracks(robot, "libcosim", np.array(times), np.array(samples))


def parameter_set(system):
    """Every component's .ssv as one fmpy ParameterSet, names prefixed with the component."""
    parameters = ParameterSet()
    for component in read_ssd(str(system)).system.elements:
        for binding in component.parameterBindings:
            for p in read_ssv(str(system), resource=binding.source).parameters:
                p.name = f"{component.name}.{p.name}"
                if p.type == "Boolean":  # fmpy's set_value compares against 0.0
                    p.value = 1.0 if p.value in ("true", "1") else 0.0
                parameters.parameters.append(p)
    return parameters


def test_fmpy_simulate_ssp_runs_with_the_shipped_parameter_files(robot, system):
    result = simulate_ssp(str(system), stop_time=STOP, step_size=1e-3, parameter_set=parameter_set(system))
    columns = sorted(task_error_columns(result.dtype.names))
    assert_tracks(robot, "fmpy.ssp", result["time"], np.column_stack([result[c] for c in columns]))


def test_without_the_parameter_files_fmpy_still_runs_on_the_start_values(exported):
    """The FMUs' own start values are the .ssv's: the route without parameter_set gives the same loop."""
    system = exported("cicese_2dof", "planar-xz").systems["System"]
    with_files = simulate_ssp(str(system), stop_time=1.0, step_size=1e-3, parameter_set=parameter_set(system))
    without = simulate_ssp(str(system), stop_time=1.0, step_size=1e-3)
    for name in task_error_columns(with_files.dtype.names):
        np.testing.assert_array_equal(with_files[name], without[name], err_msg=name)


@pytest.mark.parametrize("master", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("kind", ["System", "DrivenSystem"])
def test_simulate_and_the_fmpy_master_give_the_same_loop(robofmu, exported, kind, master, tmp_path):
    """Two masters, two importers (the fmi crate, fmpy), one system: every output bit for bit."""
    system = exported("cicese_2dof", "planar-xz").systems[kind]
    csv = tmp_path / "native.csv"
    simulate(robofmu, system, "--stop", 3, "--master", master, "--csv", csv)
    native = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
    python = fmpy_master.run(system, stop=3, master=master)
    assert python.failure is None
    assert sorted(native.dtype.names) == sorted(python.columns)
    for name in python.columns:
        np.testing.assert_array_equal(native[name], python.column(name), err_msg=name)


def test_the_default_loop_is_the_continuous_loop_sampled(robofmu, exported, tmp_path):
    """The co-simulated default loop of the planar arm approaches its continuous-time reference
    (Pinocchio + Radau, from the system's own parameters) as O(h) or faster: torque and vd held
    over h."""
    system = exported("cicese_2dof", "planar-xz").systems["System"]
    errors = errors_against_the_reference(robofmu, system, reference.system_loop(system), 3.0, tmp_path)
    assert errors[0] < 1e-7, f"errors {errors} rad"


def test_the_puma_loop_with_its_drive_trains_is_the_continuous_loop_sampled(robofmu, exported, tmp_path):
    """The PUMA 560 with its motors (armature on M's diagonal) and friction (viscous and smoothed
    Coulomb): the co-simulated default loop approaches the continuous reference, where Pinocchio
    carries the armature and the friction is added by hand, as O(h) or faster."""
    system = exported("puma560", "pose").systems["System"]
    loop = reference.system_loop(system)
    assert loop.robot.model.armature.min() > 0.17 and loop.robot.coulomb.min() > 0.5
    errors_against_the_reference(robofmu, system, loop, 1.0, tmp_path)


def errors_against_the_reference(robofmu, system, loop, stop, tmp_path):
    """max |q - q_reference| up to `stop` at h = 1, 0.5, 0.25 ms, sampled every 10 ms; checks
    that they at least halve with h (O(h) or better: the hold's first-order term is a slow torque
    error, which a fast integral rejects until the second-order term is as large)."""
    expected = loop.simulate(np.arange(0, round(stop / 0.01) + 1) * 0.01)
    n = expected.q.shape[1]
    errors = []
    for step in (1e-3, 5e-4, 2.5e-4):
        csv = tmp_path / f"h{step}.csv"
        simulate(robofmu, system, "--stop", stop, "--step", step, "--csv", csv, "--record-every", round(0.01 / step))
        data = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
        q = np.column_stack([data[f"Manipulator.q[{i}]"] for i in range(1, n + 1)])
        errors.append(np.abs(q - expected.q).max())
    ratios = [a / b for a, b in zip(errors, errors[1:])]
    assert all(r > 1.6 for r in ratios), f"errors {errors} for h = 1, 0.5, 0.25 ms: ratios {ratios}"
    return errors


@pytest.mark.parametrize("robot, kinds", [("z1", ["System", "DrivenSystem"]), ("xarm7", ["DrivenSystem"])])
def test_urdf_friction_is_in_the_loop(robofmu, exported, robot, kinds, tmp_path):
    """An arm whose URDF gives <dynamics damping friction> and no drive file: the plant carries that
    friction (both plants take it implicitly, in their ROS2 steps), both plants give the same loop
    and the circle is tracked to within 5 mm."""
    export = exported(robot, "pose")
    loops = {}
    for kind in kinds:
        csv = tmp_path / f"{kind}.csv"
        summary, _ = simulate(robofmu, export.systems[kind], "--csv", csv, "--record-every", 10)
        assert summary["failure"] is None
        data = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
        columns = task_error_columns(data.dtype.names)
        loops[kind] = np.column_stack([data[name] for name in columns])
        settled = data["time"] >= RAMP
        position = np.linalg.norm(loops[kind][settled, :3], axis=1)
        assert position.max() < 5e-3, f"{robot} {kind}: max position error after the ramp {position.max():.3e} m"
    if len(loops) == 2:
        # The two plants integrate the same friction with their own error-controlled steps.
        np.testing.assert_allclose(loops["System"], loops["DrivenSystem"], rtol=0, atol=3e-4)
    viscous = open_parameter(export.systems[kinds[0]], "viscous[1]")
    assert viscous > 0, f"{robot}: the plant has no URDF damping"


def open_parameter(system, name):
    """The plant's start value `name` from the system's .ssv."""
    with zipfile.ZipFile(system) as archive:
        plant = next(n for n in archive.namelist() if n.endswith("Manipulator.ssv"))
        with archive.open(plant) as file:
            text = file.read().decode()
    root = ElementTree.fromstring(text)
    for parameter in root.iter("{http://ssp-standard.org/SSP1/SystemStructureParameterValues}Parameter"):
        if parameter.get("name") == name:
            return float(parameter[0].get("value"))
    raise AssertionError(f"{system.name}: the plant's .ssv has no {name}")
