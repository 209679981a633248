"""The DrivenManipulator (the plant with its PI drive inside, L-stable ROS2) under fmpy.

Against an independent stiff reference: Pinocchio's aba and scipy's Radau with tight
tolerances integrate
    M(q) qdd + C(q, qd) qd + g(q) = Kp (vd - qd) + Ki xi,   xi' = vd - qd,
    Kp = kp + gamma, Ki = ki + (ki / kp) gamma,
with vd held over each communication step, interval by interval. ROS2 is second order: the
error shrinks like max_step^2 in fixed steps, and error control keeps it at least as small as the
fixed 0.1 ms steps the unit took before, with fewer steps. At gamma = 1e7 and a 1 ms communication step the unit stays
accurate and qd follows vd, where the separate PiDrive + Manipulator pair (torque held over
the step, stable only for h < 2 lambda_min{M} / (kp + gamma)) blows up.
"""

import subprocess

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import ROBOTS_DIR, loop_settings
from robofmu_scripts import fmpy_master, reference

ROBOTS = {"cicese_2dof": "planar-xz", "puma560": "position", "ur5": "pose"}
Q0 = {
    "cicese_2dof": [0.3, 1.2],
    "puma560": [0.0, 0.8, -2.8, 0.2, -0.7, 0.3],
}
# The closed loop of the z test: a CICESE circle about x(q0) + 1 cm, without a ramp.
CLOSED_LOOP_OFFSET = [0.01, -0.01]
CLOSED_LOOP_CIRCLE = {"shape": "circle", "radius": 0.05, "period": 2.0, "circle_axes": (1, 2)}


def circle_about(q0, offset, radius, period):
    """The CICESE circle about x(q0) + offset as Trajectory FMU parameters, and as the reference's."""
    robot = reference.RobotReference(ROBOTS_DIR / "cicese_2dof.urdf", "planar-xz")
    x0 = robot.task_coordinates(np.array(q0)) + np.array(offset)
    parameters = {"shape": 1, "x0": x0, "radius": radius, "period": period, "circle_axis1": 1, "circle_axis2": 2,
                  "ramp": 0.0}
    return parameters, reference.Trajectory(shape="circle", x0=x0, radius=radius, period=period)


def held_velocity(n, step, steps, amplitude=0.5, period=0.4):
    """vd_k for k = 0..steps-1: a sinusoid per joint (phase = joint index), sampled at t_k."""
    t = step * np.arange(steps)[:, None]
    return amplitude * np.sin(2 * np.pi * t / period + np.arange(n)[None, :])


def run_driven_manipulator(open_fmu, unzip_dir, q0, vd_per_step, step, kp, ki, gamma, max_step=None,
                           tolerance=None):
    """(q, qd, xi) at every communication point: vd_per_step[k] is set before the step from t_k;
    the same gains on every joint, starting from rest with xi = 0. `tolerance` 0: fixed steps."""
    unit = open_fmu(unzip_dir)
    start = dict(zip(unit.vector_names("q0"), q0)) | dict.fromkeys(unit.vector_names("xi0"), 0.0)
    start |= dict.fromkeys(unit.vector_names("qd0"), 0.0)
    for name, value in (("kp", kp), ("ki", ki), ("gamma", gamma)):
        start |= dict.fromkeys(unit.vector_names(name), value)
    if max_step is not None:
        start["max_step"] = max_step
    if tolerance is not None:
        start["tolerance"] = tolerance
    unit.initialize(start)
    vd_names = unit.vector_names("vd")
    states = [[unit.get("q"), unit.get("qd"), unit.get("xi")]]
    for vd in vd_per_step:
        unit.set(dict(zip(vd_names, vd)))
        unit.step(step)
        states.append([unit.get("q"), unit.get("qd"), unit.get("xi")])
    assert not [message for message in unit.messages if message[0] >= 3], unit.messages
    q, qd, xi = (np.array(part) for part in zip(*states))
    return q, qd, xi


def drive_gains(kp, ki, gamma):
    return kp + gamma, ki + ki / kp * gamma


