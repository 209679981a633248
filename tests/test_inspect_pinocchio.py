"""`robofmu inspect` against Pinocchio as an independent oracle.

Pinocchio's model comes from the same URDF; every movable joint off the chain is locked
at 0 with `buildReducedModel`, which is what robofmu does when it merges off-chain links.
A robot with a drive file beside its URDF gets the drive trains the exported plant carries
(robofmu reads the file; tests/drive_trains.rs checks that reading), the others the URDF's
<dynamics> as Pinocchio reads it.
"""

import subprocess
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from conftest import ERD_ROBOTS_DIR, ROBOTS_DIR
from robofmu_scripts.reference import pinocchio_configuration, rpy_rate_map, single_leaf_link, system_drive_trains

TESTS_DATA_DIR = Path(__file__).resolve().parent / "data"
RELATIVE_TOLERANCE = 1e-9
STATES_PER_ROBOT = 20
SEED = 20250601
GRAVITY = (0.0, 0.0, -9.81)
TILTED_GRAVITY = (1.3, -2.1, -9.4)
PLANAR_TASK_ROWS = {"planar-xy": [0, 1], "planar-xz": [0, 2], "planar-yz": [1, 2]}
# Below this the roll-pitch-yaw rate map is (nearly) singular.
MIN_ABS_COS_PITCH = 1e-3


@dataclass(frozen=True)
class RobotCase:
    name: str
    urdf: Path
    tip: str | None
    planar_tasks: tuple = ()


SHIPPED_ROBOTS = {
    "cicese_2dof": RobotCase("cicese_2dof", ROBOTS_DIR / "cicese_2dof.urdf", "tip", tuple(PLANAR_TASK_ROWS)),
    "puma560": RobotCase("puma560", ROBOTS_DIR / "puma560.urdf", "tool0"),
    "ur5": RobotCase("ur5", ROBOTS_DIR / "ur5.urdf", "tool0"),
}
# Any other URDF in robots/ is tested with its single leaf link as tip.
SHIPPED_ROBOTS |= {
    path.stem: RobotCase(path.stem, path, None)
    for path in sorted(ROBOTS_DIR.glob("*.urdf"))
    if path.stem not in SHIPPED_ROBOTS
}
ERD_ROBOTS = {
    "erd_ur5": RobotCase("erd_ur5", ERD_ROBOTS_DIR / "ur_description/urdf/ur5_robot.urdf", "tool0"),
    "erd_ur10": RobotCase("erd_ur10", ERD_ROBOTS_DIR / "ur_description/urdf/ur10_robot.urdf", "tool0"),
    # The two finger joints (one a mimic) hang off the chain and get locked.
    "erd_panda": RobotCase("erd_panda", ERD_ROBOTS_DIR / "panda_description/urdf/panda.urdf", "panda_link8"),
    # Three continuous joints: Pinocchio stores them as (cos, sin).
    "erd_kinova": RobotCase(
        "erd_kinova", ERD_ROBOTS_DIR / "kinova_description/robots/kinova.urdf", "j2s6s200_end_effector"
    ),
    "erd_xarm7": RobotCase("erd_xarm7", ERD_ROBOTS_DIR / "xarm_description/urdf/xarm7.urdf", "link_eef"),
}
# Inertials Pinocchio loads as they are: TIAGo's antennas, fixed to the base, have a negative
# principal moment; the test arm also has a mount fixed to the base that breaks the triangle
# inequality and a forearm moment of -1e-12 kg m^2. robofmu ignores the first (no chain joint
# carries them) and mends the last.
VENDOR_INERTIALS = {
    "erd_tiago": RobotCase("erd_tiago", ERD_ROBOTS_DIR / "tiago_description/robots/tiago.urdf", "arm_tool_link"),
    "vendor_inertials": RobotCase("vendor_inertials", TESTS_DATA_DIR / "vendor_inertials.urdf", "tcp"),
}
ROBOT_CASES = list(SHIPPED_ROBOTS.values()) + list(ERD_ROBOTS.values()) + list(VENDOR_INERTIALS.values())


# --- Pinocchio side -------------------------------------------------------------------


def rpy_rate_map_derivative(rpy, rpy_rate):
    _, pitch, yaw = rpy
    _, pitch_rate, yaw_rate = rpy_rate
    cp, sp, cy, sy = np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    d_dpitch = np.array([[-cy * sp, 0.0, 0.0], [-sy * sp, 0.0, 0.0], [-cp, 0.0, 0.0]])
    d_dyaw = np.array([[-sy * cp, -cy, 0.0], [cy * cp, -sy, 0.0], [0.0, 0.0, 0.0]])
    return d_dpitch * pitch_rate + d_dyaw * yaw_rate


