"""fmpy and Reference-FMUs' fmusim as independent FMI 3.0 importers of every unit; the FMI 2.0 unit of
the same export as the reference.

`robofmu export` writes each unit twice from one library: <name>_<Unit>.fmu (FMI 2.0, elements
q[1]..q[n]) and <name>_<Unit>_fmi3.fmu (FMI 3.0, arrays q, qd, tau, ... with a Dimension). On the
shipped robots and two arms of example-robot-data:

- fmpy's validate_fmu finds no problem in the FMI 3.0 unit;
- run alone from its start values, the FMI 3.0 unit gives the FMI 2.0 unit's outputs to 1e-12, in
  fmpy's simulate_fmu and in fmusim (an array's values are one CSV cell, separated by spaces);
- driven by smooth inputs (start values plus small sines; the Manipulator's torques g(q0) plus small
  sines, which keep the arm near q0), every unit with inputs does the same in fmpy (an array input
  a field of that shape; fmpy 0.3.32 refuses array inputs of different sizes, the Panda's Rmrc, an
  expected failure) and in fmusim, from an input CSV: in FMI 3.0 one column an array (`tau`,
  cells "tau_1 ... tau_n"), in FMI 2.0 the columns tau[1]..tau[n]. fmusim ends a run at the first
  warning: every run must exit 0 with every row written;
- fmuCheck (FMI 1.0 and 2.0 only) passes the FMI 2.0 units, so the reference is itself checked by a
  third importer.

fmusim and fmuCheck are built from third_party/ by `scripts/setup importers`.
"""

import csv

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import ERD_ARMS, FMU_KINDS, checked_run, robot_urdf

ROBOTS = {"puma560": "pose", "ur5": "pose", "cicese_2dof": "planar-xz", "panda": "pose", "ur10": "pose"}
UNITS = [(robot, kind) for robot in ROBOTS for kind in FMU_KINDS]
UNIT_IDS = [f"{robot}-{kind}" for robot, kind in UNITS]
DRIVEN = [(robot, kind) for robot, kind in UNITS if kind != "Trajectory"]  # the Trajectory has no inputs
DRIVEN_IDS = [f"{robot}-{kind}" for robot, kind in DRIVEN]
# fmpy 0.3.32's Input stacks every Float64 input of a unit into one table (np.stack in
# fmpy.simulation.Input), so it refuses array inputs of different sizes before any FMI call: the
# Panda's Rmrc has q[7], xd[6] and xd_dot[6]. fmusim runs that unit.
FMPY_STACKS_INPUTS = pytest.mark.xfail(raises=ValueError, strict=True,
                                       reason="fmpy 0.3.32 stacks array inputs of different sizes")
FMPY_DRIVEN = [pytest.param(robot, kind, id=f"{robot}-{kind}",
                            marks=FMPY_STACKS_INPUTS if (robot, kind) == ("panda", "Rmrc") else ())
               for robot, kind in DRIVEN]
STOP = 0.2  # s
INTERVAL = 1e-3  # s, the default experiment's step
ROWS = round(STOP / INTERVAL) + 1
TOLERANCE = 1e-12


@pytest.fixture(scope="module")
def units(exported):
    """`units(robot, kind)` -> (FMI 2.0 .fmu, FMI 3.0 .fmu) of one export per robot."""

    def both(robot, kind):
        export = exported(robot, ROBOTS[robot])
        return export.fmus[kind], export.fmi3_fmus[kind]

    return both


def element_columns(columns, fmu):
    """{variable: (rows, values) array} -> {element: column}: an array variable of the FMU (with a
    Dimension) becomes name[1]..name[k], as FMI 2.0 names the elements."""
    shapes = {variable.name: variable.shape for variable in fmpy.read_model_description(str(fmu)).modelVariables}
    elements = {}
    for name, values in columns.items():
        if shapes.get(name):
            elements |= {f"{name}[{i}]": values[:, i - 1] for i in range(1, values.shape[1] + 1)}
        else:
            elements[name] = values[:, 0]
    return elements