def exported_robot(exported, robot):
    """The reference of the robot's exported plant: its URDF, gravity and drive trains."""
    return reference.system_robot(exported(robot, ROBOTS[robot]).systems["DrivenSystem"])


def z_norm(result):
    """|z| = |(x~, xi, v~)| of a run of the fmpy master."""
    parts = [result.role(role) for role in ("task_error", "drive_integral", "velocity_error")]
    return np.linalg.norm(np.hstack(parts), axis=1)


@pytest.mark.parametrize("robot", list(ROBOTS))
def test_fmpy_and_robofmu_validate_find_no_problem(exported_driven_manipulator, robofmu, robot):
    path = exported_driven_manipulator(robot, ROBOTS[robot])
    problems = validate_fmu(str(path))
    assert problems == [], f"{path.name}:\n" + "\n".join(problems)
    result = subprocess.run([str(robofmu), "validate", str(path)], capture_output=True, text=True)
    assert result.returncode == 0, f"robofmu validate {path.name}:\n{result.stdout}{result.stderr}"


@pytest.mark.parametrize(
    "robot, kp, ki, gamma, step, steps, max_steps",
    [
        # Kp / lambda_min{M} ~ 330 1/s: max_step lambda from 0.16 down to 0.04.
        ("cicese_2dof", 10.0, 20.0, 20.0, 0.01, 50, (5e-4, 2.5e-4, 1.25e-4)),
        # A weak drive on the PUMA 560 (it sags under gravity): the plant dynamics dominate.
        ("puma560", 1.0, 4.0, 2.0, 0.01, 30, (1e-3, 5e-4, 2.5e-4)),
    ],
)
def test_matches_the_stiff_reference_with_second_order_error(
    exported, exported_driven_manipulator, extracted_fmu, open_fmu, robot, kp, ki, gamma, step, steps, max_steps
):
    unzip_dir = extracted_fmu(exported_driven_manipulator(robot, ROBOTS[robot]))
    robot_model = exported_robot(exported, robot)
    n, q0 = robot_model.dof, np.array(Q0[robot])
    vd = held_velocity(n, step, steps)
    expected = reference.DrivenPlantReference(robot_model, *drive_gains(kp, ki, gamma)).simulate(
        q0, np.zeros(n), vd, step, rtol=1e-11, atol=1e-13
    )
    errors = []
    for max_step in max_steps:
        actual = run_driven_manipulator(open_fmu, unzip_dir, q0, vd, step, kp, ki, gamma, max_step, tolerance=0.0)
        errors.append(max(np.abs(a - e).max() for a, e in zip(actual, expected)))
    ratios = [coarse / fine for coarse, fine in zip(errors, errors[1:])]
    # Halving max_step divides a second-order error by ~4 (3.4 at the coarse end, pre-asymptotic).
    assert all(3.0 < ratio < 4.8 for ratio in ratios), f"errors {errors} for max_step {max_steps}: ratios {ratios}"
    # vd swings by +-0.5 rad/s from step to step.
    assert errors[-1] < 2e-4, f"errors {errors} (rad, rad/s) for max_step {max_steps}"


@pytest.mark.parametrize("robot, steps", [("cicese_2dof", 100), ("puma560", 50)])
def test_gamma_1e7_at_1ms_stays_stable_and_accurate(exported, exported_driven_manipulator, extracted_fmu, open_fmu,
                                                    robot, steps):
    """Kp / lambda_min{M} ~ 1e8 (CICESE) and 2.5e11 (PUMA wrist) 1/s: max_step lambda ~ 1e4..1e7."""
    kp, ki, gamma, step = 20.0, 100.0, 1e7, 1e-3
    unzip_dir = extracted_fmu(exported_driven_manipulator(robot, ROBOTS[robot]))
    robot_model = exported_robot(exported, robot)
    n, q0 = robot_model.dof, np.array(Q0[robot])
    vd = held_velocity(n, step, steps)
    q, qd, xi = run_driven_manipulator(open_fmu, unzip_dir, q0, vd, step, kp, ki, gamma)
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(qd)) and np.all(np.isfinite(xi))
    # qd follows the held vd within a step: the velocity error left at the end of each step.
    lag = np.abs(qd[1:] - vd).max()
    assert lag < 1e-5 * np.abs(vd).max(), f"max |qd(t_k+1) - vd_k| = {lag:.3e} rad/s"
    expected = reference.DrivenPlantReference(robot_model, *drive_gains(kp, ki, gamma)).simulate(
        q0, np.zeros(n), vd, step, rtol=1e-9, atol=1e-12
    )
    for name, actual, reference_value in zip(("q", "qd", "xi"), (q, qd, xi), expected):
        error = np.abs(actual - reference_value).max()
        assert error < 1e-7, f"{robot}: max |{name} - {name}_reference| = {error:.3e}"


