"""Each exported FMU on its own, against an independent computation of what it should do.

Pinocchio (from the same URDF) is the oracle for the dynamics and kinematics; the PI law
and the trajectories are written here in closed form from the FMU specification. Start
values come from modelDescription.xml, never from this file.
"""

import numpy as np
import pinocchio as pin
import pytest
from fmpy import read_model_description, simulate_fmu
from scipy.integrate import solve_ivp

from robofmu_scripts import reference
from test_inspect_pinocchio import SHIPPED_ROBOTS, PinocchioOracle

SEED = 20250611
STEP = 1e-3  # the DefaultExperiment step size
POSE_ANGLE_ROWS = slice(3, 6)
# The task each robot's task-independent units are exported with.
ROBOT_TASKS = {"cicese_2dof": "planar-xz", "puma560": "pose", "ur5": "pose"}


def wrap_to_pi(angle):
    """Into (-pi, pi], the range the specification gives for x_err's orientation rows."""
    return np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2 * np.pi)


def angle_rows(task):
    return POSE_ANGLE_ROWS if task == "pose" else slice(0, 0)


def names(base, count):
    return [f"{base}[{i}]" for i in range(1, count + 1)]


def vector_start_values(base, values):
    return {name: float(value) for name, value in zip(names(base, len(values)), values)}


def constant_input(input_names, values, stop_time):
    """An fmpy input table holding `values` from 0 to stop_time."""
    signals = np.zeros(2, dtype=[("time", float)] + [(name, float) for name in input_names])
    signals["time"] = [0.0, stop_time]
    for name, value in zip(input_names, values):
        signals[name] = value
    return signals


def columns(result, base, count):
    return np.column_stack([result[name] for name in names(base, count)])


def relative_error(actual, expected):
    scale = max(1.0, np.abs(expected).max(initial=0.0))
    return np.abs(np.asarray(actual) - expected).max(initial=0.0) / scale


@pytest.fixture(scope="module")
def oracles(exported):
    """`oracles(robot)` -> PinocchioOracle with the drive trains of the robot's exported plant."""
    cache = {}

    def oracle(robot):
        if robot not in cache:
            case = SHIPPED_ROBOTS[robot]
            drives = reference.system_drive_trains(exported(robot, ROBOT_TASKS[robot]).systems["System"])
            cache[robot] = PinocchioOracle(case.urdf, case.tip, drives)
        return cache[robot]

    return oracle


@pytest.fixture(scope="module")
def unzipped(exported_fmus, extracted_fmu):
    """`unzipped(robot, task, kind)` -> directory of the extracted FMU."""

    def unzipped(robot, task, kind):
        return extracted_fmu(exported_fmus(robot, task)[kind])

    return unzipped


def random_configuration(oracle, rng, margin=0.8):
    """Uniform within the URDF position limits, shrunk so that no limit warning fires."""
    lower, upper = oracle.position_ranges.T
    middle, half = (lower + upper) / 2, (upper - lower) / 2
    return rng.uniform(middle - margin * half, middle + margin * half)


# --- oracle self-checks ---------------------------------------------------------------


