"""Wrong calls and wrong data through fmpy's low-level FMI 2.0 API: the FMU refuses each
with the status the FMU specification gives, says why through the logger, and never
takes the process down.

Every test body runs in a forked child process, so a crash (a signal, an abort from a
panic that crossed the C boundary) or a hang is reported as such instead of ending the
session. fmpy's `fmi2*` methods raise FMICallException for fmi2Error and worse;
`raw_status` turns that back into the status the C function returned.
"""

import multiprocessing
import shutil
import signal
import traceback
from ctypes import byref, create_string_buffer

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    fmi2Boolean,
    fmi2CoSimulation,
    fmi2Discard,
    fmi2Error,
    fmi2FMUstate,
    fmi2Integer,
    fmi2ModelExchange,
    fmi2OK,
    fmi2Real,
    fmi2String,
    fmi2ValueReference,
    fmi2Warning,
)

from conftest import FmuInstance

ROBOT, TASK = "puma560", "pose"
STEP = 1e-3
CHILD_TIMEOUT = 60.0
STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]


# --- harness --------------------------------------------------------------------------


def in_child_process(function):
    """function() in a forked process; its return value, or a failure naming the crash or hang."""
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)

    def run():
        try:
            sender.send(("returned", function()))
        except BaseException as error:  # an assertion or an fmpy exception: report it, do not hide it
            sender.send(("raised", f"{type(error).__name__}: {error}\n{traceback.format_exc()}"))

    process = context.Process(target=run)
    process.start()
    outcome = None
    if receiver.poll(CHILD_TIMEOUT):
        try:
            outcome = receiver.recv()
        except EOFError:
            pass
    process.join(5.0)
    if process.is_alive():
        process.kill()
        process.join()
        pytest.fail(f"the FMU hung for more than {CHILD_TIMEOUT} s", pytrace=False)
    if outcome is None:
        code = process.exitcode
        reason = f"signal {signal.Signals(-code).name}" if code < 0 else f"exit code {code}"
        pytest.fail(f"the process crashed ({reason})", pytrace=False)
    kind, value = outcome
    if kind == "raised":
        pytest.fail(f"in the child process: {value}", pytrace=False)
    return value


def raw_status(function, *args):
    """The fmi2Status a C function returned; fmpy raises for fmi2Error and worse."""
    try:
        return function(*args)
    except FMICallException as error:
        return error.status


def references(*values):
    return (fmi2ValueReference * len(values))(*values)


def reals(*values):
    return (fmi2Real * len(values))(*values)


def status_name(status):
    return STATUS_NAMES[status] if status in range(len(STATUS_NAMES)) else f"illegal status {status}"


def open_instance(unzip_dir, logging_on=True, initialize=True):
    instance = FmuInstance(unzip_dir).instantiate(logging_on)
    if initialize:
        instance.initialize()
    return instance


def call(instance, name, *args):
    """raw_status of slave.<name>(component, *args)."""
    return raw_status(getattr(instance.slave, name), instance.slave.component, *args)


def report(instance, status, **extra):
    """What the parent checks: the status, the log since the last report, anything else."""
    messages = list(instance.messages)
    instance.messages.clear()
    return {"status": status, "messages": messages} | extra


def names_all(message, words):
    """Every word (or, for a tuple, one of its spellings) occurs in message, ignoring case."""
    spellings = [word if isinstance(word, tuple) else (word,) for word in words]
    return all(any(spelling.lower() in message.lower() for spelling in options) for options in spellings)


def assert_refused(outcome, *words, status=fmi2Error, declared_categories=None):
    """`status` returned, and one log line of that status naming every word."""
    assert outcome["status"] == status, (
        f"returned {status_name(outcome['status'])}, expected {status_name(status)}; log: {outcome['messages']}"
    )
    matching = [
        message
        for message_status, _, message in outcome["messages"]
        if message_status == status and names_all(message, words)
    ]
    assert matching, f"no {status_name(status)} log line naming {list(words)}; log: {outcome['messages']}"
    for _, category, message in outcome["messages"]:
        # A line still holding a conversion was passed as the format string itself.
        assert "%s" not in message and "%d" not in message, f"unformatted log line {message!r}"
        if declared_categories is not None:
            assert category in declared_categories, f"category {category!r} is not declared: {message!r}"


@pytest.fixture(scope="module")
def unzipped(exported_fmus, extracted_fmu):
    """`unzipped(kind)` -> directory of the extracted puma560 pose FMU."""
    return lambda kind: extracted_fmu(exported_fmus(ROBOT, TASK)[kind])


