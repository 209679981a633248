//! Following a desired trajectory by inverse kinematics from a start configuration,
//! checking that the arm stays inside its joint limits and away from singularities.

use super::ready_pose::{Conditioning, joint_range};
use crate::control::trajectory::Trajectory;
use crate::kinematics::InverseKinematics;
use crate::model::Robot;
use crate::workspace::Workspace;

/// Longest straight move of the IK target between two solves (m or rad).
pub const CONTINUATION_STEP: f64 = 0.005;

/// What a followed path may not cross.
#[derive(Clone, Copy, Debug)]
pub struct PathLimits {
    /// Every joint stays this fraction of its range away from its limits.
    pub limit_margin: f64,
    /// The conditioning (see [`Conditioning`]) stays above this.
    pub least_conditioning: f64,
}

/// The configurations at `times` along `trajectory`, each solved from the one before
/// (the first from `q0`). The error says where (`at(t)`) and why the path failed.
#[allow(clippy::too_many_arguments)]
pub fn follow_path(
    robot: &Robot,
    ws: &mut Workspace,
    trajectory: &Trajectory,
    times: &[f64],
    at: &dyn Fn(f64) -> String,
    q0: &[f64],
    conditioning: &mut Conditioning,
    limits: PathLimits,
) -> Result<Vec<Vec<f64>>, String> {
    let mut ik = InverseKinematics::new(conditioning.space(), robot);
    let mut q = q0.to_vec();
    let mut samples = Vec::with_capacity(times.len());
    for &t in times {
        let (xd, _, _) = trajectory.at(t);
        ik.follow(robot, ws, &xd, &mut q, CONTINUATION_STEP)
            .map_err(|e| format!("{} {e}", at(t)))?;
        for (i, &qi) in q.iter().enumerate() {
            let (lo, hi) = joint_range(robot, i);
            let margin = limits.limit_margin * (hi - lo);
            let limited = robot.joints[i].limits.has_position_limits();
            if limited && !(qi > lo + margin && qi < hi - margin) {
                return Err(format!(
                    "joint '{}' reaches {qi:.4} {}, within {} of its range of its limits [{lo}, {hi}]",
                    robot.joints[i].name,
                    at(t),
                    limits.limit_margin
                ));
            }
        }
        let here = conditioning.at(robot, ws, &q).unwrap_or(0.0);
        if here < limits.least_conditioning {
            return Err(format!(
                "the arm nears a singularity {} (conditioning {here:.3}, at least {:.3} wanted)",
                at(t),
                limits.least_conditioning
            ));
        }
        samples.push(q.clone());
    }
    Ok(samples)
}
