"""Table trajectories end to end: `robofmu export --trajectory-table FILE` of the shipped examples
(examples/ur5_waypoints.csv, seven pose waypoints of the UR5; examples/panda_moveit_joints.csv, a
seven-point MoveIt joint trajectory of the Panda) tracks within 1 mm in both systems. Independent
oracles: the Trajectory FMU (run by fmpy) against scipy's CubicSpline through the same samples
(clamped for a held table, periodic for a repeated one), the joint table's task coordinates
against Pinocchio's forward kinematics of its rows, and the co-simulated loop against the
continuous one (Pinocchio + Radau, robofmu_scripts.reference).
"""

import csv
import json

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.interpolate import CubicSpline

from conftest import ERD_ROBOTS_DIR, REPO_ROOT, checked_run, simulate
from robofmu_scripts import reference
from robofmu_scripts.reference import RobotReference

EXAMPLES = REPO_ROOT / "examples"
# name: (URDF, tip, table)
ARMS = {
    "ur5": (REPO_ROOT / "robots/ur5.urdf", "tool0", EXAMPLES / "ur5_waypoints.csv"),
    "panda": (ERD_ROBOTS_DIR / "panda_description/urdf/panda.urdf", "panda_link8", EXAMPLES / "panda_moveit_joints.csv"),
}
POSITION_BOUND = 1e-3


def read_csv(path):
    rows = [row for row in csv.reader(path.read_text().splitlines()) if row and not row[0].startswith("#")]
    return rows[0], np.array(rows[1:], dtype=float)


@pytest.fixture(scope="module")
def exports(robofmu, tmp_path_factory):
    done = {}

    def export(arm, end="hold"):
        if (arm, end) not in done:
            urdf, tip, table = ARMS[arm]
            out = tmp_path_factory.mktemp(f"table_{arm}_{end}")
            result = checked_run([robofmu, "export", "--robot", urdf, "--tip", tip, "--out", out, "--name", arm,
                                  "--trajectory-table", table, "--table-end", end])
            done[(arm, end)] = (out, result.stdout)
        return done[(arm, end)]

    return export


@pytest.mark.parametrize("kind", ["System", "DrivenSystem"])
@pytest.mark.parametrize("arm", list(ARMS))
def test_a_seven_sample_table_tracks_within_a_millimetre(robofmu, exports, arm, kind):
    out, stdout = exports(arm)
    assert "trajectory: the table's 7 samples" in stdout, stdout
    summary, _ = simulate(robofmu, out / f"{arm}_{kind}.ssp")
    assert summary["failure"] is None, summary["failure"]
    position = summary["tracking"]["position_error"]["max"]
    assert position <= POSITION_BOUND, f"{arm} {kind}: max position error {position:.3e} m over the whole run"


@pytest.mark.parametrize("end", ["hold", "repeat"])
def test_the_table_loop_approaches_the_continuous_loop(robofmu, exports, end, tmp_path):
    """The UR5's System over one pass of its table (and into the repeat or the hold after it): the
    co-simulated joint positions approach the continuous loop's at least as O(h)."""
    out, _ = exports("ur5", end)
    system = out / "ur5_System.ssp"
    stop = 7.0
    expected = reference.system_loop(system).simulate(np.arange(0, round(stop / 0.01) + 1) * 0.01)
    errors = []
    for step in (1e-3, 5e-4):
        csv_path = tmp_path / f"h{step}.csv"
        simulate(robofmu, system, "--stop", stop, "--step", step, "--csv", csv_path, "--record-every", round(0.01 / step))
        data = np.genfromtxt(csv_path, delimiter=",", names=True, deletechars="")
        q = np.column_stack([data[f"Manipulator.q[{i}]"] for i in range(1, 7)])
        errors.append(np.abs(q - expected.q).max())
    assert errors[0] / errors[1] > 1.6 and errors[0] < 1e-4, f"{end}: max |q - q_reference| {errors} rad at h = 1, 0.5 ms"


def trajectory_outputs(out, arm, stop):
    names = [f"{base}[{j}]" for base in ("xd", "xd_dot", "xd_ddot") for j in range(1, 7)]
    result = simulate_fmu(str(out / f"{arm}_Trajectory.fmu"), stop_time=stop, output_interval=0.01, output=names)
    return result["time"], np.column_stack([result[name] for name in names]).reshape(-1, 3, 6)