def declared_categories(unzip_dir):
    return {category.name for category in FmuInstance(unzip_dir).model_description.logCategories}


# --- NaN and Inf ----------------------------------------------------------------------

NON_FINITE_CASES = [
    (kind, variable, value)
    for kind, variable in (
        ("Rmrc", "q[1]"),
        ("Rmrc", "xd[2]"),
        ("Rmrc", "xd_dot[6]"),
        ("PiDrive", "vd[1]"),
        ("PiDrive", "qd[6]"),
        ("Manipulator", "tau[3]"),
    )
    for value in (float("nan"), float("inf"), float("-inf"))
]


@pytest.mark.parametrize(
    "kind, variable, value", NON_FINITE_CASES, ids=[f"{k}-{v}-{x}" for k, v, x in NON_FINITE_CASES]
)
def test_non_finite_input_is_refused(kind, variable, value, unzipped):
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir)
        before = instance.get([variable])[0]
        vr = instance.variables[variable].valueReference
        status = call(instance, "fmi2SetReal", references(vr), 1, reals(value))
        return report(instance, status, before=before, after=instance.get([variable])[0])

    outcome = in_child_process(body)
    assert_refused(outcome, variable, declared_categories=declared_categories(unzip_dir))
    assert outcome["after"] == outcome["before"], f"the refused {value} was stored: {variable} = {outcome['after']}"


def test_one_non_finite_value_among_several_names_that_one(unzipped):
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir)
        names = instance.vector_names("tau")
        values = [1.0] * len(names)
        values[4] = float("nan")
        vrs = [instance.variables[name].valueReference for name in names]
        status = call(instance, "fmi2SetReal", references(*vrs), len(vrs), reals(*values))
        return report(instance, status)

    assert_refused(in_child_process(body), "tau[5]")


@pytest.mark.parametrize(
    "kind, parameter, initialization_mode",
    [
        ("PiDrive", "kp[1]", False),
        ("Rmrc", "damping", False),
        ("Manipulator", "q0[1]", True),
        ("Trajectory", "radius", True),
    ],
)
def test_non_finite_parameter_is_refused(kind, parameter, initialization_mode, unzipped):
    """Beyond inputs: a NaN gain or start value would poison every later step just the same."""
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir, initialize=False)
        instance.slave.setupExperiment(startTime=0.0)
        if initialization_mode:
            instance.slave.enterInitializationMode()
        vr = instance.variables[parameter].valueReference
        status = call(instance, "fmi2SetReal", references(vr), 1, reals(float("nan")))
        return report(instance, status)

    assert_refused(in_child_process(body), parameter)


# --- value references -----------------------------------------------------------------

UNKNOWN_REFERENCE = 10**6


@pytest.mark.parametrize("kind", ["Rmrc", "PiDrive", "Manipulator", "Trajectory"])
@pytest.mark.parametrize("function", ["fmi2GetReal", "fmi2SetReal", "fmi2GetInteger", "fmi2GetBoolean"])
def test_unknown_value_reference_is_refused(kind, function, unzipped):
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir)
        if function.endswith("Real"):
            values = reals(0.0)
        elif function.endswith("Integer"):
            values = (fmi2Integer * 1)()
        else:
            values = (fmi2Boolean * 1)()
        status = call(instance, function, references(UNKNOWN_REFERENCE), 1, values)
        return report(instance, status)

    assert_refused(in_child_process(body), str(UNKNOWN_REFERENCE))


@pytest.mark.parametrize("kind", ["Rmrc", "Manipulator"])
def test_first_unused_real_reference_is_refused(kind, unzipped):
    """One past the last Real value reference: the edge an off-by-one would miss."""
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir)
        unused = 1 + max(v.valueReference for v in instance.variables.values() if v.type == "Real")
        status = call(instance, "fmi2GetReal", references(unused), 1, reals(0.0))
        return report(instance, status, unused=unused)

    outcome = in_child_process(body)
    assert_refused(outcome, str(outcome["unused"]))


def test_string_access_is_refused_when_there_are_no_strings(unzipped):
    unzip_dir = unzipped("Rmrc")

    def body():
        instance = open_instance(unzip_dir)
        assert not any(v.type == "String" for v in instance.variables.values())
        values = (fmi2String * 1)(b"x")
        return report(instance, call(instance, "fmi2SetString", references(0), 1, values))

    assert_refused(in_child_process(body), "String")


# --- call order -----------------------------------------------------------------------


def instantiated(instance):
    """fmi2Instantiate alone already leaves the instance here."""