class PinocchioOracle:
    def __init__(self, urdf, tip, drives=None):
        """`drives`: {field: per-joint values} of the drive trains (reference.DRIVE_FIELDS); None: the
        URDF's <dynamics> friction."""
        full = pin.buildModelFromUrdf(str(urdf))
        tip_frame = full.frames[full.getFrameId(tip, pin.FrameType.BODY)]
        assert tip_frame.name == tip, f"no link {tip!r} in {urdf.name}"
        chain = []
        joint = tip_frame.parentJoint
        while joint != 0:
            chain.append(full.names[joint])
            joint = full.parents[joint]
        self.chain_joints = chain[::-1]
        self.locked_joints = [name for name in list(full.names)[1:] if name not in self.chain_joints]
        locked_ids = [full.getJointId(name) for name in self.locked_joints]
        self.model = pin.buildReducedModel(full, locked_ids, pin.neutral(full))
        # The drive trains' reflected rotor inertias: Pinocchio's armature.
        self.drives = drives
        if drives is not None:
            self.model.armature = np.array(drives["armature"], dtype=float)
        self.data = self.model.createData()
        self.tip_frame_id = self.model.getFrameId(tip, pin.FrameType.BODY)
        self.reduced_joints = list(self.model.names)[1:]
        self.dof = self.model.nv
        self.position_ranges = self._position_ranges()

    def _position_ranges(self):
        ranges = []
        for joint in list(self.model.joints)[1:]:
            assert joint.nv == 1, f"joint {joint.shortname()} is not 1-DoF"
            lower = self.model.lowerPositionLimit[joint.idx_q]
            upper = self.model.upperPositionLimit[joint.idx_q]
            continuous = joint.nq == 2
            if continuous or not (np.isfinite(lower) and np.isfinite(upper) and lower < upper):
                lower, upper = -np.pi, np.pi
            ranges.append((lower, upper))
        return np.array(ranges)

    def pinocchio_q(self, q):
        return pinocchio_configuration(self.model, q)

    def random_states(self, rng, count):
        lower, upper = self.position_ranges.T
        states = []
        for _ in range(count):
            q = rng.uniform(lower, upper)
            qd = rng.uniform(-1.5, 1.5, self.dof)
            qdd = rng.uniform(-3.0, 3.0, self.dof)
            # tau of a realistic scale: what it takes to produce some other acceleration.
            tau = self.dynamics(q, qd, rng.uniform(-3.0, 3.0, self.dof), np.zeros(self.dof))["rnea"]
            states.append((q, qd, qdd, tau))
        return states

    def dynamics(self, q, qd, qdd, tau, gravity=GRAVITY):
        model, data = self.model, self.data
        model.gravity.linear = np.array(gravity)
        q_pin = self.pinocchio_q(q)
        # Pinocchio returns views into `data`: copy before the next call overwrites them.
        return {
            "M": pin.crba(model, data, q_pin).copy(),
            "C": pin.computeCoriolisMatrix(model, data, q_pin, qd).copy(),
            "g": pin.computeGeneralizedGravity(model, data, q_pin).copy(),
            "rnea": pin.rnea(model, data, q_pin, qd, qdd).copy(),
            "aba": pin.aba(model, data, q_pin, qd, tau).copy(),
        }

    def friction(self, qd):
        """The drive trains' friction viscous qd + coulomb tanh(qd / width), by hand; without
        a drive file the URDF's <dynamics damping friction>, as Pinocchio reads them."""
        if self.drives is None:
            viscous, coulomb, width = self.model.damping, self.model.friction, 0.01
        else:
            viscous, coulomb, width = (np.asarray(self.drives[f]) for f in ("viscous", "coulomb", "coulomb_width"))
        return viscous * qd + coulomb * np.tanh(qd / width)

    def kinematics(self, q, qd):
        """Tip pose, LOCAL_WORLD_ALIGNED Jacobian and drift acceleration (qdd = 0)."""
        model, data = self.model, self.data
        q_pin = self.pinocchio_q(q)
        jacobian = pin.computeFrameJacobian(model, data, q_pin, self.tip_frame_id, pin.LOCAL_WORLD_ALIGNED).copy()
        pin.forwardKinematics(model, data, q_pin, qd, np.zeros(self.dof))
        pin.updateFramePlacements(model, data)
        drift = pin.getFrameClassicalAcceleration(model, data, self.tip_frame_id, pin.LOCAL_WORLD_ALIGNED)
        return data.oMf[self.tip_frame_id].homogeneous.copy(), jacobian, drift.linear.copy(), drift.angular.copy()

    def task(self, name, q, qd):
        tip_pose, jacobian, linear_drift, angular_drift = self.kinematics(q, qd)
        position, rotation = tip_pose[:3, 3], tip_pose[:3, :3]
        if name == "position":
            return position, jacobian[:3], linear_drift
        if name in PLANAR_TASK_ROWS:
            rows = PLANAR_TASK_ROWS[name]
            return position[rows], jacobian[rows], linear_drift[rows]
        assert name == "pose"
        rpy = pin.rpy.matrixToRpy(rotation)
        rate_map_inverse = np.linalg.inv(rpy_rate_map(rpy))
        angular_jacobian = rate_map_inverse @ jacobian[3:]
        rpy_rate = angular_jacobian @ qd
        # d/dt(E^-1) omega = -E^-1 dE/dt E^-1 omega.
        rpy_drift = rate_map_inverse @ (angular_drift - rpy_rate_map_derivative(rpy, rpy_rate) @ rpy_rate)
        return (
            np.concatenate([position, rpy]),
            np.vstack([jacobian[:3], angular_jacobian]),
            np.concatenate([linear_drift, rpy_drift]),
        )


