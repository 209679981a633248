"""`robofmu certificate` (docs/certificate.md) against Pinocchio and the simulated loop.

(a) Every inequality of the doc's sections 5 and 6 -- (B1)-(B8), (V) and the rows (D1)-(D3) of the
comparison system -- at random states of the region, with the bound values `robofmu certificate
--json` reports. Each state is drawn here, independently of robofmu: a region point (t, q) by
inverse kinematics of xd(t) + offset (and, for the PUMA 560, a wrist offset in its box), gains
d_i, alpha, and the loop's v~ and xit; every model quantity comes from Pinocchio, qdd from ABA,
the rates of vd and p from central differences along (1, qd). Each row of (C) is taken on the box
of the state itself (Xbar = |x~|, Vbar = |v~|). The identities (E1)-(E7) are checked too, to the
accuracy of those differences, and robofmu's A, b, y0 against the doc's formula.

(b) The continuous loop (solve_ivp Radau, tight tolerances) from the certificate's extreme start,
|x~(t0)| = z0 towards the circle's centre, v~(t0) = 0, xit(t0) = 0, at the threshold gamma and a few
larger ones: max |x~| <= sigma_x, max |x~| after T <= c_x, |v~| <= sigma_v, |xit| <= sigma_xit,
the last period's |(x~, xit, v~)| <= c_zt, each joint's |tau| <= its bound (R9), and the PUMA 560's
wrist drift <= its bound.

The case cicese_friction has drive trains: armature, viscous friction (inside p, kMB in (B5)) and
Coulomb friction (FC, a bounded disturbance in (D3)), and torque limits.
"""

from collections import defaultdict

import numpy as np
import pinocchio as pin
import pytest

from robofmu_scripts.certificate_reference import (
    ALPHA, CASES, FD_T, K, PERIOD, TUBE, Z0, Loop, Model, Region, bound_values, comparison_system, drive_trains,
    free_joints, trajectory_spec,
)

# States checked per case, and the gammas (above each threshold) of the simulated loops.
STATES = {"cicese": 2000, "puma": 1500, "ur5": 1500, "cicese_friction": 2000, "cicese_pattern": 2000}
# The common gamma: with --proportional each joint gets kp_i / min kp times it.
GAMMAS = {"cicese": (400.0, 3000.0, 30000.0), "puma": (500.0, 3000.0, 30000.0), "ur5": (800.0, 3000.0, 30000.0),
          "cicese_friction": (800.0, 3000.0, 30000.0), "cicese_pattern": (400.0, 3000.0, 30000.0)}


def joint_gammas(case, gamma):
    """--gamma for the common gamma of a case."""
    kp = np.atleast_1d(CASES[case]["kp"])
    if "--proportional" not in CASES[case]["extra"]:
        return repr(gamma)
    return ",".join(repr(float(k / kp.min() * gamma)) for k in kp)


@pytest.fixture(scope="module")
def certified(certificate):
    """The JSON of `robofmu certificate` for a case, at the threshold and the case's gammas."""

    def run(case):
        spec = CASES[case]
        extra = list(spec["extra"])
        for gamma in GAMMAS[case]:
            extra += ["--gamma", joint_gammas(case, gamma)]
        return certificate(spec["robot"], spec["task"], trajectory_spec(case), TUBE, spec["q0"], K, ALPHA,
                           spec["kp"], Z0, extra)

    return run


