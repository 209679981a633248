"""Every arm a user brings tracks at 1 ms with the defaults of `robofmu export --robot URDF --tip LINK`:
six example-robot-data arms, frictionless (UR10, Kinova, SO-101), lightly damped (Panda) and with
the stiff Gazebo friction of their URDFs (xArm7, z1), follow the default 5 cm circle in both systems
to 1 mm and 5 mrad from t = 2 s. The friction-stiff Manipulator's steps keep q within 1e-6 rad of a
Radau plant's in the same loop (robofmu_scripts.radau_plant). Changed drive gains keep the integral's
start torque and are checked against the step limit.
"""

import csv

import numpy as np
import pytest

from conftest import ERD_ROBOTS_DIR, checked_run, simulate
from robofmu_scripts import radau_plant

# (URDF under example-robot-data's robots, tip, task)
ARMS = {
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "tool0", "pose"),
    "kinova": ("kinova_description/robots/kinova.urdf", "j2s6s200_end_effector", "pose"),
    "panda": ("panda_description/urdf/panda.urdf", "panda_hand_tcp", "pose"),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "link_eef", "pose"),
    "z1": ("z1_description/urdf/z1.urdf", "link06", "pose"),
    "so101": ("so_arm_description/urdf/so101.urdf", "gripper_frame_link", "position"),
}
SETTLED_FROM = 2.0
POSITION_BOUND = 1e-3
ORIENTATION_BOUND = 5e-3


@pytest.fixture(scope="module")
def exports(robofmu, tmp_path_factory):
    done = {}

    def export(arm):
        if arm not in done:
            urdf, tip, task = ARMS[arm]
            out = tmp_path_factory.mktemp(f"arm_{arm}")
            result = checked_run([robofmu, "export", "--robot", ERD_ROBOTS_DIR / urdf, "--tip", tip, "--task", task,
                                  "--out", out, "--name", arm])
            done[arm] = (out, result.stdout)
        return done[arm]

    return export


@pytest.mark.parametrize("kind", ["System", "DrivenSystem"])
@pytest.mark.parametrize("arm", list(ARMS))
def test_the_default_export_tracks_the_circle(robofmu, exports, arm, kind):
    out, _ = exports(arm)
    summary, _ = simulate(robofmu, out / f"{arm}_{kind}.ssp", "--stop", 12, "--settle", SETTLED_FROM)
    assert summary["failure"] is None, summary["failure"]
    tracking = summary["tracking"]
    position = tracking["position_error"]["max_settled"]
    assert position <= POSITION_BOUND, f"{arm} {kind}: max position error from t = 2 s {position:.3e} m"
    if ARMS[arm][2] == "pose":
        orientation = tracking["orientation_error"]["max_settled"]
        assert orientation <= ORIENTATION_BOUND, f"{arm} {kind}: max orientation error {orientation:.3e} rad"


def test_the_export_says_how_the_integral_beats_friction(exports):
    _, stdout = exports("xarm7")
    assert "integral: Ki_i = alpha_i (Kp_i + viscous_i)" in stdout, stdout
    assert "takes it implicitly" in stdout, stdout


@pytest.mark.parametrize("arm", ["z1"])
def test_the_friction_stiff_manipulator_stays_with_a_radau_plant(robofmu, exports, arm, tmp_path):
    """0.4 s of the loop (the circle's start, where the torques change fastest) against the same loop
    with the plant integrated by Radau (BENCHMARKS.md has the whole 12 s)."""
    out, _ = exports(arm)
    system = out / f"{arm}_System.ssp"
    table = tmp_path / "run.csv"
    simulate(robofmu, system, "--stop", 0.4, "--csv", table)
    data = np.genfromtxt(table, delimiter=",", names=True, deletechars="")
    t, q_radau = radau_plant.run(system, 0.4)
    q = np.column_stack([data[f"Manipulator.q[{i}]"] for i in range(1, q_radau.shape[1] + 1)])
    np.testing.assert_array_equal(data["time"], t)
    error = np.abs(q - q_radau).max()
    assert error < 1e-6, f"{arm}: max |q - q_radau| = {error:.3e} rad"


def initial_torques(robofmu, system, tmp_path, *settings):
    table = tmp_path / "start.csv"
    args = [arg for setting in settings for arg in ("--set", setting)]
    simulate(robofmu, system, "--stop", 0.002, "--csv", table, *args)
    with open(table) as file:
        row = next(csv.DictReader(file))
    return np.array([float(row[name]) for name in row if name.startswith("PiDrive.tau[")])


def test_new_gains_keep_the_integrals_start_torque(robofmu, exports, tmp_path):
    """xi0 is recomputed as (old Ki xi0) / new Ki, so the arm starts held as before."""
    out, _ = exports("ur10")
    system = out / "ur10_System.ssp"
    before = initial_torques(robofmu, system, tmp_path)
    after = initial_torques(robofmu, system, tmp_path, "PiDrive.ki[2]=5000", "PiDrive.gamma[3]=1")
    np.testing.assert_allclose(after, before, rtol=1e-12, atol=1e-12)
    assert abs(before[1]) > 10, "the shoulder holds the arm against gravity"


def test_gains_past_the_step_limit_are_named_and_refused_with_strict(robofmu, exports):
    out, _ = exports("ur10")
    system = out / "ur10_System.ssp"
    gains = [arg for i in range(1, 7) for arg in ("--set", f"PiDrive.gamma[{i}]=10")]
    summary, _ = simulate(robofmu, system, "--stop", 0.01, *gains)
    assert any("past its step limit" in w and "wrist_3_joint" in w for w in summary["start_warnings"]), summary
    # Gauss-Seidel's limit is exact; Jacobi's is sufficient only, so past it the loop is not shown stable.
    assert any("so the loop is unstable" in w for w in summary["start_warnings"]), summary
    jacobi, _ = simulate(robofmu, system, "--stop", 0.01, "--master", "jacobi", *gains)
    assert any("past its step limit" in w and "no longer shown stable" in w and "unstable" not in w
               for w in jacobi["start_warnings"]), jacobi
    strict = checked_run([robofmu, "simulate", system, "--stop", 0.01, "--strict", *gains], allowed=(1,))
    assert "past its step limit" in strict.stderr and "--strict" in strict.stderr
    default, _ = simulate(robofmu, system, "--stop", 0.01)
    assert default["start_warnings"] == []
