"""Independent oracle: the continuous-time RMRC + velocity PI + manipulator closed loop, from
Pinocchio's dynamics and scipy's solve_ivp; it does not call robofmu's math.

The robot comes from the URDF through Pinocchio, the loop is integrated with tight tolerances.
State (q, qd, xi):

    x~     = xd - x(q)                       (orientation rows wrapped to (-pi, pi])
    vd     = J(q)^+ (xd_dot + K x~) + (I - J^+ J) k0 (q_rest - q)    J the analytic task Jacobian
    tau    = (kp + gamma) (vd - qd) + (ki + alpha gamma) xi,   alpha = ki / kp (per joint)
    xi'    = vd - qd
    qdd    = aba(q, qd, tau - tau_f(qd)),   tau_f = viscous qd + coulomb tanh(qd / coulomb_width)

with the drive trains' armature in Pinocchio's `model.armature` and their friction tau_f
added here by hand. The drive trains are data, not read from a drive file here: the joints are
rigid unless they are given, e.g. as an exported system's plant has them (`system_drive_trains`).

`system_loop(ssp)` builds the reference of an exported system from the system alone: the robot
from its FMUs' resources (robot.urdf, export.json), every gain, start value and the trajectory
from its .ssv files (scripts/reference_closed_loop.py runs it).

A co-simulation with communication step h differs from this by O(h) (zero-order hold of
tau and vd, explicit Euler for xi).

`DrivenPlantReference` is the reference of the DrivenManipulator alone: the same plant and
drive, with vd held constant over each communication step, integrated interval by interval.
"""

import json
import tempfile
import xml.etree.ElementTree as ElementTree
import zipfile
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

TASK_DIMENSIONS = {"pose": 6, "position": 3, "planar-xy": 2, "planar-xz": 2, "planar-yz": 2}
PLANAR_TASK_ROWS = {"planar-xy": [0, 1], "planar-xz": [0, 2], "planar-yz": [1, 2]}
SHAPES = {"constant": 0, "circle": 1, "quintic": 2, "table": 3}


def wrap_angle(angle):
    """To (-pi, pi]."""
    return np.pi - (np.pi - np.asarray(angle)) % (2 * np.pi)


def rpy_rate_map(rpy):
    """E with omega = E(rpy) d(rpy)/dt, omega in the base frame, R = Rz(yaw) Ry(pitch) Rx(roll)."""
    _, pitch, yaw = rpy
    cp, sp, cy, sy = np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    # Columns: Rz Ry e_x (roll axis), Rz e_y (pitch axis), e_z (yaw axis).
    return np.array([[cy * cp, -sy, 0.0], [sy * cp, cy, 0.0], [-sp, 0.0, 1.0]])


def single_leaf_link(urdf):
    root = ElementTree.parse(urdf).getroot()
    # Direct children only: <transmission> and <gazebo> blocks hold <joint> elements too.
    links = {link.get("name") for link in root.findall("link")}
    parents = {joint.find("parent").get("link") for joint in root.findall("joint")}
    leaves = sorted(links - parents)
    if len(leaves) != 1:
        raise ValueError(f"{urdf} has leaves {leaves}: give the tip link")
    return leaves[0]


DRIVE_FIELDS = ("armature", "viscous", "coulomb", "coulomb_width")
RIGID = {"armature": 0.0, "viscous": 0.0, "coulomb": 0.0, "coulomb_width": 1.0}


def pinocchio_configuration(model, q):
    """Pinocchio's q of the joint angles q: continuous joints are (cos, sin) there."""
    q_pin = np.empty(model.nq)
    for joint in list(model.joints)[1:]:
        angle = q[joint.idx_v]
        if joint.nq == 2:
            q_pin[joint.idx_q : joint.idx_q + 2] = np.cos(angle), np.sin(angle)
        else:
            q_pin[joint.idx_q] = angle
    return q_pin