@pytest.mark.parametrize("case", CASES)
def test_comparison_system_is_the_docs_formula(certified, case):
    result = certified(case)
    F = bound_values(result)
    for entry in [result["threshold"]] + [r for r in result["at_gains"] if r["holds"]]:
        c = entry["certificate"]
        A, b, y0, v0, v_row = comparison_system(F, ALPHA, c["d_min"], c["d_max"], c["Xbar"], c["Vbar"], Z0,
                                                c["follows_pattern"])
        np.testing.assert_allclose(c["A"], A, rtol=1e-12)
        np.testing.assert_allclose(c["b"], b, rtol=1e-12)
        np.testing.assert_allclose(c["y0"], y0, rtol=1e-12, atol=1e-300)
        # y_inf = -A^-1 b, the box B is feasible, (V) at B is sigma_v, and the box holds B (R3).
        np.testing.assert_allclose(c["y_inf"], -np.linalg.solve(A, b), rtol=1e-9)
        B = np.array(c["B"])
        assert np.all(B >= y0) and np.all(A @ B + b <= 1e-12 * (np.abs(A) @ B + b))
        assert c["sigma_v"] == pytest.approx(v0 + v_row @ B, rel=1e-12)
        assert c["sigma_x"] < c["Xbar"] <= TUBE and c["sigma_v"] < c["Vbar"]
        assert np.all(np.linalg.eigvals(A).real < 0)


