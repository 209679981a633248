//! Rigid-body dynamics M(q) qdd + C(q, qd) qd + g(q) = tau (Featherstone 2008,
//! ch. 5-7). RNEA, ABA, the Coriolis matrix and gravity work in the world (root link)
//! frame, so that composite quantities add without frame changes (Pinocchio's WORLD
//! convention); CRBA works in the joint frames (Pinocchio's LOCAL), where joints about
//! a coordinate axis make its products a few entries, and on chains of more than 8
//! joints in the world frame, whose cost per entry of M is lower.

mod aba;
mod checked_robot;
mod coriolis;
mod crba;
mod gravity;
mod rnea;

pub use aba::aba;
pub use coriolis::coriolis_matrix;
pub use crba::crba;
pub use gravity::gravity;
pub use rnea::rnea;

use crate::kinematics::{forward_kinematics, motion_subspaces};
use crate::model::Robot;
use crate::workspace::Workspace;

/// The shared first pass: joint placements, motion subspaces and body inertias,
/// all in the world frame.
fn world_bodies(robot: &Robot, ws: &mut Workspace, q: &[f64]) {
    forward_kinematics(robot, ws, q);
    motion_subspaces(robot, ws);
    for (i, body) in robot.bodies.iter().enumerate() {
        ws.inertias[i] = body.transformed(&ws.placements[i]);
    }
}
