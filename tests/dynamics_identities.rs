//! The dynamics algorithms checked against each other and against finite
//! differences (Pinocchio's own test strategy), on every shipped robot.

mod common;

use common::{States, relative_error, robots};
use nalgebra::DMatrix;
use robofmu::dynamics::{aba, coriolis_matrix, crba, gravity, rnea};
use robofmu::{Robot, Workspace};

const STATES: usize = 25;

fn mass_matrix(robot: &Robot, q: &[f64]) -> DMatrix<f64> {
    crba(robot, &mut Workspace::new(robot), q).clone()
}

/// dM/dq_k by a central difference (step h: error O(h^2) ~ 1e-10 relative).
fn mass_matrix_derivative(robot: &Robot, q: &[f64], direction: &[f64], h: f64) -> DMatrix<f64> {
    let shifted = |s: f64| -> Vec<f64> { q.iter().zip(direction).map(|(q, d)| q + s * d).collect() };
    (mass_matrix(robot, &shifted(h)) - mass_matrix(robot, &shifted(-h))) / (2.0 * h)
}

/// Runs `check` at `count` random configurations q of every robot, drawn from
/// `States::new(seed)`, which `check` draws its other inputs from; it gets the robot's
/// name for its messages and a workspace for the robot.
fn at_random_states(
    seed: u64,
    count: usize,
    mut check: impl FnMut(&str, &Robot, &mut Workspace, &[f64], &mut States),
) {
    let mut states = States::new(seed);
    for (name, robot) in robots() {
        let mut ws = Workspace::new(&robot);
        for _ in 0..count {
            let q = states.q(&robot);
            check(name, &robot, &mut ws, &q, &mut states);
        }
    }
}

#[test]
fn crba_columns_equal_rnea_of_unit_accelerations() {
    at_random_states(1, STATES, |name, robot, ws, q, _| {
        let zero = vec![0.0; robot.dof()];
        let m = crba(robot, ws, q).clone();
        let g = gravity(robot, ws, q).clone();
        for j in 0..robot.dof() {
            let mut e = zero.clone();
            e[j] = 1.0;
            let column = rnea(robot, ws, q, &zero, &e) - &g;
            let err = relative_error(column.iter(), m.column(j).iter());
            assert!(
                err < 1e-12,
                "{name}: column {j} of M differs from RNEA by {err:e}"
            );
        }
        assert!((&m - m.transpose()).amax() == 0.0, "{name}: M is not symmetric");
    });
}

#[test]
fn aba_inverts_rnea() {
    at_random_states(2, STATES, |name, robot, ws, q, states| {
        let qd = states.vector(robot, 2.0);
        let qdd = states.vector(robot, 5.0);
        let tau: Vec<f64> = rnea(robot, ws, q, &qd, &qdd).iter().copied().collect();
        let back = aba(robot, ws, q, &qd, &tau);
        let err = relative_error(back.iter(), qdd.iter());
        assert!(
            err < 1e-12,
            "{name}: ABA(RNEA(qdd)) differs from qdd by {err:e} at q = {q:?}"
        );
    });
}

#[test]
fn aba_equals_mass_matrix_solve() {
    at_random_states(3, STATES, |name, robot, ws, q, states| {
        let qd = states.vector(robot, 2.0);
        let tau = states.vector(robot, 20.0);
        let zero = vec![0.0; robot.dof()];
        let bias = rnea(robot, ws, q, &qd, &zero).clone();
        let m = crba(robot, ws, q).clone();
        let expected = m
            .cholesky()
            .unwrap()
            .solve(&(nalgebra::DVector::from_column_slice(&tau) - bias));
        let qdd = aba(robot, ws, q, &qd, &tau);
        let err = relative_error(qdd.iter(), expected.iter());
        assert!(err < 1e-10, "{name}: ABA differs from M^-1 (tau - b) by {err:e}");
    });
}

#[test]
fn coriolis_and_gravity_reproduce_rnea() {
    at_random_states(4, STATES, |name, robot, ws, q, states| {
        let qd = states.vector(robot, 2.0);
        let zero = vec![0.0; robot.dof()];
        let c = coriolis_matrix(robot, ws, q, &qd).clone();
        let g = gravity(robot, ws, q).clone();
        let expected = rnea(robot, ws, q, &qd, &zero).clone();
        let err = relative_error(
            (c * nalgebra::DVector::from_column_slice(&qd) + &g).iter(),
            expected.iter(),
        );
        assert!(
            err < 1e-12,
            "{name}: C qd + g differs from RNEA(q, qd, 0) by {err:e}"
        );
        let g_rnea = rnea(robot, ws, q, &zero, &zero);
        let err = relative_error(g.iter(), g_rnea.iter());
        assert!(err < 1e-12, "{name}: g differs from RNEA(q, 0, 0) by {err:e}");
    });
}

#[test]
fn non_default_gravity_enters_every_algorithm() {
    let mut states = States::new(7);
    for (name, mut robot) in robots() {
        robot.gravity = nalgebra::Vector3::new(1.5, -2.0, -9.0);
        let mut ws = Workspace::new(&robot);
        let q = states.q(&robot);
        let zero = vec![0.0; robot.dof()];
        let g = gravity(&robot, &mut ws, &q).clone();
        let g_rnea = rnea(&robot, &mut ws, &q, &zero, &zero).clone();
        assert!(relative_error(g.iter(), g_rnea.iter()) < 1e-12, "{name}");
        // At rest under tau = g(q) the arm does not accelerate.
        let qdd = aba(&robot, &mut ws, &q, &zero, g.as_slice());
        assert!(
            qdd.amax() < 1e-9,
            "{name}: holding torque accelerates the arm: {qdd}"
        );
        // Reversing gravity reverses g.
        robot.gravity = -robot.gravity;
        let reversed = gravity(&robot, &mut ws, &q);
        assert!(relative_error((-reversed).iter(), g.iter()) < 1e-12, "{name}");
    }
}

#[test]
fn mass_matrix_rate_minus_twice_coriolis_is_skew() {
    at_random_states(5, STATES, |name, robot, ws, q, states| {
        let qd = states.vector(robot, 2.0);
        let m_dot = mass_matrix_derivative(robot, q, &qd, 1e-5);
        let c = coriolis_matrix(robot, ws, q, &qd);
        let n = &m_dot - c * 2.0;
        let scale = m_dot.amax().max(1.0);
        let asymmetry = (&n + n.transpose()).amax() / scale;
        assert!(
            asymmetry < 1e-8,
            "{name}: dM/dt - 2C is not skew (symmetric part {asymmetry:e})"
        );
    });
}

/// C_ij = sum_k Gamma_ijk qd_k, Gamma_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2:
/// the Christoffel form itself, from finite differences of M.
#[test]
fn coriolis_equals_christoffel_symbols_of_mass_matrix() {
    at_random_states(6, 5, |name, robot, ws, q, states| {
        let n = robot.dof();
        let qd = states.vector(robot, 2.0);
        let dm: Vec<DMatrix<f64>> = (0..n)
            .map(|k| {
                let mut e = vec![0.0; n];
                e[k] = 1.0;
                mass_matrix_derivative(robot, q, &e, 1e-5)
            })
            .collect();
        let christoffel = DMatrix::from_fn(n, n, |i, j| {
            (0..n)
                .map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * qd[k])
                .sum()
        });
        let c = coriolis_matrix(robot, ws, q, &qd);
        let err = relative_error(c.iter(), christoffel.iter());
        assert!(
            err < 1e-8,
            "{name}: C differs from the Christoffel form by {err:e}"
        );
    });
}