@pytest.mark.parametrize("end", ["hold", "repeat"])
def test_the_trajectory_fmu_is_scipys_cubic_spline(exports, end):
    """The waypoints' first and last rows agree, so the table may repeat: scipy's periodic spline
    then; a held table is the spline with zero end velocities, resting (xd_ddot = 0) at and after
    its ends."""
    out, _ = exports("ur5", end)
    _, table = read_csv(ARMS["ur5"][2])
    time, points = table[:, 0] - table[0, 0], table[:, 1:]
    spline = CubicSpline(time, points, bc_type="clamped" if end == "hold" else "periodic")
    duration = time[-1]
    t, outputs = trajectory_outputs(out, "ur5", 2.5 * duration)
    if end == "hold":
        inside = np.minimum(t, duration)
        expected = np.stack([spline(inside), spline(inside, 1), spline(inside, 2)], axis=1)
        expected[(t <= 0.0) | (t >= duration), 1:] = 0.0
    else:
        expected = np.stack([spline(t % duration, d) for d in range(3)], axis=1)
    error = np.abs(outputs - expected).max(axis=(0, 2))
    assert error.max() < 1e-10, f"{end}: max |FMU - scipy| of xd, xd_dot, xd_ddot: {error}"


def test_a_joint_table_becomes_pinocchios_forward_kinematics(exports):
    """At each sample's time the Trajectory's xd is the tip pose of that row of joint positions
    (positions, and the rotations the roll-pitch-yaw angles make: the angles are unwrapped)."""
    out, _ = exports("panda")
    urdf, tip, path = ARMS["panda"]
    _, table = read_csv(path)
    reference = RobotReference(urdf, "pose", tip=tip)
    result = simulate_fmu(str(out / "panda_Trajectory.fmu"), stop_time=table[-1, 0], output_interval=0.5,
                          output=[f"xd[{j}]" for j in range(1, 7)])
    xd = np.column_stack([result[f"xd[{j}]"] for j in range(1, 7)])
    np.testing.assert_allclose(result["time"], table[:, 0], atol=1e-12)
    for row, x in zip(table[:, 1:], xd):
        expected = reference.task_coordinates(row)
        np.testing.assert_allclose(x[:3], expected[:3], atol=1e-12)
        np.testing.assert_allclose(rotation(x[3:]), rotation(expected[3:]), atol=1e-12)


def rotation(rpy):
    roll, pitch, yaw = rpy
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


@pytest.mark.parametrize("edit, message", [
    (lambda text: text.replace("2.0,-0.250", "0.5,-0.250"), "line 6, column 1 (time)"),
    (lambda text: text.replace("-0.240,0.440", "-0.240,nan"), "line 7, column 3 (y)"),
    (lambda text: text.replace("time,x,y,z,roll,pitch,yaw", "time,x,y,z"), "line 3: the header is 'time,x,y,z'; expected time,x,y,z,roll,pitch,yaw"),
])
def test_export_refuses_a_bad_table_naming_file_line_and_column(robofmu, tmp_path, edit, message):
    table = tmp_path / "bad.csv"
    table.write_text(edit(ARMS["ur5"][2].read_text()))
    result = checked_run([robofmu, "export", "--robot", ARMS["ur5"][0], "--out", tmp_path / "out",
                          "--trajectory-table", table], allowed=(2,))
    assert f"{table} {message}" in result.stderr, result.stderr
    assert not (tmp_path / "out").exists()


def test_the_bounds_take_the_tables_norms_and_region(robofmu):
    """||xd||, ||xd_dot||, ||xd_ddot|| over the pass are the sup norms of scipy's clamped spline
    (dense samples; xd_ddot is linear on each segment, so its largest norm is at a knot), and the
    region's extremes lie on the table's pass."""
    result = checked_run([robofmu, "bounds", "--robot", ARMS["ur5"][0], "--task", "pose", "--tube", "0.01",
                          "--trajectory", f"table={ARMS['ur5'][2]}", "--json"])
    bounds = json.loads(result.stdout)
    _, table = read_csv(ARMS["ur5"][2])
    time, points = table[:, 0] - table[0, 0], table[:, 1:]
    spline = CubicSpline(time, points, bc_type="clamped")
    t = np.linspace(0.0, time[-1], 200_001)
    for key, derivative in [("xd_norm", 0), ("xd_dot_norm", 1), ("xd_ddot_norm", 2)]:
        expected = np.linalg.norm(spline(t, derivative), axis=1).max()
        assert bounds[key] == pytest.approx(expected, rel=1e-8), key
    times = [extreme["t"] for extreme in bounds["extremes"].values() if extreme and "t" in extreme]
    assert times and all(0.0 <= t <= time[-1] for t in times), times
