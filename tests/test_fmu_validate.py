"""The exported FMUs' modelDescription.xml and archives against FMI 2.0 and the FMU specification.

fmpy checks the schema, names, causality/variability combinations, start values, units
and the set of ModelStructure outputs and initial unknowns; the tests here add what it
does not: the variable table the specification names, the order and the dependencies of
ModelStructure/Outputs, the units, distinct GUIDs, and the `robofmu validate` and
`robofmu info` verbs. `robofmu validate` passes every FMI 3.0 unit of the exports too, and
names the element of each broken FMI 3.0 description, platform folder and library.
"""

import re
import subprocess
import uuid
import zipfile
from dataclasses import dataclass
from pathlib import Path

import fmpy
import pinocchio as pin
import pytest
from fmpy.validation import validate_fmu

from conftest import FMU_KINDS, ROBOTS_DIR, rewritten

TASK_DIMENSIONS = {"pose": 6, "position": 3, "planar-xy": 2, "planar-xz": 2, "planar-yz": 2}
EXPORTS = [
    ("cicese_2dof", "planar-xz"),
    ("puma560", "pose"),
    ("puma560", "position"),
    ("ur5", "pose"),
    ("ur5", "position"),
]
EXPORT_IDS = [f"{robot}-{task}" for robot, task in EXPORTS]
FMUS = [(robot, task, kind) for robot, task in EXPORTS for kind in FMU_KINDS]
FMU_IDS = [f"{robot}-{task}-{kind}" for robot, task, kind in FMUS]
LOG_CATEGORIES = {"logStatusError", "logStatusWarning", "logEvents", "logAll"}