@pytest.mark.parametrize("case", CASES)
def test_inequalities_hold_at_random_states_of_the_region(certified, case):
    result = certified(case)
    F = bound_values(result)
    free = free_joints(result)
    model = Model(case, free, drive_trains(result))
    viscous = model.rob.viscous
    TQ = np.array([joint["TQ"]["value"] for joint in result["joints"]])
    pattern = np.array(result["drive_pattern"])
    kp_min = np.min(CASES[case]["kp"])
    TORQUE_MARGIN = result["threshold"]["certificate"]["torque_margin"]
    free_radius = result["null_space"].get("radius", 0.0)
    region = Region(model, CASES[case]["q0"], free_radius)
    rng = np.random.default_rng(7)
    n = model.n
    ratio, residual = defaultdict(float), defaultdict(float)

    def check(name, lhs, rhs):
        ratio[name] = max(ratio[name], lhs / rhs if rhs > 0 else (np.inf if lhs > 0 else 0.0))

    def identity(name, a, b):
        scale = max(np.linalg.norm(a), np.linalg.norm(b), 1e-300)
        residual[name] = max(residual[name], np.linalg.norm(a - b) / scale)

    for k in range(STATES[case]):
        t, q = region.random_point(rng, surface=k % 3 == 0)
        d = kp_min + 10 ** rng.uniform(np.log10(30), 5)
        alpha = rng.choice([0.5, 1.0, 2.0, 5.0])
        weights = pattern.copy()
        if k % 3 == 2:
            # Per-joint gains d_i = d w_i above the bounds' pattern P, min w = 1.
            top = 10 ** rng.uniform(0, 1.5)
            factors = np.concatenate([[1.0, top], rng.uniform(1.0, top, size=n - 2)])
            rng.shuffle(factors)
            weights = pattern * factors
            weights /= weights.min()
            weights = np.maximum(weights, pattern)
        follows = bool(np.all(np.abs(weights - pattern) <= 1e-12 * pattern))
        Dv = d * weights
        loc = model.local(q)
        J, Jp = loc["J"], loc["Jp"]
        _, x1, x2 = model.trajectory(t)
        xe = model.task_error(t, loc["x"])
        X = np.linalg.norm(xe)
        p, vd, a0 = model.p_of(t, loc, xe)
        y = x1 + model.K @ xe
        xit = rng.normal(size=n)
        xit *= 10 ** rng.uniform(-5, -1) * rng.uniform() ** 0.5 / np.linalg.norm(xit)
        if k % 2:
            # Near the quasi-steady state: e = D phi - p small, v~ = D^-1 (p + e) - alpha xit.
            e = rng.normal(size=n)
            e *= d * 10 ** rng.uniform(-8, -1) / np.linalg.norm(e)
            vt = (p + e) / Dv - alpha * xit
        else:
            vt = rng.normal(size=n)
            vt *= 10 ** rng.uniform(-5, -1) * rng.uniform() ** 0.5 / np.linalg.norm(vt)
        qd = vd - vt
        gq = loc["g"]
        Ki = alpha * Dv
        tau = Dv * vt + Ki * (xit + gq / Ki)
        qdd = model.rob.forward_dynamics(q, qd, tau)
        coulomb = model.coulomb(qd)
        Mq = model.rob.mass_matrix(q)
        Minv = np.linalg.inv(Mq)
        Gq = model.G(q)
        # Rates along the motion.
        xe_dot = x1 - J @ qd
        vd_dot = model.along(model.vd, t, q, qd)
        delta = Gq @ qd / Ki
        xit_dot = vt - delta
        phi = vt + alpha * xit
        phi_dot = vd_dot - qdd + alpha * xit_dot
        e = Dv * phi - p
        p_dot = model.along(model.ptilde, t, q, qd)
        e_dot = Dv * phi_dot - p_dot
        # Section 4: identities.
        identity("E1", xe_dot, -model.K @ xe + J @ vt)
        a = vd_dot + alpha * (vt - delta)
        cq = model.cvel(q, qd)
        identity("E3", Mq @ phi_dot + Dv * phi, Mq @ a + cq + viscous * qd + coulomb)
        dJp_v = sum(vt[j] * loc["dJp"][j] for j in range(n))
        identity("E4", vd_dot, a0 - dJp_v @ y + Jp @ model.K @ J @ vt)
        rM = -dJp_v @ y + Jp @ model.K @ J @ vt + alpha * (vt - delta)
        # The viscous friction B qd = B vd - B v~: B vd is inside p, -B v~ joins r_C.
        rC = cq - model.cvel(q, vd) - viscous * vt
        identity("E5", Mq @ a + cq + viscous * qd, p + Mq @ rM + rC)
        identity("E6", e_dot, -Dv * (Minv @ e) + Dv * rM + Dv * (Minv @ (rC + coulomb)) - p_dot)
        if k % 5 == 0:
            slope = np.column_stack([(model.ptilde(t, q + h) - model.ptilde(t, q - h)) / (2 * FD_T)
                                     for h in FD_T * np.eye(n)])
            nominal = model.along(model.ptilde, t, q, vd)
            identity("E7", p_dot, nominal - slope @ vt)
        if free:
            residual["E9 vd_W = 0"] = max(residual["E9 vd_W = 0"], np.abs(vd[free]).max())
        # Section 5: the inequalities, with robofmu's bound values.
        nv = np.linalg.norm(vt)
        check("B1", np.linalg.norm(p), F["P0"] + F["PL"] * X + F["PQ"] * X**2)
        # The bounds marked P are of P^-1 p and P^-1 G (docs/certificate.md, (B1P)).
        check("B1'", np.linalg.norm(J @ (p / pattern)), F["JP0"] + F["JPL"] * X + F["JPQ"] * X**2)
        check("B1P", np.linalg.norm(p / pattern), F["P0P"] + F["PLP"] * X + F["PQP"] * X**2)
        check("B2", np.linalg.norm(Gq @ vd / pattern), F["G0"] + F["GL"] * X)
        check("B2'", np.linalg.norm(Gq @ vt / pattern), F["kG"] * nv)
        check("B3", np.linalg.norm(dJp_v @ y), (F["DJ0"] + F["kdJp1"] * K * X) * nv)
        check("B4", np.linalg.norm(Jp @ model.K @ J @ vt), F["kJKJ"] * nv)
        check("B5", np.linalg.norm(Minv @ rC),
              (2 * F["GamV0"] + 2 * F["kGam"] * F["kJpK"] * X + F["kGam"] * nv + F["kMB"]) * nv)
        check("FC |M^-1 F|", np.linalg.norm(Minv @ coulomb), F["FC"])
        for i in range(n):
            check(f"R9 |p + g|_{i + 1}", abs(p[i] + gq[i]), (1 + TORQUE_MARGIN) * TQ[i])
        check("B6", np.linalg.norm(p_dot), F["P1"] + F["PD"] * nv)
        check("B7", np.linalg.norm(e) ** 2 / F["lambda_max_M"], e @ Minv @ e)
        check("B8", np.linalg.norm(J, 2), F["kJ"])
        if free:
            check("R4 |g_W|", np.linalg.norm(gq[free]), F["kgW"])
        # Section 6: each row of (C) on the state's own box, and (V).
        Z = np.linalg.norm(xit)
        E = np.linalg.norm(e / np.sqrt(Dv)) / np.sqrt(d)
        A, b, _, v0, v_row = comparison_system(F, alpha, d, Dv.max(), X, nv, X, follows)
        state = np.array([X, Z, E])
        rhs = A @ state + b
        rates = [xe @ xe_dot / X, xit @ xit_dot / Z, (e / Dv) @ e_dot / (np.linalg.norm(e / np.sqrt(Dv)) * np.sqrt(d))]
        for i, name in enumerate(["D1", "D2", "D3"]):
            # D+y_i <= (A y + b)_i iff (D+y_i - A_ii y_i) / ((A y + b)_i - A_ii y_i) <= 1 (both sides > 0).
            shift = -A[i, i] * state[i]
            check(name, rates[i] + shift, rhs[i] + shift)
        check("V", nv, v0 + v_row @ state)

    worst = ", ".join(f"{name} {value:.6f}" for name, value in ratio.items())
    print(f"\n{case}: {STATES[case]} states, worst lhs/rhs: {worst}")
    print(f"{case}: largest relative residuals: " + ", ".join(f"{k} {v:.1e}" for k, v in residual.items()))
    # B4 is an equality for K = k I (J^+ J is a projector): rounding may reach 1.
    assert all(value <= 1.0 + 1e-12 for value in ratio.values()), worst
    # The identities hold to the accuracy of the central differences.
    assert residual["E1"] < 1e-10 and residual["E3"] < 1e-8
    assert max(residual["E4"], residual["E5"], residual["E6"], residual["E7"]) < 1e-4, dict(residual)
    if free:
        assert residual["E9 vd_W = 0"] < 1e-12


