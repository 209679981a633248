use super::{RpySingularity, TaskKinematics};
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::DMatrix;

/// The partial derivatives dJ/dq_k (m x n each) of the task Jacobian at q, written to
/// `derivatives` (one per joint). Column j of dJ/dq_k is the Hessian
/// h_kj = d^2 x / dq_k dq_j, read from the drift (dJ/dt) u = sum_kj h_kj u_k u_j by
/// polarisation: h_kk = drift(e_k), 2 h_kj = drift(e_k + e_j) - h_kk - h_jj. Exact, no
/// finite differences, and one forward kinematics for all the drifts; `task` is left
/// evaluated at q (x and J) with the last direction's drift.
pub fn jacobian_derivatives(
    task: &mut TaskKinematics,
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    derivatives: &mut [DMatrix<f64>],
) -> Result<(), RpySingularity> {
    let n = robot.dof();
    assert_eq!(derivatives.len(), n, "one derivative per joint");
    let mut direction = vec![0.0; n];
    task.compute_at_rest(robot, ws, q)?;
    for k in 0..n {
        direction[k] = 1.0;
        task.compute_drift(ws, &direction);
        direction[k] = 0.0;
        derivatives[k].set_column(k, &task.drift);
    }
    for k in 0..n {
        for j in k + 1..n {
            direction[k] = 1.0;
            direction[j] = 1.0;
            task.compute_drift(ws, &direction);
            direction[k] = 0.0;
            direction[j] = 0.0;
            let h = (&task.drift - derivatives[k].column(k) - derivatives[j].column(j)) * 0.5;
            derivatives[k].set_column(j, &h);
            derivatives[j].set_column(k, &h);
        }
    }
    Ok(())
}