def in_initialization_mode(instance):
    instance.slave.setupExperiment(startTime=0.0)
    instance.slave.enterInitializationMode()


def initialized(instance):
    instance.initialize()


def terminated(instance):
    instance.initialize()
    instance.slave.terminate()


CALL_ORDER_CASES = {
    "doStep before initialization": (instantiated, "fmi2DoStep", (0.0, STEP, 1)),
    "doStep in initialization mode": (in_initialization_mode, "fmi2DoStep", (0.0, STEP, 1)),
    "doStep after terminate": (terminated, "fmi2DoStep", (0.0, STEP, 1)),
    "setupExperiment after initialization": (initialized, "fmi2SetupExperiment", (0, 0.0, 0.0, 0, 0.0)),
    "setupExperiment in initialization mode": (in_initialization_mode, "fmi2SetupExperiment", (0, 0.0, 0.0, 0, 0.0)),
    "exitInitializationMode before enter": (instantiated, "fmi2ExitInitializationMode", ()),
    "enterInitializationMode twice": (in_initialization_mode, "fmi2EnterInitializationMode", ()),
    "enterInitializationMode after initialization": (initialized, "fmi2EnterInitializationMode", ()),
    "terminate before initialization": (instantiated, "fmi2Terminate", ()),
}


@pytest.mark.parametrize("kind", ["Rmrc", "Manipulator"])
@pytest.mark.parametrize("case", list(CALL_ORDER_CASES))
def test_call_in_the_wrong_state_is_refused(case, kind, unzipped):
    """fmi2Error and a log line naming the function (rule 10: "illegal call sequence")."""
    unzip_dir = unzipped(kind)
    prepare, function, args = CALL_ORDER_CASES[case]

    def body():
        instance = open_instance(unzip_dir, initialize=False)
        prepare(instance)
        instance.messages.clear()
        return report(instance, call(instance, function, *args))

    assert_refused(in_child_process(body), function.removeprefix("fmi2"))


def test_reset_returns_to_instantiated(unzipped):
    """After fmi2Reset a doStep is out of order again (the refusal is an error, which sticks until the
    next fmi2Reset), and a new initialization starts afresh."""
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir, initialize=False)
        instance.initialize({"q0[1]": 0.4})
        for _ in range(20):
            instance.step(STEP)
        moved = instance.get("q")
        instance.slave.reset()
        instance.messages.clear()
        refused = report(instance, call(instance, "fmi2DoStep", 0.0, STEP, 1))
        instance.slave.reset()
        instance.initialize({"q0[1]": 0.4})
        restarted = instance.get("q")
        for _ in range(20):
            instance.step(STEP)
        return {"refused": refused, "moved": moved, "restarted": restarted, "again": instance.get("q")}

    outcome = in_child_process(body)
    assert_refused(outcome["refused"], "DoStep")
    assert outcome["restarted"][0] == 0.4
    assert np.array_equal(outcome["again"], outcome["moved"]), "the second run differs from the first"


def test_deserializing_a_foreign_state_is_refused(unzipped):
    """A Manipulator's serialized state handed to an Rmrc must not be read as one of its own."""
    manipulator_dir, rmrc_dir = unzipped("Manipulator"), unzipped("Rmrc")

    def body():
        manipulator, rmrc = open_instance(manipulator_dir), open_instance(rmrc_dir)
        serialized = manipulator.slave.serializeFMUstate(manipulator.slave.getFMUstate())
        data = create_string_buffer(serialized, len(serialized))
        status = call(rmrc, "fmi2DeSerializeFMUstate", data, len(serialized), byref(fmi2FMUstate()))
        return report(rmrc, status)

    outcome = in_child_process(body)
    assert outcome["status"] == fmi2Error, f"returned {status_name(outcome['status'])}; log {outcome['messages']}"
    assert outcome["messages"], "refused without a log line"


def test_deserializing_garbage_is_refused(unzipped):
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir)
        garbage = bytes(range(256)) * 4
        data = create_string_buffer(garbage, len(garbage))
        return report(instance, call(instance, "fmi2DeSerializeFMUstate", data, len(garbage), byref(fmi2FMUstate())))

    outcome = in_child_process(body)
    assert outcome["status"] == fmi2Error, f"returned {status_name(outcome['status'])}; log {outcome['messages']}"
    assert outcome["messages"], "refused without a log line"


# --- NULL pointers --------------------------------------------------------------------