class RobotReference:
    """Chain root -> tip of a URDF in Pinocchio; off-chain joints locked at 0 (as robofmu does)."""

    def __init__(self, urdf, task, tip=None, gravity=(0.0, 0.0, -9.81), drives=None):
        """`drives`: {field of DRIVE_FIELDS: per-joint values}, e.g. system_drive_trains(ssp); a field
        left out, or drives None, takes RIGID's value: no motor, no friction."""
        if task not in TASK_DIMENSIONS:
            raise ValueError(f"unknown task {task!r}; one of {', '.join(TASK_DIMENSIONS)}")
        tip = tip or single_leaf_link(urdf)
        full = pin.buildModelFromUrdf(str(urdf))
        tip_frame = full.frames[full.getFrameId(tip, pin.FrameType.BODY)]
        if tip_frame.name != tip:
            raise ValueError(f"no link {tip!r} in {urdf}")
        chain = set()
        joint = tip_frame.parentJoint
        while joint != 0:
            chain.add(joint)
            joint = full.parents[joint]
        locked = [joint for joint in range(1, full.njoints) if joint not in chain]
        self.model = pin.buildReducedModel(full, locked, pin.neutral(full))
        self.model.gravity.linear = np.asarray(gravity, dtype=float)
        n = self.model.nv
        trains = {field: np.broadcast_to(np.asarray((drives or {}).get(field, RIGID[field]), dtype=float), (n,))
                  for field in DRIVE_FIELDS}
        self.model.armature = trains["armature"].copy()
        self.viscous, self.coulomb, self.coulomb_width = trains["viscous"], trains["coulomb"], trains["coulomb_width"]
        self.data = self.model.createData()
        self.tip_frame_id = self.model.getFrameId(tip, pin.FrameType.BODY)
        self.task = task
        self.dof = self.model.nv
        self.task_dimension = TASK_DIMENSIONS[task]
        self.name = ElementTree.parse(urdf).getroot().get("name")

    def pinocchio_q(self, q):
        return pinocchio_configuration(self.model, q)

    def task_coordinates_and_jacobian(self, q):
        """x(q) and the analytic task Jacobian dx/dq (m x n)."""
        model, data = self.model, self.data
        q_pin = self.pinocchio_q(q)
        pin.forwardKinematics(model, data, q_pin)
        pin.updateFramePlacements(model, data)
        jacobian = pin.computeFrameJacobian(model, data, q_pin, self.tip_frame_id, pin.LOCAL_WORLD_ALIGNED)
        placement = data.oMf[self.tip_frame_id]
        position = placement.translation.copy()
        if self.task == "position":
            return position, jacobian[:3].copy()
        if self.task in PLANAR_TASK_ROWS:
            rows = PLANAR_TASK_ROWS[self.task]
            return position[rows], jacobian[rows].copy()
        rpy = pin.rpy.matrixToRpy(placement.rotation)
        angular = np.linalg.solve(rpy_rate_map(rpy), jacobian[3:])
        return np.concatenate([position, rpy]), np.vstack([jacobian[:3], angular])

    def task_coordinates(self, q):
        return self.task_coordinates_and_jacobian(q)[0]

    def task_error(self, xd, x):
        error = np.asarray(xd) - x
        if self.task == "pose":
            error[3:] = wrap_angle(error[3:])
        return error

    def mass_matrix(self, q):
        return pin.crba(self.model, self.data, self.pinocchio_q(q)).copy()

    def friction(self, qd):
        return self.viscous * qd + self.coulomb * np.tanh(qd / self.coulomb_width)

    def friction_slope(self, qd):
        return self.viscous + self.coulomb / self.coulomb_width * (1.0 - np.tanh(qd / self.coulomb_width) ** 2)

    def forward_dynamics(self, q, qd, tau):
        """qdd for the drive torque tau, the friction taken off."""
        return pin.aba(self.model, self.data, self.pinocchio_q(q), qd, tau - self.friction(qd)).copy()