# --- comparison -----------------------------------------------------------------------


def wrap_angle(angle):
    return (angle + np.pi) % (2 * np.pi) - np.pi


def max_error(actual, expected, angle_rows=None):
    difference = np.asarray(actual, dtype=float) - expected
    if angle_rows is not None:
        # roll/yaw of +pi and -pi are the same orientation.
        difference[angle_rows] = wrap_angle(difference[angle_rows])
    return np.abs(difference).max(initial=0.0)


def assert_matches_over_states(robot, quantity, comparisons, angle_rows=None):
    """comparisons: (state index, actual, expected); all states are checked before failing."""
    failures = []
    for state, actual, expected in comparisons:
        actual = np.asarray(actual, dtype=float)
        if actual.shape != expected.shape:
            failures.append((np.inf, state, f"shape {actual.shape}, expected {expected.shape}"))
            continue
        error = max_error(actual, expected, angle_rows)
        tolerance = RELATIVE_TOLERANCE * max(1.0, np.abs(expected).max(initial=0.0))
        if not error <= tolerance:
            failures.append((error, state, f"max error {error:.3e} > tolerance {tolerance:.1e}"))
    if failures:
        worst = max(failures, key=lambda failure: failure[0])
        pytest.fail(
            f"{robot} {quantity}: {len(failures)}/{len(comparisons)} states differ; "
            f"worst state {worst[1]}: {worst[2]}",
            pytrace=False,
        )


def check_task(robot, task, runs):
    """Compare x, J_task, Jdot_qd of `task` (its robofmu and oracle answers are in each run)."""
    pitch_row = 4
    states = [
        (index, run)
        for index, run in enumerate(runs)
        if task != "pose" or abs(np.cos(run["oracle_pose"][0][pitch_row])) >= MIN_ABS_COS_PITCH
    ]
    for position, quantity in enumerate(("x", "J_task", "Jdot_qd")):
        comparisons = [(index, run[task][quantity], run[f"oracle_{task}"][position]) for index, run in states]
        angle_rows = slice(3, 6) if task == "pose" and quantity == "x" else None
        assert_matches_over_states(robot, f"{task} {quantity}", comparisons, angle_rows)


# --- fixtures -------------------------------------------------------------------------


def robot_seed(name):
    return np.random.default_rng([SEED, zlib.crc32(name.encode())])


def drive_trains(case, exported):
    """The drive trains of a robot with a drive file beside its URDF, as its exported plant carries
    them; None for the others."""
    if not case.urdf.with_name(f"{case.urdf.stem}.drives.toml").is_file():
        return None
    return system_drive_trains(exported(case.name, "pose").systems["System"])


@pytest.fixture(scope="module", params=ROBOT_CASES, ids=lambda case: case.name)
def robot(request, exported):
    case = request.param
    if not case.urdf.is_file():
        pytest.fail(f"{case.urdf} is missing", pytrace=False)
    tip = case.tip or single_leaf_link(case.urdf)
    return case, tip, PinocchioOracle(case.urdf, tip, drive_trains(case, exported))


