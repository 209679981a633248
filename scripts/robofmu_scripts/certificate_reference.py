"""Independent oracle: the loop of docs/certificate.md with Pinocchio's dynamics (through
robofmu_scripts.reference's RobotReference, with the drive trains' armature and friction); it
does not call robofmu's math. The shipped robots' certificate cases, every quantity of the doc's
sections 1 and 4 at (t, q), the region of a tube by inverse kinematics, the comparison system (C)
as the doc writes it, and the continuous closed loop from the certificate's extreme start
(solve_ivp Radau with the fast loop's Jacobian). Used by tests/test_certificate.py and
scripts/certificate_table.py.
"""

import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp

from robofmu_scripts import ROBOTS_DIR, reference

# Made-up drive trains of the CICESE arm (armature, viscous and Coulomb friction, torque limits).
FRICTION_DRIVES = ROBOTS_DIR.parent / "tests" / "data" / "cicese_2dof_friction.drives.toml"

# The cases of docs/certificate.md section 9: a circle of 5 cm radius and 4 s period, K = 5 I,
# alpha = 2, z0 = 1 cm in a 2 cm tube. `extra` are the flags robofmu needs for the case.
K, ALPHA, TUBE, Z0, PERIOD = 5.0, 2.0, 0.02, 0.01, 4.0
CASES = {
    "cicese": dict(name="CICESE (planar-xz)", robot="cicese_2dof", task="planar-xz", q0=[0.3, 1.6],
                   x0=[-0.56, -0.28], axes=(1, 2), kp=8.8, extra=()),
    # The PUMA 560's drive file adds friction, which the certificate does not cover: rigid joints.
    "puma": dict(name="PUMA 560 (position)", robot="puma560", task="position", q0=[0.0, 0.8, -2.8, 0.2, -0.7, 0.3],
                 x0=[0.635, -0.15, 0.112], axes=(1, 3), kp=10.0, extra=("--drives", "none")),
    "ur5": dict(name="UR5 (pose)", robot="ur5", task="pose", q0=[0.0, -1.2, 1.6, -1.8, -np.pi / 2, 0.3],
                x0=[0.5446, 0.1092, 0.2353, 2.9783, -0.0502, -1.8667], axes=(1, 2), kp=10.0, extra=()),
    "cicese_friction": dict(name="CICESE (planar-xz) with drive trains", robot="cicese_2dof", task="planar-xz",
                            q0=[0.3, 1.6], x0=[-0.56, -0.28], axes=(1, 2), kp=8.8,
                            extra=("--drives", str(FRICTION_DRIVES))),
    # Per-joint gains in a fixed pattern: the shoulder four times the elbow, gamma raising both in it.
    "cicese_pattern": dict(name="CICESE (planar-xz), drive gains 4:1", robot="cicese_2dof", task="planar-xz",
                           q0=[0.3, 1.6], x0=[-0.56, -0.28], axes=(1, 2), kp=[35.2, 8.8], extra=("--proportional",)),
}
FD_J = 1e-6  # central differences of J (rad)
FD_T = 1e-5  # central differences along (1, qd) (s)


def trajectory_spec(case):
    """The case's --trajectory for robofmu."""
    spec = CASES[case]
    axes = ",".join(map(str, spec["axes"]))
    return f"shape=circle;x0={','.join(map(repr, spec['x0']))};radius=0.05;period={PERIOD};axes={axes}"