def quintic(u, duration):
    """s(u) = 10u^3 - 15u^4 + 6u^5 and its time derivatives for u = t / duration (flat outside [0, 1])."""
    inside = 0.0 < u < 1.0
    u = min(max(u, 0.0), 1.0)
    s = 10 * u**3 - 15 * u**4 + 6 * u**5
    s_dot = (30 * u**2 - 60 * u**3 + 30 * u**4) / duration if inside else 0.0
    s_ddot = (60 * u - 180 * u**2 + 120 * u**3) / duration**2 if inside else 0.0
    return s, s_dot, s_ddot


@dataclass(frozen=True)
class Table:
    """A table trajectory as the Trajectory FMU carries it (export.json): samples from time 0, the
    cubic spline through them (scipy's, zero end velocities when held, periodic when repeated)."""

    time: np.ndarray
    points: np.ndarray
    end: str

    @cached_property
    def spline(self):
        return CubicSpline(self.time, self.points, bc_type="clamped" if self.end == "hold" else "periodic")

    def __call__(self, elapsed):
        """xd, xd_dot, xd_ddot `elapsed` seconds after the start; at rest on the first sample before
        it, and on the last after a held table's end."""
        duration = self.time[-1]
        if self.end == "repeat" and elapsed > 0.0:
            elapsed %= duration
        elif not 0.0 < elapsed < duration:
            zero = np.zeros(self.points.shape[1])
            return self.spline(min(max(elapsed, 0.0), duration)), zero, zero.copy()
        return self.spline(elapsed), self.spline(elapsed, 1), self.spline(elapsed, 2)


@dataclass(frozen=True)
class Trajectory:
    """The Trajectory FMU's formulas: constant x0, a circle about x0 (its radius grown over `ramp`
    seconds by the quintic blend), a quintic x0 -> x1, or a table from t_start on."""

    shape: str
    x0: np.ndarray
    x1: np.ndarray | None = None
    radius: float = 0.0
    period: float = 1.0
    circle_axes: tuple = (1, 2)
    t_start: float = 0.0
    duration: float = 1.0
    ramp: float = 0.0
    table: Table | None = None

    def __call__(self, t):
        """xd, xd_dot, xd_ddot at time t."""
        m = len(self.x0)
        zero = np.zeros(m)
        if self.shape == "constant":
            return self.x0.copy(), zero, zero.copy()
        if self.shape == "circle":
            axis_a, axis_b = np.zeros(m), np.zeros(m)
            axis_a[self.circle_axes[0] - 1] = 1.0
            axis_b[self.circle_axes[1] - 1] = 1.0
            rate = 2 * np.pi / self.period
            moving = t >= self.t_start
            elapsed = t - self.t_start if moving else 0.0
            if self.ramp > 0:
                s, s_dot, s_ddot = quintic(elapsed / self.ramp, self.ramp)
            else:
                s, s_dot, s_ddot = 1.0, 0.0, 0.0
            rho, rho_dot, rho_ddot = self.radius * s, self.radius * s_dot, self.radius * s_ddot
            c, sn = np.cos(rate * elapsed), np.sin(rate * elapsed)
            radial, tangential = c * axis_a + sn * axis_b, -sn * axis_a + c * axis_b
            xd = self.x0 + rho * radial
            if not moving:
                return xd, zero, zero.copy()
            xd_dot = rho_dot * radial + rho * rate * tangential
            xd_ddot = (rho_ddot - rho * rate**2) * radial + 2 * rho_dot * rate * tangential
            return xd, xd_dot, xd_ddot
        if self.shape == "quintic":
            s, s_dot, s_ddot = quintic((t - self.t_start) / self.duration, self.duration)
            delta = self.x1 - self.x0
            return self.x0 + delta * s, delta * s_dot, delta * s_ddot
        if self.shape == "table":
            return self.table(t - self.t_start)
        raise ValueError(f"unknown shape {self.shape!r}; one of {', '.join(SHAPES)}")


@dataclass(frozen=True)
class Gains:
    """Drive gains per joint (scalars or arrays of n), the task gain K (m) and the null-space
    term's gain k0 and rest position q_rest (n; None: no null-space term)."""

    kp: float | np.ndarray
    ki: float | np.ndarray
    gamma: float | np.ndarray
    K: np.ndarray
    damping: float = 0.0
    k0: float = 0.0
    q_rest: np.ndarray | None = None

    @property
    def velocity_gain(self):
        return self.kp + self.gamma

    @property
    def integral_gain(self):
        return self.ki + self.ki / self.kp * self.gamma


