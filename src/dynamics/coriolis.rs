use super::world_bodies;
use crate::model::Robot;
use crate::spatial::{Force, Motion};
use crate::workspace::Workspace;
use nalgebra::{DMatrix, Matrix3, Vector3};

/// The Christoffel-consistent Coriolis matrix C(q, qd), so that C qd is the
/// velocity-product torque and dM/dt - 2C is skew-symmetric, written to `ws.coriolis`.
///
/// Echeandia & Wensing 2021 (the form Pinocchio's computeCoriolisMatrix uses):
/// C = sum_k J_k^T (I_k dJ_k + B_k J_k) with
/// B_k = 1/2 [(v_k x*) I_k - I_k (v_k x) + (I_k v_k) xbar], (f xbar) m = m x* f.
/// With everything in the world frame B_k is
/// 1/2 [[0, -[hd + fl]], [[hd - fl], dI - [n]]], where (fl, n) = I_k v_k,
/// hd = m v + w x h is the rate of the first moment and dI the rate of the
/// rotational inertia. Sums over the subtree of each joint give, for a >= b,
/// C_ab = S_a . (I^c_a dS_b + B^c_a S_b) and C_ba = S_b . (I^c_a dS_a + B^c_a S_a).
pub fn coriolis_matrix<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64], qd: &[f64]) -> &'w DMatrix<f64> {
    let n = robot.dof();
    assert_eq!(qd.len(), n, "qd has one entry per joint");
    world_bodies(robot, ws, q);
    let mut v = Motion::ZERO;
    for i in 0..n {
        v += ws.axes[i] * qd[i];
        ws.velocities[i] = v;
        ws.axis_rates[i] = v.cross(&ws.axes[i]);
    }
    // Subtree sums of the blocks of B: hd + fl, hd - fl, n and dI.
    let mut sum_plus = Vector3::zeros();
    let mut sum_minus = Vector3::zeros();
    let mut momentum = Vector3::zeros();
    let mut inertia_rate = Matrix3::zeros();
    for j in (0..n).rev() {
        let body = ws.inertias[j];
        let vj = ws.velocities[j];
        let h = body.mass * vj.lin + vj.ang.cross(&body.first_moment);
        let f = body.mul_motion(&vj);
        sum_plus += h + f.lin;
        sum_minus += h - f.lin;
        momentum += f.ang;
        // z = [w] I - [l][y] with [l][y] = y l^T - (l . y) 1, by columns.
        let (w, l, y) = (&vj.ang, &vj.lin, &body.first_moment);
        let r = &body.rotational;
        let mut z = Matrix3::from_columns(&[
            w.cross(&r.column(0)),
            w.cross(&r.column(1)),
            w.cross(&r.column(2)),
        ]) - y * l.transpose();
        let along = l.dot(y);
        for k in 0..3 {
            z[(k, k)] += along;
        }
        inertia_rate += z + z.transpose();

        ws.composites[j] = body;
        if j + 1 < n {
            let child = ws.composites[j + 1];
            ws.composites[j] += child;
        }
        let composite = &ws.composites[j];
        let s = ws.axes[j];
        let b_times = |m: &Motion| Force {
            lin: -0.5 * sum_plus.cross(&m.ang),
            ang: 0.5 * (sum_minus.cross(&m.lin) + inertia_rate * m.ang - momentum.cross(&m.ang)),
        };
        let column = composite.mul_motion(&ws.axis_rates[j]) + b_times(&s);
        for a in 0..=j {
            ws.coriolis[(a, j)] = ws.axes[a].dot(&column);
        }
        let row_rates = composite.mul_motion(&s);
        let row_axes = Force {
            lin: -0.5 * sum_minus.cross(&s.ang),
            ang: 0.5 * (sum_plus.cross(&s.lin) + inertia_rate * s.ang + momentum.cross(&s.ang)),
        };
        for b in 0..j {
            ws.coriolis[(j, b)] = ws.axis_rates[b].dot(&row_rates) + ws.axes[b].dot(&row_axes);
        }
    }
    &ws.coriolis
}
