"""Third-party FMUs in robofmu's closed loop, in every master: robofmu simulate, libcosim, the fmpy master.

robofmu's systems take their wiring from the SSD alone, so anyone's FMU can take a unit's place
(issue "Third-party FMUs"). The stand-ins in tests/thirdparty/ are PythonFMU units with their own
variable names and PythonFMU's stock ModelStructure (no output `dependencies`, which FMI reads as
every output depending on every input):

- PinocchioPlant (axis{i}_tau -> axis{i}_angle, axis{i}_speed; Pinocchio's ABA, RK4 substeps)
  in the Manipulator's place;
- VelocityPI (axis{i}_speed_ref, axis{i}_speed -> axis{i}_torque; integral axis{i}_xi) in the
  PiDrive's place.

Each derived system is the exported <name>_System.ssp with one component replaced: its FMU,
connectors, connections (renamed), .ssv (translated from the unit's) and the closed-loop
annotation's signals. The stand-ins compute the same dynamics and control law as the units they
replace (RK4 on the same substeps; xi advanced by h (vd - qd)), so every master must give the
derived system the joint positions it gives the original, to rounding: 1e-9 rad over 10 s. The
plant's undeclared dependencies make algebraic loops through it, which the masters must name
and break by a one-step delay on the edges out of the plant; its outputs are its state, so the
delay changes nothing.

A PythonFMU binary runs Python inside and leaves the Py* symbols undefined: a process that is
not Python (robofmu simulate) gets the venv's libpython preloaded, and PYTHONEXECUTABLE makes the
embedded interpreter find the venv's site-packages. (tests/thirdparty/pythonfmu_exit.py keeps
PythonFMU 0.7 from corrupting such a host's heap at exit.)
"""

import os
import re
import sys
import sysconfig
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssd, read_ssv
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from lxml import etree

from conftest import ROBOTS_DIR, simulate
from robofmu_scripts import fmpy_master
from thirdparty.build_fmus import build_plant, build_velocity_pi

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
NS = {"ssd": SSD, "ssc": SSC, "ssv": SSV}
PREFIXES = {SSD: "ssd", SSC: "ssc", SSV: "ssv"}
CLOSED_LOOP_SIGNAL = "{urn:robofmu:closed-loop:1}Signal"
FIXED_STEP = "{http://opensimulationplatform.com/SSP/OSPAnnotations}FixedStepAlgorithm"

ROBOTS = {"ur5": ("pose", 6), "cicese_2dof": ("planar-xz", 2)}
STOP = 10.0  # s
TOLERANCE = 1e-9  # rad
NANOSECONDS = 1_000_000_000
LIBCOSIM_SAMPLE_STEPS = 10  # libcosim's last values are read every 10 communication steps
PLANT, DRIVE = "Plant", "PI"
SWAPS = {"plant": ("Manipulator", PLANT), "drive": ("PiDrive", DRIVE)}


# --- deriving a system with one component replaced ----------------------------------------------


def axis_renames(n, names):
    """{"q": "angle"} -> {"q[1]": "axis1_angle", ..., "q[n]": "axis<n>_angle"}."""
    return {f"{old}[{i}]": f"axis{i}_{new}" for old, new in names.items() for i in range(1, n + 1)}


def read_system(ssp):
    with zipfile.ZipFile(ssp) as archive:
        return etree.fromstring(archive.read("SystemStructure.ssd"))


def component_element(ssd_root, name):
    element = ssd_root.find(f"ssd:System/ssd:Elements/ssd:Component[@name='{name}']", NS)
    assert element is not None, f"the system has no component '{name}'"
    return element


def component_parameters(ssp, name):
    """{parameter: value} of the component's .ssv (Real as float, Boolean as bool)."""
    binding = component_element(read_system(ssp), name).find("ssd:ParameterBindings/ssd:ParameterBinding", NS)
    values = {}
    for parameter in read_ssv(str(ssp), resource=binding.get("source")).parameters:
        values[parameter.name] = parameter.value == "true" if parameter.type == "Boolean" else float(parameter.value)
    return values


def parameter_set(name, values):
    root = etree.Element(f"{{{SSV}}}ParameterSet", nsmap={"ssv": SSV, "ssc": SSC}, version="1.0", name=name)
    parameters = etree.SubElement(root, f"{{{SSV}}}Parameters")
    for parameter, value in values.items():
        element = etree.SubElement(parameters, f"{{{SSV}}}Parameter", name=parameter)
        etree.SubElement(element, f"{{{SSV}}}Real", value=repr(float(value)))
    return root


