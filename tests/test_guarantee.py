"""`robofmu tune`'s guarantee against the co-simulated closed loop.

For each design, tune (--json --params-out) gives kp, ki, gamma, K and the bounds
    |z(t)| <= sigma for all t >= t0,   |z(t)| <= c for t >= t0 + T,   z = (x~, xi, v~),
for an initial error |z(t0)| <= z0. The robot's DrivenSystem runs the design's guaranteed (huge)
gamma at a 1 ms step (`robofmu simulate SYSTEM --params FILE`), started on the guarantee's
extreme: the tip z0 (1 - 1e-9) from xd(t0) (found here by inverse kinematics with Pinocchio),
qd0 = vd(t0), xi = 0, so |z(t0)| <= z0.

Checked besides: tune's numbers against the paper's formulas (with the README's corrections),
its model bounds against Pinocchio on every configuration the loop visits, and the gamma
sweep of scripts/gamma_sweep.py.

Theorem 1's T (Appendix B, eta' = 1.01 eta) is 0 when z0 <= eta' and hundreds of seconds
otherwise; tune also reports T_sublevel (the comparison ODE of V on sublevel sets), the c check
then runs from there.
"""

import json
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO_ROOT, ROBOTS_DIR, simulate
from robofmu_scripts import reference

CICESE_CIRCLE = "shape=circle;x0=-0.56,-0.28;radius=0.05;period=4;axes=1,2"
DESIGNS = {
    # The gain search: the smallest gamma for z0 = 5 mm in a 5 cm tube (T = 0: z0 <= eta').
    "cicese_search": {
        "robot": "cicese_2dof", "task": "planar-xz", "trajectory": CICESE_CIRCLE, "tube": 0.05, "z0": 0.005,
        "q0": [0.3, 1.6], "extra": ("--search",), "stop": 4.0,
    },
    # Given gains and a small theta: eta' < z0, so T > 0 (Appendix B ~ 500 s, sublevel ~ 17 s).
    "cicese_settling": {
        "robot": "cicese_2dof", "task": "planar-xz", "trajectory": CICESE_CIRCLE, "tube": 0.05, "z0": 0.008,
        "q0": [0.3, 1.6], "extra": ("--kp=8.8", "--K=2", "--ki-fraction=0.99", "--theta=1e-3"), "stop": 20.0,
    },
    # PUMA 560, position task (redundant: n = 6 > m = 3, tune says the guarantee does not close).
    "puma_search": {
        "robot": "puma560", "task": "position", "trajectory": "shape=circle;x0=0.635,-0.15,0.112;radius=0.05;"
        "period=4;axes=1,3", "tube": 0.05, "z0": 1e-4, "q0": [0.0, 0.8, -2.8, 0.2, -0.7, 0.3], "extra": ("--search",),
        "stop": 4.0,
    },
    # UR5, pose task (n = m = 6): a circle in the horizontal plane through x(q0).
    "ur5_search": {
        "robot": "ur5", "task": "pose",
        "trajectory": "shape=circle;x0=0.5446,0.1092,0.2353,2.9783,-0.0502,-1.8667;radius=0.05;period=4;axes=1,2",
        "tube": 0.05, "z0": 1e-3, "q0": [0.0, -1.2, 1.6, -1.8, -np.pi / 2, 0.3], "extra": ("--search",), "stop": 4.0,
    },
}
STEP = 1e-3
# The keys the tests rely on; where tune's name differs from the planned one, both.
EXPECTED_KEYS = [
    "kM", "kC", "kg", "lambda_min_M", "lambda_max_M", "kJ", "kJp", "kdJp", "qd_max", "xd_norm", "xd_dot_norm",
    "xd_ddot_norm", "alpha", "ki_max", "kp", "ki", "gamma", ("K", "lambda_K"), "s0", "s1", "s2", "lambda1",
    "lambda1_paper", "lambda2", "lambda3", "eps", "eta", "sigma", "eta_prime", "c", "T",
    ("step_limit_gauss_seidel", "h_max_gauss_seidel"), ("step_limit_jacobi", "h_max_jacobi"), "rho", "z0",
]


def value(design, key):
    """design[key], key a name or a tuple of alternative names."""
    for name in (key,) if isinstance(key, str) else key:
        if name in design:
            return design[name]
    raise KeyError(key)