NULL_POINTER_CASES = {
    "setReal NULL vr": ("fmi2SetReal", lambda i: (None, 2, reals(0.0, 0.0))),
    "setReal NULL values": ("fmi2SetReal", lambda i: (references(0, 1), 2, None)),
    "getReal NULL vr": ("fmi2GetReal", lambda i: (None, 2, reals(0.0, 0.0))),
    "getReal NULL values": ("fmi2GetReal", lambda i: (references(0, 1), 2, None)),
    "getInteger NULL values": ("fmi2GetInteger", lambda i: (references(0), 1, None)),
    "getFMUstate NULL": ("fmi2GetFMUstate", lambda i: (None,)),
    "setFMUstate NULL": ("fmi2SetFMUstate", lambda i: (None,)),
    "freeFMUstate NULL": ("fmi2FreeFMUstate", lambda i: (None,)),
    "serializedFMUstateSize NULL size": ("fmi2SerializedFMUstateSize", lambda i: (i.slave.getFMUstate(), None)),
    "deSerializeFMUstate NULL data": ("fmi2DeSerializeFMUstate", lambda i: (None, 16, byref(fmi2FMUstate()))),
    "setDebugLogging NULL categories": ("fmi2SetDebugLogging", lambda i: (1, 2, None)),
    "getBooleanStatus NULL value": ("fmi2GetBooleanStatus", lambda i: (3, None)),
}


@pytest.mark.parametrize("case", list(NULL_POINTER_CASES))
def test_null_pointer_is_refused(case, unzipped):
    unzip_dir = unzipped("PiDrive")
    function, arguments = NULL_POINTER_CASES[case]

    def body():
        instance = open_instance(unzip_dir)
        return report(instance, call(instance, function, *arguments(instance)))

    outcome = in_child_process(body)
    if case == "freeFMUstate NULL":
        # A NULL state pointer leaves nothing to free: fmi2OK is as good as fmi2Error.
        assert outcome["status"] in (fmi2OK, fmi2Error), status_name(outcome["status"])
    else:
        assert_refused(outcome, function.removeprefix("fmi2"))


def test_empty_request_with_null_arrays_does_not_crash(unzipped):
    unzip_dir = unzipped("PiDrive")

    def body():
        instance = open_instance(unzip_dir)
        return report(instance, call(instance, "fmi2GetReal", None, 0, None))

    outcome = in_child_process(body)
    assert outcome["status"] in (fmi2OK, fmi2Error), status_name(outcome["status"])


@pytest.mark.parametrize(
    "function, args",
    [
        ("fmi2DoStep", (0.0, STEP, 1)),
        ("fmi2GetReal", (references(0), 1, reals(0.0))),
        ("fmi2SetReal", (references(0), 1, reals(0.0))),
        ("fmi2Terminate", ()),
        ("fmi2Reset", ()),
        ("fmi2EnterInitializationMode", ()),
    ],
    ids=lambda value: value if isinstance(value, str) else "",
)
def test_null_instance_is_refused(function, args, unzipped):
    unzip_dir = unzipped("Rmrc")

    def body():
        instance = FmuInstance(unzip_dir)
        status = raw_status(getattr(instance.slave, function), None, *args)
        # fmi2FreeInstance(NULL) must be a harmless no-op.
        instance.slave.fmi2FreeInstance(None)
        return {"status": status}

    outcome = in_child_process(body)
    assert outcome["status"] == fmi2Error, f"{function}(NULL, ...) returned {status_name(outcome['status'])}"


# --- doStep arguments -----------------------------------------------------------------


@pytest.mark.parametrize("kind", ["Manipulator", "PiDrive", "Trajectory"])
@pytest.mark.parametrize("step_size", [0.0, -STEP, float("nan"), float("inf")])
def test_step_size_must_be_positive_and_finite(kind, step_size, unzipped):
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir)
        outputs = [name for name, v in instance.variables.items() if v.causality == "output"]
        before = instance.get(outputs)
        status = call(instance, "fmi2DoStep", 0.0, step_size, 1)
        return report(instance, status, before=before, after=instance.get(outputs))

    outcome = in_child_process(body)
    assert_refused(outcome, ("step size", "stepsize", "communicationStepSize", "step"))
    assert np.array_equal(outcome["before"], outcome["after"]), "a refused step changed the outputs"


@pytest.mark.parametrize("kind", ["Manipulator", "Trajectory"])
@pytest.mark.parametrize("communication_point", [0.5 * STEP, -STEP, 1.0, float("nan")])
def test_communication_point_must_be_the_fmu_time(kind, communication_point, unzipped):
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir)
        instance.step(STEP)
        return report(instance, call(instance, "fmi2DoStep", STEP + communication_point, STEP, 1))

    assert_refused(in_child_process(body), ("time", "communication point", "currentCommunicationPoint"))