def xml_bytes(root):
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)


def replace_component(original, out, old, new, fmu, renames, parameters):
    """Writes `out`: `original` with component `old` replaced by `new` (the FMU `fmu`); returns `out`.

    renames maps the old component's connectors and annotated variables to the new FMU's;
    parameters become resources/<new>.ssv. A closed-loop signal of `old` with a variable that has
    no counterpart is dropped. The SSD is edited in place with lxml, which keeps the ssd:, ssc:
    and ssv: prefixes libcosim matches literally.
    """
    root = read_system(original)
    component = component_element(root, old)
    connectors = component.find("ssd:Connectors", NS)
    units = {c.get("name"): c.find("ssc:Real", NS).get("unit") for c in connectors}
    old_names = {new_name: old_name for old_name, new_name in renames.items()}
    for connector in list(connectors):
        connectors.remove(connector)
    for variable in read_model_description(str(fmu)).modelVariables:
        if variable.causality in ("input", "output") and variable.type == "Real":
            connector = etree.SubElement(connectors, f"{{{SSD}}}Connector", name=variable.name, kind=variable.causality)
            real = etree.SubElement(connector, f"{{{SSC}}}Real")
            unit = units.get(old_names.get(variable.name))
            if unit:
                real.set("unit", unit)
    old_fmu = component.get("source")
    component.set("name", new)
    component.set("source", f"resources/{fmu.name}")
    binding = component.find("ssd:ParameterBindings/ssd:ParameterBinding", NS)
    old_ssv = binding.get("source")
    binding.set("source", f"resources/{new}.ssv")

    for connection in root.find("ssd:System/ssd:Connections", NS):
        for end in ("start", "end"):
            if connection.get(f"{end}Element") == old:
                connector = connection.get(f"{end}Connector")
                assert connector in renames, f"connection to {old}.{connector}: no counterpart in {fmu.name}"
                connection.set(f"{end}Element", new)
                connection.set(f"{end}Connector", renames[connector])
    for signal in list(root.iter(CLOSED_LOOP_SIGNAL)):
        if signal.get("component") == old:
            variables = signal.get("variables").split()
            if all(v in renames for v in variables):
                signal.set("component", new)
                signal.set("variables", " ".join(renames[v] for v in variables))
            else:
                signal.getparent().remove(signal)

    with zipfile.ZipFile(original) as source, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as target:
        for entry in source.namelist():
            if entry not in ("SystemStructure.ssd", old_fmu, old_ssv):
                target.writestr(entry, source.read(entry))
        target.write(fmu, f"resources/{fmu.name}")
        target.writestr(f"resources/{new}.ssv", xml_bytes(parameter_set(new, parameters)))
        target.writestr("SystemStructure.ssd", xml_bytes(root))
    return out


def plant_parameters(manipulator, n):
    """PinocchioPlant's parameters from the Manipulator's .ssv values."""
    values = {}
    for i in range(1, n + 1):
        values[f"axis{i}_angle0"] = manipulator.pop(f"q0[{i}]")
        values[f"axis{i}_speed0"] = manipulator.pop(f"qd0[{i}]")
    for k, axis in enumerate("xyz", start=1):
        values[f"gravity_{axis}"] = manipulator.pop(f"gravity[{k}]")
    values["max_step"] = manipulator.pop("max_step")
    for name in ("armature", "viscous", "coulomb"):
        drive_train = [manipulator.pop(f"{name}[{i}]") for i in range(1, n + 1)]
        assert drive_train == [0.0] * n, f"Manipulator.ssv has {name} = {drive_train}: PinocchioPlant has rigid joints"
    assert manipulator.pop("limit_torque") is False, "Manipulator.ssv limits the torque; PinocchioPlant does not"
    payload = [manipulator.pop(name) for name in payload_names()]
    assert payload == [0.0] * len(payload), f"Manipulator.ssv carries a payload {payload}; PinocchioPlant does not"
    for i in range(1, n + 1):
        manipulator.pop(f"coulomb_width[{i}]")  # unused without Coulomb friction
        manipulator.pop(f"tau_max[{i}]")  # unused without limit_torque
    manipulator.pop("tolerance")  # the friction-stiff step's; unused without friction
    assert not manipulator, f"Manipulator.ssv sets {sorted(manipulator)}, which PinocchioPlant has no counterpart for"
    return values