@pytest.fixture(scope="module")
def designs(tune):
    def design(name):
        case = DESIGNS[name]
        return tune(
            case["robot"], case["task"], case["trajectory"], case["tube"], case["z0"], case["q0"], case["extra"]
        )

    return design


def start_on_the_initial_error(robot, design_file):
    """(q0, qd0): the tip z0 (1 - 1e-9) from xd(t0) towards the circle's centre, by damped Newton from the
    design's q0 (which starts on xd(t0)), and qd0 = vd(t0), so that v~(t0) = 0 and |z(t0)| = |x~(t0)|."""
    design = json.loads(design_file.read_text())
    n, m = robot.dof, robot.task_dimension
    q = np.array([design["Manipulator"][f"q0[{i}]"] for i in range(1, n + 1)])
    trajectory = design["Trajectory"]
    path = reference.Trajectory(
        shape={0: "constant", 1: "circle", 2: "quintic"}[trajectory["shape"]],
        x0=np.array([trajectory[f"x0[{j}]"] for j in range(1, m + 1)]),
        x1=np.array([trajectory[f"x1[{j}]"] for j in range(1, m + 1)]),
        radius=trajectory.get("radius", 0.0), period=trajectory.get("period", 1.0),
        circle_axes=(trajectory.get("circle_axis1", 1), trajectory.get("circle_axis2", 2)),
        t_start=trajectory["t_start"], duration=trajectory.get("duration", 1.0), ramp=trajectory.get("ramp", 0.0),
    )
    xd, xd_dot, _ = path(trajectory["t_start"])
    towards = path.x0 - xd
    z0 = design["guarantee"]["z0"]
    target = xd + (1 - 1e-9) * z0 * towards / np.linalg.norm(towards)
    for _ in range(50):
        x, jacobian = robot.task_coordinates_and_jacobian(q)
        error = robot.task_error(target, x)
        if np.linalg.norm(error) < 1e-15:
            break
        q = q + reference.pseudoinverse(jacobian, 0.0) @ error
    x, jacobian = robot.task_coordinates_and_jacobian(q)
    gain = np.array([design["Rmrc"][f"K[{j}]"] for j in range(1, m + 1)])
    qd0 = reference.pseudoinverse(jacobian, 0.0) @ (xd_dot + gain * robot.task_error(xd, x))
    return q, qd0


class LoopRun:
    """The recorded loop: time, q, and |z| = |(x~, xi, v~)| from simulate's CSV."""

    def __init__(self, csv_path, summary):
        data = np.genfromtxt(csv_path, delimiter=",", names=True, deletechars="")
        names = data.dtype.names
        self.t = data["time"]
        self.q = np.column_stack([data[n] for n in names if n.startswith("DrivenManipulator.q[")])
        parts = [n for n in names if n.startswith(("Rmrc.x_err[", "DrivenManipulator.xi[", "DrivenManipulator.v_err["))]
        self.z_norm = np.sqrt(sum(data[n] ** 2 for n in parts))
        self.summary = summary


@pytest.fixture(scope="module")
def closed_loops(robofmu, designs, exported, tmp_path_factory):
    """The co-simulated loop of each design in the robot's DrivenSystem, run once per module."""
    runs = {}

    def closed_loop(name):
        if name not in runs:
            case = DESIGNS[name]
            _, params = designs(name)
            system = exported(case["robot"], case["task"]).systems["DrivenSystem"]
            robot = reference.system_robot(system)
            q0, qd0 = start_on_the_initial_error(robot, params)
            settings = []
            for i in range(robot.dof):
                settings += ["--set", f"DrivenManipulator.q0[{i + 1}]={float(q0[i])!r}"]
                settings += ["--set", f"DrivenManipulator.qd0[{i + 1}]={float(qd0[i])!r}"]
                settings += ["--set", f"DrivenManipulator.xi0[{i + 1}]=0"]
            csv = tmp_path_factory.mktemp(name) / "loop.csv"
            summary, _ = simulate(robofmu, system, "--params", params, "--step", STEP, "--stop", case["stop"],
                                  "--csv", csv, *settings)
            runs[name] = LoopRun(csv, summary)
        return runs[name]

    return closed_loop