def test_communication_point_drift_within_tolerance_is_accepted(unzipped):
    """Rule 8: an importer summing 0.01 steps passes 0.009999999999999998 for 0.01 and so on."""
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir)
        statuses = [call(instance, "fmi2DoStep", 0.0, 0.01, 1)]
        statuses.append(call(instance, "fmi2DoStep", 0.009999999999999998, 0.01, 1))
        time = 0.02
        for k in range(3, 50):
            # 0.01 * k and the running sum differ in the last bits; both name the same point.
            statuses.append(call(instance, "fmi2DoStep", time, 0.01, 1))
            time = 0.01 * k if k % 2 else time + 0.01
        return report(instance, statuses)

    outcome = in_child_process(body)
    # fmi2Warning is no refusal: the falling arm may leave its joint limits, which is reported.
    refused = [(k, status_name(s)) for k, s in enumerate(outcome["status"]) if s > fmi2Warning]
    assert not refused, f"steps refused: {refused}; log {outcome['messages']}"


def test_variable_step_sizes_are_accepted(unzipped):
    """canHandleVariableCommunicationStepSize is true."""
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir)
        statuses = []
        for step_size in (1e-3, 2.5e-3, 1e-4, 7e-3, 3.3e-5):
            statuses.append(call(instance, "fmi2DoStep", instance.time, step_size, 1))
            instance.time += step_size
        return report(instance, statuses)

    outcome = in_child_process(body)
    assert outcome["status"] == [fmi2OK] * 5, (outcome["status"], outcome["messages"])


# --- parameters -----------------------------------------------------------------------

FIXED_PARAMETER_CASES = [
    ("Manipulator", "q0[1]"),
    ("Manipulator", "qd0[2]"),
    ("Manipulator", "gravity[3]"),
    ("Manipulator", "max_step"),
    ("Trajectory", "radius"),
    ("Trajectory", "x0[1]"),
    ("Trajectory", "shape"),
    ("Trajectory", "circle_axis1"),
]


def set_one(instance, name, value):
    """Raw status of setting one variable of any type."""
    variable = instance.variables[name]
    vr = references(variable.valueReference)
    if variable.type == "Integer":
        return call(instance, "fmi2SetInteger", vr, 1, (fmi2Integer * 1)(int(value)))
    if variable.type == "Boolean":
        return call(instance, "fmi2SetBoolean", vr, 1, (fmi2Boolean * 1)(int(value)))
    return call(instance, "fmi2SetReal", vr, 1, reals(value))


@pytest.mark.parametrize("kind, parameter", FIXED_PARAMETER_CASES, ids=[f"{k}-{p}" for k, p in FIXED_PARAMETER_CASES])
def test_fixed_parameter_after_initialization_is_refused(kind, parameter, unzipped):
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir, initialize=False)
        in_initialization_mode(instance)
        start = instance.start_value(parameter)
        # A value that passes every parameter check: the start value itself, or 1 for an axis.
        in_mode = set_one(instance, parameter, start)
        instance.slave.exitInitializationMode()
        instance.messages.clear()
        after = set_one(instance, parameter, start + 1 if parameter != "shape" else 0)
        return report(instance, after, in_mode=in_mode, value=instance.get([parameter])[0], start=start)

    outcome = in_child_process(body)
    assert outcome["in_mode"] == fmi2OK, (
        f"setting {parameter} in initialization mode returned {status_name(outcome['in_mode'])}"
    )
    assert_refused(outcome, parameter)
    assert outcome["value"] == outcome["start"], f"the refused value was stored: {parameter} = {outcome['value']}"


@pytest.mark.parametrize(
    "kind, parameter, value", [("PiDrive", "kp[2]", 20.0), ("Rmrc", "damping", 0.1), ("Rmrc", "K[2]", 4.0)]
)
def test_tunable_parameter_after_initialization_is_accepted(kind, parameter, value, unzipped):
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir)
        status = set_one(instance, parameter, value)
        return report(instance, status, value=instance.get([parameter])[0])

    outcome = in_child_process(body)
    assert outcome["status"] == fmi2OK, (status_name(outcome["status"]), outcome["messages"])
    assert outcome["value"] == value


