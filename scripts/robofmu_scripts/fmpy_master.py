"""Independent oracle: a co-simulation master on fmpy for SSP systems, the cross-check of
`robofmu simulate`; it does not call robofmu's code (fmpy loads the FMUs, the SSD is read here).

The components, connections (with their ssc:LinearTransformation), .ssv files and step (the OSP
annotation) come from the system alone. At every communication point, as the README describes
the masters of `robofmu simulate`:

- Gauss-Seidel: the components, each after those whose direct-feedthrough outputs it reads, get
  their inputs and have their outputs read again. A cycle of direct feedthrough (an output without
  `dependencies` depends on every input, as FMI says) is broken by reading one of its edges from
  the previous step: out of a component that declares no dependencies, else the cycle's first.
- Jacobi: every component reads the outputs of the previous step (the first point as Gauss-Seidel).

Then every component steps and every output is read. Recorded: the time, every Real output and
the variables the closed-loop annotation names.
"""

import tempfile
import zipfile
from collections import namedtuple
from ctypes import byref
from dataclasses import dataclass
from pathlib import Path

import fmpy
import numpy as np
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy
from lxml import etree

MASTERS = ("gauss-seidel", "jacobi")
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSC = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
FIXED_STEP = "{http://opensimulationplatform.com/SSP/OSPAnnotations}FixedStepAlgorithm"
CLOSED_LOOP_SIGNAL = "{urn:robofmu:closed-loop:1}Signal"
STATUS_LABELS = ("ok", "warning", "discard", "error", "fatal", "pending")
# A connection: output `output` of component `source` to input `input` of `target` (indices), scaled.
Link = namedtuple("Link", "source output target input factor offset")


def logger_callbacks(messages):
    """FMI callbacks whose logger appends (status, category, message) to `messages`."""

    def log(component_environment, instance_name, status, category, message):
        messages.append((status, category.decode(errors="replace"), message.decode(errors="replace")))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)
    # The proxy formats the printf-style arguments, which ctypes cannot pass to Python.
    addLoggerProxy(byref(callbacks))
    return callbacks


class SimulationError(RuntimeError):
    """A call that failed or an output that is not finite, with the component's last log lines."""

    def __init__(self, component, call, t, what):
        log = "\n".join(f"    [{STATUS_LABELS[status]}] {message}" for status, _, message in component.messages[-6:])
        super().__init__(f"component '{component.name}': {call} at t = {t:.9g} s: {what}\n  its last log lines:\n"
                         + (log or "    (the FMU logged nothing)"))
        self.component, self.call, self.t = component.name, call, t


class Component:
    """One FMU of the system, instantiated with logging on."""

    def __init__(self, name, fmu_path, work_dir):
        self.name = name
        unzip_dir = fmpy.extract(str(fmu_path), unzipdir=Path(work_dir) / name)
        description = fmpy.read_model_description(unzip_dir)
        self.variables = {v.name: v for v in description.modelVariables}
        # {output: None (no dependencies attribute: every input) or the variables it depends on}.
        # fmpy reads an absent attribute as an empty one, which FMI does not: read the XML.
        listed = etree.parse(str(Path(unzip_dir) / "modelDescription.xml")).getroot()
        names = [v.get("name") for v in listed.iterfind("ModelVariables/ScalarVariable")]
        self.dependencies = {
            names[int(u.get("index")) - 1]: None if u.get("dependencies") is None
            else {names[int(i) - 1] for i in u.get("dependencies").split()}
            for u in listed.iterfind("ModelStructure/Outputs/Unknown")}
        self.outputs = [n for n in self.dependencies if self.variables[n].type == "Real"]
        self.messages = []
        self.callbacks = logger_callbacks(self.messages)
        self.slave = FMU2Slave(guid=description.guid, unzipDirectory=unzip_dir, instanceName=name,
                               modelIdentifier=description.coSimulation.modelIdentifier)
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=True)
        self.initialized = False

    def references(self, names):
        missing = [n for n in names if n not in self.variables]
        if missing:
            raise ValueError(f"component '{self.name}' has no variable '{missing[0]}'")
        return [self.variables[n].valueReference for n in names]

    def set(self, name, value):
        """A value of an .ssv (text) or of the caller, as the variable's type."""
        reference, kind = self.references([name]), self.variables[name].type
        if kind == "Real":
            self.slave.setReal(reference, [float(value)])
        elif kind == "Boolean":
            self.slave.setBoolean(reference, [value in (True, 1, "true", "1")])
        else:
            self.slave.setInteger(reference, [int(value)])

    def close(self):
        try:
            if self.initialized:
                self.slave.terminate()
            self.slave.freeInstance()
        except FMICallException:
            pass  # after an error only fmi2FreeInstance is left, and it may have been the one refused