@pytest.mark.parametrize("name", list(DESIGNS))
def test_tune_writes_the_expected_json_and_params(designs, name):
    design, params_path = designs(name)
    missing = [key for key in EXPECTED_KEYS if not any(k in design for k in ((key,) if isinstance(key, str) else key))]
    assert not missing, f"tune --json lacks {missing}; it has {sorted(design)}"
    params = json.loads(params_path.read_text())
    assert set(params) >= {"robot", "urdf_sha256", "tip", "task", "Rmrc", "PiDrive", "Manipulator",
                           "DrivenManipulator", "Trajectory", "guarantee"}
    assert (params["robot"], params["task"]) == (DESIGNS[name]["robot"], DESIGNS[name]["task"])
    for key in ("sigma", "c", "T", "z0"):
        assert params["guarantee"][key] == pytest.approx(design[key], rel=1e-12), key
    n = design["dof"]
    for kind in ("PiDrive", "DrivenManipulator"):
        for key in ("kp", "ki", "gamma"):
            assert [params[kind][f"{key}[{i}]"] for i in range(1, n + 1)] == pytest.approx([design[key]] * n, rel=1e-12)
    m = design["m"]
    np.testing.assert_allclose([params["Rmrc"][f"K[{j}]"] for j in range(1, m + 1)], value(design, ("K", "lambda_K")))
    if design["redundant"]:
        assert design["caveat"], "a redundant robot (n > m) must come with the caveat of the README's correction 7"


@pytest.mark.parametrize("name", list(DESIGNS))
def test_tune_follows_the_papers_formulas(designs, name):
    """(27), (38) with the sharper lambda1 (README, correction 2), (40), (43)-(46), (56)-(59), Appendix B."""
    d, _ = designs(name)
    kp, ki, alpha, gain = d["kp"], d["ki"], d["alpha"], value(d, ("K", "lambda_K"))
    lmin, lmax, kj = d["lambda_min_M"], d["lambda_max_M"], d["kJ"]
    assert alpha == pytest.approx(ki / kp, rel=1e-12)
    assert d["ki_max"] == pytest.approx(2 * kp**2 * lmin / (lmax**2 - lmin**2), rel=1e-12)
    assert ki < d["ki_max"], "(40) must be strict"
    assert gain > kj**2 / (4 * kp), "(46) must hold"
    block = np.array([[alpha * kp + alpha**2 * lmin / 2, alpha * lmin / 2], [alpha * lmin / 2, lmin / 2]])
    paper_p1 = np.array(
        [[0.5, 0, 0], [0, alpha * kp + alpha**2 * lmin / 2, -alpha * lmax / 2], [0, -alpha * lmax / 2, lmin / 2]]
    )
    p2 = np.array(
        [[0.5, 0, 0], [0, alpha * kp + alpha**2 * lmax / 2, alpha * lmax / 2], [0, alpha * lmax / 2, lmax / 2]]
    )
    q = np.array([[gain, 0, -kj / 2], [0, alpha * ki, 0], [-kj / 2, 0, kp]])
    lambda1 = min(0.5, np.linalg.eigvalsh(block)[0])
    lambda2, lambda3 = np.linalg.eigvalsh(p2)[-1], np.linalg.eigvalsh(q)[0]
    assert d["lambda1"] == pytest.approx(lambda1, rel=1e-9)
    assert d["lambda1_paper"] == pytest.approx(np.linalg.eigvalsh(paper_p1)[0], rel=1e-6, abs=1e-15)
    assert d["lambda1"] >= d["lambda1_paper"]
    assert d["lambda2"] == pytest.approx(lambda2, rel=1e-9)
    assert d["lambda3"] == pytest.approx(lambda3, rel=1e-9)

    s0, s1, s2, eps = d["s0"], d["s1"], d["s2"], d["eps"]
    assert 0 < eps < lambda3 / s2, "(57)"
    margin = lambda3 - eps * s2
    eta = (eps * s1 + np.sqrt(eps**2 * s1**2 + 4 * eps * s0 * margin)) / (2 * margin)
    delta = np.sqrt(lambda2 / lambda1)
    sigma = delta * max(d["z0"], eta)
    assert d["eta"] == pytest.approx(eta, rel=1e-9)
    assert d["sigma"] == pytest.approx(sigma, rel=1e-9)
    assert d["gamma"] == pytest.approx((sigma**2 * s2 + sigma * s1 + s0) / eps, rel=1e-9), "(56)"
    assert d["eta_prime"] > eta
    assert d["c"] == pytest.approx(delta * d["eta_prime"], rel=1e-9), "(61)"
    decrease = -margin * d["eta_prime"] ** 2 + eps * s1 * d["eta_prime"] + eps * s0
    settling = 0.0 if d["z0"] <= d["eta_prime"] else (lambda1 * d["eta_prime"] ** 2 - lambda2 * d["z0"] ** 2) / decrease
    assert d["T"] == pytest.approx(settling, rel=1e-9, abs=1e-12), "Appendix B"
    if "T_sublevel" in d:
        assert 0 <= d["T_sublevel"] <= d["T"] + 1e-12
    assert d["sigma"] <= d["rho"] * (1 + 1e-12), "self-consistency: the state stays in the tube"
    velocity_gain = kp + d["gamma"]
    assert value(d, ("step_limit_gauss_seidel", "h_max_gauss_seidel")) == pytest.approx(2 * lmin / velocity_gain)
    assert value(d, ("step_limit_jacobi", "h_max_jacobi")) == pytest.approx(lmin / velocity_gain)