class Model:
    """The loop's quantities at (t, q), from Pinocchio (docs/certificate.md, sections 1 and 4)."""

    def __init__(self, case, free_joints, drives=None):
        """`drives`: the drive trains robofmu certified, `drive_trains(result)` (None: rigid joints, as the
        PUMA 560 with --drives none, the UR5 whose drive file publishes no armature or friction, and the
        CICESE arm without a drive file have them)."""
        spec = CASES[case]
        self.rob = reference.RobotReference(ROBOTS_DIR / f"{spec['robot']}.urdf", spec["task"], drives=drives)
        self.trajectory = reference.Trajectory(shape="circle", x0=np.array(spec["x0"], float), radius=0.05,
                                               period=PERIOD, circle_axes=spec["axes"])
        self.n, self.m = self.rob.dof, self.rob.task_dimension
        self.md, self.dd = self.rob.model, self.rob.data
        self.K = K * np.eye(self.m)
        self.free_joints = free_joints

    def qp(self, q):
        return self.rob.pinocchio_q(q)

    def kin(self, q):
        return self.rob.task_coordinates_and_jacobian(q)

    def g(self, q):
        return pin.computeGeneralizedGravity(self.md, self.dd, self.qp(q)).copy()

    def G(self, q):
        return pin.computeGeneralizedGravityDerivatives(self.md, self.dd, self.qp(q)).copy()

    def cvel(self, q, u):
        """c_q(u) = C(q, u) u."""
        return pin.rnea(self.md, self.dd, self.qp(q), u, np.zeros(self.n)) - self.g(q)

    @staticmethod
    def pinv(J):
        return J.T @ np.linalg.inv(J @ J.T)

    def local(self, q):
        """J, J^+ and d(J^+)/dq_k (dJ/dq_k by central differences of J)."""
        x, J = self.kin(q)
        Jp = self.pinv(J)
        inv_gram = np.linalg.inv(J @ J.T)
        null = np.eye(self.n) - Jp @ J
        dJp = []
        for k in range(self.n):
            e = np.zeros(self.n)
            e[k] = FD_J
            dk = (self.kin(q + e)[1] - self.kin(q - e)[1]) / (2 * FD_J)
            dJp.append(-Jp @ dk @ Jp + null @ dk.T @ inv_gram)
        return dict(q=q, x=x, J=J, Jp=Jp, dJp=dJp, g=self.g(q))

    def coulomb(self, qd):
        """The drive trains' Coulomb friction at qd (the certificate's bounded disturbance F)."""
        return self.rob.coulomb * np.tanh(qd / self.rob.coulomb_width)

    def p_of(self, t, loc, xe):
        """p = rnea(q, vd, a0) - g + B vd, vd = J^+ y, a0 = dJ^+[vd] y + J^+ (xd'' - K^2 x~), y = xd' + K x~,
        B the viscous friction."""
        _, x1, x2 = self.trajectory(t)
        y = x1 + self.K @ xe
        vd = loc["Jp"] @ y
        dJp_vd = sum(vd[k] * loc["dJp"][k] for k in range(self.n))
        a0 = dJp_vd @ y + loc["Jp"] @ (x2 - self.K @ self.K @ xe)
        p = pin.rnea(self.md, self.dd, self.qp(loc["q"]), vd, a0) - loc["g"] + self.rob.viscous * vd
        return p, vd, a0

    def task_error(self, t, x):
        return self.rob.task_error(self.trajectory(t)[0], x)

    def vd(self, t, q):
        x, J = self.kin(q)
        return self.pinv(J) @ (self.trajectory(t)[1] + self.K @ self.task_error(t, x))

    def ptilde(self, t, q):
        loc = self.local(q)
        return self.p_of(t, loc, self.task_error(t, loc["x"]))[0]

    def along(self, f, t, q, qd):
        """d/ds f(t + s, q + s qd) at s = 0."""
        return (f(t + FD_T, q + FD_T * qd) - f(t - FD_T, q - FD_T * qd)) / (2 * FD_T)


class Region:
    """The tube's configurations: h(q) = xd(t) + offset by Newton steps with J^+ along the trajectory
    from q0 (its branch), the free joints offset within their box."""

    def __init__(self, model, q0, free_radius, centres=128):
        self.model, self.free_radius = model, free_radius
        self.times = np.linspace(0.0, PERIOD, centres, endpoint=False)
        q = self.solve(model.trajectory(0.0)[0], np.array(q0, float), steps=40)
        self.q_start = q.copy()
        self.centre = []
        for t in self.times:
            q = self.solve(model.trajectory(t)[0], q)
            self.centre.append(q.copy())

    def solve(self, target, q, steps=1):
        rob = self.model.rob
        x = self.model.kin(q)[0]
        start_error = rob.task_error(target, x)
        for s in range(1, steps + 1):
            goal = x + start_error * s / steps
            for _ in range(60):
                xq, J = self.model.kin(q)
                error = rob.task_error(goal, xq)
                if np.linalg.norm(error) < 1e-13:
                    break
                q = q + self.model.pinv(J) @ error
        assert np.linalg.norm(rob.task_error(target, self.model.kin(q)[0])) < 1e-10, "IK failed"
        return q

    def random_point(self, rng, surface):
        m = self.model.m
        t = rng.uniform(0.01, PERIOD)
        u = rng.normal(size=m)
        radius = TUBE * (1 if surface else rng.uniform() ** (1 / m))
        offset = radius * u / np.linalg.norm(u)
        centre = self.centre[int(np.argmin(np.abs(self.times - t)))]
        q = self.solve(self.model.trajectory(t)[0], centre.copy())
        q = self.solve(self.model.trajectory(t)[0] + offset, q, steps=max(1, int(np.ceil(TUBE / 0.01))))
        free = self.model.free_joints
        if free:
            q[free] = self.q_start[free] + rng.uniform(-self.free_radius, self.free_radius, size=len(free))
        return t, q