@dataclass
class ReferenceResult:
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    xi: np.ndarray
    x: np.ndarray
    xd: np.ndarray
    x_err: np.ndarray
    vd: np.ndarray
    tau: np.ndarray

    @property
    def x_err_norm(self):
        return np.linalg.norm(self.x_err, axis=1)

    @property
    def z_norm(self):
        """|z| = |(x~, xi, v~)|, v~ = vd - qd: the state norm of the guarantee."""
        v_err = self.vd - self.qd
        return np.sqrt((self.x_err**2).sum(axis=1) + (self.xi**2).sum(axis=1) + (v_err**2).sum(axis=1))


class DrivenPlantReference:
    """M qdd + C qd + g = Kp (vd - qd) + Ki xi, xi' = vd - qd, with vd held over each step.

    Kp = kp + gamma, Ki = ki + alpha gamma (the drive's gains); the stiff drive needs an
    implicit method (Radau by default). Each communication interval is integrated on its own,
    so the kinks where vd jumps fall on interval ends.
    """

    def __init__(self, robot, velocity_gain, integral_gain):
        self.robot, self.velocity_gain, self.integral_gain = robot, velocity_gain, integral_gain

    def derivative(self, t, state, vd):
        n = self.robot.dof
        q, qd, xi = state[:n], state[n : 2 * n], state[2 * n :]
        tau = self.velocity_gain * (vd - qd) + self.integral_gain * xi
        return np.concatenate([qd, self.robot.forward_dynamics(q, qd, tau), vd - qd])

    def jacobian(self, t, state, vd):
        """Of the fast loop only (the C and g terms left out): enough for Radau's Newton steps."""
        n = self.robot.dof
        inverse_mass = np.linalg.inv(self.robot.mass_matrix(state[:n]))
        jacobian = np.zeros((3 * n, 3 * n))
        jacobian[:n, n : 2 * n] = np.eye(n)
        damping = self.velocity_gain + self.robot.friction_slope(state[n : 2 * n])
        jacobian[n : 2 * n, n : 2 * n] = -inverse_mass * damping
        jacobian[n : 2 * n, 2 * n :] = self.integral_gain * inverse_mass
        jacobian[2 * n :, n : 2 * n] = -np.eye(n)
        return jacobian

    def simulate(self, q0, qd0, vd_per_step, step, xi0=None, rtol=1e-11, atol=1e-13, method="Radau"):
        """States (q, qd, xi) at t = k step, k = 0..len(vd_per_step); vd_per_step[k] acts on [t_k, t_k+1]."""
        n = self.robot.dof
        xi0 = np.zeros(n) if xi0 is None else np.asarray(xi0, dtype=float)
        state = np.concatenate([np.asarray(q0, dtype=float), np.asarray(qd0, dtype=float), xi0])
        states = [state]
        for k, vd in enumerate(np.asarray(vd_per_step, dtype=float)):
            solution = solve_ivp(
                self.derivative, (k * step, (k + 1) * step), state, method=method, args=(vd,), rtol=rtol,
                atol=atol, jac=lambda t, y, vd=vd: self.jacobian(t, y, vd),
            )
            if not solution.success:
                raise RuntimeError(f"solve_ivp failed on step {k}: {solution.message}")
            state = solution.y[:, -1]
            states.append(state)
        states = np.array(states)
        return states[:, :n], states[:, n : 2 * n], states[:, 2 * n :]


def pseudoinverse(jacobian, damping):
    """J^T (J J^T + damping^2 I)^-1; damping 0 is the exact right pseudoinverse."""
    gram = jacobian @ jacobian.T + damping**2 * np.eye(jacobian.shape[0])
    return jacobian.T @ np.linalg.inv(gram)


