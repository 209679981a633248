use super::world_bodies;
use crate::model::Robot;
use crate::spatial::Motion;
use crate::workspace::Workspace;
use nalgebra::{DVector, Matrix6, Vector6};

/// Forward dynamics by the articulated-body algorithm (Featherstone 2008, table 7.1),
/// qdd = M(q)^-1 (tau - C(q, qd) qd - g(q)), written to `ws.qdd`. In the world
/// frame the articulated inertias of a child add to its parent without a transform:
/// I^A_{i-1} += I^A_i - U_i U_i^T / D_i with U_i = I^A_i S_i, D_i = S_i . U_i + armature_i
/// (Pinocchio adds the armature to D the same way).
///
/// The acceleration a_i = b_i + sum_{k<=i} S_k qdd_k splits off its part
/// b_i = -gravity + sum_{k<=i} v_k x S_k qd_k, known after the first pass, into each
/// body's bias force p_i = I_i b_i + v_i x* I_i v_i. The recursion then runs on the
/// remaining accelerations, whose velocity-product terms c_i are zero, so the
/// backward pass needs no product of the articulated inertia with c_i.
///
/// # Panics
/// If a vector does not have one entry per joint.
pub fn aba<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64], qd: &[f64], tau: &[f64]) -> &'w DVector<f64> {
    let n = robot.dof();
    assert!(
        qd.len() == n && tau.len() == n,
        "qd and tau have one entry per joint"
    );
    world_bodies(robot, ws, q);
    let mut v = Motion::ZERO;
    let mut bias_acceleration = Motion::new(-robot.gravity, nalgebra::Vector3::zeros());
    for i in 0..n {
        let joint_velocity = ws.axes[i] * qd[i];
        v += joint_velocity;
        bias_acceleration += v.cross(&joint_velocity);
        let inertia = &ws.inertias[i];
        inertia.write_matrix(&mut ws.articulated[i]);
        let bias = inertia.mul_motion(&bias_acceleration) + v.cross_force(&inertia.mul_motion(&v));
        ws.bias_forces[i] = bias.to_vector();
    }
    for i in (0..n).rev() {
        let s = ws.axes[i].to_vector();
        let (parents, rest) = ws.articulated.split_at_mut(i);
        let articulated = &rest[0];
        let u_axis = mul_axis(articulated, &s);
        let d = dot(&s, &u_axis) + robot.joints[i].drive.armature;
        let u = tau[i] - dot(&s, &ws.bias_forces[i]);
        // The one division per joint, kept off the last pass's chain of dependences.
        let inverse_d = 1.0 / d;
        let (scaled_axis, scaled_torque) = (u_axis * inverse_d, u * inverse_d);
        ws.axis_inertias[i] = d;
        ws.scaled_axes[i] = scaled_axis;
        ws.scaled_torques[i] = scaled_torque;
        if let Some(parent) = parents.last_mut() {
            add_reduced(parent, articulated, &u_axis, &scaled_axis);
            let bias = ws.bias_forces[i] + u_axis * scaled_torque;
            ws.bias_forces[i - 1] += bias;
        }
    }
    // qdd_i = (u_i - U_i . a_{i-1}) / D_i.
    let mut a = Vector6::zeros();
    for i in 0..n {
        let qdd = ws.scaled_torques[i] - dot(&ws.scaled_axes[i], &a);
        a += ws.axes[i].to_vector() * qdd;
        ws.qdd[i] = qdd;
    }
    &ws.qdd
}

// The backward and last passes are chains, each joint waiting on the one before: these
// sum in halves, with shorter chains of additions than nalgebra's running sums.

/// `a s` as the sum of its two 6 x 3 halves.
#[inline]
fn mul_axis(a: &Matrix6<f64>, s: &Vector6<f64>) -> Vector6<f64> {
    a.fixed_columns::<3>(0) * s.fixed_rows::<3>(0) + a.fixed_columns::<3>(3) * s.fixed_rows::<3>(3)
}

/// `u . v` as the sum of its two 3-vector halves.
#[inline]
fn dot(u: &Vector6<f64>, v: &Vector6<f64>) -> f64 {
    u.fixed_rows::<3>(0).dot(&v.fixed_rows::<3>(0)) + u.fixed_rows::<3>(3).dot(&v.fixed_rows::<3>(3))
}

/// `parent += child - u scaled^T`, with scaled = u / d, in one pass over the entries.
#[inline]
fn add_reduced(parent: &mut Matrix6<f64>, child: &Matrix6<f64>, u: &Vector6<f64>, scaled: &Vector6<f64>) {
    for c in 0..6 {
        for r in 0..6 {
            parent[(r, c)] += child[(r, c)] - u[r] * scaled[c];
        }
    }
}