@pytest.mark.parametrize("case", CASES)
def test_simulated_loop_stays_within_the_certificate(certified, case):
    result = certified(case)
    assert result["threshold"]["gamma"] < min(GAMMAS[case])
    model = Model(case, free_joints(result), drive_trains(result))
    region = Region(model, CASES[case]["q0"], 0.0)
    entries = [result["threshold"]["certificate"]]
    entries += [r["certificate"] for r in result["at_gains"]]
    assert all(r["holds"] for r in result["at_gains"])
    t_end = 2 * PERIOD
    for c in entries:
        d = np.asarray(CASES[case]["kp"], float) + np.array(c["gamma"])
        loop = Loop(model, d, ALPHA)
        t, rows = loop.run(loop.start(region), t_end)
        X, Zt, V, drift = rows[:, :4].T
        torque = rows[:, 4:]
        label = f"{case} gamma = {c['gamma'][0]:.6g}"
        assert X.max() <= c["sigma_x"], label
        assert c["T"] < t_end - PERIOD, label
        assert X[t >= c["T"]].max() <= c["c_x"], label
        assert V.max() <= c["sigma_v"] and Zt.max() <= c["sigma_xit"], label
        last = t >= t_end - PERIOD
        assert np.sqrt(X**2 + Zt**2 + V**2)[last].max() <= c["c_zt"], label
        if c["free_joint_drift"] is not None:
            assert drift.max() <= c["free_joint_drift"], label
        for i, joint in enumerate(c["joint_torque"]):
            assert torque[:, i].max() <= joint["bound"], f"{label}: |tau| of {joint['joint']}"
            assert joint["limit"] is None or joint["bound"] < joint["limit"], label
        print(f"{label}: ultimate |x~| {X[last].max():.3e} <= c_x {c['c_x']:.3e}; max |v~| {V.max():.3e} <= "
              f"{c['sigma_v']:.3e}; max |xit| {Zt.max():.3e} <= {c['sigma_xit']:.3e}")