@pytest.mark.parametrize("name", list(DESIGNS))
def test_closed_loop_stays_within_sigma_and_c(closed_loops, designs, name):
    design, _ = designs(name)
    result = closed_loops(name)
    norm = result.z_norm
    assert np.all(np.isfinite(norm)), f"{name}: the loop diverged"
    assert norm[0] <= design["z0"], f"{name}: |z(t0)| = {norm[0]:.6e} > z0 = {design['z0']}"
    assert norm[0] >= 0.999 * design["z0"], f"{name}: |z(t0)| = {norm[0]:.6e}, meant z0 = {design['z0']}"
    worst = norm.max()
    print(
        f"{name}: gamma {design['gamma']:.3e}, sigma {design['sigma']:.4e}, c {design['c']:.4e}, "
        f"T {design['T']:.4g} s, "
        f"T_sublevel {design.get('T_sublevel', float('nan')):.4g} s; observed max |z| {worst:.4e}, "
        f"|z| over the last second {norm[result.t >= result.t[-1] - 1.0].max():.4e}, final {norm[-1]:.4e}"
    )
    assert worst <= design["sigma"], f"{name}: max |z| = {worst:.4e} > sigma = {design['sigma']:.4e}"
    checked = False
    for key in ("T", "T_sublevel"):
        if key in design and design[key] <= result.t[-1]:
            after = norm[result.t >= result.t[0] + design[key]]
            assert after.max() <= design["c"], (
                f"{name}: max |z| for t >= {key} = {after.max():.4e} > c = {design['c']:.4e}"
            )
            checked = True
    assert checked, f"{name}: neither T = {design['T']} s nor T_sublevel falls inside the {result.t[-1]} s run"


@pytest.mark.parametrize("name", ["cicese_search", "puma_search"])
def test_model_bounds_hold_on_the_visited_configurations(closed_loops, designs, exported, name):
    """Pinocchio's M (with the exported plant's drive trains), g and task Jacobian along the
    co-simulated loop stay within tune's bounds."""
    case = DESIGNS[name]
    design, _ = designs(name)
    robot = reference.system_robot(exported(case["robot"], case["task"]).systems["DrivenSystem"])
    result = closed_loops(name)
    worst = {"lambda_min_M": np.inf, "lambda_max_M": 0.0, "kJ": 0.0, "kJp": 0.0, "kg": 0.0}
    for q in result.q[::20]:
        eigenvalues = np.linalg.eigvalsh(robot.mass_matrix(q))
        _, jacobian = robot.task_coordinates_and_jacobian(q)
        singular_values = np.linalg.svd(jacobian, compute_uv=False)
        gravity = reference.pin.computeGeneralizedGravity(robot.model, robot.data, robot.pinocchio_q(q))
        worst["lambda_min_M"] = min(worst["lambda_min_M"], eigenvalues[0])
        worst["lambda_max_M"] = max(worst["lambda_max_M"], eigenvalues[-1])
        worst["kJ"] = max(worst["kJ"], singular_values[0])
        worst["kJp"] = max(worst["kJp"], 1.0 / singular_values[-1])
        worst["kg"] = max(worst["kg"], np.linalg.norm(gravity))
    tolerance = 1e-9
    assert worst["lambda_min_M"] >= design["lambda_min_M"] * (1 - tolerance), worst
    for key in ("lambda_max_M", "kJ", "kJp", "kg"):
        assert worst[key] <= design[key] * (1 + tolerance), f"{key}: visited {worst[key]:.6g} > bound {design[key]:.6g}"
    assert design["kM"] >= design["lambda_max_M"] * (1 - tolerance)