def payload_names():
    """The Manipulator's payload parameters: mass, centre of mass, inertia."""
    return ["payload_mass", *(f"payload_com[{k}]" for k in range(1, 4)), *(f"payload_inertia[{k}]" for k in range(1, 7))]


def drive_parameters(drive, n):
    """VelocityPI's parameters from the PiDrive's .ssv values: tau = kp v~ + ki xi, as PiDrive's for gamma = 0."""
    gamma = [drive.pop(f"gamma[{i}]") for i in range(1, n + 1)]
    assert gamma == [0.0] * n, f"PiDrive.ssv has gamma = {gamma}: VelocityPI stands in for gamma = 0 only"
    assert drive.pop("limit_torque") is False, "PiDrive.ssv limits the torque; VelocityPI does not"
    values = {}
    for i in range(1, n + 1):
        drive.pop(f"tau_max[{i}]")  # unused without limit_torque
        values[f"axis{i}_kp"] = drive.pop(f"kp[{i}]")
        values[f"axis{i}_ki"] = drive.pop(f"ki[{i}]")
        values[f"axis{i}_xi0"] = drive.pop(f"xi0[{i}]")
    assert not drive, f"PiDrive.ssv sets {sorted(drive)}, which VelocityPI has no counterpart for"
    return values


def closed_loop_signals(ssp):
    """{role: (component, [variables])} of the system's closed-loop annotation."""
    signals = read_system(ssp).iter(CLOSED_LOOP_SIGNAL)
    return {s.get("role"): (s.get("component"), s.get("variables").split()) for s in signals}


def joint_position_signal(ssp):
    signals = closed_loop_signals(ssp)
    assert "joint_position" in signals, f"{ssp.name}: the closed-loop annotation names no joint_position signal"
    return signals["joint_position"]


@dataclass
class Systems:
    """One robot's exported System.ssp and the two systems derived from it."""

    robot: str
    original: Path
    plant: Path  # PinocchioPlant for the Manipulator
    drive: Path  # VelocityPI for the PiDrive


@pytest.fixture(scope="module")
def systems(exported, tmp_path_factory):
    """`systems(robot)` -> Systems; the stand-in FMUs are built once per robot."""
    made = {}

    def derived(robot):
        if robot not in made:
            task, n = ROBOTS[robot]
            original = exported(robot, task).systems["System"]
            out = tmp_path_factory.mktemp(f"thirdparty_{robot}")
            plant = replace_component(
                original, out / f"{robot}_PlantSystem.ssp", "Manipulator", PLANT,
                build_plant(ROBOTS_DIR / f"{robot}.urdf", n, out),
                axis_renames(n, {"tau": "tau", "q": "angle", "qd": "speed"}),
                plant_parameters(component_parameters(original, "Manipulator"), n),
            )
            drive = replace_component(
                original, out / f"{robot}_DriveSystem.ssp", "PiDrive", DRIVE, build_velocity_pi(n, out),
                axis_renames(n, {"vd": "speed_ref", "qd": "speed", "tau": "torque", "xi": "xi"}),
                drive_parameters(component_parameters(original, "PiDrive"), n),
            )
            made[robot] = Systems(robot, original, plant, drive)
        return made[robot]

    return derived


# --- the masters ----------------------------------------------------------------------------------


def python_host_environment():
    """The environment in which a process that is not Python can run a PythonFMU."""
    libpython = Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("INSTSONAME")
    assert libpython.is_file(), f"no shared libpython at {libpython}: a PythonFMU needs one in a non-Python host"
    environment = dict(os.environ, LD_PRELOAD=str(libpython), PYTHONEXECUTABLE=sys.executable)
    environment.pop("PYTHONHOME", None)
    return environment


@dataclass
class SimulateRun:
    summary: dict
    stderr: str
    columns: list
    data: np.ndarray

    @property
    def t(self):
        return self.data[:, 0]

    def signal(self, component, variables):
        return np.column_stack([self.data[:, self.columns.index(f"{component}.{v}")] for v in variables])


@pytest.fixture(scope="module")
def simulated(robofmu, tmp_path_factory):
    """`simulated(ssp)` -> SimulateRun of `robofmu simulate SSP --stop 10 --json --csv`, once per system."""
    runs = {}

    def run(ssp):
        if ssp not in runs:
            csv = tmp_path_factory.mktemp("simulate") / f"{ssp.stem}.csv"
            summary, done = simulate(robofmu, ssp, "--stop", STOP, "--csv", csv, env=python_host_environment())
            with open(csv) as file:
                columns = file.readline().strip().split(",")
            runs[ssp] = SimulateRun(summary, done.stderr, columns, np.loadtxt(csv, delimiter=",", skiprows=1))
        return runs[ssp]

    return run