@pytest.fixture(scope="module")
def robot_runs(robot, inspect):
    """robofmu's answers for every task at random states, next to Pinocchio's."""
    case, tip, oracle = robot
    runs = []
    for q, qd, qdd, tau in oracle.random_states(robot_seed(case.name), STATES_PER_ROBOT):
        run = {"q": q, "qd": qd, "qdd": qdd, "tau": tau}
        for task in ("pose", "position"):
            run[task] = inspect(case.urdf, q, qd=qd, qdd=qdd, tau=tau, tip=tip, task=task)
            run[f"oracle_{task}"] = oracle.task(task, q, qd)
        run["oracle_dynamics"] = oracle.dynamics(q, qd, qdd, tau) | {"friction": oracle.friction(qd)}
        run["oracle_kinematics"] = oracle.kinematics(q, qd)
        runs.append(run)
    return runs


# --- tests: the oracle itself ---------------------------------------------------------


def test_rpy_rate_map_matches_pinocchio():
    rng = np.random.default_rng(SEED)
    for _ in range(50):
        rpy = rng.uniform([-np.pi, -1.5, -np.pi], [np.pi, 1.5, np.pi])
        rpy_rate = rng.normal(size=3)
        assert np.allclose(rpy_rate_map(rpy), pin.rpy.computeRpyJacobian(rpy, pin.WORLD), atol=1e-14)
        assert np.allclose(
            rpy_rate_map_derivative(rpy, rpy_rate),
            pin.rpy.computeRpyJacobianTimeDerivative(rpy, rpy_rate, pin.WORLD),
            atol=1e-14,
        )


@pytest.mark.parametrize("task", ["pose", "position"])
@pytest.mark.parametrize("case", list(ERD_ROBOTS.values()), ids=lambda case: case.name)
def test_oracle_task_derivatives_match_finite_differences(case, task):
    """J_task qd and Jdot_qd are the first and second time derivatives of x(q + qd t)."""
    oracle = PinocchioOracle(case.urdf, case.tip)
    angle_rows = slice(3, 6) if task == "pose" else slice(0, 0)
    step = 1e-3
    for q, qd, _, _ in oracle.random_states(robot_seed(case.name), 5):
        x, task_jacobian, drift = oracle.task(task, q, qd)
        # Five-point stencils: truncation error O(step^4).
        samples = {k: oracle.task(task, q + k * step * qd, qd)[0] for k in (-2, -1, 1, 2)}
        for k in samples:
            samples[k][angle_rows] = x[angle_rows] + wrap_angle(samples[k][angle_rows] - x[angle_rows])
        velocity = (samples[-2] - 8 * samples[-1] + 8 * samples[1] - samples[2]) / (12 * step)
        acceleration = (-samples[-2] + 16 * samples[-1] - 30 * x + 16 * samples[1] - samples[2]) / (12 * step**2)
        assert np.abs(task_jacobian @ qd - velocity).max() <= 1e-8 * max(1.0, np.abs(velocity).max())
        assert np.abs(drift - acceleration).max() <= 1e-6 * max(1.0, np.abs(acceleration).max())


# --- tests: robofmu against the oracle ------------------------------------------------


def test_chain_joints(robot, robot_runs):
    case, _, oracle = robot
    output = robot_runs[0]["pose"]
    assert oracle.reduced_joints == oracle.chain_joints
    assert output["joints"] == oracle.chain_joints
    assert sorted(output["locked_joints"]) == sorted(oracle.locked_joints)
    assert output["dof"] == oracle.dof


def test_drive_trains_are_in_the_model(robot, robot_runs):
    """The shipped PUMA 560 and UR5 have drive files, whose armature inspect and export agree on;
    the PUMA's is not zero."""
    case, _, oracle = robot
    output = robot_runs[0]["pose"]
    if case.name in ("puma560", "ur5"):
        assert oracle.drives is not None
    expected = np.zeros(oracle.dof) if oracle.drives is None else oracle.drives["armature"]
    assert np.abs(np.array(output["armature"]) - expected).max() <= 1e-15
    if case.name == "puma560":
        assert min(output["armature"]) > 0.17


@pytest.mark.parametrize("quantity", ["M", "C", "g", "rnea", "aba", "friction"])
def test_dynamics(robot, robot_runs, quantity):
    case = robot[0]
    assert_matches_over_states(
        case.name,
        quantity,
        [(i, run["pose"][quantity], run["oracle_dynamics"][quantity]) for i, run in enumerate(robot_runs)],
    )