def assert_same_outputs(reference, fmi3, context):
    """Both {element: column} hold the same elements, equal to TOLERANCE."""
    assert sorted(fmi3) == sorted(reference), f"{context}: FMI 3.0 elements {sorted(fmi3)}, FMI 2.0 {sorted(reference)}"
    for name, column in reference.items():
        assert len(fmi3[name]) == len(column) == ROWS, f"{context}: {name}: {len(fmi3[name])}, {len(column)} rows"
        error = np.abs(fmi3[name] - column).max()
        assert error <= TOLERANCE, f"{context}: {name}: max |FMI 3.0 - FMI 2.0| = {error:.3e}"


def fmpy_outputs(fmu, inputs=None):
    result = fmpy.simulate_fmu(str(fmu), stop_time=STOP, output_interval=INTERVAL, fmi_type="CoSimulation",
                               input=inputs)
    return element_columns({name: result[name].reshape(len(result), -1) for name in result.dtype.names}, fmu)


def fmusim_outputs(fmusim, fmu, out_dir, input_file=None):
    """Runs fmusim on the unit alone, from its start values or driven by `input_file`; its output CSV as
    {element: column}."""
    out = out_dir / f"{fmu.stem}_{'alone' if input_file is None else 'driven'}.csv"
    # Logging on, a warning that ends the run shows in checked_run's message.
    args = [fmusim, "--interface-type", "cs", "--logging-on", "--stop-time", STOP, "--output-interval", INTERVAL,
            "--output-file", out]
    if input_file is not None:
        args += ["--input-file", input_file]
    checked_run([*args, fmu])
    with open(out, newline="") as file:
        header, *rows = csv.reader(file)
    columns = {name: np.array([[float(v) for v in row[j].split()] for row in rows]) for j, name in enumerate(header)}
    return element_columns(columns, fmu)


@pytest.mark.parametrize(("robot", "kind"), UNITS, ids=UNIT_IDS)
def test_fmpy_finds_no_problem_in_the_fmi3_unit(units, robot, kind):
    _, fmi3 = units(robot, kind)
    assert validate_fmu(str(fmi3)) == []


@pytest.mark.parametrize(("robot", "kind"), UNITS, ids=UNIT_IDS)
def test_fmpy_runs_the_fmi3_unit_as_the_fmi2_unit(units, robot, kind):
    fmi2, fmi3 = units(robot, kind)
    assert_same_outputs(fmpy_outputs(fmi2), fmpy_outputs(fmi3), f"fmpy {robot} {kind}")


@pytest.mark.parametrize(("robot", "kind"), UNITS, ids=UNIT_IDS)
def test_fmusim_runs_the_fmi3_unit_as_the_fmi2_unit(importers, units, robot, kind, tmp_path):
    fmi2, fmi3 = units(robot, kind)
    reference = fmusim_outputs(importers["fmusim"], fmi2, tmp_path)
    assert_same_outputs(reference, fmusim_outputs(importers["fmusim"], fmi3, tmp_path), f"fmusim {robot} {kind}")


def input_profile(inspect, robot, kind, fmu):
    """(times, {input: (rows, k) values}) at every communication point: each input's start value plus
    5 Hz sines of 0.1 % of (1 + |value|); the Manipulator's tau about g(q0), which holds the arm against
    gravity, instead of its start 0."""
    variables = {variable.name: variable for variable in fmpy.read_model_description(str(fmu)).modelVariables}

    def start(name):
        return np.array([float(value) for value in variables[name].start.split()])

    t = np.linspace(0.0, STOP, ROWS)
    profile = {}
    for variable in variables.values():
        if variable.causality != "input":
            continue
        assert variable.type == "Float64", f"{fmu.name}: input {variable.name} is {variable.type}"
        base = start(variable.name)
        if kind == "Manipulator":  # its one input, tau
            tip = ERD_ARMS[robot][1] if robot in ERD_ARMS else None
            base = np.array(inspect(robot_urdf(robot), start("q0"), tip=tip)["g"])
        # A phase of its own for every element of every input (the PiDrive's vd and qd must differ).
        phases = len(profile) * 10 + np.arange(len(base))
        profile[variable.name] = base + 1e-3 * (1 + np.abs(base)) * np.sin(2 * np.pi * 5 * t[:, None] + phases)
    return t, profile


def literal(value):
    # repr keeps every digit: both units read the same doubles.
    return repr(float(value))


