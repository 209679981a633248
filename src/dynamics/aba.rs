use super::world_bodies;
use crate::model::Robot;
use crate::spatial::Motion;
use crate::workspace::Workspace;
use nalgebra::{DVector, Vector6};

/// Forward dynamics by the articulated-body algorithm (Featherstone 2008, table 7.1),
/// qdd = M(q)^-1 (tau - C(q, qd) qd - g(q)), written to `ws.qdd`. In the world
/// frame the articulated inertias of a child add to its parent without a transform:
/// I^A_{i-1} += I^A_i - U_i U_i^T / D_i with U_i = I^A_i S_i, D_i = S_i . U_i + armature_i
/// (Pinocchio adds the armature to D the same way).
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
    for i in 0..n {
        let joint_velocity = ws.axes[i] * qd[i];
        v += joint_velocity;
        // The velocity-product acceleration c_i, kept in `accelerations` until pass 3.
        ws.accelerations[i] = v.cross(&joint_velocity);
        let inertia = &ws.inertias[i];
        ws.articulated[i] = inertia.to_matrix();
        ws.bias_forces[i] = v.cross_force(&inertia.mul_motion(&v)).to_vector();
    }
    for i in (0..n).rev() {
        let s = ws.axes[i].to_vector();
        let u_axis = ws.articulated[i] * s;
        let d = s.dot(&u_axis) + robot.joints[i].drive.armature;
        let u = tau[i] - s.dot(&ws.bias_forces[i]);
        ws.articulated_axes[i] = u_axis;
        ws.axis_inertias[i] = d;
        ws.bias_torques[i] = u;
        if i > 0 {
            // I^a = I^A - U U^T / D and p^a = p + I^a c + U u / D = p + I^A c + U (u - U.c) / D:
            // one 6x6 product by c instead of two.
            let c = ws.accelerations[i].to_vector();
            let bias = ws.bias_forces[i] + ws.articulated[i] * c + u_axis * ((u - u_axis.dot(&c)) / d);
            let mut reduced = ws.articulated[i];
            reduced.ger(-1.0 / d, &u_axis, &u_axis, 1.0);
            ws.articulated[i - 1] += reduced;
            ws.bias_forces[i - 1] += bias;
        }
    }
    let mut a = Vector6::new(
        -robot.gravity.x,
        -robot.gravity.y,
        -robot.gravity.z,
        0.0,
        0.0,
        0.0,
    );
    for i in 0..n {
        a += ws.accelerations[i].to_vector();
        let qdd = (ws.bias_torques[i] - ws.articulated_axes[i].dot(&a)) / ws.axis_inertias[i];
        a += ws.axes[i].to_vector() * qdd;
        ws.qdd[i] = qdd;
    }
    &ws.qdd
}
