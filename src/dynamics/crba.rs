use crate::kinematics::{forward_kinematics, motion_subspaces};
use crate::model::Robot;
use crate::spatial::Inertia;
use crate::workspace::Workspace;
use nalgebra::DMatrix;

/// The joint-space mass matrix by the composite-rigid-body algorithm (Featherstone
/// 2008, table 6.2), full and symmetric, written to `ws.mass_matrix`:
/// M_ij = S_i . (I^c_j S_j) for i <= j, with I^c_j = sum_{k>=j} I_k the inertia of
/// everything joint j moves, plus each joint's armature on the diagonal. In the world
/// frame the composite adds each body as the backward pass reaches it, and the upper
/// triangle is computed column by column (contiguous) and mirrored at the end.
pub fn crba<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64]) -> &'w DMatrix<f64> {
    forward_kinematics(robot, ws, q);
    motion_subspaces(robot, ws);
    let n = robot.dof();
    let mut composite = Inertia::ZERO;
    for j in (0..n).rev() {
        composite += robot.bodies[j].transformed(&ws.placements[j]);
        let f = composite.mul_motion(&ws.axes[j]);
        let column = &mut ws.mass_matrix.as_mut_slice()[j * n..(j + 1) * n];
        for (m, s) in column.iter_mut().zip(&ws.axes[..j]) {
            *m = s.dot(&f);
        }
        column[j] = ws.axes[j].dot(&f) + robot.joints[j].drive.armature;
    }
    for j in 0..n {
        for i in j + 1..n {
            ws.mass_matrix[(i, j)] = ws.mass_matrix[(j, i)];
        }
    }
    &ws.mass_matrix
}