def libcosim_joint_positions(ssp):
    """(t, joint positions) in libcosim: the annotation's joint_position signal every LIBCOSIM_SAMPLE_STEPS steps."""
    component, variables = joint_position_signal(ssp)
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp))
    # libcosim's slave indices do not follow the SSD's order.
    slaves = {info.name.decode(): info.index for info in execution.slave_infos()}
    assert component in slaves, f"libcosim loaded {sorted(slaves)} from {ssp.name}, no '{component}'"
    references = {v.name.decode(): v.reference for v in execution.slave_variables(slaves[component])}
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    step_ns = round(float(next(read_system(ssp).iter(FIXED_STEP)).get("baseStepSize")) * NANOSECONDS)
    times, rows = [], []
    for _ in range(round(STOP * NANOSECONDS / step_ns) // LIBCOSIM_SAMPLE_STEPS):
        assert execution.step(LIBCOSIM_SAMPLE_STEPS), f"{ssp.name}: libcosim failed a step before t = {STOP} s"
        times.append(execution.status().current_time / NANOSECONDS)
        rows.append(observer.last_real_values(slaves[component], [references[v] for v in variables]))
    assert times[-1] == STOP, f"{ssp.name}: libcosim stopped at t = {times[-1]} s"
    return np.array(times), np.array(rows)


@pytest.fixture(scope="module")
def libcosim_run():
    """`libcosim_run(ssp)` -> (t, joint positions) in libcosim, once per system."""
    runs = {}

    def run(ssp):
        if ssp not in runs:
            runs[ssp] = libcosim_joint_positions(ssp)
        return runs[ssp]

    return run


@pytest.fixture(scope="module")
def fmpy_run():
    """`fmpy_run(ssp)` -> fmpy_master.Result up to STOP, once per system."""
    runs = {}

    def run(ssp):
        if ssp not in runs:
            runs[ssp] = fmpy_master.run(ssp, stop=STOP)
            assert runs[ssp].failure is None, f"the fmpy master on {ssp.name}: {runs[ssp].failure}"
        return runs[ssp]

    return run


# --- checks -----------------------------------------------------------------------------------------


def assert_agree(t, original, derived, what, moves=True):
    """derived (samples x axes, at times t) equals original to TOLERANCE rad."""
    assert derived.shape == original.shape, f"{what}: {derived.shape} samples x axes, the original {original.shape}"
    if moves:
        # Agreement means something only if the loop moves.
        travel = np.ptp(original, axis=0).max()
        assert travel > 0.01, f"{what}: the joints move only {travel:.2e} rad in {STOP} s"
    difference = np.abs(derived - original)
    sample, axis = np.unravel_index(np.argmax(difference), difference.shape)
    assert difference.max() <= TOLERANCE, (
        f"{what}: [{axis + 1}] differs from the original's by {difference.max():.3e} rad at t = {t[sample]:.3f} s "
        f"({float(derived[sample, axis])!r} vs {float(original[sample, axis])!r})"
    )


def assert_loops_cut_out_of_plant(cuts, master):
    """cuts: the (source, target) components of the edges delayed to break the algebraic loops."""
    # Every input counts as feedthrough for the plant: the loops through it are cut on its edges.
    assert cuts, f"{master} found no algebraic loop through the plant, whose outputs declare no dependencies"
    wrong = [cut for cut in cuts if cut[0] != PLANT]
    assert not wrong, f"{master} broke these loops elsewhere than on an edge out of {PLANT}: {wrong}"


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("swap", SWAPS)
def test_derived_system_is_valid_ssp_with_the_stand_in_wired(systems, robot, swap):
    derived = systems(robot)
    ssp, (old, new) = getattr(derived, swap), SWAPS[swap]
    # Validates against the SSP 1.0 schemas fmpy ships.
    system = read_ssd(str(ssp))
    read_ssv(str(ssp), resource=f"resources/{new}.ssv")
    names = [element.name for element in system.system.elements]
    assert old not in names and new in names, f"{ssp.name}: components {names}"
    ends = sorted({(c.startElement, c.endElement) for c in system.system.connections})
    assert not any(old in pair for pair in ends), f"{ssp.name} still connects {old}: {ends}"
    with zipfile.ZipFile(ssp) as archive:
        assert f"resources/{robot}_{old}.fmu" not in archive.namelist(), f"{ssp.name} still carries the {old} FMU"
        documents = {name: etree.fromstring(archive.read(name))
                     for name in ("SystemStructure.ssd", f"resources/{new}.ssv")}
    for name, root in documents.items():
        unprefixed = {e.tag for e in root.iter() if etree.QName(e).namespace in PREFIXES
                      and e.prefix != PREFIXES[etree.QName(e).namespace]}
        assert not unprefixed, f"{ssp.name}: {name} writes {sorted(unprefixed)} without the prefix libcosim matches"

    n = ROBOTS[robot][1]
    signals, original = closed_loop_signals(ssp), closed_loop_signals(derived.original)
    expected = {role: signal for role, signal in original.items() if signal[0] != old}
    if swap == "plant":
        expected["joint_position"] = (PLANT, [f"axis{i}_angle" for i in range(1, n + 1)])
    else:
        # VelocityPI has no velocity-error output: that signal goes.
        expected["joint_torque"] = (DRIVE, [f"axis{i}_torque" for i in range(1, n + 1)])
        expected["drive_integral"] = (DRIVE, [f"axis{i}_xi" for i in range(1, n + 1)])
    assert signals == expected, f"{ssp.name}: closed-loop signals {signals}"


def assert_simulate_runs_the_stand_in_like_robofmus_unit(derived, simulated, swap):
    """simulate runs the system with the stand-in to the original's times and joint positions;
    returns both runs (original, derived)."""
    ssp = getattr(derived, swap)
    original, run = simulated(derived.original), simulated(ssp)
    assert run.summary["failure"] is None, run.summary["failure"]
    np.testing.assert_array_equal(run.t, original.t, err_msg="the recorded times differ")
    assert_agree(original.t, original.signal(*joint_position_signal(derived.original)),
                 run.signal(*joint_position_signal(ssp)), f"simulate {ssp.name}")
    return original, run


@pytest.mark.parametrize("robot", ROBOTS)
def test_simulate_runs_the_pinocchio_plant_like_the_manipulator(systems, simulated, robot):
    original, plant = assert_simulate_runs_the_stand_in_like_robofmus_unit(systems(robot), simulated, "plant")
    assert "algebraic loop" in plant.stderr and PLANT in plant.stderr, f"stderr:\n{plant.stderr}"
    cuts = [re.search(r"one-step delay on (\S+) -> (\S+)", loop).groups() for loop in plant.summary["algebraic_loops"]]
    assert_loops_cut_out_of_plant(cuts, "simulate")
    assert original.summary["algebraic_loops"] == [], original.summary["algebraic_loops"]


@pytest.mark.parametrize("robot", ROBOTS)
def test_simulate_runs_the_velocity_pi_like_the_pi_drive(systems, simulated, robot):
    derived = systems(robot)
    original, drive = assert_simulate_runs_the_stand_in_like_robofmus_unit(derived, simulated, "drive")
    # The PI's undeclared dependencies are its true ones (the torque on both inputs): no loop.
    assert drive.summary["algebraic_loops"] == [], drive.summary["algebraic_loops"]
    # The annotation's drive_integral makes simulate record the PI's local xi.
    assert_agree(original.t, original.signal(*closed_loop_signals(derived.original)["drive_integral"]),
                 drive.signal(*closed_loop_signals(derived.drive)["drive_integral"]),
                 f"simulate {derived.drive.name}, drive integral", moves=False)


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("swap", SWAPS)
def test_libcosim_runs_the_stand_in_like_robofmus_unit(systems, libcosim_run, robot, swap):
    derived = systems(robot)
    ssp = getattr(derived, swap)
    (t, original), (t_derived, positions) = libcosim_run(derived.original), libcosim_run(ssp)
    np.testing.assert_array_equal(t_derived, t, err_msg="the sampled times differ")
    assert_agree(t, original, positions, f"libcosim {ssp.name}")


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("swap", SWAPS)
def test_the_fmpy_master_runs_the_stand_in_like_robofmus_unit(systems, fmpy_run, robot, swap):
    derived = systems(robot)
    ssp = getattr(derived, swap)
    original, result = fmpy_run(derived.original), fmpy_run(ssp)
    np.testing.assert_array_equal(result.t, original.t, err_msg="the recorded times differ")
    assert_agree(original.t, original.role("joint_position"), result.role("joint_position"), f"fmpy {ssp.name}")
    if swap == "plant":
        assert_loops_cut_out_of_plant(result.delayed, "the fmpy master")
    else:
        assert result.delayed == [], result.delayed
