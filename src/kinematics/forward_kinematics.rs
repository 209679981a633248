use crate::model::Robot;
use crate::spatial::Transform;
use crate::workspace::Workspace;

/// Places every joint frame and the tip in the world (root link) frame:
/// `o_M_i = o_M_{i-1} * M_i(q_i)`, written to `ws.placements` and `ws.tip_placement`.
///
/// # Panics
/// If `q` does not have one entry per joint.
pub fn forward_kinematics(robot: &Robot, ws: &mut Workspace, q: &[f64]) {
    assert_eq!(q.len(), robot.dof(), "q has one entry per joint");
    let mut parent = Transform::IDENTITY;
    for (i, joint) in robot.joints.iter().enumerate() {
        parent = joint.place(&parent, q[i]);
        ws.placements[i] = parent;
    }
    ws.tip_placement = parent * robot.tip_placement;
}

/// The world-frame motion subspace S_i of every joint from `ws.placements`
/// (a unit twist about or along the joint axis), written to `ws.axes`.
pub fn motion_subspaces(robot: &Robot, ws: &mut Workspace) {
    for (i, joint) in robot.joints.iter().enumerate() {
        ws.axes[i] = joint.world_motion_subspace(&ws.placements[i]);
    }
}

/// The world placement of URDF link `link` (an index into `robot.links`), after
/// [`forward_kinematics`].
pub fn link_placement(robot: &Robot, ws: &Workspace, link: usize) -> Transform {
    let frame = &robot.links[link];
    match frame.joint {
        Some(j) => ws.placements[j] * frame.placement,
        None => frame.placement,
    }
}
