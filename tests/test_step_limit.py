"""The co-simulation step limit h* = 2 lambda_min{M} / (kp + gamma), checked on the separate PiDrive + Manipulator pair.

With the PI torque held over a communication step h, the fast velocity mode of an arm holding
a configuration behaves like v~(k+1) = (I - h M^-1 Kp) v~(k), Kp = kp + gamma:
    Gauss-Seidel master: stable iff h < h* = 2 lambda_min{M(q)} / (kp + gamma),
    Jacobi master (one more step of delay, v~(k+1) = v~(k) - h M^-1 Kp v~(k-1)):
                         stable iff h < h* =   lambda_min{M(q)} / (kp + gamma).
The integral term shifts the limit slightly: with xi(k+1) = xi(k) + h v~(k) and Ki = alpha Kp
the exact boundary of the linearised loop moves by about +-h* alpha / 2 (0.25 % here); the
tests compute it from the same matrices and compare the bisection with both.

The arm holds q0 in the exported System (robofmu_scripts.fmpy_master, the fmpy master): a constant
trajectory at x(q0), K = 1e-6 1/s (Rmrc refuses K = 0) and no null-space term, so vd ~ 0.
lambda_min{M} (with the drive trains' armature) comes from `robofmu inspect` at q0. The
formula is for the drive loop alone: the plant's friction is switched off (within the
Coulomb smoothing width it is a stiff damper, which moves the limit).
"""

import numpy as np
import pytest

from conftest import ROBOTS_DIR, loop_settings
from robofmu_scripts import fmpy_master, reference

ZERO_GRAVITY = [0.0, 0.0, 0.0]
CASES = {
    # lambda_min{M} = 0.0944 kg m^2 at q0: h* ~ 1 ms (Gauss-Seidel) for kp + gamma = 190.
    "cicese_2dof": {
        "task": "planar-xz", "q0": [0.3, 1.2], "gains": {"kp": 20.0, "ki": 100.0, "gamma": 170.0},
        "gravity": None,
    },
    # lambda_min{M} = 0.171 kg m^2 (a wrist motor's armature): h* ~ 1 ms for kp + gamma = 340.
    # Without xi0 the drive lets the arm sag under gravity: zero gravity.
    "puma560": {
        "task": "position", "q0": [0.0, 0.8, -2.8, 0.2, -0.7, 0.3],
        "gains": {"kp": 40.0, "ki": 400.0, "gamma": 300.0}, "gravity": ZERO_GRAVITY,
    },
}
MASTERS = {"gauss-seidel": 2.0, "jacobi": 1.0}  # h* = factor lambda_min{M} / (kp + gamma)
STEPS = 600


@pytest.fixture(scope="module")
def systems(exported):
    return {robot: exported(robot, case["task"]).systems["System"] for robot, case in CASES.items()}


@pytest.fixture(scope="module")
def mass_matrices(inspect):
    return {
        robot: np.array(inspect(ROBOTS_DIR / f"{robot}.urdf", case["q0"], task=case["task"])["M"])
        for robot, case in CASES.items()
    }


def drive_gains(gains):
    kp, ki, gamma = gains["kp"], gains["ki"], gains["gamma"]
    return kp + gamma, ki + ki / kp * gamma


def notes_limit(mass, gains, master):
    return MASTERS[master] * np.linalg.eigvalsh(mass)[0] / drive_gains(gains)[0]


def linearised_limit(mass, gains, master):
    """The largest h with spectral radius <= 1 of the sampled loop at rest (vd = 0, C = 0, g const).

    Gauss-Seidel, state (v~_k, xi_k):  v~+ = v~ - h M^-1 (Kp v~ + Ki xi),  xi+ = xi + h v~.
    Jacobi, state (v~_k, v~_k-1, xi_k): the drive's torque uses the velocity of the step before,
    v~+ = v~ - h M^-1 (Kp v~_k-1 + Ki xi),  xi+ = xi + h v~.
    """
    n = len(mass)
    velocity_gain, integral_gain = drive_gains(gains)
    inverse, identity, zero = np.linalg.inv(mass), np.eye(n), np.zeros((n, n))

    def radius(h):
        if master == "gauss-seidel":
            loop = np.block(
                [[identity - h * velocity_gain * inverse, -h * integral_gain * inverse], [h * identity, identity]]
            )
        else:
            loop = np.block(
                [
                    [identity, -h * velocity_gain * inverse, -h * integral_gain * inverse],
                    [identity, zero, zero],
                    [h * identity, zero, identity],
                ]
            )
        return np.abs(np.linalg.eigvals(loop)).max()

    low, high = 0.5 * notes_limit(mass, gains, master), 1.5 * notes_limit(mass, gains, master)
    for _ in range(60):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if radius(middle) <= 1.0 else (low, middle)
    return low