def test_separate_pair_diverges_where_the_driven_manipulator_tracks(exported):
    """The same closed loop (CICESE circle, gamma = 1e7, h = 1 ms) in both systems (the fmpy master)."""
    systems = exported("cicese_2dof", "planar-xz").systems
    circle, _ = circle_about(Q0["cicese_2dof"], [0.0, 0.0], radius=0.05, period=2.0)
    loop = {"q0": Q0["cicese_2dof"], "qd0": 0.0, "xi0": 0.0, "kp": 20.0, "ki": 100.0, "gamma": 1e7, "K": 10.0,
            "damping": 0.0, "trajectory": circle}
    driven = fmpy_master.run(systems["DrivenSystem"], step=1e-3, stop=1.0,
                             settings=loop_settings("DrivenSystem", **loop))
    assert driven.failure is None, driven.failure
    # The circle starts 0.05 m away; K = 10 1/s closes it while qd follows the held vd.
    assert np.linalg.norm(driven.role("task_error"), axis=1)[driven.t >= 0.7].max() < 1e-4
    qd = np.column_stack([driven.column(f"DrivenManipulator.qd[{i}]") for i in (1, 2)])
    vd = np.column_stack([driven.column(f"Rmrc.vd[{i}]") for i in (1, 2)])
    lag = np.abs(qd[1:] - vd[:-1]).max()
    assert lag < 1e-5, f"max |qd(t_k+1) - vd(t_k)| = {lag:.3e} rad/s"

    # Kp h / lambda_min{M} ~ 1e5: |v~| grows by ~1e5 per step until the plant's state is not finite.
    separate = fmpy_master.run(systems["System"], step=1e-3, stop=1.0, settings=loop_settings("System", **loop))
    assert separate.failure is not None and "diverged" in str(separate.failure), separate.failure
    assert separate.failure.t < 0.1, f"the separate pair failed only at t = {separate.failure.t} s"


@pytest.fixture(scope="module")
def continuous_closed_loop():
    """The continuous RMRC + PI + plant loop (Pinocchio, Radau) on a 10 ms grid over 2 s."""
    robot_model = reference.RobotReference(ROBOTS_DIR / "cicese_2dof.urdf", "planar-xz")
    gains = reference.Gains(kp=10.0, ki=100.0, gamma=20.0, K=np.full(2, 10.0))
    _, trajectory = circle_about(Q0["cicese_2dof"], CLOSED_LOOP_OFFSET, radius=0.05, period=2.0)
    loop = reference.ClosedLoop(robot_model, gains, trajectory)
    return gains, loop.simulate(Q0["cicese_2dof"], np.arange(201) * 0.01)