@pytest.mark.parametrize(
    "kind, variable", [("Rmrc", "vd[1]"), ("Manipulator", "q[2]"), ("PiDrive", "xi[1]"), ("Trajectory", "xd[1]")]
)
def test_setting_an_output_or_local_is_refused(kind, variable, unzipped):
    """FMI 2.0 allows fmi2SetReal only on inputs and parameters."""
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir)
        return report(instance, set_one(instance, variable, 0.123))

    assert_refused(in_child_process(body), variable)


INVALID_PARAMETER_CASES = [
    ("PiDrive", {"kp[1]": 0.0}, "kp[1]"),
    ("PiDrive", {"ki[3]": -1.0}, "ki[3]"),
    ("PiDrive", {"limit_torque": True, "tau_max[2]": 0.0}, "tau_max[2]"),
    ("Manipulator", {"max_step": 0.0}, "max_step"),
    ("Manipulator", {"max_step": -1e-4}, "max_step"),
    ("Trajectory", {"shape": 7}, "shape"),
    ("Trajectory", {"shape": 1, "circle_axis1": 0}, "circle_axis1"),
    ("Trajectory", {"shape": 1, "circle_axis2": 7}, "circle_axis2"),
    ("Trajectory", {"shape": 1, "circle_axis1": 2, "circle_axis2": 2}, "circle_axis"),
    ("Trajectory", {"shape": 1, "period": 0.0}, "period"),
    ("Trajectory", {"shape": 2, "duration": 0.0}, "duration"),
]


@pytest.mark.parametrize(
    "kind, values, named",
    INVALID_PARAMETER_CASES,
    ids=[
        f"{kind}-" + "-".join(f"{name}={value}" for name, value in values.items())
        for kind, values, _ in INVALID_PARAMETER_CASES
    ],
)
def test_invalid_parameter_value_is_refused(kind, values, named, unzipped):
    """Beyond the specification's list: values its formulas cannot take (a division by
    kp, period or duration, an index outside the task, a max_step that never ends a step)
    are refused at fmi2Set* or at fmi2ExitInitializationMode, with the parameter named."""
    unzip_dir = unzipped(kind)

    def body():
        instance = open_instance(unzip_dir, initialize=False)
        in_initialization_mode(instance)
        statuses = [set_one(instance, name, value) for name, value in values.items()]
        statuses.append(call(instance, "fmi2ExitInitializationMode"))
        if statuses[-1] == fmi2OK:
            # Accepted: a step must still neither crash nor hang, nor produce NaN silently.
            statuses.append(call(instance, "fmi2DoStep", 0.0, STEP, 1))
        return report(instance, max(statuses), statuses=statuses)

    outcome = in_child_process(body)
    assert_refused(outcome, named)


def test_tunable_parameter_change_is_checked_too(unzipped):
    """kp = 0 set in step mode: refused like at initialization (alpha = ki / kp)."""
    unzip_dir = unzipped("PiDrive")

    def body():
        instance = open_instance(unzip_dir)
        status = set_one(instance, "kp[1]", 0.0)
        return report(instance, status, tau=instance.get("tau").tolist())

    outcome = in_child_process(body)
    assert_refused(outcome, "kp[1]")
    assert np.all(np.isfinite(outcome["tau"])), outcome["tau"]


def test_diverging_motion_is_reported(unzipped):
    """Beyond the specification: a torque that blows the state up to Inf/NaN ends the step
    with an error that says so, rather than passing NaN on to the other FMUs."""
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir)
        names = instance.vector_names("tau")
        instance.set(dict.fromkeys(names, 1e300))
        statuses = [call(instance, "fmi2DoStep", instance.time + k * STEP, STEP, 1) for k in range(3)]
        return report(instance, max(statuses), statuses=statuses)

    outcome = in_child_process(body)
    assert outcome["status"] in (fmi2Discard, fmi2Error), (outcome["statuses"], outcome["messages"])
    lines = [message.lower() for _, _, message in outcome["messages"]]
    assert any("diverg" in line or "finite" in line for line in lines), outcome["messages"]


# --- unsupported functions ------------------------------------------------------------


@pytest.mark.parametrize(
    "function, capability",
    [
        ("fmi2GetDirectionalDerivative", "providesDirectionalDerivative"),
        ("fmi2SetRealInputDerivatives", "canInterpolateInputs"),
        ("fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder"),
    ],
)
def test_unsupported_function_returns_error_with_a_log_line(function, capability, unzipped):
    """Rule 1: every symbol exists; what the capability flags do not claim returns fmi2Error."""
    unzip_dir = unzipped("Rmrc")

    def body():
        instance = open_instance(unzip_dir)
        claimed = getattr(instance.model_description.coSimulation, capability)
        if function == "fmi2GetDirectionalDerivative":
            args = (references(0), 1, references(0), 1, reals(1.0), reals(0.0))
        else:
            args = (references(0), 1, (fmi2Integer * 1)(1), reals(0.0))
        return report(instance, call(instance, function, *args), claimed=claimed)

    outcome = in_child_process(body)
    if outcome["claimed"]:
        pytest.skip(f"{capability} is claimed")
    assert_refused(outcome, function.removeprefix("fmi2"))