def hold(system, robot, step, master, gravity, qd0):
    """v~ = vd - qd of the loop holding q0 for STEPS steps; None when the plant's state stopped being finite."""
    case = CASES[robot]
    x0 = reference.RobotReference(ROBOTS_DIR / f"{robot}.urdf", case["task"]).task_coordinates(np.array(case["q0"]))
    settings = loop_settings(
        "System", q0=case["q0"], qd0=np.full(len(case["q0"]), qd0), gravity=gravity, xi0=0.0, K=1e-6, damping=0.0,
        trajectory={"shape": 0, "x0": x0}, friction=0.0, k0=0.0, **case["gains"],
    )
    result = fmpy_master.run(system, step=step, stop=STEPS * step, master=master, settings=settings)
    if result.failure is not None:
        assert "diverged" in str(result.failure), result.failure
        return None
    return result.role("velocity_error")


def is_unstable(v_err):
    """Whether the fast velocity mode grows: |v~(k+1) - v~(k)| (the fast mode, the slow ones hardly
    change over a step) grows 1000-fold, or is larger over the last quarter than over the second.
    The 1000-fold test catches a growth that the nonlinear dynamics later turn into a large bounded
    swing (seen with gravity just past the limit)."""
    if v_err is None or not np.all(np.isfinite(v_err)):
        return True
    change = np.linalg.norm(np.diff(v_err, axis=0), axis=1)
    if change.max() > 1e3 * change[:10].max():
        return True
    quarter = len(change) // 4
    return change[3 * quarter :].max() > change[quarter : 2 * quarter].max()


@pytest.mark.parametrize("master", list(MASTERS))
@pytest.mark.parametrize("robot", list(CASES))
def test_stable_below_and_unstable_above_the_predicted_limit(systems, mass_matrices, robot, master):
    """At 0.9 h* and 1.1 h*, with the robot's gravity (CICESE: the drive holds the arm)."""
    case = CASES[robot]
    limit = notes_limit(mass_matrices[robot], case["gains"], master)
    below = hold(systems[robot], robot, 0.9 * limit, master, case["gravity"], qd0=1e-3)
    above = hold(systems[robot], robot, 1.1 * limit, master, case["gravity"], qd0=1e-3)
    assert not is_unstable(below), f"{robot} {master}: unstable at 0.9 h* = {0.9 * limit:.4e} s"
    change = np.linalg.norm(np.diff(below, axis=0), axis=1)
    decay = change[-50:].max() / change[:10].max()
    # What is left is the slow motion (the sag under gravity while the integral fills up).
    assert decay < 0.05, f"{robot} {master}: the fast mode at 0.9 h* decayed only by {decay:.2e}"
    assert is_unstable(above), f"{robot} {master}: stable at 1.1 h* = {1.1 * limit:.4e} s"


@pytest.mark.parametrize("master", list(MASTERS))
@pytest.mark.parametrize("robot", list(CASES))
def test_bisected_limit_matches_the_prediction(systems, mass_matrices, robot, master):
    """Bisection in [0.9 h*, 1.1 h*] to 0.02 %, in zero gravity from a small velocity error (the
    loop stays linear): within 1 % of the formula, within 0.1 % of the linearised loop."""
    case = CASES[robot]
    predicted = notes_limit(mass_matrices[robot], case["gains"], master)
    exact = linearised_limit(mass_matrices[robot], case["gains"], master)
    low, high = 0.9 * predicted, 1.1 * predicted
    for _ in range(10):
        middle = 0.5 * (low + high)
        unstable = is_unstable(hold(systems[robot], robot, middle, master, ZERO_GRAVITY, qd0=1e-6))
        low, high = (low, middle) if unstable else (middle, high)
    measured = 0.5 * (low + high)
    report = (
        f"{robot} {master}: lambda_min{{M}} = {np.linalg.eigvalsh(mass_matrices[robot])[0]:.6g}, "
        f"h* (formula) = {predicted:.6e} s, linearised with the integral term {exact:.6e} s, "
        f"bisection {measured:.6e} s ({measured / predicted - 1:+.3%} vs the formula, {measured / exact - 1:+.3%})"
    )
    print(report)
    assert abs(measured / predicted - 1) < 0.01, report
    assert abs(measured / exact - 1) < 0.001, report