@pytest.mark.parametrize("master", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("kind", ["System", "DrivenSystem"])
def test_recorded_state_z_converges_to_the_continuous_loop(exported, continuous_closed_loop, kind, master):
    """x~, xi and |z| of both systems (both masters) approach the continuous loop as O(h): the drive's xi
    read from the FMU is the same integral of v~ as the reference's."""
    system = exported("cicese_2dof", "planar-xz").systems[kind]
    gains, expected = continuous_closed_loop
    circle, _ = circle_about(Q0["cicese_2dof"], CLOSED_LOOP_OFFSET, radius=0.05, period=2.0)
    settings = loop_settings(kind, q0=Q0["cicese_2dof"], qd0=0.0, xi0=0.0, kp=gains.kp, ki=gains.ki,
                             gamma=gains.gamma, K=gains.K, damping=0.0, trajectory=circle)
    errors = []
    for step in (1e-3, 5e-4):
        result = fmpy_master.run(system, step=step, stop=2.0, master=master, settings=settings)
        assert result.failure is None, result.failure
        every = int(round(0.01 / step))
        np.testing.assert_allclose(result.t[::every], expected.t, atol=1e-12)
        errors.append(
            [
                np.abs(result.role("task_error")[::every] - expected.x_err).max(),
                np.abs(result.role("drive_integral")[::every] - expected.xi).max(),
                np.abs(z_norm(result)[::every] - expected.z_norm).max(),
            ]
        )
    ratios = np.array(errors[0]) / np.array(errors[1])
    assert np.all((1.7 < ratios) & (ratios < 2.3)), f"{kind} {master}: errors (x~, xi, |z|) {errors}, ratios {ratios}"
    # The velocity error right after the initial jump dominates |z|: O(h) with a large constant.
    assert max(errors[1][:2]) < 2e-3 and errors[1][2] < 0.03, f"{kind} {master}: errors (x~, xi, |z|) {errors}"



UR5_Q0 = [0.1, -1.0, 1.2, -0.4, 1.1, 0.3]
# Max |error| in (q, qd, xi) against Radau of the fixed 0.1 ms steps this unit took before its
# steps were error-controlled (rad, rad/s, rad s), on the run below.
FIXED_STEP_ERRORS = {
    1e4: {"q": 1.82e-6, "qd": 5.10e-3, "xi": 1.82e-6},
    1e7: {"q": 8.38e-10, "qd": 4.19e-9, "xi": 8.38e-10},
    1e10: {"q": 8.40e-10, "qd": 4.20e-9, "xi": 8.40e-10},
}


def ur5_against_radau(exported, extracted_fmu, open_fmu, gamma, tolerance=None):
    """Max |error| of q, qd and xi over 50 steps of 1 ms of a held sinusoidal vd from rest."""
    kp, ki, step, steps = 20.0, 100.0, 1e-3, 50
    unzip_dir = extracted_fmu(exported("ur5", "pose").fmus["DrivenManipulator"])
    robot_model = exported_robot(exported, "ur5")
    n, q0 = robot_model.dof, np.array(UR5_Q0)
    vd = held_velocity(n, step, steps)
    actual = run_driven_manipulator(open_fmu, unzip_dir, q0, vd, step, kp, ki, gamma, tolerance=tolerance)
    expected = reference.DrivenPlantReference(robot_model, *drive_gains(kp, ki, gamma)).simulate(
        q0, np.zeros(n), vd, step, rtol=1e-10, atol=1e-13
    )
    return {name: np.abs(a - e).max() for name, a, e in zip(("q", "qd", "xi"), actual, expected)}


@pytest.mark.parametrize("gamma", list(FIXED_STEP_ERRORS))
def test_error_controlled_steps_keep_the_accuracy_against_radau(exported, extracted_fmu, open_fmu, gamma):
    errors = ur5_against_radau(exported, extracted_fmu, open_fmu, gamma)
    # 2 % above the old figures is the same accuracy (the reference itself is good to ~1e-10 rad).
    worse = {name: (error, FIXED_STEP_ERRORS[gamma][name]) for name, error in errors.items()
             if error > 1.02 * FIXED_STEP_ERRORS[gamma][name]}
    assert not worse, f"gamma {gamma:g}: (error, fixed-step error) {worse}"


def test_a_tighter_tolerance_gives_a_smaller_error(exported, extracted_fmu, open_fmu):
    """At gamma = 1e4 the drive's response to each jump of vd is resolved, within the tolerance."""
    coarse, fine = (
        ur5_against_radau(exported, extracted_fmu, open_fmu, 1e4, tolerance)
        for tolerance in (1e-3, 1e-5)
    )
    for name in coarse:
        assert fine[name] < coarse[name] / 20, f"{name}: {coarse[name]:.2e} at 1e-3, {fine[name]:.2e} at 1e-5"