class ClosedLoop:
    def __init__(self, robot, gains, trajectory):
        self.robot, self.gains, self.trajectory = robot, gains, trajectory

    def signals(self, t, state):
        """x, xd, x~, vd, tau at (t, state)."""
        n = self.robot.dof
        q, qd, xi = state[:n], state[n : 2 * n], state[2 * n :]
        xd, xd_dot, _ = self.trajectory(t)
        x, jacobian = self.robot.task_coordinates_and_jacobian(q)
        x_err = self.robot.task_error(xd, x)
        inverse = pseudoinverse(jacobian, self.gains.damping)
        vd = inverse @ (xd_dot + self.gains.K * x_err)
        if self.gains.k0 > 0:
            rest_motion = self.gains.k0 * (self.gains.q_rest - q)
            vd += rest_motion - inverse @ (jacobian @ rest_motion)
        tau = self.gains.velocity_gain * (vd - qd) + self.gains.integral_gain * xi
        return x, xd, x_err, vd, tau

    def derivative(self, t, state):
        n = self.robot.dof
        q, qd = state[:n], state[n : 2 * n]
        _, _, _, vd, tau = self.signals(t, state)
        return np.concatenate([qd, self.robot.forward_dynamics(q, qd, tau), vd - qd])

    def simulate(self, q0, t_eval, qd0=None, xi0=None, rtol=1e-10, atol=1e-12, method="Radau"):
        """Integrate from t_eval[0] and sample every signal at t_eval."""
        n = self.robot.dof
        qd0 = np.zeros(n) if qd0 is None else np.asarray(qd0, dtype=float)
        xi0 = np.zeros(n) if xi0 is None else np.asarray(xi0, dtype=float)
        state0 = np.concatenate([np.asarray(q0, dtype=float), qd0, xi0])
        t_eval = np.asarray(t_eval, dtype=float)
        solution = solve_ivp(
            self.derivative, (t_eval[0], t_eval[-1]), state0, method=method, t_eval=t_eval, rtol=rtol, atol=atol
        )
        if not solution.success:
            raise RuntimeError(f"solve_ivp failed: {solution.message}")
        states = solution.y.T
        columns = list(zip(*(self.signals(t, state) for t, state in zip(t_eval, states))))
        x, xd, x_err, vd, tau = (np.array(column) for column in columns)
        q, qd, xi = states[:, :n], states[:, n : 2 * n], states[:, 2 * n :]
        return ReferenceResult(t=t_eval, q=q, qd=qd, xi=xi, x=x, xd=xd, x_err=x_err, vd=vd, tau=tau)


def read_system_values(ssp_path):
    """{component: {"unit": robofmu unit kind, "settings": export.json, "values": {name: value}, "urdf": text}}."""
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    out = {}
    with zipfile.ZipFile(ssp_path) as archive:
        root = ElementTree.fromstring(archive.read("SystemStructure.ssd"))
        for component in root.findall("ssd:System/ssd:Elements/ssd:Component", ns):
            with zipfile.ZipFile(archive.open(component.get("source"))) as fmu:
                settings = json.loads(fmu.read("resources/export.json"))
                urdf = fmu.read("resources/robot.urdf").decode()
            values = {}
            for binding in component.findall("ssd:ParameterBindings/ssd:ParameterBinding", ns):
                ssv = ElementTree.fromstring(archive.read(binding.get("source")))
                for parameter in ssv.iter("{http://ssp-standard.org/SSP1/SystemStructureParameterValues}Parameter"):
                    typed = parameter[0]
                    text = typed.get("value")
                    kind = typed.tag.split("}")[1]
                    values[parameter.get("name")] = {"Real": float, "Integer": int}.get(kind, lambda v: v == "true")(
                        text.replace("INF", "inf"))
            out[component.get("name")] = {"unit": settings["unit"], "settings": settings, "values": values,
                                          "urdf": urdf}
    return out


def vector(values, name):
    """values["name[1]"], values["name[2]"], ... as an array."""
    return np.array([values[f"{name}[{i}]"] for i in range(1, 1 + sum(1 for k in values if k.startswith(name + "[")))])