def test_tip_pose(robot, robot_runs):
    assert_matches_over_states(
        robot[0].name,
        "tip_pose",
        [(i, run["pose"]["tip_pose"], run["oracle_kinematics"][0]) for i, run in enumerate(robot_runs)],
    )


def test_geometric_jacobian(robot, robot_runs):
    assert_matches_over_states(
        robot[0].name,
        "J",
        [(i, run["pose"]["J"], run["oracle_kinematics"][1]) for i, run in enumerate(robot_runs)],
    )


@pytest.mark.parametrize("task", ["pose", "position"])
def test_task(robot, robot_runs, task):
    check_task(robot[0].name, task, robot_runs)


@pytest.mark.parametrize(
    "case, task",
    [(case, task) for case in ROBOT_CASES for task in case.planar_tasks],
    ids=lambda value: value if isinstance(value, str) else value.name,
)
def test_planar_task(case, task, inspect):
    oracle = PinocchioOracle(case.urdf, case.tip)
    runs = [
        {task: inspect(case.urdf, q, qd=qd, tip=case.tip, task=task), f"oracle_{task}": oracle.task(task, q, qd)}
        for q, qd, _, _ in oracle.random_states(robot_seed(case.name), STATES_PER_ROBOT)
    ]
    check_task(case.name, task, runs)


@pytest.mark.parametrize("case", [ERD_ROBOTS["erd_panda"], ERD_ROBOTS["erd_ur10"]], ids=lambda case: case.name)
def test_tilted_gravity(case, inspect):
    oracle = PinocchioOracle(case.urdf, case.tip)
    comparisons = {"g": [], "rnea": [], "aba": []}
    for index, (q, qd, qdd, tau) in enumerate(oracle.random_states(robot_seed(case.name), STATES_PER_ROBOT)):
        output = inspect(case.urdf, q, qd=qd, qdd=qdd, tau=tau, tip=case.tip, gravity=TILTED_GRAVITY)
        expected = oracle.dynamics(q, qd, qdd, tau, gravity=TILTED_GRAVITY)
        for quantity, entries in comparisons.items():
            entries.append((index, output[quantity], expected[quantity]))
    for quantity, entries in comparisons.items():
        assert_matches_over_states(case.name, f"{quantity} (gravity {TILTED_GRAVITY})", entries)


def test_qdd_and_tau_default_to_zero(inspect):
    """Without --qdd and --tau, rnea uses qdd = 0 and aba uses tau = 0."""
    case = ERD_ROBOTS["erd_panda"]
    oracle = PinocchioOracle(case.urdf, case.tip)
    zero = np.zeros(oracle.dof)
    comparisons = {"rnea": [], "aba": []}
    for index, (q, qd, _, _) in enumerate(oracle.random_states(robot_seed(case.name), 5)):
        output = inspect(case.urdf, q, qd=qd, tip=case.tip)
        expected = oracle.dynamics(q, qd, zero, zero)
        for quantity, entries in comparisons.items():
            entries.append((index, output[quantity], expected[quantity]))
    for quantity, entries in comparisons.items():
        assert_matches_over_states(case.name, f"{quantity} (defaults)", entries)


# --- tests: the CLI surface -----------------------------------------------------------


def test_summary_names_every_joint(robot, robofmu):
    case, tip, oracle = robot
    result = subprocess.run(
        [robofmu, "inspect", "--robot", case.urdf, f"--tip={tip}"], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stderr
    missing = [name for name in oracle.chain_joints + oracle.locked_joints if name not in result.stdout]
    assert not missing, f"summary does not name {missing}:\n{result.stdout}"


@pytest.mark.parametrize("flag", ["q", "qd", "qdd", "tau"])
def test_wrong_vector_length_is_a_usage_error(flag, robofmu):
    case = ERD_ROBOTS["erd_ur5"]
    vectors = {"q": "0,0,0,0,0,0"} | {flag: "0.1,0.2"}
    args = [robofmu, "inspect", "--robot", case.urdf, f"--tip={case.tip}"]
    args += [f"--{name}={values}" for name, values in vectors.items()]
    result = subprocess.run(args, capture_output=True, text=True)
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    message = result.stderr.strip()
    assert message and "\n" not in message, f"stderr is not one line:\n{result.stderr}"