def comparison_system(F, alpha, d, d_max, Xbar, Vbar, x0, follows=None):
    """A, b, y0 and the row (v0, vX, alpha, 1) of (V), as docs/certificate.md section 6 writes them;
    `follows`: D / d_min is the bounds' pattern P (default: equal gains, for bounds without one)."""
    sD = np.sqrt(d_max / d)
    if follows is None:
        follows = d_max <= d * (1 + 1e-12)
    PX = F["PL"] + F["PQ"] * Xbar
    P0P, PXP = F["P0P"], F["PLP"] + F["PQP"] * Xbar
    if follows:
        JP0, JPX = F["JP0"], F["JPL"] + F["JPQ"] * Xbar
    else:
        JP0, JPX = F["kJ"] * P0P, F["kJ"] * PXP
    v0, vX = P0P / d, PXP / d
    cM = F["DJ0"] + F["kdJp1"] * K * Xbar + F["kJKJ"] + alpha + F["kG"] / d
    cC = 2 * F["GamV0"] + 2 * F["kGam"] * F["kJpK"] * Xbar + F["kGam"] * Vbar + F["kMB"]
    cE = sD * (cM + cC) + F["PD"] / d
    A = np.array([
        [-K + JPX / d, alpha * F["kJ"], F["kJ"]],
        [vX + (F["GL"] + F["kG"] * vX) / (alpha * d), -alpha + F["kG"] / d, 1 + F["kG"] / (alpha * d)],
        [cE * vX + sD * F["GL"] / d, cE * alpha, -d / F["lambda_max_M"] + cE],
    ])
    b = np.array([JP0 / d, v0 + (F["G0"] + F["kG"] * v0) / (alpha * d),
                  cE * v0 + (sD * F["G0"] + F["P1"]) / d + sD * F["FC"]])
    y0 = np.array([x0, 0.0, (F["P0"] + PX * x0) / d])
    return A, b, y0, v0, np.array([vX, alpha, 1.0])


class Loop:
    """The continuous loop in (q, qd, xi), Radau with the fast loop's Jacobian."""

    def __init__(self, model, d, alpha):
        self.model, self.d, self.ki = model, np.asarray(d, float), alpha * np.asarray(d, float)

    def signals(self, t, y):
        n, mo = self.model.n, self.model
        q, qd, xi = y[:n], y[n:2 * n], y[2 * n:]
        x, J = mo.kin(q)
        xe = mo.task_error(t, x)
        Jp = mo.pinv(J)
        return q, qd, xi, xe, Jp @ (mo.trajectory(t)[1] + mo.K @ xe), J, Jp

    def rhs(self, t, y):
        q, qd, xi, _, vd, _, _ = self.signals(t, y)
        tau = self.d * (vd - qd) + self.ki * xi
        qdd = self.model.rob.forward_dynamics(q, qd, tau)
        return np.concatenate([qd, qdd, vd - qd])

    def jac(self, t, y):
        n = self.model.n
        _, _, _, _, _, J, Jp = self.signals(t, y)
        Minv = np.linalg.inv(self.model.rob.mass_matrix(y[:n]))
        dvd_dq = -Jp @ self.model.K @ J
        jac = np.zeros((3 * n, 3 * n))
        jac[:n, n:2 * n] = np.eye(n)
        jac[n:2 * n, :n] = (Minv * self.d) @ dvd_dq
        jac[n:2 * n, n:2 * n] = -Minv * (self.d + self.model.rob.friction_slope(y[n:2 * n]))
        jac[n:2 * n, 2 * n:] = Minv * self.ki
        jac[2 * n:, :n] = dvd_dq
        jac[2 * n:, n:2 * n] = -np.eye(n)
        return jac

    def start(self, region):
        """|x~(0)| = z0 (1 - 1e-9) towards the circle's centre, v~ = 0, xit = 0."""
        mo = self.model
        xd = mo.trajectory(0.0)[0]
        towards = mo.trajectory.x0 - xd
        q0 = region.solve(xd + Z0 * (1 - 1e-9) * towards / np.linalg.norm(towards), region.q_start.copy(), steps=4)
        vd0 = self.signals(0.0, np.concatenate([q0, np.zeros(2 * mo.n)]))[4]
        return np.concatenate([q0, vd0, mo.g(q0) / self.ki])

    def run(self, y0, t_end, dt=2e-3):
        """Times and, per time, |x~|, |xit|, |v~|, the free joints' drift |q_W - q_W(0)| and then each
        joint's |tau|."""
        ts = np.arange(0.0, t_end + 1e-12, dt)
        sol = solve_ivp(self.rhs, (0.0, t_end), y0, method="Radau", t_eval=ts, rtol=1e-9, atol=1e-11, jac=self.jac)
        assert sol.success, sol.message
        n, mo = self.model.n, self.model
        rows = []
        for t, y in zip(sol.t, sol.y.T):
            q, qd, xi, xe, vd, _, _ = self.signals(t, y)
            torque = np.abs(self.d * (vd - qd) + self.ki * xi)
            rows.append([np.linalg.norm(xe), np.linalg.norm(xi - mo.g(q) / self.ki), np.linalg.norm(vd - qd),
                         np.linalg.norm(q[mo.free_joints] - y0[:n][mo.free_joints]) if mo.free_joints else 0.0,
                         *torque])
        return sol.t, np.array(rows)


def bound_values(result):
    """{symbol: value} of `robofmu certificate --json`'s bounds."""
    return {key: extreme["value"] for key, extreme in result["bounds"].items()}


def drive_trains(result):
    """{field: per-joint values} of the drive trains `robofmu certificate --json` certified, for Model."""
    return {field: [joint["drive"][field] for joint in result["joints"]] for field in reference.DRIVE_FIELDS}


def free_joints(result):
    """The 0-based joints the task does not move, from `robofmu certificate --json`."""
    space = result["null_space"]
    return [j - 1 for j in space["joints"]] if space["kind"] == "free_joints" else []