# --- fmi2Instantiate ------------------------------------------------------------------


def copy_of(unzip_dir, destination):
    shutil.copytree(unzip_dir, destination)
    return destination


MODEL_GUID = "the modelDescription's GUID"


def instantiate_raw(instance, resource_location, guid=MODEL_GUID, fmu_type=fmi2CoSimulation):
    """fmi2Instantiate's raw result (None for NULL), logging on; guid None passes NULL."""
    if guid == MODEL_GUID:
        guid = instance.model_description.guid.encode()
    return instance.slave.fmi2Instantiate(
        b"instance", fmu_type, guid, resource_location, byref(instance.callbacks), 0, 1
    )


URDF_DAMAGE = [
    "missing robot.urdf",
    "truncated robot.urdf",
    "robot.urdf not XML",
    "robot.urdf without links",
    "robot.urdf of another robot",
]


def damage_urdf(urdf, damage, other_robot_urdf):
    if damage == "missing robot.urdf":
        urdf.unlink()
    elif damage == "truncated robot.urdf":
        urdf.write_bytes(urdf.read_bytes()[:300])
    elif damage == "robot.urdf not XML":
        urdf.write_bytes(b"\x00\xff garbage")
    elif damage == "robot.urdf without links":
        urdf.write_text('<robot name="empty"/>')
    else:
        # Parses, but its joint count disagrees with modelDescription.xml.
        shutil.copy(other_robot_urdf, urdf)


@pytest.mark.parametrize("kind", ["Rmrc", "Manipulator"])
@pytest.mark.parametrize("damage", URDF_DAMAGE)
def test_broken_robot_urdf_fails_instantiation(damage, kind, unzipped, robots_dir, tmp_path):
    unzip_dir = copy_of(unzipped(kind), tmp_path / "fmu")
    resources = unzip_dir / "resources"
    damage_urdf(resources / "robot.urdf", damage, robots_dir / "cicese_2dof.urdf")

    def body():
        instance = FmuInstance(unzip_dir)
        component = instantiate_raw(instance, resources.as_uri().encode())
        return {"null": component is None, "messages": list(instance.messages)}

    outcome = in_child_process(body)
    assert outcome["null"], f"fmi2Instantiate returned an instance with {damage}"
    assert any("robot.urdf" in message for _, _, message in outcome["messages"]), (
        f"no log line names robot.urdf: {outcome['messages']}"
    )


@pytest.mark.parametrize("damage", ["missing export.json", "corrupt export.json"])
def test_broken_export_config_fails_instantiation(damage, unzipped, tmp_path):
    unzip_dir = copy_of(unzipped("Rmrc"), tmp_path / "fmu")
    config = unzip_dir / "resources" / "export.json"
    if damage.startswith("missing"):
        config.unlink()
    else:
        config.write_text(config.read_text()[:-5])

    def body():
        instance = FmuInstance(unzip_dir)
        component = instantiate_raw(instance, (unzip_dir / "resources").as_uri().encode())
        return {"null": component is None, "messages": list(instance.messages)}

    outcome = in_child_process(body)
    assert outcome["null"], f"fmi2Instantiate returned an instance with {damage}"
    assert any("export.json" in message for _, _, message in outcome["messages"]), outcome["messages"]


INSTANTIATE_CASES = {
    "wrong GUID": dict(guid=b"{00000000-0000-0000-0000-000000000000}", words=["GUID"]),
    "ModelExchange type": dict(
        fmu_type=fmi2ModelExchange, words=[("Co-Simulation", "CoSimulation", "Model Exchange", "ModelExchange")]
    ),
    "resources that do not exist": dict(
        resource_location=b"file:///nonexistent/robofmu/resources", words=[("resources", "robot.urdf", "nonexistent")]
    ),
    "resource location not a file URI": dict(
        resource_location=b"http://example.com/resources", words=[("file", "URI")]
    ),
    "NULL resource location": dict(resource_location=None, words=["resource"]),
    "NULL GUID": dict(guid=None, words=["GUID"]),
}


