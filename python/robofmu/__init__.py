"""robofmu from Python: export a robot's FMI units and SSP systems, run a system, inspect the model.

The work is done by robofmu's Rust library (the native module robofmu._robofmu); this module turns
its results into what Python users expect: pathlib paths, a pandas DataFrame of every recorded
variable, numpy arrays. Bad input raises ValueError, a failure RuntimeError, with the library's
message; what the user should know (notes on the chain, broken algebraic loops) are warnings.
"""

import json
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from . import _robofmu

__all__ = ["export", "simulate", "inspect", "SimulationStopped", "PROGRAM", "LIBRARY"]

# The robofmu program and the FMU library it packs, built for glibc 2.17 and shipped in the wheel.
PROGRAM = Path(__file__).parent / "bin" / "robofmu"
LIBRARY = Path(__file__).parent / "bin" / "librobofmu.so"

# The keys of inspect's result that are numbers, vectors or matrices.
ARRAYS = ("armature", "friction", "M", "C", "g", "rnea", "aba", "tip_pose", "J", "x", "J_task", "Jdot_qd")


class SimulationStopped(RuntimeError):
    """A run that ended early: the message says where and why; `data` and `summary` hold what was
    computed until then."""

    def __init__(self, message, data, summary):
        super().__init__(message)
        self.data = data
        self.summary = summary


def _given(**options):
    """The options the caller gave: the library's own defaults apply to the others."""
    return {key: value for key, value in options.items() if value is not None}


def _vector(values):
    return None if values is None else [float(x) for x in values]


def _warn(messages):
    for message in messages:
        warnings.warn(message, stacklevel=3)


def export(robot=None, task="pose", out="fmus", *, tip=None, drives=None, name=None, q0=None, params=None,
           step=None, stop=None, trajectory_table=None, table_end="hold", fmi="both", force=False):
    """Writes the units and systems `robofmu export` writes (robot None: the embedded PUMA 560) into
    `out`, and returns {file stem: pathlib.Path} of every file written, e.g. paths["puma560_System"]."""
    written, notes = _robofmu.export(
        str(LIBRARY), out, task=task, table_end=table_end, fmi=fmi, force=force,
        **_given(robot=robot, tip=tip, drives=drives, name=name, q0=_vector(q0),
                 params=params, step=step, stop=stop, trajectory_table=trajectory_table))
    _warn(notes)
    return {Path(path).stem: Path(path) for path in written}


def _setting(variable, value):
    """`COMPONENT.VARIABLE=VALUE` as the master reads it; a float with all its digits."""
    text = str(value).lower() if isinstance(value, bool) else repr(value) if isinstance(value, float) else str(value)
    return f"{variable}={text}"


def simulate(ssp, set=None, stop=None, step=None, *, master="gauss-seidel", params=None, settle=None,
             strict=False):
    """Runs the system `ssp` (an .ssp, a folder holding SystemStructure.ssd, or the .ssd) as
    `robofmu simulate` does, with `set` ({"Rmrc.K[1]": 5.0, ...}) applied before initialization.
    Returns (a DataFrame of every communication point: time, then component.variable of every
    output, the summary `simulate --json` prints, as a dict). A run that stops early raises
    SimulationStopped, which holds both."""
    settings = [_setting(variable, value) for variable, value in (set or {}).items()]
    columns, values, summary, messages, failure = _robofmu.simulate(
        ssp, settings, master=master, strict=strict, **_given(stop=stop, step=step, params=params, settle=settle))
    _warn(messages)
    rows = np.frombuffer(values, dtype=np.float64).reshape(-1, len(columns))
    data = pd.DataFrame(rows, columns=columns, copy=True)
    summary = json.loads(summary)
    if failure is not None:
        raise SimulationStopped(f"the run stopped: {failure}", data, summary)
    return data, summary


def inspect(robot=None, q=None, *, tip=None, drives=None, task="pose", qd=None, qdd=None, tau=None,
            gravity=(0.0, 0.0, -9.81)):
    """The model of `robot` (None: the embedded PUMA 560) at joint positions `q` (qd, qdd, tau
    default to 0), as `robofmu inspect --q` prints it: M, C, g, rnea, aba, friction, armature, J,
    tip_pose, x, J_task, Jdot_qd as numpy arrays (J_task and Jdot_qd None where the task Jacobian is
    singular), and robot, joints, locked_joints, dof, task."""
    if q is None:
        raise ValueError("inspect needs q, the joint positions base to tip (rad or m)")
    text, messages = _robofmu.inspect(
        _vector(q), task=task, gravity=_vector(gravity),
        **_given(robot=robot, tip=tip, drives=drives, qd=_vector(qd), qdd=_vector(qdd), tau=_vector(tau)))
    _warn(messages)
    model = json.loads(text)
    return {key: np.array(value, dtype=np.float64) if key in ARRAYS and value is not None else value
            for key, value in model.items()}