def test_simulate_reports_the_guarantee_it_checked(closed_loops, designs):
    """simulate's own summary judges the run against the design's sigma and c as the test does."""
    design, _ = designs("cicese_search")
    result = closed_loops("cicese_search")
    tracking = result.summary["tracking"]
    assert tracking["guarantee"]["sigma"] == pytest.approx(design["sigma"], rel=1e-12)
    assert tracking["z"]["max"] == pytest.approx(result.z_norm.max(), rel=1e-9)
    assert tracking["guarantee"]["sigma_holds"] is True


def test_gamma_sweep_prints_the_table_and_stays_below_c_at_the_guaranteed_gamma(robofmu, designs, exported, tmp_path):
    case = DESIGNS["cicese_search"]
    design, params = designs("cicese_search")
    system = exported(case["robot"], case["task"]).systems["DrivenSystem"]
    table_path, plot_path = tmp_path / "sweep.csv", tmp_path / "sweep.png"
    done = subprocess.run([sys.executable, REPO_ROOT / "scripts" / "gamma_sweep.py", system, "--params", params,
                           "--factors", "1,1e-2,1e-4", "--step", repr(STEP), "--periods", "1", "--robofmu", robofmu,
                           "--csv", table_path, "--plot", plot_path], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "ultimate |z|" in done.stdout and len(done.stdout.splitlines()) >= 4, done.stdout
    rows = np.genfromtxt(table_path, delimiter=",", names=True)
    assert set(rows.dtype.names) >= {"gamma", "factor", "ultimate", "c", "ratio", "max", "sigma"}
    np.testing.assert_array_equal(rows["factor"], [1.0, 1e-2, 1e-4])
    np.testing.assert_allclose(rows["gamma"], rows["factor"] * design["gamma"], rtol=1e-12)
    np.testing.assert_allclose(rows["ratio"], rows["ultimate"] / design["c"], rtol=1e-12)
    assert np.all(np.isfinite(rows["ultimate"]))
    assert rows["ultimate"][0] < design["c"], rows[0]
    assert plot_path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_export_takes_the_design_and_refuses_one_for_another_robot(robofmu, designs, tmp_path):
    """`robofmu export --params`: every unit starts from the design; another robot's design is refused."""
    _, params = designs("cicese_search")
    design = json.loads(params.read_text())
    out = tmp_path / "designed"
    urdf = ROBOTS_DIR / "cicese_2dof.urdf"
    done = subprocess.run([str(robofmu), "export", "--robot", str(urdf), "--task", "planar-xz", "--params",
                           str(params), "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "unstable with these gains; run the DrivenSystem" in done.stdout, done.stdout
    from fmpy.ssp.ssd import read_ssv

    system = out / "cicese_2dof_planar_xz_DrivenSystem.ssp"
    written = {p.name: float(p.value) for p in read_ssv(str(system), resource="resources/DrivenManipulator.ssv").parameters
               if p.type == "Real"}
    for name, value in design["DrivenManipulator"].items():
        assert written[name] == value, f"{name}: the .ssv has {written[name]}, the design {value}"
    refused = subprocess.run([str(robofmu), "export", "--robot", str(ROBOTS_DIR / "ur5.urdf"), "--params",
                              str(params), "--out", str(tmp_path / "other")], capture_output=True, text=True)
    assert refused.returncode == 1
    assert "the design was made for robot 'cicese_2dof', but this export has robot 'ur5'" in refused.stderr, (
        refused.stderr
    )