@dataclass
class Result:
    # "time", then "component.variable" of every Real output, then of the signals that are not outputs.
    columns: list
    data: np.ndarray
    order: list  # the Gauss-Seidel order, by component name
    delayed: list  # (source, target) component names whose connections are read from the previous step
    roles: dict  # closed-loop role -> its columns
    failure: SimulationError | None

    @property
    def t(self):
        return self.data[:, 0]

    def column(self, name):
        return self.data[:, self.columns.index(name)]

    def role(self, role):
        """The closed-loop signal's columns as an (N, k) array."""
        return np.column_stack([self.column(name) for name in self.roles[role]])


def find_cycle(edges, count):
    """A cycle of the directed graph on 0..count-1 as its nodes in order, searched from node 0; or None."""
    finished = set()

    def visit(node, path):
        if node in path:
            return path[path.index(node):]
        if node not in finished:
            for a, b in sorted(edges):
                if a == node and (cycle := visit(b, path + [node])):
                    return cycle
            finished.add(node)
        return None

    return next((cycle for start in range(count) if (cycle := visit(start, []))), None)


def run(system_path, step=None, stop=None, master="gauss-seidel", settings=None):
    """Co-simulates the .ssp; returns a Result (with `failure` set if the run stopped early).
    settings: {"COMPONENT.VARIABLE": value}, applied after the .ssv files."""
    if master not in MASTERS:
        raise ValueError(f"unknown master {master!r}; one of {', '.join(MASTERS)}")
    with tempfile.TemporaryDirectory(prefix="fmpy_master_") as work_dir, zipfile.ZipFile(system_path) as archive:
        root = etree.fromstring(archive.read("SystemStructure.ssd"))
        experiment = root.find(f"{SSD}DefaultExperiment")
        times = {} if experiment is None else experiment.attrib
        start = float(times.get("startTime", 0.0))
        step = step or next((float(a.get("baseStepSize")) for a in root.iter(FIXED_STEP)), None)
        stop = stop or float(times.get("stopTime", "nan"))
        if not (step and step > 0 and stop > start):
            raise ValueError(f"{system_path}: the step {step} and stop time {stop} must be > 0 and > {start}")
        archive.extractall(Path(work_dir) / "system")
        components = []
        try:
            for element in root.iter(f"{SSD}Component"):
                components.append(Component(element.get("name"), Path(work_dir) / "system" / element.get("source"),
                                            work_dir))
                for binding in element.iter(f"{SSD}ParameterBinding"):
                    for parameter in etree.fromstring(archive.read(binding.get("source"))).iter(f"{SSV}Parameter"):
                        components[-1].set(parameter.get("name"), parameter[0].get("value"))
            index = {c.name: k for k, c in enumerate(components)}
            for key, value in (settings or {}).items():
                name, _, variable = key.partition(".")
                if name not in index:
                    raise ValueError(f"there is no component '{name}'; the components are {', '.join(index)}")
                components[index[name]].set(variable, value)
            links = []
            for c in root.iter(f"{SSD}Connection"):
                scale = c.find(f"{SSC}LinearTransformation")
                links.append(Link(index[c.get("startElement")], c.get("startConnector"), index[c.get("endElement")],
                                  c.get("endConnector"), 1.0 if scale is None else float(scale.get("factor", 1.0)),
                                  0.0 if scale is None else float(scale.get("offset", 0.0))))
            signals = {s.get("role"): (s.get("component"), s.get("variables").split())
                       for s in root.iter(CLOSED_LOOP_SIGNAL)}
            steps = max(1, int(np.ceil((stop - start) / step - 1e-9)))
            return co_simulate(components, links, signals, start, step, steps, master)
        finally:
            for component in components:
                component.close()