def units(ssp_path, settings=None):
    """{robofmu unit kind: read_system_values' entry} of a system `robofmu export` wrote, with
    `settings` ({"COMPONENT.VARIABLE": value}) applied as `robofmu simulate --set` does."""
    components = read_system_values(ssp_path)
    for key, value in (settings or {}).items():
        name, variable = key.split(".", 1)
        components[name]["values"][variable] = value
    return {c["unit"]: c for c in components.values()}


def plant(by_unit):
    return by_unit.get("Manipulator") or by_unit["DrivenManipulator"]


def system_drive_trains(ssp_path):
    """{field of DRIVE_FIELDS: per-joint array}: the drive trains of the system's plant, as its .ssv gives them."""
    values = plant(units(ssp_path))["values"]
    return {field: vector(values, field) for field in DRIVE_FIELDS}


def plant_robot(by_unit):
    """The RobotReference of the plant: its URDF, tip, task, gravity and drive trains."""
    unit = plant(by_unit)
    with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as file:
        file.write(unit["urdf"])
    values = unit["values"]
    try:
        return RobotReference(file.name, unit["settings"]["task"], tip=unit["settings"]["tip"],
                              gravity=vector(values, "gravity"),
                              drives={field: vector(values, field) for field in DRIVE_FIELDS})
    finally:
        Path(file.name).unlink()


def system_robot(ssp_path):
    """The RobotReference of the plant of a system `robofmu export` wrote, from the system alone."""
    return plant_robot(units(ssp_path))


@dataclass
class SystemLoop:
    """The continuous loop of an exported system, with the system's own start state."""

    robot: RobotReference
    gains: Gains
    trajectory: Trajectory
    q0: np.ndarray
    qd0: np.ndarray
    xi0: np.ndarray

    def simulate(self, t_eval, rtol=1e-10, atol=1e-12):
        loop = ClosedLoop(self.robot, self.gains, self.trajectory)
        return loop.simulate(self.q0, t_eval, qd0=self.qd0, xi0=self.xi0, rtol=rtol, atol=atol)


def exported_table(settings):
    """The Table of a Trajectory FMU's export.json, or None when it was exported without one."""
    trajectory = settings["parameters"]["trajectory"]
    if trajectory["shape"] != "table":
        return None
    return Table(time=np.array(trajectory["time"], dtype=float), points=np.array(trajectory["points"], dtype=float),
                 end=trajectory["end"])


def system_loop(ssp_path, settings=None):
    """The reference of a system `robofmu export` wrote (_System or _DrivenSystem), from the system
    alone; `settings` ({"COMPONENT.VARIABLE": value}) change values as `robofmu simulate --set` does."""
    by_unit = units(ssp_path, settings)
    start = plant(by_unit)["values"]
    drive = (by_unit.get("PiDrive") or by_unit["DrivenManipulator"])["values"]
    rmrc, trajectory = by_unit["Rmrc"]["values"], by_unit["Trajectory"]["values"]
    shapes = {value: name for name, value in SHAPES.items()}
    path = Trajectory(
        shape=shapes[trajectory["shape"]], x0=vector(trajectory, "x0"), x1=vector(trajectory, "x1"),
        radius=trajectory["radius"], period=trajectory["period"],
        circle_axes=(trajectory["circle_axis1"], trajectory["circle_axis2"]), t_start=trajectory["t_start"],
        duration=trajectory["duration"], ramp=trajectory["ramp"],
        table=exported_table(by_unit["Trajectory"]["settings"]),
    )
    gains = Gains(kp=vector(drive, "kp"), ki=vector(drive, "ki"), gamma=vector(drive, "gamma"), K=vector(rmrc, "K"),
                  damping=rmrc["damping"], k0=rmrc["k0"], q_rest=vector(rmrc, "q_rest"))
    return SystemLoop(robot=plant_robot(by_unit), gains=gains, trajectory=path, q0=vector(start, "q0"),
                      qd0=vector(start, "qd0"), xi0=vector(drive, "xi0"))