def runge_kutta4(rate, y, step, substeps):
    """Classical RK4 over `substeps` equal substeps of step / substeps: the FMU's scheme."""
    h = step / substeps
    for _ in range(substeps):
        k1 = rate(y)
        k2 = rate(y + h / 2 * k1)
        k3 = rate(y + h / 2 * k2)
        k4 = rate(y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y


def substeps_for(step, max_step):
    # The small slack keeps 1e-3 / 1e-4 from rounding up to 11 substeps.
    return max(1, int(np.ceil(step / max_step - 1e-9)))


def free_motion_rate(oracle, tau, gravity):
    model, data, n = oracle.model, oracle.data, oracle.dof
    model.gravity.linear = np.asarray(gravity, dtype=float)

    def rate(y):
        # The drive trains' armature is in the model, their friction comes off tau.
        return np.concatenate([y[n:], pin.aba(model, data, y[:n], y[n:], tau - oracle.friction(y[n:]))])

    return rate


def reference_motion(oracle, q0, qd0, tau, gravity, times):
    """(q, qd) at `times` from DOP853 at rtol = atol = 1e-13: far below RK4's error at max_step."""
    rate = free_motion_rate(oracle, tau, gravity)
    solution = solve_ivp(
        lambda t, y: rate(y), (times[0], times[-1]), np.concatenate([q0, qd0]), method="DOP853",
        rtol=1e-13, atol=1e-13, t_eval=times,
    )
    assert solution.success, solution.message
    return solution.y.T


def replica_motion(oracle, q0, qd0, tau, gravity, step, max_step, step_count):
    rate = free_motion_rate(oracle, tau, gravity)
    y = np.concatenate([q0, qd0])
    states = [y]
    for _ in range(step_count):
        y = runge_kutta4(rate, y, step, substeps_for(step, max_step))
        states.append(y)
    return np.array(states)


def test_rk4_replica_converges_to_the_reference_at_fourth_order(oracles):
    """The free-fall tolerance rests on this: RK4's error at the FMU's substep is measured, not guessed."""
    oracle = oracles("puma560")
    rng = np.random.default_rng(SEED)
    q0, qd0, tau = random_configuration(oracle, rng), rng.uniform(-0.5, 0.5, oracle.dof), np.zeros(oracle.dof)
    times = np.arange(101) * STEP
    reference = reference_motion(oracle, q0, qd0, tau, (0, 0, -9.81), times)
    errors = [
        np.abs(replica_motion(oracle, q0, qd0, tau, (0, 0, -9.81), STEP, max_step, 100) - reference).max()
        for max_step in (1e-3, 5e-4)
    ]
    # Halving the substep divides the global error by 2^4 = 16 (about).
    assert 10 < errors[0] / errors[1] < 24, errors


def circle_closed_form(t, x0, radius, period, axis1, axis2, t_start):
    """(xd, xd_dot, xd_ddot) rows at times t; axes are 1-based task coordinates."""
    t = np.asarray(t, dtype=float)[:, None]
    moving = t >= t_start
    omega = 2 * np.pi / period
    phi = np.where(moving, omega * (t - t_start), 0.0)
    a, b = np.eye(len(x0))[axis1 - 1], np.eye(len(x0))[axis2 - 1]
    xd = x0 + radius * (np.cos(phi) * a + np.sin(phi) * b)
    xd_dot = moving * radius * omega * (-np.sin(phi) * a + np.cos(phi) * b)
    xd_ddot = moving * -radius * omega**2 * (np.cos(phi) * a + np.sin(phi) * b)
    return xd, xd_dot, xd_ddot


def quintic_closed_form(t, x0, x1, t_start, duration):
    t = np.asarray(t, dtype=float)[:, None]
    u = np.clip((t - t_start) / duration, 0.0, 1.0)
    inside = (u > 0) & (u < 1)
    s = 10 * u**3 - 15 * u**4 + 6 * u**5
    s_dot = inside * (30 * u**2 - 60 * u**3 + 30 * u**4) / duration
    s_ddot = inside * (60 * u - 180 * u**2 + 120 * u**3) / duration**2
    delta = np.asarray(x1) - x0
    return x0 + delta * s, delta * s_dot, delta * s_ddot


def test_trajectory_closed_forms_are_derivatives_of_each_other():
    h = 1e-4
    times = np.arange(4001) * h
    for (xd, xd_dot, xd_ddot), kinks in (
        (circle_closed_form(times, np.array([0.3, -0.2, 0.5]), 0.1, 0.7, 1, 3, 0.05), [0.05]),
        (quintic_closed_form(times, np.array([0.3, -0.2]), np.array([-0.1, 0.4]), 0.05, 0.3), [0.05, 0.35]),
    ):
        smooth = np.all([np.abs(times[1:-1] - kink) > 1.5 * h for kink in kinks], axis=0)
        velocity = (xd[2:] - xd[:-2]) / (2 * h)
        acceleration = (xd_dot[2:] - xd_dot[:-2]) / (2 * h)
        assert np.abs(velocity - xd_dot[1:-1])[smooth].max() < 1e-5
        assert np.abs(acceleration - xd_ddot[1:-1])[smooth].max() < 1e-3


# --- Manipulator ----------------------------------------------------------------------


def manipulator_parameters(model_description):
    starts = {
        v.name: float(v.start) for v in model_description.modelVariables if v.start is not None and v.type == "Real"
    }
    gravity = np.array([starts[f"gravity[{k}]"] for k in (1, 2, 3)])
    return starts, gravity


def simulate_manipulator(unzip_dir, n, tau, stop_time, start_values):
    return simulate_fmu(
        str(unzip_dir), start_time=0.0, stop_time=stop_time, output_interval=STEP, start_values=start_values,
        input=constant_input(names("tau", n), tau, stop_time), output=names("q", n) + names("qd", n),
    )


@pytest.mark.parametrize("robot", list(SHIPPED_ROBOTS))
@pytest.mark.parametrize("start", ["default q0", "random q0"])
def test_manipulator_stays_at_rest_under_its_gravity_torque(robot, start, oracles, unzipped):
    """tau = g(q0) from Pinocchio, held: q stays at q0 and qd at 0 for 1 s.

    Tolerance 1e-8: Pinocchio's and robofmu's g agree to ~1e-13 relative, and the
    resulting drift stays below 1e-11 over 1 s (the equilibrium may be unstable).
    """
    oracle = oracles(robot)
    unzip_dir = unzipped(robot, ROBOT_TASKS[robot], "Manipulator")
    starts, gravity = manipulator_parameters(read_model_description(str(unzip_dir)))
    n = oracle.dof
    if start == "default q0":
        q0 = np.array([starts[name] for name in names("q0", n)])
        start_values = {}
    else:
        q0 = random_configuration(oracle, np.random.default_rng([SEED, n]))
        start_values = vector_start_values("q0", q0) | vector_start_values("qd0", np.zeros(n))
    oracle.model.gravity.linear = gravity
    tau = pin.computeGeneralizedGravity(oracle.model, oracle.data, q0).copy()
    result = simulate_manipulator(unzip_dir, n, tau, 1.0, start_values)
    q, qd = columns(result, "q", n), columns(result, "qd", n)
    assert np.abs(q - q0).max() < 1e-8, f"q drifted by {np.abs(q - q0).max():.3e} from q0 = {q0}"
    assert np.abs(qd).max() < 1e-8, f"qd reached {np.abs(qd).max():.3e}"


@pytest.mark.parametrize("robot", list(SHIPPED_ROBOTS))
@pytest.mark.parametrize("max_step", ["default", 1e-3, 2.5e-4])
def test_manipulator_free_fall_matches_pinocchio(robot, max_step, oracles, unzipped):
    """tau = 0 from a random (q0, qd0) for 0.5 s, against Pinocchio's ABA integrated twice.

    - Against DOP853 (rtol 1e-13): tolerance max(1e-9, 10 x the error of an RK4 replica
      with the same substeps) relative to max(1, |state|). With the default
      max_step = 1e-4 s, RK4's global error here is ~1e-11, so 1e-9 leaves room for
      rounding only; a coarser max_step widens it by exactly what RK4 itself loses.
    - Against the RK4 replica: 1e-9 relative; both run the same arithmetic up to the
      order of floating-point operations.
    """
    oracle = oracles(robot)
    unzip_dir = unzipped(robot, ROBOT_TASKS[robot], "Manipulator")
    starts, gravity = manipulator_parameters(read_model_description(str(unzip_dir)))
    max_step = starts["max_step"] if max_step == "default" else max_step
    n = oracle.dof
    rng = np.random.default_rng([SEED, n, 1])
    q0, qd0, tau = random_configuration(oracle, rng), rng.uniform(-0.5, 0.5, n), np.zeros(n)
    start_values = vector_start_values("q0", q0) | vector_start_values("qd0", qd0) | {"max_step": max_step}
    step_count = 500
    result = simulate_manipulator(unzip_dir, n, tau, step_count * STEP, start_values)
    actual = np.hstack([columns(result, "q", n), columns(result, "qd", n)])
    times = np.asarray(result["time"])
    assert len(times) == step_count + 1 and np.allclose(times, np.arange(step_count + 1) * STEP)

    replica = replica_motion(oracle, q0, qd0, tau, gravity, STEP, max_step, step_count)
    reference = reference_motion(oracle, q0, qd0, tau, gravity, np.arange(step_count + 1) * STEP)
    scale = max(1.0, np.abs(reference).max())
    rk4_error = np.abs(replica - reference).max() / scale
    tolerance = max(1e-9, 10 * rk4_error)
    error_vs_reference = np.abs(actual - reference).max() / scale
    assert error_vs_reference <= tolerance, (
        f"{robot} max_step {max_step}: error {error_vs_reference:.3e} vs DOP853 > {tolerance:.1e} "
        f"(RK4 replica's own error {rk4_error:.3e})"
    )
    error_vs_replica = np.abs(actual - replica).max() / scale
    assert error_vs_replica <= 1e-9, f"{robot} max_step {max_step}: {error_vs_replica:.3e} from the RK4 replica"


# --- PiDrive --------------------------------------------------------------------------

PI_PARAMETERS = {"kp": 7.5, "ki": 30.0, "gamma": 2.5}


def pi_gains(kp, ki, gamma):
    alpha = ki / kp
    return kp + gamma, ki + alpha * gamma


def per_joint(n, parameters):
    """Scalar gains on every joint of an n-joint drive, xi starting at 0, as start values."""
    values = {f"{name}[{i}]": value for name, value in parameters.items() for i in range(1, n + 1)}
    return values | {f"xi0[{i}]": 0.0 for i in range(1, n + 1)}


def open_pi_drive(open_fmu, unzipped, robot, parameters=None):
    """The robot's PiDrive: with its default gains, or `parameters` on every joint from xi = 0."""
    drive = open_fmu(unzipped(robot, ROBOT_TASKS[robot], "PiDrive"))
    n = len(drive.vector_names("vd"))
    drive.initialize({} if parameters is None else per_joint(n, parameters))
    return drive


@pytest.mark.parametrize("robot", ["cicese_2dof", "puma560"])
@pytest.mark.parametrize("gains", ["default", "custom"])
def test_pi_drive_constant_input(robot, gains, open_fmu, unzipped):
    """Held v~: v_err = v~, xi = xi0 + k h v~ after k steps, tau = Kp v~ + Ki xi, per joint."""
    drive = open_pi_drive(open_fmu, unzipped, robot, PI_PARAMETERS if gains == "custom" else None)
    n = len(drive.vector_names("vd"))
    if gains == "custom":
        proportional, integral = pi_gains(**PI_PARAMETERS)
        xi0 = np.zeros(n)
    else:
        proportional, integral = pi_gains(*(drive.start_vector(name) for name in ("kp", "ki", "gamma")))
        xi0 = drive.start_vector("xi0")
        assert len(set(proportional)) > 1, "the default drive gives each joint its own gain"
    rng = np.random.default_rng([SEED, n, 2])
    vd, qd = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    drive.set(vector_start_values("vd", vd) | vector_start_values("qd", qd))
    velocity_error = vd - qd
    for k in range(201):
        if k:
            drive.step(STEP)
        xi = xi0 + k * STEP * velocity_error
        expected_tau = proportional * velocity_error + integral * xi
        assert np.array_equal(drive.get("v_err"), velocity_error), f"step {k}"
        assert relative_error(drive.get("xi"), xi) < 1e-12, f"step {k}: xi {drive.get('xi')} != {xi}"
        tau = drive.get("tau")
        assert relative_error(tau, expected_tau) < 1e-12, f"step {k}: tau {tau} != {expected_tau}"


def test_default_drive_holds_the_start_configuration_against_gravity(open_fmu, unzipped, oracles):
    """xi0 = g(q0) / Ki: at rest on q0 (vd = qd = 0) the drive's torque is the gravity torque."""
    oracle = oracles("puma560")
    drive = open_pi_drive(open_fmu, unzipped, "puma560")
    plant = open_fmu(unzipped("puma560", "pose", "Manipulator"))
    q0 = plant.start_vector("q0")
    oracle.model.gravity.linear = np.array([0.0, 0.0, -9.81])
    gravity = pin.computeGeneralizedGravity(oracle.model, oracle.data, q0)
    np.testing.assert_allclose(drive.get("tau"), gravity, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("robot", ["cicese_2dof", "puma560"])
def test_pi_drive_ramp_input(robot, open_fmu, unzipped):
    """vd = a + b t set at each communication point t_k = k h and held over the step:
    xi_K = h sum_{k<K} v~(t_k) = K h (a - qd) + b h^2 K (K - 1) / 2."""
    drive = open_pi_drive(open_fmu, unzipped, robot, PI_PARAMETERS)
    proportional, integral = pi_gains(**PI_PARAMETERS)
    n = len(drive.vector_names("vd"))
    rng = np.random.default_rng([SEED, n, 3])
    offset, slope, qd = rng.uniform(-1, 1, n), rng.uniform(-2, 2, n), rng.uniform(-1, 1, n)
    drive.set(vector_start_values("qd", qd))
    for k in range(301):
        if k:
            drive.step(STEP)
        vd = offset + slope * k * STEP
        drive.set(vector_start_values("vd", vd))
        xi = k * STEP * (offset - qd) + slope * STEP**2 * k * (k - 1) / 2
        expected_tau = proportional * (vd - qd) + integral * xi
        assert relative_error(drive.get("xi"), xi) < 1e-11, f"step {k}: xi {drive.get('xi')} != {xi}"
        assert relative_error(drive.get("tau"), expected_tau) < 1e-11, f"step {k}"


def test_pi_drive_tau_max_defaults_to_urdf_effort(open_fmu, unzipped, oracles):
    drive = open_fmu(unzipped("puma560", "pose", "PiDrive"))
    assert np.array_equal(drive.start_vector("tau_max"), oracles("puma560").model.effortLimit)
    assert drive.start_value("limit_torque") is False


def test_pi_drive_limit_torque_clips_and_stops_integrating(open_fmu, unzipped):
    """Joint 1 driven far into +saturation, joint 2 into -saturation, joint 3 unsaturated."""
    drive = open_fmu(unzipped("puma560", "pose", "PiDrive"))
    drive.initialize(per_joint(6, PI_PARAMETERS) | {"limit_torque": True})
    proportional, integral = pi_gains(**PI_PARAMETERS)
    tau_max = drive.start_vector("tau_max")
    n = len(tau_max)
    velocity_error = np.zeros(n)
    velocity_error[0] = 10 * tau_max[0] / proportional
    velocity_error[1] = -10 * tau_max[1] / proportional
    velocity_error[2] = 0.01 * tau_max[2] / proportional
    drive.set(vector_start_values("vd", velocity_error) | vector_start_values("qd", np.zeros(n)))
    for k in range(1, 51):
        drive.step(STEP)
        tau, xi = drive.get("tau"), drive.get("xi")
        assert tau[0] == tau_max[0] and tau[1] == -tau_max[1], f"step {k}: tau {tau[:2]}, limits {tau_max[:2]}"
        assert xi[0] == 0.0 and xi[1] == 0.0, f"step {k}: saturated joints wound up, xi {xi[:2]}"
        assert abs(xi[2] - k * STEP * velocity_error[2]) < 1e-12 * max(1, abs(xi[2]))
        expected = proportional * velocity_error[2] + integral * xi[2]
        assert abs(tau[2] - expected) < 1e-12 * max(1, abs(expected)), f"step {k}: unsaturated joint 3"


# --- Rmrc -----------------------------------------------------------------------------

RMRC_CASES = [
    ("puma560", "pose", 0.0),
    ("puma560", "pose", 0.05),
    ("puma560", "position", 0.0),
    ("puma560", "position", 0.05),
    ("ur5", "pose", 0.0),
    ("ur5", "pose", 0.05),
    ("ur5", "position", 0.0),
    ("ur5", "position", 0.05),
    ("cicese_2dof", "planar-xz", 0.0),
    ("cicese_2dof", "planar-xz", 0.05),
]
RMRC_STATES = 25
# Beyond this condition number of J the pseudoinverse amplifies rounding past the tolerance.
MAX_JACOBIAN_CONDITION = 1e3


def rmrc_expected(oracle, task, q, xd, xd_dot, gains, damping, k0=0.0, q_rest=None):
    """x, x_err and vd = J^+ (xd_dot + K x_err) + (I - J^+ J) k0 (q_rest - q) with
    J^+ = J^T (J J^T + damping^2 I)^-1, from Pinocchio."""
    x, jacobian, _ = oracle.task(task, q, np.zeros(oracle.dof))
    error = xd - x
    error[angle_rows(task)] = wrap_to_pi(error[angle_rows(task)])
    m = len(x)
    inverse = jacobian.T @ np.linalg.inv(jacobian @ jacobian.T + damping**2 * np.eye(m))
    vd = inverse @ (xd_dot + gains * error)
    if k0:
        vd += (np.eye(oracle.dof) - inverse @ jacobian) @ (k0 * (q_rest - q))
    return x, error, vd, jacobian


def usable_state(oracle, task, q, damping):
    x, jacobian, _ = oracle.task(task, q, np.zeros(oracle.dof))
    if task == "pose" and abs(np.cos(x[4])) < 0.1:
        return False
    return damping > 0 or np.linalg.cond(jacobian) < MAX_JACOBIAN_CONDITION


def open_rmrc(open_fmu, unzipped, robot, task, gains, damping, k0=0.0, q_rest=None):
    rmrc = open_fmu(unzipped(robot, task, "Rmrc"))
    start = vector_start_values("K", gains) | {"damping": damping, "k0": k0}
    if q_rest is not None:
        start |= vector_start_values("q_rest", q_rest)
    rmrc.initialize(start)
    return rmrc


@pytest.mark.parametrize("robot, task, damping", RMRC_CASES, ids=[f"{r}-{t}-damping{d}" for r, t, d in RMRC_CASES])
def test_rmrc_matches_pinocchio(robot, task, damping, oracles, open_fmu, unzipped):
    """Random q, xd near x (so wrapping does not matter), random xd_dot and K, and a null-space
    term with random k0 and q_rest (it acts where n > m); outputs read right after the inputs
    are set, without a doStep."""
    oracle = oracles(robot)
    rng = np.random.default_rng([SEED, oracle.dof, int(damping * 100), len(task)])
    m = {"pose": 6, "position": 3}.get(task, 2)
    gains = rng.uniform(1.0, 10.0, m)
    k0, q_rest = rng.uniform(0.5, 5.0), random_configuration(oracle, rng)
    rmrc = open_rmrc(open_fmu, unzipped, robot, task, gains, damping, k0, q_rest)
    checked, failures = 0, []
    while checked < RMRC_STATES:
        q = random_configuration(oracle, rng, margin=1.0)
        if not usable_state(oracle, task, q, damping):
            continue
        x_now = oracle.task(task, q, np.zeros(oracle.dof))[0]
        xd = x_now + rng.uniform(-0.05, 0.05, m)
        xd_dot = rng.uniform(-0.2, 0.2, m)
        rmrc.set(vector_start_values("q", q) | vector_start_values("xd", xd) | vector_start_values("xd_dot", xd_dot))
        x, x_err, vd, _ = rmrc_expected(oracle, task, q, xd, xd_dot, gains, damping, k0, q_rest)
        actual_x = rmrc.get("x")
        x_difference = actual_x - x
        x_difference[angle_rows(task)] = wrap_to_pi(x_difference[angle_rows(task)])
        for quantity, error in (
            ("x", np.abs(x_difference).max() / max(1.0, np.abs(x).max())),
            ("x_err", relative_error(rmrc.get("x_err"), x_err)),
            ("vd", relative_error(rmrc.get("vd"), vd)),
        ):
            if not error <= 1e-8:
                failures.append(f"state {checked} q={np.round(q, 4)}: {quantity} off by {error:.3e}")
        checked += 1
    assert not failures, f"{robot} {task} damping {damping}: {len(failures)} mismatches\n" + "\n".join(failures[:10])


@pytest.mark.parametrize("robot", ["puma560", "ur5"])
def test_rmrc_wraps_orientation_error(robot, oracles, open_fmu, unzipped):
    """xd angles 2 pi k away from x plus a small offset: x_err and vd see only the offset;
    for xd angles anywhere, x_err's angle rows lie in (-pi, pi] and equal xd - x mod 2 pi."""
    oracle = oracles(robot)
    rng = np.random.default_rng([SEED, 7])
    gains = np.full(6, 3.0)
    rmrc = open_rmrc(open_fmu, unzipped, robot, "pose", gains, 0.0)
    offsets = np.array([0.0, 0.0, 0.0, 0.3, -0.2, 0.25])
    turns = np.array([0, 0, 0, 1, -1, 2]) * 2 * np.pi
    checked = 0
    while checked < 10:
        q = random_configuration(oracle, rng, margin=1.0)
        if not usable_state(oracle, "pose", q, 0.0):
            continue
        x = oracle.task("pose", q, np.zeros(oracle.dof))[0]
        xd_dot = np.zeros(6)
        rmrc.set(
            vector_start_values("q", q)
            | vector_start_values("xd", x + offsets + turns)
            | vector_start_values("xd_dot", xd_dot)
        )
        x_err, vd = rmrc.get("x_err"), rmrc.get("vd")
        assert np.abs(x_err - offsets).max() < 1e-9, f"x_err {x_err}, expected {offsets}"
        _, _, expected_vd, _ = rmrc_expected(oracle, "pose", q, x + offsets, xd_dot, gains, 0.0)
        assert relative_error(vd, expected_vd) < 1e-8, f"vd {vd} is not J^-1 K x_err = {expected_vd}"

        xd = np.concatenate([x[:3], rng.uniform(-np.pi, np.pi, 3)])
        rmrc.set(vector_start_values("xd", xd))
        angle_errors = rmrc.get("x_err")[POSE_ANGLE_ROWS]
        assert np.all((angle_errors > -np.pi) & (angle_errors <= np.pi)), angle_errors
        raw = xd[POSE_ANGLE_ROWS] - rmrc.get("x")[POSE_ANGLE_ROWS]
        assert np.abs(wrap_to_pi(angle_errors - raw)).max() < 1e-12
        checked += 1


@pytest.mark.parametrize("robot, task", [("puma560", "pose"), ("ur5", "position"), ("cicese_2dof", "planar-xz")])
def test_rmrc_outputs_are_valid_right_after_initialization(robot, task, oracles, open_fmu, unzipped):
    """No input set, no doStep: x = h(q start), x_err = xd start - x."""
    oracle = oracles(robot)
    rmrc = open_fmu(unzipped(robot, task, "Rmrc"))
    rmrc.initialize()
    q, xd = rmrc.start_vector("q"), rmrc.start_vector("xd")
    x = oracle.task(task, q, np.zeros(oracle.dof))[0]
    x_difference = rmrc.get("x") - x
    x_difference[angle_rows(task)] = wrap_to_pi(x_difference[angle_rows(task)])
    assert np.abs(x_difference).max() < 1e-9, f"x {rmrc.get('x')} at q start {q}, expected {x}"
    expected_error = xd - x
    expected_error[angle_rows(task)] = wrap_to_pi(expected_error[angle_rows(task)])
    assert np.abs(rmrc.get("x_err") - expected_error).max() < 1e-9


# --- Trajectory -----------------------------------------------------------------------


def simulate_trajectory(unzip_dir, m, start_values, stop_time):
    return simulate_fmu(
        str(unzip_dir), start_time=0.0, stop_time=stop_time, output_interval=STEP, start_values=start_values,
        output=names("xd", m) + names("xd_dot", m) + names("xd_ddot", m),
    )


TRAJECTORY_CASES = {
    "circle-pose": ("puma560", "pose", "circle"),
    "circle-planar": ("cicese_2dof", "planar-xz", "circle"),
    "quintic-pose": ("puma560", "pose", "quintic"),
    "quintic-position": ("ur5", "position", "quintic"),
}


def trajectory_setup(task, shape, rng):
    """(start values, closed form of (xd, xd_dot, xd_ddot), |x'''| bound, |x''''| bound, kinks, stop time)."""
    m = {"pose": 6, "position": 3}.get(task, 2)
    x0 = rng.uniform(-0.5, 0.5, m)
    if shape == "circle":
        # t_start off the 1 ms grid: the jump of xd_dot falls between two samples; no ramp (tested
        # against the reference's formulas in test_trajectory_follows_the_reference_formulas).
        radius, period, t_start = 0.1, 0.8, 0.2505
        axis1, axis2 = (1, 3) if m > 2 else (1, 2)
        start_values = vector_start_values("x0", x0) | {
            "shape": 1,
            "radius": radius,
            "period": period,
            "circle_axis1": axis1,
            "circle_axis2": axis2,
            "t_start": t_start,
            "ramp": 0.0,
        }
        omega = 2 * np.pi / period
        return (
            start_values,
            lambda t: circle_closed_form(t, x0, radius, period, axis1, axis2, t_start),
            radius * omega**3,
            radius * omega**4,
            [t_start],
            1.5,
        )
    x1 = rng.uniform(-0.5, 0.5, m)
    t_start, duration = 0.2005, 0.9
    start_values = vector_start_values("x0", x0) | vector_start_values("x1", x1) | {
        "shape": 2, "t_start": t_start, "duration": duration,
    }
    delta = np.abs(x1 - x0).max()
    # max |s'''| = 60 and max |s''''| = 360 on [0, 1].
    return (
        start_values,
        lambda t: quintic_closed_form(t, x0, x1, t_start, duration),
        60 * delta / duration**3,
        360 * delta / duration**4,
        [t_start, t_start + duration],
        1.4,
    )


@pytest.mark.parametrize("case", list(TRAJECTORY_CASES))
def test_trajectory_matches_closed_form_and_is_self_consistent(case, unzipped):
    """Closed form to 1e-10; central differences of the sampled xd (xd_dot) match xd_dot
    (xd_ddot) to the difference quotient's own error h^2/6 max|x'''| (h^2/6 max|x''''|)."""
    robot, task, shape = TRAJECTORY_CASES[case]
    m = {"pose": 6, "position": 3}.get(task, 2)
    start_values, closed_form, third_bound, fourth_bound, kinks, stop_time = trajectory_setup(
        task, shape, np.random.default_rng([SEED, len(case)])
    )
    result = simulate_trajectory(unzipped(robot, task, "Trajectory"), m, start_values, stop_time)
    times = np.asarray(result["time"])
    sampled = [columns(result, base, m) for base in ("xd", "xd_dot", "xd_ddot")]
    for base, actual, expected in zip(("xd", "xd_dot", "xd_ddot"), sampled, closed_form(times)):
        error = np.abs(actual - expected).max(axis=1)
        worst = int(np.argmax(error))
        assert error[worst] < 1e-10, f"{base} at t = {times[worst]}: {actual[worst]} != {expected[worst]}"

    h = np.diff(times).mean()
    interior = times[1:-1]
    # The difference quotient is not a derivative across a kink (start, end of the move).
    smooth = np.all([np.abs(interior - kink) > 1.5 * h for kink in kinks], axis=0)
    for name, function, derivative, bound in (
        ("xd_dot", sampled[0], sampled[1], third_bound),
        ("xd_ddot", sampled[1], sampled[2], fourth_bound),
    ):
        quotient = (function[2:] - function[:-2]) / (2 * h)
        tolerance = 1.5 * h**2 / 6 * bound + 1e-10
        error = np.abs(quotient - derivative[1:-1]).max(axis=1)[smooth]
        assert error.max() <= tolerance, (
            f"{name} differs from the central difference by {error.max():.3e} > {tolerance:.1e}"
        )



@pytest.mark.parametrize(
    "shape, extra",
    [
        ("constant", {}),
        ("circle", {"radius": 0.07, "period": 1.5, "circle_axis1": 2, "circle_axis2": 1, "ramp": 0.0}),
        ("circle", {"radius": 0.05, "period": 1.0, "ramp": 0.6}),
        ("quintic", {"x1[1]": -0.4, "x1[2]": -0.6, "duration": 0.8}),
    ],
)
def test_trajectory_follows_the_reference_formulas(open_fmu, unzipped, shape, extra):
    """xd, xd_dot, xd_ddot before, during and after the motion, against robofmu_scripts.reference's
    Trajectory (a circle with and without its ramp, a quintic)."""
    x0, t_start = np.array([-0.5, -0.45]), 0.3
    unit = open_fmu(unzipped("cicese_2dof", "planar-xz", "Trajectory"))
    values = {"shape": reference.SHAPES[shape], "x0[1]": x0[0], "x0[2]": x0[1], "t_start": t_start} | extra
    unit.initialize(values)
    start = {name: unit.start_value(name) for name in ("radius", "period", "circle_axis1", "circle_axis2", "ramp",
                                                        "duration")} | {k: v for k, v in extra.items() if "[" not in k}
    x1 = np.array([extra.get("x1[1]", unit.start_value("x1[1]")), extra.get("x1[2]", unit.start_value("x1[2]"))])
    expected = reference.Trajectory(
        shape=shape, x0=x0, x1=x1, radius=start["radius"], period=start["period"],
        circle_axes=(start["circle_axis1"], start["circle_axis2"]), t_start=t_start, duration=start["duration"],
        ramp=start["ramp"],
    )
    step = 0.01
    for k in range(200):
        t = k * step
        actual = unit.get([f"{name}[{j}]" for name in ("xd", "xd_dot", "xd_ddot") for j in (1, 2)]).reshape(3, 2)
        np.testing.assert_allclose(actual, np.array(expected(t)), rtol=1e-12, atol=1e-12, err_msg=f"t = {t}")
        unit.step(step)


# --- instances and FMU states ---------------------------------------------------------


def manipulator_schedule(n):
    """Torque at step k: a deterministic, non-trivial input sequence."""
    return lambda k: 5.0 * np.sin(0.05 * k + np.arange(n))


def pi_drive_schedule(n):
    return lambda k: np.concatenate([np.sin(0.1 * k + np.arange(n)), 0.5 * np.cos(0.07 * k + np.arange(n))])


def run_steps(instance, input_names, schedule, first_step, step_count, output_names):
    outputs = []
    for k in range(first_step, first_step + step_count):
        if input_names:
            instance.set(dict(zip(input_names, schedule(k))))
        instance.step(STEP)
        outputs.append(instance.get(output_names))
    return np.array(outputs)


def unit_io(instance):
    """(input names, input schedule, output names) of an instance."""
    inputs = [name for name, v in instance.variables.items() if v.causality == "input"]
    outputs = [name for name, v in instance.variables.items() if v.causality == "output"]
    rng_schedule = np.random.default_rng(SEED).uniform(-0.5, 0.5, (400, len(inputs)))
    return inputs, (lambda k: rng_schedule[k]), outputs


def test_two_manipulator_instances_are_independent(open_fmu, unzipped, oracles):
    """Interleaved steps of two instances give bit for bit what each gives alone."""
    oracle = oracles("puma560")
    unzip_dir = unzipped("puma560", "pose", "Manipulator")
    n = oracle.dof
    rng = np.random.default_rng([SEED, 9])
    starts = [vector_start_values("q0", random_configuration(oracle, rng)) for _ in range(2)]
    schedules = [manipulator_schedule(n), lambda k: -2.0 * np.cos(0.03 * k + np.arange(n))]
    outputs = names("q", n) + names("qd", n)

    def solo(index):
        instance = open_fmu(unzip_dir, f"solo{index}")
        instance.initialize(starts[index])
        return run_steps(instance, names("tau", n), schedules[index], 0, 200, outputs)

    alone = [solo(0), solo(1)]
    pair = [open_fmu(unzip_dir, f"pair{index}") for index in (0, 1)]
    for instance, start in zip(pair, starts):
        instance.initialize(start)
    together = [[], []]
    for k in range(200):
        for index, instance in enumerate(pair):
            together[index].append(run_steps(instance, names("tau", n), schedules[index], k, 1, outputs)[0])
    for index in (0, 1):
        assert np.array_equal(np.array(together[index]), alone[index]), f"instance {index} depends on the other"


def test_two_pi_drive_instances_are_independent(open_fmu, unzipped):
    unzip_dir = unzipped("puma560", "pose", "PiDrive")
    first, second = open_fmu(unzip_dir, "first"), open_fmu(unzip_dir, "second")
    first.initialize(per_joint(6, {"kp": 5.0}))
    second.initialize(per_joint(6, {"kp": 50.0, "ki": 1.0}))
    inputs = first.vector_names("vd") + first.vector_names("qd")
    n = len(first.vector_names("vd"))
    first.set(dict(zip(inputs, np.ones(2 * n))))
    second.set(dict(zip(inputs, -np.ones(2 * n) * np.r_[np.ones(n), np.zeros(n)])))
    for _ in range(10):
        first.step(STEP)
        second.step(STEP)
    assert np.allclose(first.get("xi"), 0.0), "first's velocity error is 0: its xi must stay 0"
    assert np.allclose(second.get("xi"), -10 * STEP), second.get("xi")
    assert np.allclose(first.get("tau"), 0.0)


@pytest.mark.parametrize("kind", ["Manipulator", "PiDrive", "Rmrc", "Trajectory"])
def test_fmu_state_round_trips_are_bit_exact(kind, open_fmu, unzipped):
    """Run, save, run more, restore, rerun: identical outputs. The same through
    serialize / deserialize, on the same instance and on a second one."""
    unzip_dir = unzipped("puma560", "pose", kind)
    instance = open_fmu(unzip_dir, "original")
    instance.initialize()
    inputs, schedule, outputs = unit_io(instance)
    run_steps(instance, inputs, schedule, 0, 50, outputs)
    saved_time = instance.time
    state = instance.slave.getFMUstate()
    first_run = run_steps(instance, inputs, schedule, 50, 50, outputs)
    tunable = [name for name, v in instance.variables.items() if v.variability == "tunable" and v.type == "Real"]
    if tunable:
        # A tunable parameter changed after the save must come back with the state.
        instance.set({tunable[0]: 1.5 * instance.start_value(tunable[0]) + 0.1})

    instance.slave.setFMUstate(state)
    instance.time = saved_time
    rerun = run_steps(instance, inputs, schedule, 50, 50, outputs)
    assert first_run.tobytes() == rerun.tobytes(), f"setFMUstate: max difference {np.abs(first_run - rerun).max():.3e}"

    serialized = instance.slave.serializeFMUstate(state)
    assert isinstance(serialized, bytes) and len(serialized) > 0
    restored = instance.slave.deSerializeFMUstate(serialized)
    instance.slave.setFMUstate(restored)
    instance.time = saved_time
    rerun = run_steps(instance, inputs, schedule, 50, 50, outputs)
    assert first_run.tobytes() == rerun.tobytes(), "deserialized state differs on the same instance"

    other = open_fmu(unzip_dir, "other")
    other.initialize()
    other_state = other.slave.deSerializeFMUstate(serialized)
    other.slave.setFMUstate(other_state)
    other.time = saved_time
    rerun = run_steps(other, inputs, schedule, 50, 50, outputs)
    assert first_run.tobytes() == rerun.tobytes(), "deserialized state differs on a second instance"
    assert instance.slave.serializeFMUstate(restored) == serialized, "serialize(deserialize(s)) != s"
    for owner, fmu_state in ((instance, state), (instance, restored), (other, other_state)):
        owner.slave.freeFMUstate(fmu_state)
