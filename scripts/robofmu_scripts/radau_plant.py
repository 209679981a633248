"""The closed loop of an exported System with its Manipulator swapped for a Radau reference of the
same plant: the Trajectory, Rmrc and PiDrive FMUs run in fmpy, stepped in the Gauss-Seidel order
`robofmu simulate` uses, and the plant (M(q) + diag(armature)) qdd + C qd + g + tau_f(qd) = tau,
from the system's own URDF, gravity and drive trains (Pinocchio), integrates each communication
step with tau held, by scipy's Radau with tight tolerances. So the two runs differ only in how the
plant integrates: the oracle of the Manipulator's integrator over a whole run.
"""

import tempfile
import zipfile
from pathlib import Path

import numpy as np
from lxml import etree
from scipy.integrate import solve_ivp

from robofmu_scripts import fmpy_master, reference

CONTROLLER = ("Trajectory", "Rmrc", "PiDrive")


class RadauPlant:
    """The plant of `robot` (a reference.RobotReference), state (q, qd), tau held per step."""

    def __init__(self, robot, q0, qd0, rtol=1e-9, atol=1e-12):
        self.robot, self.rtol, self.atol = robot, rtol, atol
        self.state = np.concatenate([np.asarray(q0, dtype=float), np.asarray(qd0, dtype=float)])

    @property
    def q(self):
        return self.state[: self.robot.dof]

    @property
    def qd(self):
        return self.state[self.robot.dof :]

    def derivative(self, t, state, tau):
        n = self.robot.dof
        return np.concatenate([state[n:], self.robot.forward_dynamics(state[:n], state[n:], tau)])

    def jacobian(self, t, state, tau):
        """Of the friction's damping only (C and g left out): enough for Radau's Newton steps."""
        n = self.robot.dof
        jacobian = np.zeros((2 * n, 2 * n))
        jacobian[:n, n:] = np.eye(n)
        damping = self.robot.friction_slope(state[n:])
        jacobian[n:, n:] = -np.linalg.inv(self.robot.mass_matrix(state[:n])) * damping
        return jacobian

    def step(self, t, h, tau):
        solution = solve_ivp(self.derivative, (t, t + h), self.state, method="Radau", args=(tau,), rtol=self.rtol,
                             atol=self.atol, jac=self.jacobian)
        if not solution.success:
            raise RuntimeError(f"Radau failed on the step from t = {t}: {solution.message}")
        self.state = solution.y[:, -1]


def run(system_path, stop, step=None):
    """(t, q) of the System `system_path` at every communication point up to `stop`, with the
    Radau plant in place of its Manipulator."""
    by_unit = reference.units(system_path)
    plant_values = by_unit["Manipulator"]["values"]
    plant = RadauPlant(reference.plant_robot(by_unit), reference.vector(plant_values, "q0"),
                       reference.vector(plant_values, "qd0"))
    n = plant.robot.dof
    with tempfile.TemporaryDirectory(prefix="radau_plant_") as work_dir, zipfile.ZipFile(system_path) as archive:
        root = etree.fromstring(archive.read("SystemStructure.ssd"))
        step = step or next(float(a.get("baseStepSize")) for a in root.iter(fmpy_master.FIXED_STEP))
        archive.extractall(Path(work_dir) / "system")
        units = {}
        try:
            for element in root.iter(f"{fmpy_master.SSD}Component"):
                unit = next((u for u in CONTROLLER if element.get("source").endswith(f"_{u}.fmu")), None)
                if unit is None:
                    continue
                component = fmpy_master.Component(element.get("name"), Path(work_dir) / "system" / element.get("source"),
                                                  work_dir)
                units[unit] = component
                for binding in element.iter(f"{fmpy_master.SSD}ParameterBinding"):
                    for parameter in etree.fromstring(archive.read(binding.get("source"))).iter(
                            f"{fmpy_master.SSV}Parameter"):
                        component.set(parameter.get("name"), parameter[0].get("value"))
            return co_simulate(units, plant, n, step, stop)
        finally:
            for component in units.values():
                component.close()


def co_simulate(units, plant, n, step, stop):
    trajectory, rmrc, drive = units["Trajectory"], units["Rmrc"], units["PiDrive"]
    m = len([v for v in rmrc.variables if v.startswith("xd[")])

    def names(prefix, count):
        return [f"{prefix}[{i}]" for i in range(1, count + 1)]

    xd, xd_dot = trajectory.references(names("xd", m)), trajectory.references(names("xd_dot", m))
    rmrc_q, rmrc_xd, rmrc_xd_dot = (rmrc.references(names(p, c)) for p, c in (("q", n), ("xd", m), ("xd_dot", m)))
    rmrc_vd = rmrc.references(names("vd", n))
    drive_vd, drive_qd, drive_tau = (drive.references(names(p, n)) for p in ("vd", "qd", "tau"))
    for component in units.values():
        component.slave.setupExperiment(startTime=0.0, stopTime=stop)
        component.slave.enterInitializationMode()
        component.slave.exitInitializationMode()
        component.initialized = True
    steps = max(1, int(np.ceil(stop / step - 1e-9)))
    times, positions = [], []
    for k in range(steps + 1):
        t = k * step
        rmrc.slave.setReal(rmrc_q, list(plant.q))
        rmrc.slave.setReal(rmrc_xd, trajectory.slave.getReal(xd))
        rmrc.slave.setReal(rmrc_xd_dot, trajectory.slave.getReal(xd_dot))
        drive.slave.setReal(drive_vd, rmrc.slave.getReal(rmrc_vd))
        drive.slave.setReal(drive_qd, list(plant.qd))
        tau = np.array(drive.slave.getReal(drive_tau))
        times.append(t)
        positions.append(plant.q.copy())
        if k == steps:
            break
        for component in units.values():
            component.slave.doStep(t, step)
        plant.step(t, step, tau)
    return np.array(times), np.array(positions)