# SI base-unit exponents of every unit the specification implies (all shipped joints are revolute).
UNIT_EXPONENTS = {
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "m": {"m": 1},
    "m/s": {"m": 1, "s": -1},
    "m/s2": {"m": 1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "s": {"s": 1},
    "1/s": {"s": -1},
    "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1},
    "N.m/rad": {"kg": 1, "m": 2, "s": -2, "rad": -1},
}
# Other spellings of the same unit that an importer would also understand.
UNIT_SPELLINGS = {
    "rad/s2": {"rad/s2", "rad/s^2"},
    "m/s2": {"m/s2", "m/s^2"},
    "N.m": {"N.m", "Nm", "N*m"},
    "1/s": {"1/s", "s-1"},
}
BASE_UNIT_NAMES = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


def joint_count(robot):
    return pin.buildModelFromUrdf(str(ROBOTS_DIR / f"{robot}.urdf")).nv


def task_unit(task, j, derivative_order):
    """Unit of task coordinate j (0-based) and its time derivatives: pose rows 3..5 are angles."""
    base = "rad" if task == "pose" and j >= 3 else "m"
    return [base, f"{base}/s", f"{base}/s2"][derivative_order]


def spec_variables(kind, n, task):
    """{name: (type, causality, variability, unit or None)} as the FMU specification lists them."""
    m = TASK_DIMENSIONS[task]
    table = {}

    def joint_vector(base, causality, variability, unit):
        for i in range(1, n + 1):
            table[f"{base}[{i}]"] = ("Real", causality, variability, unit)

    def task_vector(base, causality, variability, derivative_order):
        for j in range(1, m + 1):
            table[f"{base}[{j}]"] = ("Real", causality, variability, task_unit(task, j - 1, derivative_order))

    if kind == "Rmrc":
        joint_vector("q", "input", "continuous", "rad")
        task_vector("xd", "input", "continuous", 0)
        task_vector("xd_dot", "input", "continuous", 1)
        joint_vector("vd", "output", "continuous", "rad/s")
        task_vector("x", "output", "continuous", 0)
        task_vector("x_err", "output", "continuous", 0)
        for j in range(1, m + 1):
            table[f"K[{j}]"] = ("Real", "parameter", "tunable", "1/s")
        table["damping"] = ("Real", "parameter", "tunable", None)
    elif kind == "PiDrive":
        pi_law(joint_vector)
        joint_vector("qd", "input", "continuous", "rad/s")
        joint_vector("tau_max", "parameter", "tunable", "N.m")
        table["limit_torque"] = ("Boolean", "parameter", "tunable", None)
    elif kind in ("Manipulator", "DrivenManipulator"):
        if kind == "Manipulator":
            joint_vector("tau", "input", "continuous", "N.m")
            table["friction_substep"] = ("Real", "local", "discrete", "s")
        else:
            pi_law(joint_vector)
            table["tolerance"] = ("Real", "parameter", "fixed", None)
            table["next_substep"] = ("Real", "local", "continuous", "s")
        joint_vector("q", "output", "continuous", "rad")
        joint_vector("qd", "output", "continuous", "rad/s")
        joint_vector("q0", "parameter", "fixed", "rad")
        joint_vector("qd0", "parameter", "fixed", "rad/s")
        for k in range(1, 4):
            table[f"gravity[{k}]"] = ("Real", "parameter", "fixed", "m/s2")
        table["max_step"] = ("Real", "parameter", "fixed", "s")
    else:
        task_vector("xd", "output", "continuous", 0)
        task_vector("xd_dot", "output", "continuous", 1)
        task_vector("xd_ddot", "output", "continuous", 2)
        task_vector("x0", "parameter", "fixed", 0)
        task_vector("x1", "parameter", "fixed", 0)
        table["radius"] = ("Real", "parameter", "fixed", "m")
        for name in ("period", "ramp", "t_start", "duration"):
            table[name] = ("Real", "parameter", "fixed", "s")
        for name in ("shape", "circle_axis1", "circle_axis2"):
            table[name] = ("Integer", "parameter", "fixed", None)
    return table


def pi_law(joint_vector):
    """The PI law's variables, the PiDrive's and the DrivenManipulator's alike: vd in, tau and v_err
    out, the integral xi, the gains kp, ki, gamma (tunable, per joint) and the initial integral xi0."""
    joint_vector("vd", "input", "continuous", "rad/s")
    joint_vector("tau", "output", "continuous", "N.m")
    joint_vector("v_err", "output", "continuous", "rad/s")
    joint_vector("xi", "local", "continuous", "rad")
    joint_vector("kp", "parameter", "tunable", "N.m.s/rad")
    joint_vector("ki", "parameter", "tunable", "N.m/rad")
    joint_vector("gamma", "parameter", "tunable", "N.m.s/rad")
    joint_vector("xi0", "parameter", "fixed", "rad")


def base_names(variables, *bases):
    """Names of the elements of the array variables `bases` among `variables`."""
    return {v.name for v in variables if v.name.split("[")[0] in bases}


@dataclass(frozen=True)
class ExportedFmu:
    robot: str
    task: str
    kind: str
    path: Path


@pytest.fixture(scope="module")
def fmu(request, exported_fmus):
    robot, task, kind = request.param
    return ExportedFmu(robot, task, kind, exported_fmus(robot, task)[kind])


@pytest.fixture(scope="module")
def model_description(fmu):
    return fmpy.read_model_description(str(fmu.path))


# --- what fmpy and robofmu check ------------------------------------------------------


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_fmpy_validate_reports_no_problem(fmu):
    problems = validate_fmu(str(fmu.path))
    assert problems == [], f"{fmu.path.name}:\n" + "\n".join(problems)


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_robofmu_validate_exits_zero(fmu, robofmu):
    result = subprocess.run([robofmu, "validate", fmu.path], capture_output=True, text=True)
    assert result.returncode == 0, f"{fmu.path.name}: exit {result.returncode}\n{result.stdout}\n{result.stderr}"


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_robofmu_info_names_robot_and_variables(fmu, model_description, robofmu):
    result = subprocess.run([robofmu, "info", fmu.path], capture_output=True, text=True)
    assert result.returncode == 0, f"{fmu.path.name}: exit {result.returncode}\n{result.stderr}"
    assert fmu.robot in result.stdout, f"`robofmu info {fmu.path.name}` does not name {fmu.robot}:\n{result.stdout}"
    missing = [v.name for v in model_description.modelVariables if v.name not in result.stdout]
    assert not missing, f"`robofmu info {fmu.path.name}` does not list {missing}:\n{result.stdout}"


def test_robofmu_validate_rejects_a_broken_fmu(exported_fmus, robofmu, tmp_path):
    """A validator that passes everything is no check: a truncated modelDescription.xml must fail."""
    original = exported_fmus("puma560", "pose")["Rmrc"]
    broken = rewritten(original, tmp_path / original.name, "modelDescription.xml", lambda xml: xml[: len(xml) // 2])
    result = subprocess.run([robofmu, "validate", broken], capture_output=True, text=True)
    assert result.returncode != 0, f"`robofmu validate` accepted a truncated modelDescription.xml:\n{result.stdout}"
    assert result.stderr.strip() or result.stdout.strip(), "`robofmu validate` failed without saying why"


@pytest.mark.parametrize("start", ["inf", "NaN", "1.2.3"])
def test_robofmu_validate_rejects_a_start_that_is_no_xs_double(exported_fmus, robofmu, tmp_path, start):
    """fmpy's XSD check rejects start="inf" (xs:double spells it INF); robofmu validate does too, and a
    NaN start, which no simulation can start from."""
    original = exported_fmus("puma560", "pose")["PiDrive"]

    def with_the_start(xml):
        text = xml.decode()
        assert 'start="INF"' in text or 'start="100"' in text
        return text.replace('<Real unit="N.m" start="100" />', f'<Real unit="N.m" start="{start}" />', 1).encode()

    broken = rewritten(original, tmp_path / original.name, "modelDescription.xml", with_the_start)
    result = subprocess.run([robofmu, "validate", broken], capture_output=True, text=True)
    assert result.returncode != 0
    assert f'start="{start}"' in result.stdout + result.stderr


# --- robofmu validate on FMI 3.0 ------------------------------------------------------


def fmi3_path(path):
    """The FMI 3.0 FMU the export writes beside the FMI 2.0 one."""
    return path.with_name(f"{path.stem}_fmi3.fmu")


def validate_output(robofmu, path):
    """(exit code, stdout and stderr) of `robofmu validate path`."""
    result = subprocess.run([robofmu, "validate", path], capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def replaced(*pairs):
    """An edit of modelDescription.xml that replaces, for each (old, new) of `pairs`, the first `old`
    (which must be there) by `new`."""

    def edit(xml):
        text = xml.decode()
        for old, new in pairs:
            assert old in text, f"{old!r} is not in the description"
            text = text.replace(old, new, 1)
        return text.encode()

    return edit


def moved(member, before):
    """An edit that moves the line holding `member` to just before the line holding `before`."""

    def edit(xml):
        lines = xml.decode().splitlines(keepends=True)
        line = next(line for line in lines if member in line)
        lines.remove(line)
        at = next(k for k, other in enumerate(lines) if before in other)
        return "".join(lines[:at] + [line] + lines[at:]).encode()

    return edit


def renamed_folder(archive, target, old, new):
    """Writes `archive` as `target` with binaries/`old`/ renamed binaries/`new`/; returns `target`."""
    with zipfile.ZipFile(archive) as source, zipfile.ZipFile(target, "w") as out:
        for item in source.infolist():
            out.writestr(item.filename.replace(f"binaries/{old}/", f"binaries/{new}/"), source.read(item))
    return target


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_robofmu_validate_finds_no_problem_in_the_fmi3_unit(fmu, robofmu):
    path = fmi3_path(fmu.path)
    code, output = validate_output(robofmu, path)
    assert code == 0, f"{path.name}: exit {code}\n{output}"
    assert "binaries/x86_64-linux/" in output and "exports every fmi3 function" in output, output


# The PUMA 560's pose Rmrc as FMI 3.0: time is 0, then q 1, xd 2, xd_dot 3, the outputs vd 4, x 5,
# x_err 6, the parameters K 7 (the first), k0 8, q_rest 9, damping 10, the local near_singularity 11.
BROKEN_FMI3 = {
    "duplicate-value-reference": (
        replaced(('name="xd" valueReference="2"', 'name="xd" valueReference="1"')),
        "<Float64 name=\"xd\">: valueReference=\"1\" is also 'q's",
    ),
    "dimension-and-start-count": (
        replaced(('<Dimension start="6" />', '<Dimension start="7" />')),
        '<Float64 name="q">: 6 start values for an array whose <Dimension> elements give it 7 elements',
    ),
    "dimension-of-a-structural-parameter": (
        replaced(('causality="independent" variability="continuous" />',
                  'causality="independent" variability="continuous" />\n'
                  '    <UInt64 name="n" valueReference="50" causality="structuralParameter" start="5" />'),
                 ('<Dimension start="6" />', '<Dimension valueReference="50" />')),
        '<Float64 name="q">: 6 start values for an array whose <Dimension> elements give it 5 elements',
    ),
    "output-missing-from-model-structure": (
        replaced(('<Output valueReference="5" dependencies="1" />', "")),
        'output <Float64 name="x"> has 0 <Output> elements in <ModelStructure>',
    ),
    "continuous-parameter": (
        replaced(('causality="parameter" variability="tunable"', 'causality="parameter" variability="continuous"')),
        '<Float64 name="K">: causality="parameter" with variability="continuous" is not allowed',
    ),
    "tunable-input": (
        replaced(('causality="input" variability="continuous"', 'causality="input" variability="tunable"')),
        '<Float64 name="q">: causality="input" with variability="tunable" is not allowed: a fixed or tunable input is'
        ' a parameter',
    ),
    "calculated-output-with-a-start": (
        replaced(('initial="calculated" unit="rad/s"', 'initial="calculated" unit="rad/s" start="0"')),
        '<Float64 name="vd">: initial="calculated" takes no start value',
    ),
    "dependency-on-a-local": (
        replaced(('<Output valueReference="4" dependencies="1 2 3" />',
                  '<Output valueReference="4" dependencies="1 2 11" />')),
        '<Output valueReference="4">: dependencies lists 11, <Boolean name="near_singularity"> (causality="local")',
    ),
    "dependencies-kind-count": (
        replaced(('dependencies="1 2 3"', 'dependencies="1 2 3" dependenciesKind="dependent"')),
        '<Output valueReference="4">: dependenciesKind has 1 entries, dependencies 3',
    ),
    "undeclared-unit": (
        replaced(('unit="1/s"', 'unit="1/min"')),
        '<Float64 name="K">: unit="1/min" is not declared in <UnitDefinitions>',
    ),
    "element-order": (
        moved("<DefaultExperiment", "<UnitDefinitions>"),
        "<UnitDefinitions> comes after <DefaultExperiment> in <fmiModelDescription>",
    ),
    "instantiation-token": (
        lambda xml: re.sub(rb'instantiationToken="[^"]*"', b'instantiationToken="{0}"', xml),
        '<fmiModelDescription instantiationToken="{0}">: the instantiationToken of a robofmu FMU is the GUID'
        " resources/export.json records",
    ),
    "fmi-version": (
        replaced(('fmiVersion="3.0"', 'fmiVersion="3.1"')),
        '<fmiModelDescription fmiVersion="3.1">: robofmu validate checks FMI 2.0 (fmiVersion="2.0") and FMI 3.0',
    ),
}


@pytest.mark.parametrize("broken", BROKEN_FMI3, ids=list(BROKEN_FMI3))
def test_robofmu_validate_names_what_breaks_an_fmi3_description(exported_fmus, robofmu, tmp_path, broken):
    edit, message = BROKEN_FMI3[broken]
    original = fmi3_path(exported_fmus("puma560", "pose")["Rmrc"])
    code, output = validate_output(robofmu, rewritten(original, tmp_path / original.name, "modelDescription.xml", edit))
    assert code != 0 and message in output, output


def test_robofmu_validate_names_a_platform_folder_of_the_other_fmi_version(exported_fmus, robofmu, tmp_path):
    fmu2 = exported_fmus("puma560", "pose")["Rmrc"]
    for original, folder, wrong, versions in ((fmi3_path(fmu2), "x86_64-linux", "linux64", ("FMI 2.0", "FMI 3.0")),
                                              (fmu2, "linux64", "x86_64-linux", ("FMI 3.0", "FMI 2.0"))):
        code, output = validate_output(robofmu, renamed_folder(original, tmp_path / original.name, folder, wrong))
        assert code != 0, output
        assert (f"binaries/{wrong}/ is an {versions[0]} platform folder; an {versions[1]} FMU keeps that platform's"
                f" library in binaries/{folder}/") in output, output


def test_robofmu_validate_names_an_fmi3_function_the_library_lacks(exported_fmus, robofmu, tmp_path):
    """fmi3DoStep's dynamic symbol renamed in place: the same length keeps the ELF readable."""
    original = fmi3_path(exported_fmus("puma560", "pose")["Rmrc"])

    def without_do_step(library):
        assert b"\0fmi3DoStep\0" in library
        return library.replace(b"\0fmi3DoStep\0", b"\0fmi3DoStop\0")

    library = "binaries/x86_64-linux/puma560_Rmrc.so"
    code, output = validate_output(robofmu, rewritten(original, tmp_path / original.name, library, without_do_step))
    assert code != 0 and f"{library} does not export fmi3DoStep" in output, output


# --- the archive and the CoSimulation element -----------------------------------------


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_archive_layout_and_capabilities(fmu, model_description):
    co_simulation = model_description.coSimulation
    assert model_description.fmiVersion == "2.0"
    assert model_description.modelExchange is None, "the FMUs are Co-Simulation only"
    assert co_simulation.modelIdentifier == fmu.path.stem
    with zipfile.ZipFile(fmu.path) as archive:
        names = set(archive.namelist())
    for required in (
        "modelDescription.xml",
        f"binaries/linux64/{co_simulation.modelIdentifier}.so",
        "resources/robot.urdf",
        "resources/export.json",
    ):
        assert required in names, f"{fmu.path.name} has no {required}; it holds {sorted(names)}"
    assert co_simulation.canGetAndSetFMUstate
    assert co_simulation.canSerializeFMUstate
    assert co_simulation.canHandleVariableCommunicationStepSize
    assert not co_simulation.canBeInstantiatedOnlyOncePerProcess, "instances must be independent (no global state)"
    experiment = model_description.defaultExperiment
    assert experiment is not None and float(experiment.startTime) == 0.0 and float(experiment.stepSize) == 1e-3
    assert {category.name for category in model_description.logCategories} == LOG_CATEGORIES


@pytest.mark.parametrize("robot, task", EXPORTS, ids=EXPORT_IDS)
def test_the_five_fmus_have_distinct_guids(robot, task, exported_fmus):
    guids = {kind: fmpy.read_model_description(str(path)).guid for kind, path in exported_fmus(robot, task).items()}
    assert len(set(guids.values())) == len(FMU_KINDS), guids
    for kind, guid in guids.items():
        # FMI 2.0 asks for a GUID; any brace-less or braced UUID spelling parses here.
        uuid.UUID(guid.strip("{}"))


@pytest.mark.parametrize("task", ["pose", "position"])
def test_a_task_larger_than_the_chain_is_refused(robofmu, tmp_path, task):
    """The planar arm has two joints: a 6-D pose or 3-D position loop would be singular everywhere."""
    result = subprocess.run([robofmu, "export", "--robot", ROBOTS_DIR / "cicese_2dof.urdf", "--task", task, "--out",
                             tmp_path], capture_output=True, text=True)
    assert result.returncode == 1
    assert f"the {task} task has" in result.stderr and "only 2 joints" in result.stderr, result.stderr
    assert not list(tmp_path.iterdir()), "nothing is written for a refused export"


# --- the variable table ---------------------------------------------------------------


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_variables_named_in_the_specification(fmu, model_description):
    expected = spec_variables(fmu.kind, joint_count(fmu.robot), fmu.task)
    actual = {v.name: v for v in model_description.modelVariables}
    missing = sorted(set(expected) - set(actual))
    assert not missing, f"{fmu.path.name} lacks {missing}"
    wrong = [
        f"{name}: {(v.type, v.causality, v.variability)} != {(value_type, causality, variability)}"
        for name, (value_type, causality, variability, _) in expected.items()
        if ((v := actual[name]).type, v.causality, v.variability) != (value_type, causality, variability)
    ]
    assert not wrong, f"{fmu.path.name}:\n" + "\n".join(wrong)
    # Inputs and outputs are the interface other FMUs connect to: exactly the specified ones.
    for causality in ("input", "output"):
        declared = {name for name, v in actual.items() if v.causality == causality}
        specified = {name for name, entry in expected.items() if entry[1] == causality}
        assert declared == specified, (
            f"{fmu.path.name} {causality}s: extra {declared - specified}, missing {specified - declared}"
        )


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_units_are_declared_and_right(fmu, model_description):
    definitions = {unit.name: unit for unit in model_description.unitDefinitions}
    variables = {v.name: v for v in model_description.modelVariables}
    problems = []
    for name, (_, _, _, expected_unit) in spec_variables(fmu.kind, joint_count(fmu.robot), fmu.task).items():
        variable = variables[name]
        unit = variable.unit or (variable.declaredType.unit if variable.declaredType is not None else None)
        if expected_unit is None:
            continue
        if unit is None:
            problems.append(f"{name} has no unit, expected {expected_unit}")
        elif unit not in definitions:
            problems.append(f"{name} uses unit {unit!r}, which UnitDefinitions does not declare")
        elif (base_unit := definitions[unit].baseUnit) is not None:
            exponents = {key: getattr(base_unit, key) for key in BASE_UNIT_NAMES if getattr(base_unit, key)}
            if exponents != UNIT_EXPONENTS[expected_unit] or (base_unit.factor, base_unit.offset) != (1.0, 0.0):
                problems.append(f"{name}: unit {unit!r} is {exponents} x {base_unit.factor}, expected {expected_unit}")
        elif unit not in UNIT_SPELLINGS.get(expected_unit, {expected_unit}):
            problems.append(f"{name}: unit {unit!r}, expected {expected_unit}")
    assert not problems, f"{fmu.path.name}:\n" + "\n".join(problems)


# --- ModelStructure -------------------------------------------------------------------


def allowed_dependencies(kind, output_name, inputs):
    """(inputs the output may depend on, inputs it must depend on) per the specification."""
    base = output_name.split("[")[0]
    index = output_name[len(base) :]
    if kind == "Rmrc":
        if base == "vd":
            return base_names(inputs, "q", "xd", "xd_dot"), set()
        if base == "x":
            return base_names(inputs, "q"), set()
        return base_names(inputs, "q", "xd"), {f"xd{index}"}
    if kind == "PiDrive":
        return base_names(inputs, "vd", "qd"), {f"vd{index}", f"qd{index}"}
    if kind == "DrivenManipulator" and base in ("tau", "v_err"):
        return base_names(inputs, "vd"), {f"vd{index}"}
    return set(), set()


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_model_structure_outputs_in_order(fmu, model_description):
    variables = model_description.modelVariables
    declared_outputs = [v.name for v in variables if v.causality == "output"]
    structure_outputs = [unknown.variable.name for unknown in model_description.outputs]
    assert structure_outputs == declared_outputs


@pytest.mark.parametrize("fmu", FMUS, ids=FMU_IDS, indirect=True)
def test_model_structure_output_dependencies(fmu, model_description):
    """Dependencies are exact enough that an importer sees the right direct feedthrough.

    A sparse pattern is allowed (a joint that does not move a task coordinate), so each
    output's dependencies must lie within the specified inputs and contain the ones it
    always needs; over all vd the union must cover xd, xd_dot and some q.
    """
    kind = fmu.kind
    inputs = [v for v in model_description.modelVariables if v.causality == "input"]
    problems = []
    vd_union = set()
    for unknown in model_description.outputs:
        name = unknown.variable.name
        if unknown.dependencies is None:
            problems.append(f"{name}: no dependencies attribute (means: depends on every input)")
            continue
        dependencies = {v.name for v in unknown.dependencies}
        allowed, required = allowed_dependencies(kind, name, inputs)
        if not dependencies <= allowed:
            problems.append(f"{name} depends on {sorted(dependencies - allowed)}, which it may not")
        if not required <= dependencies:
            problems.append(f"{name} does not depend on {sorted(required - dependencies)}")
        if kind in ("Manipulator", "Trajectory") and dependencies:
            problems.append(f"{name} of a {kind} has no direct feedthrough but lists {sorted(dependencies)}")
        if name.startswith("vd["):
            vd_union |= dependencies
        if kind == "Rmrc" and name.startswith("x[") and not dependencies:
            problems.append(f"{name} depends on no q")
    if kind == "Rmrc":
        needed = base_names(inputs, "xd", "xd_dot")
        if not needed <= vd_union or not vd_union & base_names(inputs, "q"):
            problems.append(f"the vd together depend only on {sorted(vd_union)}")
    assert not problems, f"{fmu.path.name}:\n" + "\n".join(problems)
