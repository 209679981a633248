//! The loop's start on the desired trajectory.

use super::input::DesignInput;
use crate::Workspace;
use crate::kinematics::InverseKinematics;
use nalgebra::DVector;

/// q0 by inverse kinematics from the input's q0 to xd(t0) (the branch connected to it),
/// qd0 = J^+ xd_dot(t0).
pub fn start_on_trajectory(input: &DesignInput) -> Result<(Vec<f64>, Vec<f64>), String> {
    let robot = &input.robot;
    let mut ws = Workspace::new(robot);
    let mut ik = InverseKinematics::new(input.space, robot);
    let (xd, xd_dot, _) = input.trajectory.at(input.trajectory.t_start);
    let mut q0 = input.q0.clone();
    ik.follow(robot, &mut ws, &xd, &mut q0, 0.02)
        .map_err(|e| format!("the trajectory's start is not reached from --q0: {e}"))?;
    ik.evaluate(robot, &mut ws, &q0).map_err(|e| e.to_string())?;
    let j = &ik.task.jacobian;
    let qd0 = (j * j.transpose())
        .cholesky()
        .map(|c| j.transpose() * c.solve(&DVector::from_column_slice(&xd_dot)))
        .ok_or("the task Jacobian is singular at the trajectory's start")?;
    Ok((q0, qd0.iter().copied().collect()))
}
