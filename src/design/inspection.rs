//! The model at one state: every quantity `robofmu inspect --q` prints, computed once for
//! every front end (the CLI prints its JSON, the Python module hands it to numpy).

use crate::dynamics::{aba, coriolis_matrix, crba, gravity, rnea};
use crate::kinematics::{TaskKinematics, TaskSpace, jacobian};
use crate::{Robot, Workspace};
use nalgebra::{DVector, Dim, Matrix, RawStorage};
use serde_json::{Value, json};

/// The model at (q, qd, qdd, tau): `json` with the keys robot, joints, locked_joints, dof,
/// task, armature, friction, M, C, g, rnea, aba, tip_pose, J, x, J_task, Jdot_qd (matrices
/// as arrays of rows; J_task and Jdot_qd null where the task Jacobian is singular, and
/// `singular` then says why).
pub struct Inspection {
    pub json: Value,
    pub singular: Option<String>,
}

/// Inspects `robot` at a state whose vectors have one entry per joint (check them with
/// `Robot::check_len`, naming them as the caller's user knows them).
pub fn inspect(
    robot: &Robot,
    task: TaskSpace,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    tau: &[f64],
) -> Inspection {
    let mut ws = Workspace::new(robot);
    let m = rows(crba(robot, &mut ws, q));
    let c = rows(coriolis_matrix(robot, &mut ws, q, qd));
    let g = column(gravity(robot, &mut ws, q));
    let tau_rnea = column(rnea(robot, &mut ws, q, qd, qdd));
    let qdd_aba = column(aba(robot, &mut ws, q, qd, tau));
    let j = rows(jacobian(robot, &mut ws, q));
    let tip_pose = rows(&ws.tip_placement.to_homogeneous());
    let mut task_kinematics = TaskKinematics::new(task, robot);
    let (j_task, drift, singular) = match task_kinematics.compute(robot, &mut ws, q, qd) {
        Ok(()) => (
            rows(&task_kinematics.jacobian),
            column(&task_kinematics.drift),
            None,
        ),
        Err(singular) => (Value::Null, Value::Null, Some(singular.to_string())),
    };
    let json = json!({
        "robot": robot.name,
        "joints": robot.joints.iter().map(|j| &j.name).collect::<Vec<_>>(),
        "locked_joints": robot.locked_joints,
        "dof": robot.dof(),
        "task": task.to_string(),
        "armature": robot.joints.iter().map(|j| j.drive.armature).collect::<Vec<_>>(),
        "friction": robot.joints.iter().zip(qd).map(|(j, &v)| j.drive.friction(v)).collect::<Vec<_>>(),
        "M": m,
        "C": c,
        "g": g,
        "rnea": tau_rnea,
        "aba": qdd_aba,
        "tip_pose": tip_pose,
        "J": j,
        "x": column(&task_kinematics.x),
        "J_task": j_task,
        "Jdot_qd": drift,
    });
    Inspection { json, singular }
}

fn rows<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> Value {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<_>>())
        .collect()
}

fn column(v: &DVector<f64>) -> Value {
    v.iter().copied().collect()
}