def input_files(out_dir, t, profile):
    """fmusim's input CSVs of `profile`, (FMI 2.0, FMI 3.0): in FMI 2.0 the columns name[1]..name[k],
    in FMI 3.0 one column an array, its values in one cell separated by spaces."""
    fmi2 = [["time", *(f"{name}[{i}]" for name, values in profile.items() for i in range(1, values.shape[1] + 1))]]
    fmi3 = [["time", *profile]]
    for row, ti in enumerate(t):
        fmi2.append([literal(ti), *(literal(v) for values in profile.values() for v in values[row])])
        fmi3.append([literal(ti), *(" ".join(map(literal, values[row])) for values in profile.values())])
    paths = out_dir / "input_fmi2.csv", out_dir / "input_fmi3.csv"
    for path, table in zip(paths, (fmi2, fmi3)):
        with open(path, "w", newline="") as file:
            csv.writer(file).writerows(table)
    return paths


def fmpy_inputs(t, profile):
    """fmpy's inputs of `profile`, (FMI 2.0, FMI 3.0): structured arrays, in FMI 2.0 a field a
    name[i], in FMI 3.0 a field an array."""
    fmi2 = np.zeros(len(t), dtype=[("time", float), *((f"{name}[{i}]", float) for name, values in profile.items()
                                                      for i in range(1, values.shape[1] + 1))])
    fmi3 = np.zeros(len(t), dtype=[("time", float), *((name, float, values.shape[1:]) for name, values in profile.items())])
    fmi2["time"] = fmi3["time"] = t
    for name, values in profile.items():
        fmi3[name] = values
        for i in range(1, values.shape[1] + 1):
            fmi2[f"{name}[{i}]"] = values[:, i - 1]
    return fmi2, fmi3


@pytest.mark.parametrize(("robot", "kind"), FMPY_DRIVEN)
def test_fmpy_drives_the_fmi3_unit_as_the_fmi2_unit(units, inspect, robot, kind):
    fmi2, fmi3 = units(robot, kind)
    fmi2_inputs, fmi3_inputs = fmpy_inputs(*input_profile(inspect, robot, kind, fmi3))
    driven = fmpy_outputs(fmi3, fmi3_inputs)
    assert_same_outputs(fmpy_outputs(fmi2, fmi2_inputs), driven, f"fmpy {robot} {kind} with inputs")
    assert_inputs_reached(driven, fmpy_outputs(fmi3), kind)


def assert_inputs_reached(driven, alone, kind):
    """The unit's outputs left those of its run from its start values."""
    change = max(np.abs(driven[name] - alone[name]).max() for name in driven if name != "time")
    assert change > 1e-6, f"{kind}: the inputs changed no output by more than {change:.3e}"


@pytest.mark.parametrize(("robot", "kind"), DRIVEN, ids=DRIVEN_IDS)
def test_fmusim_drives_the_fmi3_unit_from_a_csv_as_the_fmi2_unit(importers, units, inspect, robot, kind, tmp_path):
    fmi2, fmi3 = units(robot, kind)
    fmi2_input, fmi3_input = input_files(tmp_path, *input_profile(inspect, robot, kind, fmi3))
    reference = fmusim_outputs(importers["fmusim"], fmi2, tmp_path, fmi2_input)
    driven = fmusim_outputs(importers["fmusim"], fmi3, tmp_path, fmi3_input)
    assert_same_outputs(reference, driven, f"fmusim {robot} {kind} with inputs from a CSV")
    assert_inputs_reached(driven, fmusim_outputs(importers["fmusim"], fmi3, tmp_path), kind)


@pytest.mark.parametrize(("robot", "kind"), UNITS, ids=UNIT_IDS)
def test_fmucheck_passes_the_fmi2_reference_unit(importers, units, robot, kind, tmp_path):
    fmi2, _ = units(robot, kind)
    log = tmp_path / "fmucheck.log"
    checked_run([importers["fmuCheck"], "-k", "cs", "-h", INTERVAL, "-n", 0, "-s", STOP,
                 "-o", tmp_path / "out.csv", "-e", log, fmi2])
    summary = log.read_text()
    for line in ("0 warning(s) and error(s)", "0 Warning(s)", "0 Error(s)"):
        assert line in summary, f"fmuCheck {fmi2.name}:\n{summary}"