def co_simulate(components, links, signals, start, step, steps, master):
    """Orders the components (breaking algebraic loops), initializes them and runs `steps` steps."""
    count = len(components)
    own = [[link for link in links if link.target == c] for c in range(count)]

    def feeds_through(link):
        depends, connected = components[link.source].dependencies[link.output], {l.input for l in own[link.source]}
        return bool(connected) if depends is None else bool(depends & connected)

    edges = {(link.source, link.target) for link in links if feeds_through(link)}
    undeclared = {c for c in range(count) if None in components[c].dependencies.values()}
    delayed = set()
    while cycle := find_cycle(edges - delayed, count):
        hops = list(zip(cycle, cycle[1:] + cycle[:1]))
        delayed.add(next((hop for hop in hops if hop[0] in undeclared), hops[0]))
    order = []
    while len(order) < count:
        order.append(next(c for c in range(count)
                          if c not in order and all(a in order for a, b in edges - delayed if b == c)))

    for component in components:
        try:
            component.slave.setupExperiment(startTime=start, stopTime=start + steps * step)
            component.slave.enterInitializationMode()
            component.slave.exitInitializationMode()
        except FMICallException as error:
            raise SimulationError(component, "initialization", start, str(error)) from None
        component.initialized = True

    extras = [list(dict.fromkeys(v for name, variables in signals.values() if name == component.name
                                 for v in variables if v not in component.outputs)) for component in components]
    read = [component.outputs + extra for component, extra in zip(components, extras)]
    read_references = [component.references(names) for component, names in zip(components, read)]
    input_references = [components[c].references([link.input for link in own[c]]) for c in range(count)]
    values = [dict.fromkeys(names, 0.0) for names in read]
    recorded = [(c, n) for c, component in enumerate(components) for n in component.outputs]
    recorded += [(c, n) for c, names in enumerate(extras) for n in names]

    def call(c, what, t, function, *args):
        try:
            return function(*args)
        except FMICallException as error:
            raise SimulationError(components[c], what, t, str(error)) from None

    def get(c, t):
        got = call(c, "fmi2GetReal", t, components[c].slave.getReal, read_references[c])
        for name, value in zip(read[c], got):
            if not np.isfinite(value):
                raise SimulationError(components[c], "fmi2GetReal", t, f"output '{name}' is {value}")
        values[c].update(zip(read[c], got))

    rows, failure = [], None
    try:
        for c in range(count):
            get(c, start)
        for k in range(steps + 1):
            t = start + k * step
            for c in order:
                if own[c]:
                    call(c, "fmi2SetReal", t, components[c].slave.setReal, input_references[c],
                         [link.factor * values[link.source][link.output] + link.offset for link in own[c]])
                if k == 0 or master == "gauss-seidel":
                    get(c, t)
            rows.append([t] + [values[c][name] for c, name in recorded])
            if k == steps:
                break
            for c, component in enumerate(components):
                call(c, "fmi2DoStep", t, component.slave.doStep, t, step)
            for c in range(count):
                get(c, t + step)
    except SimulationError as error:
        failure = error
    columns = ["time"] + [f"{components[c].name}.{name}" for c, name in recorded]
    return Result(columns=columns, data=np.array(rows, dtype=float).reshape(-1, len(columns)),
                  order=[components[c].name for c in order],
                  delayed=[(components[a].name, components[b].name) for a, b in sorted(delayed)],
                  roles={role: [f"{name}.{v}" for v in variables] for role, (name, variables) in signals.items()},
                  failure=failure)