@pytest.mark.parametrize("case", list(INSTANTIATE_CASES))
def test_instantiate_refuses_bad_arguments(case, unzipped):
    unzip_dir = unzipped("Rmrc")
    arguments = dict(INSTANTIATE_CASES[case])
    words = arguments.pop("words")

    def body():
        instance = FmuInstance(unzip_dir)
        location = arguments.pop("resource_location", (unzip_dir / "resources").as_uri().encode())
        component = instantiate_raw(instance, location, **arguments)
        return {"null": component is None, "messages": list(instance.messages)}

    outcome = in_child_process(body)
    assert outcome["null"], f"fmi2Instantiate accepted {case}"
    lines = [message for _, _, message in outcome["messages"]]
    assert any(names_all(line, words) for line in lines), f"no log line naming {words}: {lines}"


@pytest.mark.parametrize(
    "directory_name, uri_form",
    [
        ("with space and %", "percent-encoded"),
        ("plain", "file:/ without authority"),
        ("plain", "file://localhost"),
        ("plain", "trailing slash"),
    ],
)
def test_instantiate_accepts_every_form_of_file_uri(directory_name, uri_form, unzipped, tmp_path):
    """Rule 2: the resource location is a percent-encoded file URI in any of its spellings."""
    unzip_dir = copy_of(unzipped("Rmrc"), tmp_path / directory_name / "fmu")
    resources = (unzip_dir / "resources").resolve()
    location = {
        "percent-encoded": resources.as_uri(),
        "file:/ without authority": "file:" + resources.as_uri().removeprefix("file://"),
        "file://localhost": "file://localhost" + resources.as_uri().removeprefix("file://"),
        "trailing slash": resources.as_uri() + "/",
    }[uri_form]
    assert uri_form != "percent-encoded" or "%20" in location

    def body():
        instance = FmuInstance(unzip_dir)
        component = instantiate_raw(instance, location.encode())
        if component is None:
            return {"null": True, "messages": list(instance.messages)}
        instance.slave.component = component
        instance.initialize()
        x = instance.get("x").tolist()
        instance.free()
        return {"null": False, "x": x, "messages": list(instance.messages)}

    outcome = in_child_process(body)
    assert not outcome["null"], f"{location} was refused: {outcome['messages']}"
    assert np.all(np.isfinite(outcome["x"]))


# --- logging --------------------------------------------------------------------------


def test_no_log_line_while_logging_is_off_then_lines_after_set_debug_logging(unzipped):
    """Rule 9: log only when loggingOn; fmi2SetDebugLogging(on, 0 categories) turns all on."""
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir, logging_on=False)
        vr = instance.variables["tau[1]"].valueReference
        silent = report(instance, call(instance, "fmi2SetReal", references(vr), 1, reals(float("nan"))))
        switched = call(instance, "fmi2SetDebugLogging", 1, 0, None)
        instance.slave.reset()  # the refusal above is an error that sticks until a reset
        status = call(instance, "fmi2SetReal", references(vr), 1, reals(float("nan")))
        loud = report(instance, status, switched=switched)
        return {"silent": silent, "loud": loud}

    outcome = in_child_process(body)
    assert outcome["silent"]["status"] == fmi2Error
    assert outcome["silent"]["messages"] == [], f"logged with logging off: {outcome['silent']['messages']}"
    assert outcome["loud"]["switched"] == fmi2OK
    assert_refused(outcome["loud"], "tau[1]")


def test_set_debug_logging_warns_of_an_undeclared_category_and_goes_on(unzipped):
    """A category typo is a warning, not a sticky error: the instance still steps."""
    unzip_dir = unzipped("Manipulator")

    def body():
        instance = open_instance(unzip_dir)
        categories = (fmi2String * 1)(b"logNoSuchCategory")
        warned = report(instance, call(instance, "fmi2SetDebugLogging", 1, 1, categories))
        return warned | {"step": call(instance, "fmi2DoStep", 0.0, STEP, 1)}

    outcome = in_child_process(body)
    assert_refused(outcome, "logNoSuchCategory", status=fmi2Warning)
    assert outcome["step"] == fmi2OK


def test_free_instance_after_errors_is_clean(unzipped):
    """After a run of refused calls the instance still frees without a crash."""
    unzip_dir = unzipped("PiDrive")

    def body():
        instance = open_instance(unzip_dir)
        call(instance, "fmi2SetReal", references(UNKNOWN_REFERENCE), 1, reals(0.0))
        call(instance, "fmi2DoStep", 42.0, STEP, 1)
        call(instance, "fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
        instance.free()
        return {"freed": True}

    assert in_child_process(body) == {"freed": True}
